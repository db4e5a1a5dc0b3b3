// `satinflow serve`: the subcommand's options, for main.cpp to add and
// dispatch (the server itself is in server/).
#pragma once

#include "server.hpp"

namespace CLI {
class App;
}

namespace satinflow {

// Adds the subcommand `serve` with its options, which fill `options`.
CLI::App* add_serve_command(CLI::App& app, server::ServerOptions& options);

}  // namespace satinflow
