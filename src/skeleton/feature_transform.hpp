// The exact Euclidean feature transform (thesis 3.1.1): for every pixel, one
// nearest background pixel, in linear time by the two-stage algorithm of
// Meijster, Roerdink and Hesselink (a 1-D pass per column, then per row the
// lower envelope of parabolas).
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow {

// For each pixel, the index (y * width + x) of a nearest background (0) pixel;
// -1 everywhere when the mask has no background. When `distance2` is given it
// receives the squared distance of every pixel to its feature pixel (0 where
// there is none). Squared distances fit 32 bits for any accepted image.
std::vector<int32_t> feature_transform(const Mask& mask, std::vector<int32_t>* distance2 = nullptr);

// Squared distance of pixel i to its feature pixel.
inline int64_t feature_distance2(int width, int32_t i, int32_t f) {
    int64_t dx = int64_t(i % width) - f % width, dy = int64_t(i / width) - f / width;
    return dx * dx + dy * dy;
}

}  // namespace satinflow
