// The HTTP API on an httplib::Server: the routes of routes.hpp, their
// answers, JSON errors for every failure (httplib's own included) and the
// design store behind GET /api/designs.
#pragma once

#include <memory>

#include "design_store.hpp"
#include "digitize_job.hpp"
#include "routes.hpp"
#include "server.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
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
    // Keeps a result and answers with its JSON and the paths of its files.
    void answer_result(httplib::Response& res, JobResult result, Clock::time_point start);
    // A kept design (404 for an unknown id).
    std::shared_ptr<const StoredDesign> kept(const std::string& id);
    // GET /api/designs/<id>/<file> and /api/designs/<id>/point.
    void answer_kept(const Route& route, const httplib::Request& req, httplib::Response& res);

    ServerOptions options_;
    int workers_;
    JobLimits limits_;
    DesignStore store_;
};

}  // namespace satinflow::server
