// The server's life: options checked, the worker pool and timeouts set,
// bound, answering on a thread of its own, stopped and joined; and the
// foreground run of `satinflow serve` until a signal.
#include "server.hpp"

#include <httplib.h>
#include <pthread.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "api.hpp"
#include "listen_backlog.hpp"
#include "satinflow/error.hpp"

namespace satinflow::server {

struct Server::Impl {
    ServerOptions options;
    int workers = 1;
    httplib::Server http;
    std::unique_ptr<Api> api;
    std::thread thread;
    std::atomic<bool> listening_done{false};
    int port = -1;
    bool stopped = false;
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>()) { impl_->options = std::move(options); }

Server::~Server() { stop(); }

void Server::start() {
    Impl& m = *impl_;
    const ServerOptions& o = m.options;
    if (m.thread.joinable() || m.stopped) throw std::runtime_error("the server was started before");
    if (o.port < 0 || o.port > 65535) throw std::runtime_error("port must be in [0, 65535]");
    if (o.workers < 0 || o.workers > 1024) throw std::runtime_error("workers must be in [0, 1024]");
    if (o.max_upload_mb < 1 || o.max_upload_mb > 4096) throw std::runtime_error("max-upload-mb must be in [1, 4096]");
    if (o.timeout_s < 1 || o.timeout_s > 3600) throw std::runtime_error("timeout-s must be in [1, 3600]");
    if (o.max_pixels < 1 || o.store_designs < 1) throw std::runtime_error("max-pixels and the store must be positive");

    // A client that goes away mid-answer must not end the process.
    std::signal(SIGPIPE, SIG_IGN);
    m.workers = o.workers > 0 ? o.workers : std::max(1, int(std::thread::hardware_concurrency()));
    const int workers = m.workers;
    m.http.new_task_queue = [workers] { return new httplib::ThreadPool(size_t(workers)); };
    m.http.set_payload_max_length(size_t(o.max_upload_mb) << 20);
    m.http.set_read_timeout(o.timeout_s, 0);
    m.http.set_write_timeout(o.timeout_s, 0);
    // SO_REUSEADDR alone (httplib's default adds SO_REUSEPORT, with which a
    // second server could share a port that is in use).
    m.http.set_socket_options([](socket_t sock) {
        int yes = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    // A connection holds a worker for as long as it is open: one request a
    // connection (so no worker waits on an idle one and waiting connections
    // are served in turn), and a new connection has 2 s to send it.
    m.http.set_keep_alive_max_count(1);
    m.http.set_keep_alive_timeout(2);
    m.api = std::make_unique<Api>(o, workers);
    m.api->install(m.http);

    if (o.port == 0) {
        m.port = m.http.bind_to_any_port(o.host);
    } else {
        m.port = m.http.bind_to_port(o.host, o.port) ? o.port : -1;
    }
    if (m.port <= 0)
        throw std::runtime_error("cannot listen on " + o.host + ":" + std::to_string(o.port) +
                                 " (in use, or not an address of this machine)");
    // (The library listens with a backlog of 5 connections: see
    // listen_backlog.hpp.)
    widen_listen_backlog(m.port);
    m.thread = std::thread([&m] {
        m.http.listen_after_bind();
        m.listening_done = true;
    });
    while (!m.http.is_running() && !m.listening_done) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

int Server::port() const { return impl_->port; }

void Server::stop() {
    Impl& m = *impl_;
    if (!m.thread.joinable()) return;
    if (!m.stopped) {
        m.stopped = true;
        if (m.http.is_running()) m.http.stop();
    }
    m.thread.join();
}

int run_server(const ServerOptions& options) {
    // SIGINT and SIGTERM are taken by sigwait below, so every thread the
    // server starts has them blocked.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    Server server(options);
    try {
        server.start();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        return int(ExitCode::io_failure);
    }
    const bool loopback = options.host == "127.0.0.1" || options.host == "localhost" || options.host == "::1" ||
                          options.host.rfind("127.", 0) == 0;
    if (!loopback)
        std::fprintf(stderr, "satinflow: warning: listening on %s: every machine that can reach it can use the server\n",
                     options.host.c_str());
    const bool v6 = options.host.find(':') != std::string::npos;
    const int workers = options.workers > 0 ? options.workers : std::max(1, int(std::thread::hardware_concurrency()));
    std::fprintf(stderr, "satinflow: serving on http://%s%s%s:%d/ with %d worker%s (Ctrl-C stops)\n", v6 ? "[" : "",
                 options.host.c_str(), v6 ? "]" : "", server.port(), workers, workers == 1 ? "" : "s");
    int sig = 0;
    sigwait(&signals, &sig);
    std::fprintf(stderr, "satinflow: stopping\n");
    server.stop();
    return 0;
}

}  // namespace satinflow::server
