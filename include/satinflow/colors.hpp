// Colour logos: the image's colours reduced to thread colours, each a layer
// of the design. Flat colours keep their exact values; anti-aliased edges
// and JPEG-like noise add no colours of their own.
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/stitch.hpp"

namespace satinflow {

struct ColorOptions {
    // 0: as many thread colours as the image has (at most max_colors);
    // N > 0: at most N (the N most used, the rest joined to the nearest).
    int colors = 0;
    int max_colors = 32;
    // Colours closer than this (CIE76 Delta E) are one thread colour.
    double tolerance = 14.0;
    // Specks: a shape (or a hole) smaller than this many square millimetres
    // is dropped, its pixels given to what surrounds it.
    double min_area_mm2 = 0.1;
};

// One thread colour of a design. Its id is its place in the sewing order.
struct ColorLayer {
    int id = -1;
    Thread thread;
    bool from_image = false;  // the image's colour (else the default thread of a grey image)
    bool operator==(const ColorLayer&) const = default;
};

// What speck removal took away.
struct Specks {
    int shapes = 0;  // specks dropped
    int64_t shape_pixels = 0;
    int holes = 0;   // pinholes filled
    int64_t hole_pixels = 0;
    bool operator==(const Specks&) const = default;
};

}  // namespace satinflow
