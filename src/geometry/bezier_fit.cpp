// Least-squares cubic Bezier fitting with fixed end points: chord-length
// parameters and the closed-form solution of the 2 x 2 normal equations for
// the two inner control points.
#include "geometry/bezier_fit.hpp"

#include <cmath>
#include <cstddef>

#include "geometry/lanes.hpp"

namespace satinflow {

std::vector<double> chord_parameters(std::span<const Vec2> pts) {
    const std::size_t n = pts.size();
    std::vector<double> t(n, 0.0);
    if (n < 2) return t;
    for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + distance(pts[i - 1], pts[i]);
    const double total = t.back();
    if (!(total > 0.0) || !std::isfinite(total)) {
        // All points coincide (or the input is not finite): uniform spacing.
        for (std::size_t i = 0; i < n; ++i) t[i] = double(i) / double(n - 1);
        return t;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) t[i] /= total;
    t.back() = 1.0;
    return t;
}

namespace {

// The least-squares solve over the points' bases. The sums run in point
// order; x and y (and the two diagonal terms) side by side in a lane each,
// which keeps every sum's order and so its bits.
Bezier solve_cubic(std::span<const Vec2> pts, std::span<const CubicBasis> basis) {
    const Vec2 p0 = pts.front();
    const Vec2 p3 = pts.back();
    const Pair q0 = {p0.x, p0.y}, q3 = {p3.x, p3.y};
    Pair diag = {0.0, 0.0}, s1 = {0.0, 0.0}, s2 = {0.0, 0.0};
    double a12 = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double b0 = basis[i].b0, b1 = basis[i].b1, b2 = basis[i].b2, b3 = basis[i].b3;
        const Pair r = Pair{pts[i].x, pts[i].y} - q0 * b0 - q3 * b3;  // residual the inner points must explain
        const Pair b12 = {b1, b2};
        diag += b12 * b12;
        a12 += b1 * b2;
        s1 += r * b1;
        s2 += r * b2;
    }
    const double a1 = diag[0], a2 = diag[1];
    const Vec2 c1{s1[0], s1[1]}, c2{s2[0], s2[1]};
    const double scale = a1 * a2;
    const double det = scale - a12 * a12;
    if (!(scale > 0.0) || !(std::fabs(det) >= 1e-12 * scale)) return Bezier::line(p0, p3);

    const Vec2 p1 = (c1 * a2 - c2 * a12) / det;
    const Vec2 p2 = (c2 * a1 - c1 * a12) / det;
    return Bezier{{p0, p1, p2, p3}};
}

}  // namespace

Bezier fit_cubic(std::span<const Vec2> pts, std::span<const double> t) {
    if (pts.size() < 3 || t.size() != pts.size()) return Bezier::line(pts.front(), pts.back());
    std::vector<CubicBasis> basis(t.begin(), t.end());
    return solve_cubic(pts, basis);
}

Bezier fit_cubic(std::span<const Vec2> pts, std::span<const double> t, std::span<CubicBasis> basis) {
    for (std::size_t i = 0; i < t.size() && i < basis.size(); ++i) basis[i] = CubicBasis(t[i]);
    if (pts.size() < 3 || t.size() != pts.size()) return Bezier::line(pts.front(), pts.back());
    return solve_cubic(pts, basis);
}

}  // namespace satinflow
