// The width and height a PNG or PNM file declares, read from its header
// before anything is decoded, so that an image over a pixel limit is refused
// (by load_image, and by the server with 413) before the rest of the file is
// read or anything is allocated for it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace satinflow {

struct ImageSize {
    uint64_t width = 0, height = 0;
};

// Nothing when the data is not a PNG or PNM header that can be read (the
// decoder then says what is wrong with it).
std::optional<ImageSize> declared_image_size(std::string_view data);

// The size the PNG or PNM file at `path` declares, from its first bytes;
// nothing when it cannot be read, is not a regular file, or not such a file.
std::optional<ImageSize> declared_image_size_of_file(const std::string& path);

}  // namespace satinflow
