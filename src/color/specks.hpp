// Specks: shapes and holes too small to sew (under a minimum area), given
// to what surrounds them: a shape speck to the colour (or background) most
// of its edge touches, a pinhole to the shape around it. Shapes are
// 8-connected, holes and background 4-connected, as everywhere else.
#pragma once

#include <cstdint>

#include "color/separation.hpp"

namespace satinflow {

struct SpeckReport {
    int specks = 0;              // shape specks dropped
    int64_t speck_pixels = 0;
    int pinholes = 0;            // holes filled
    int64_t pinhole_pixels = 0;
};

SpeckReport drop_specks(LabelImage& image, int64_t min_pixels);

}  // namespace satinflow
