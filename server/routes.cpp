// The route table: "/", "/assets/<name>", "/api/health", "/api/fonts",
// "/api/digitize", "/api/designs/<id>/<file>", "/api/designs/<id>/point"
// and "/api/designs/<id>/sew".
#include "routes.hpp"

#include "assets.hpp"
#include "design_store.hpp"

namespace satinflow::server {
namespace {

bool is_design_id(std::string_view s) {
    if (s.size() != design_id_length) return false;
    for (char c : s)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    return true;
}

}  // namespace

bool Route::allows(std::string_view method) const {
    switch (kind) {
    case RouteKind::none: return false;
    case RouteKind::digitize:
    case RouteKind::sew: return method == "POST";
    default: return method == "GET" || method == "HEAD";
    }
}

std::string Route::allow_header() const {
    return kind == RouteKind::digitize || kind == RouteKind::sew ? "POST" : "GET, HEAD";
}

Route route_for(std::string_view path) {
    Route r;
    if (path == "/") {
        r.kind = RouteKind::page;
        r.asset = "index.html";
        return r;
    }
    if (path == "/api/health") {
        r.kind = RouteKind::health;
        return r;
    }
    if (path == "/api/fonts") {
        r.kind = RouteKind::fonts;
        return r;
    }
    if (path == "/api/digitize") {
        r.kind = RouteKind::digitize;
        return r;
    }
    constexpr std::string_view assets_prefix = "/assets/";
    if (path.starts_with(assets_prefix)) {
        const std::string_view name = path.substr(assets_prefix.size());
        if (find_asset(name)) {
            r.kind = RouteKind::asset;
            r.asset = std::string(name);
        }
        return r;
    }
    constexpr std::string_view designs_prefix = "/api/designs/";
    if (path.starts_with(designs_prefix)) {
        const std::string_view rest = path.substr(designs_prefix.size());
        const size_t slash = rest.find('/');
        if (slash == std::string_view::npos) return r;
        const std::string_view id = rest.substr(0, slash), file = rest.substr(slash + 1);
        if (!is_design_id(id)) return r;
        if (design_file_index(file) >= 0) {
            r.kind = RouteKind::design_file;
            r.file = std::string(file);
        } else if (file == "point") {
            r.kind = RouteKind::point;
        } else if (file == "sew") {
            r.kind = RouteKind::sew;
        } else {
            return r;
        }
        r.id = std::string(id);
        return r;
    }
    return r;
}

}  // namespace satinflow::server
