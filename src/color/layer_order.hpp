// The order colour layers are sewn in: a shape lying inside another (in one
// of its holes) is sewn after it, so its layer comes after the other's.
// Among layers free to go next, the largest area first (the ground before
// the details); where the nesting goes both ways, the largest breaks the
// cycle.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/components.hpp"

namespace satinflow {

struct LayeredCrop {
    ShapeCrop crop;
    int layer = 0;
};

// Whether shape a lies in a hole of shape b (both in one image's frame).
bool lies_inside(const ShapeCrop& a, const ShapeCrop& b);

// Layer indices (0..layers-1) in sewing order.
std::vector<int> layer_order(const std::vector<LayeredCrop>& shapes, int layers);

}  // namespace satinflow
