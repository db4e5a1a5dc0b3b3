// Decoding PNG (every colour type and bit depth, through libpng) and PNM
// (P1-P6, 8 and 16 bit) into an Image. Every failure is an InputError with
// a one-line message; width * height is checked against the limit before any
// pixel is decoded.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow {

Image decode_png(const uint8_t* data, size_t size, const LoadOptions& options);
Image decode_pnm(const uint8_t* data, size_t size, const LoadOptions& options);
// Chooses the decoder from the leading bytes.
Image decode_image(const uint8_t* data, size_t size, const LoadOptions& options);
Image load_image(const std::string& path, const LoadOptions& options);

}  // namespace satinflow
