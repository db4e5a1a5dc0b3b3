// Splitting a mask into its shapes: 8-connected components of shape pixels,
// each cropped with a margin of background and alone in its crop (pixels of
// other shapes, e.g. one lying in its hole, become background).
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"

namespace satinflow {

struct ShapeCrop {
    Pixel origin;  // position of crop pixel (0, 0) in the full mask (may be negative)
    Mask mask;
    size_t area = 0;
};

// Components in raster order of their first pixel. `margin` >= 1.
std::vector<ShapeCrop> split_shapes(const Mask& mask, int margin = 2);

// Number of 8-connected components of 1-pixels.
int count_components8(const Mask& mask);
// Number of 4-connected components of 0-pixels that do not touch the border
// (the holes of the 1-pixels).
int count_holes4(const Mask& mask);

}  // namespace satinflow
