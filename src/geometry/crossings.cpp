#include "geometry/crossings.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/intersections.hpp"

namespace satinflow {

bool segments_cross(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double margin) {
    const double la = distance(a0, a1), lb = distance(b0, b1);
    if (la <= 2 * margin || lb <= 2 * margin) return false;
    double t = 0, s = 0;
    if (!line_line_parameters(a0, a1, b0, b1, t, s)) {
        // Parallel: a crossing only when collinear and overlapping by more
        // than the margin.
        const Vec2 da = (a1 - a0) / la;
        if (std::abs(cross(da, b0 - a0)) > 1e-9 * std::max(1.0, la)) return false;
        double s0 = dot(b0 - a0, da), s1 = dot(b1 - a0, da);
        if (s0 > s1) std::swap(s0, s1);
        return std::min(la, s1) - std::max(0.0, s0) > margin;
    }
    return t * la > margin && (1 - t) * la > margin && s * lb > margin && (1 - s) * lb > margin;
}

}  // namespace satinflow
