// The width and height an uploaded PNG or PNM declares, read from its
// header before anything is decoded, so an image over the server's pixel
// limit is refused (413) without allocating for it.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace satinflow::server {

struct ImageSize {
    uint64_t width = 0, height = 0;
};

// Nothing when the data is not a PNG or PNM header that can be read (the
// decoder then says what is wrong with it).
std::optional<ImageSize> declared_image_size(std::string_view data);

}  // namespace satinflow::server
