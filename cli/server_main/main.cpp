// satinflow-serve: the server of `satinflow serve`, a program of its own so
// that the others do not load the HTTP library and what it brings (OpenSSL,
// Brotli: some 5 ms of every start). `satinflow serve ...` starts it with
// its own arguments; it takes the same ones.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "serve.hpp"
#include "util/process_setup.hpp"

int main(int argc, char** argv) {
    // (A server lasts: huge pages pay for its second start.)
    satinflow::prepare_process(argv);
    CLI::App app{"satinflow serve: an HTTP server for digitizing"};
    app.require_subcommand(1);
    satinflow::server::ServerOptions options;
    satinflow::add_serve_command(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        std::fprintf(stderr, "satinflow: %s (see --help)\n", e.what());
        return 2;
    }
    return satinflow::server::run_server(options);
}
