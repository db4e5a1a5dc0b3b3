// Loading and storing Octs of point coordinates and doubles, and adding up
// an Oct's lanes. Only for the curve-fit kernels, which are all built for
// the same instruction set (elsewhere an Oct may be passed differently),
// each with its own copies (static).
#pragma once

#include "geometry/lanes.hpp"

namespace satinflow {

// The x and the y coordinates of eight consecutive points, and eight
// consecutive doubles.
static inline Oct xs8(const Vec2* p) { return Oct{p[0].x, p[1].x, p[2].x, p[3].x, p[4].x, p[5].x, p[6].x, p[7].x}; }
static inline Oct ys8(const Vec2* p) { return Oct{p[0].y, p[1].y, p[2].y, p[3].y, p[4].y, p[5].y, p[6].y, p[7].y}; }
static inline Oct load8(const double* d) { return Oct{d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]}; }
static inline void store8(double* d, Oct v) {
    for (int k = 0; k < 8; ++k) d[k] = v[k];
}
// The sum of the lanes, in a fixed order (halves added pairwise).
static inline double lane_sum(Oct v) {
    return ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
}

}  // namespace satinflow
