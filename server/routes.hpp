// Which answer a request path names, decided on the decoded path alone:
// the page, an embedded asset, the API's routes, or nothing (404). The
// query string is not part of the path. Only
// exact names are routes: a path with "..", a backslash, a NUL, a doubled
// or trailing slash or any name outside the tables is no route at all.
#pragma once

#include <string>
#include <string_view>

namespace satinflow::server {

enum class RouteKind {
    none,
    page,         // GET /
    asset,        // GET /assets/<name>
    health,       // GET /api/health
    fonts,        // GET /api/fonts
    digitize,     // POST /api/digitize
    design_file,  // GET /api/designs/<id>/<file>
    point,        // GET /api/designs/<id>/point?x=&y=
    sew,          // POST /api/designs/<id>/sew
};

struct Route {
    RouteKind kind = RouteKind::none;
    std::string asset;  // page and asset: the asset's name
    std::string id;     // design_file, point, sew: the design's id (32 lowercase hex digits)
    std::string file;   // design_file: the file's name ("design.dst", ...)

    // The methods the route answers (HEAD with GET), for 405 and Allow.
    bool allows(std::string_view method) const;
    std::string allow_header() const;
};

Route route_for(std::string_view path);

// Length of a design id in hex digits.
inline constexpr size_t design_id_length = 32;

}  // namespace satinflow::server
