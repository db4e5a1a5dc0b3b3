// The HTTP API on an httplib::Server: the routes of routes.hpp, their
// answers, JSON errors for every failure (httplib's own included) and the
// design store behind GET /api/designs.
#pragma once

#include <memory>

#include "design_store.hpp"
#include "digitize_job.hpp"
#include "server.hpp"

namespace httplib {
class Server;
}

namespace satinflow::server {

class Api {
public:
    // `workers`: the size of the server's pool (the pipeline threads of one
    // request are the cores shared among them).
    Api(const ServerOptions& options, int workers);
    // Sets the handlers of `http`; the Api must outlive it.
    void install(httplib::Server& http);

private:
    ServerOptions options_;
    int workers_;
    JobLimits limits_;
    DesignStore store_;
};

}  // namespace satinflow::server
