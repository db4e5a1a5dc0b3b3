// The embedded table as assets with their content types.
#include "assets.hpp"

#include <vector>

#include "embedded_files.hpp"

namespace satinflow::server {
namespace {

std::string_view content_type_of(std::string_view name) {
    auto ends = [&](std::string_view ext) { return name.ends_with(ext); };
    if (ends(".html")) return "text/html; charset=utf-8";
    if (ends(".js")) return "text/javascript; charset=utf-8";
    if (ends(".css")) return "text/css; charset=utf-8";
    if (ends(".svg")) return "image/svg+xml";
    if (ends(".png")) return "image/png";
    if (ends(".json")) return "application/json";
    if (ends(".txt")) return "text/plain; charset=utf-8";
    return "application/octet-stream";
}

const std::vector<Asset>& assets() {
    static const std::vector<Asset> table = [] {
        std::vector<Asset> t;
        for (size_t i = 0; i < embedded_file_count; ++i) {
            const EmbeddedFile& f = embedded_files[i];
            t.push_back({f.name, std::string_view(reinterpret_cast<const char*>(f.bytes), f.size),
                         content_type_of(f.name)});
        }
        return t;
    }();
    return table;
}

}  // namespace

const Asset* find_asset(std::string_view name) {
    for (const Asset& a : assets())
        if (a.name == name) return &a;
    return nullptr;
}

}  // namespace satinflow::server
