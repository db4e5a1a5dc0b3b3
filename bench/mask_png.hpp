// Writes a mask as an 8-bit grey PNG, shape white (255) on black (0), so
// that the benchmark programs and the Python peers read the same pixels.
#pragma once

#include <png.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "satinflow/error.hpp"
#include "satinflow/image.hpp"

namespace satinflow::bench {

inline void write_mask_png(const std::string& path, const Mask& m) {
    std::vector<uint8_t> grey(m.data.size());
    for (size_t i = 0; i < grey.size(); ++i) grey[i] = m.data[i] ? 255 : 0;
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = png_uint_32(m.width);
    image.height = png_uint_32(m.height);
    image.format = PNG_FORMAT_GRAY;
    if (!png_image_write_to_file(&image, path.c_str(), 0, grey.data(), 0, nullptr)) {
        std::string msg = image.message;
        png_image_free(&image);
        throw OutputError("cannot write " + path + ": " + msg);
    }
}

}  // namespace satinflow::bench
