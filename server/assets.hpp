// The page and its assets, compiled into the program: looked up by their
// exact name in the embedded table and nothing else, so no request can name
// a file on disk.
#pragma once

#include <string_view>

namespace satinflow::server {

struct Asset {
    std::string_view name;
    std::string_view bytes;
    std::string_view content_type;
};

// The asset called exactly `name` ("index.html", ...), or nullptr.
const Asset* find_asset(std::string_view name);

}  // namespace satinflow::server
