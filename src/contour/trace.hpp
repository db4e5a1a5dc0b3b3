// Tracing the boundaries of one shape (thesis 3.1.3, first step): for the
// outer boundary and every hole, the background pixels 8-adjacent to the shape,
// in order around it.
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"

namespace satinflow {

struct TracedContour {
    bool hole = false;
    std::vector<Pixel> pixels;  // crop coordinates, a closed 4-connected loop
};

// `crop` holds one 8-connected shape (1) with at least one pixel of background
// around it. The outer contour comes first, then the holes in raster order.
// A background pixel may occur more than once (in narrow gaps).
std::vector<TracedContour> trace_contours(const Mask& crop);

}  // namespace satinflow
