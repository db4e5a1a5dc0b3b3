// Least-squares cubic Bezier fitting with fixed end points: chord-length
// parameters and the closed-form solution of the 2 x 2 normal equations for
// the two inner control points.
#include "geometry/bezier_fit.hpp"

#include <cmath>
#include <cstddef>

#include "geometry/lanes8.hpp"

namespace satinflow {

void chord_parameters(std::span<const Vec2> pts, std::vector<double>& t) {
    const std::size_t n = pts.size();
    t.assign(n, 0.0);
    if (n < 2) return;
    for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + distance(pts[i - 1], pts[i]);
    const double total = t.back();
    if (!(total > 0.0) || !std::isfinite(total)) {
        // All points coincide (or the input is not finite): uniform spacing.
        for (std::size_t i = 0; i < n; ++i) t[i] = double(i) / double(n - 1);
        return;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) t[i] /= total;
    t.back() = 1.0;
}

std::vector<double> chord_parameters(std::span<const Vec2> pts) {
    std::vector<double> t;
    chord_parameters(pts, t);
    return t;
}

namespace {

// The sums of the normal equations: with B_k = B_k^3(t_i) and the residual
// r_i = p_i - P0 B_0 - P3 B_3 that the inner control points must explain,
// A = [sum B_1^2, sum B_1 B_2; sum B_1 B_2, sum B_2^2] and the right-hand
// sides sum r_i B_1, sum r_i B_2 (x and y). V is a double or a lane-full of
// points.
template <class V>
struct NormalSums {
    V b11{}, b22{}, b12{}, r1x{}, r1y{}, r2x{}, r2y{};
};

template <class V>
inline void add_points(NormalSums<V>& s, V t, V px, V py, Vec2 p0, Vec2 p3) {
    const V u = 1.0 - t;
    const V b0 = u * u * u, b1 = 3.0 * u * u * t, b2 = 3.0 * u * t * t, b3 = t * t * t;
    const V rx = px - p0.x * b0 - p3.x * b3, ry = py - p0.y * b0 - p3.y * b3;
    s.b11 += b1 * b1;
    s.b22 += b2 * b2;
    s.b12 += b1 * b2;
    s.r1x += rx * b1;
    s.r1y += ry * b1;
    s.r2x += rx * b2;
    s.r2y += ry * b2;
}

}  // namespace

Bezier fit_cubic(std::span<const Vec2> pts, std::span<const double> t) {
    const std::size_t n = pts.size();
    if (n < 3 || t.size() != n) return Bezier::line(pts.front(), pts.back());
    const Vec2 p0 = pts.front(), p3 = pts.back();
    // Eight points at a time, each lane summing every eighth; the lanes and
    // the rest are added in a fixed order, so the result does not depend on
    // anything but the input.
    NormalSums<Oct> lanes;
    NormalSums<double> rest;
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) add_points(lanes, load8(t.data() + i), xs8(&pts[i]), ys8(&pts[i]), p0, p3);
    for (; i < n; ++i) add_points(rest, t[i], pts[i].x, pts[i].y, p0, p3);
    const double a1 = lane_sum(lanes.b11) + rest.b11, a2 = lane_sum(lanes.b22) + rest.b22;
    const double a12 = lane_sum(lanes.b12) + rest.b12;
    const Vec2 c1{lane_sum(lanes.r1x) + rest.r1x, lane_sum(lanes.r1y) + rest.r1y};
    const Vec2 c2{lane_sum(lanes.r2x) + rest.r2x, lane_sum(lanes.r2y) + rest.r2y};
    const double scale = a1 * a2;
    const double det = scale - a12 * a12;
    if (!(scale > 0.0) || !(std::fabs(det) >= 1e-12 * scale)) return Bezier::line(p0, p3);

    const Vec2 p1 = (c1 * a2 - c2 * a12) / det;
    const Vec2 p2 = (c2 * a1 - c1 * a12) / det;
    return Bezier{{p0, p1, p2, p3}};
}

}  // namespace satinflow
