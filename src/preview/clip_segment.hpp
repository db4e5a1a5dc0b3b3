// Cutting a segment to a box (Liang-Barsky), so that raster work on a plan
// only ever sees coordinates near the raster, however far a stitch strays.
#pragma once

#include <algorithm>
#include <utility>

#include "satinflow/geometry.hpp"

namespace satinflow {

// Shortens a-b to its part inside `box`; false when none is inside.
inline bool clip_segment(Vec2& a, Vec2& b, const Box& box) {
    const Vec2 d = b - a;
    double t0 = 0, t1 = 1;
    // Each side: the segment is inside where p t <= q.
    const std::pair<double, double> sides[4] = {
        {-d.x, a.x - box.lo.x}, {d.x, box.hi.x - a.x}, {-d.y, a.y - box.lo.y}, {d.y, box.hi.y - a.y}};
    for (auto [p, q] : sides) {
        if (p == 0) {
            if (q < 0) return false;
        } else if (p < 0) {
            t0 = std::max(t0, q / p);
        } else {
            t1 = std::min(t1, q / p);
        }
    }
    if (t0 > t1) return false;
    // Ends inside stay bit-exact.
    const Vec2 a0 = a;
    if (t0 > 0) a = a0 + d * t0;
    if (t1 < 1) b = a0 + d * t1;
    return true;
}

}  // namespace satinflow
