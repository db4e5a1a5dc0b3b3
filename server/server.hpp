// `satinflow serve`: an HTTP server that digitizes uploaded images and
// lettering and hands out the results (API in docs/server-api.md). It binds
// to loopback unless told otherwise, answers on a fixed pool of worker
// threads, caps the size of a request, the time spent reading and writing
// it and the time spent digitizing it, keeps the latest results in memory
// and serves no file but the page and assets compiled into the program.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace satinflow::server {

struct ServerOptions {
    std::string host = "127.0.0.1";
    int port = 8080;                     // 0: any free port (Server::port() tells which)
    int workers = 0;                     // worker threads; 0: all cores
    int max_upload_mb = 16;              // largest request body, MiB (413 above)
    int timeout_s = 30;                  // socket read/write timeout and wall-clock limit of one digitize
    uint64_t max_pixels = 16'000'000;    // largest image, working image or preview (413 above)
    size_t max_text_chars = 500;         // longest lettering text
    size_t store_designs = 64;           // results kept for GET /api/designs (least recently used go first)
    size_t store_mb = 256;               // ... and their total size, MiB
    bool log = false;                    // one line per request on standard error
};

// A server in this process: start() binds and answers on a thread of its
// own until stop() (or the destructor). Not copyable.
class Server {
public:
    explicit Server(ServerOptions options);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    // Binds (port 0: an ephemeral port) and starts answering; returns once
    // requests are accepted. Throws std::runtime_error when the address
    // cannot be bound or the options are out of range. SIGPIPE is ignored
    // from then on in the whole process (a client may leave mid-answer).
    void start();
    // The bound port (after start()).
    int port() const;
    // Stops accepting, lets the workers finish the requests they hold and
    // joins them. Safe to call more than once.
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Runs a server in the foreground until SIGINT or SIGTERM; prints where it
// listens on standard error. Returns the process exit code.
int run_server(const ServerOptions& options);

}  // namespace satinflow::server
