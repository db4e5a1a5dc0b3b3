// The options of `satinflow serve`.
#include "serve.hpp"

#include <CLI/CLI.hpp>

namespace satinflow {

CLI::App* add_serve_command(CLI::App& app, server::ServerOptions& o) {
    auto* sv = app.add_subcommand("serve", "an HTTP server: digitize images and lettering from a browser or a program");
    sv->add_option("--host", o.host, "address to listen on (loopback unless told otherwise)")->capture_default_str();
    sv->add_option("--port", o.port, "port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
    sv->add_option("--workers", o.workers, "requests answered at once (0: all cores)")
        ->check(CLI::Range(0, 1024))->capture_default_str();
    sv->add_option("--max-upload-mb", o.max_upload_mb, "largest request body in MiB")
        ->check(CLI::Range(1, 4096))->capture_default_str();
    sv->add_option("--timeout-s", o.timeout_s, "socket read/write timeout and wall-clock limit of one digitize, seconds")
        ->check(CLI::Range(1, 3600))->capture_default_str();
    sv->add_option("--max-pixels", o.max_pixels, "largest image, working image, rendered text or preview in pixels")
        ->check(CLI::Range(uint64_t(1), uint64_t(1'000'000'000)))->capture_default_str();
    sv->add_option("--store", o.store_designs, "results kept for download (least recently used go first)")
        ->check(CLI::Range(size_t(1), size_t(100000)))->capture_default_str();
    sv->add_option("--store-mb", o.store_mb, "most MiB the kept results take")
        ->check(CLI::Range(size_t(1), size_t(1) << 20))->capture_default_str();
    sv->add_flag("--log", o.log, "one line per request on standard error");
    return sv;
}

}  // namespace satinflow
