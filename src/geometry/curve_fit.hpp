// Fitting one cubic Bezier to an ordered run of points and finding where it
// misses: the common step of contour approximation (3.1.3) and skeleton
// vectorization (3.1.6). Parameters start at chord length and are improved by
// Newton steps towards each point's nearest curve point while that lowers the
// error (the usual reparameterisation of least-squares curve fitting).
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "geometry/bezier_nearest.hpp"
#include "geometry/lanes.hpp"
#include "satinflow/geometry.hpp"

namespace satinflow {

struct FittedCurve {
    Bezier bezier;
    std::vector<double> t;     // per point: its parameter (an approximation of its nearest point)
    double param_error = 0.0;  // max |p_i - C(t_i)|: an upper bound of the true distance
    // The interior point farthest from its curve point (the first of equals;
    // -1 without interior points) and |p_i - C(t_i)|^2 there; NaN when some
    // interior distance is not a number.
    int worst = -1;
    double worst_distance2 = 0.0;
};

// Into f, reusing its buffers. `linear`: the straight segment between the
// end points. Reparameterises (at most 3 times) only while the error is
// above `target`, and not at all when the first fit misses it by more than
// four times. `unit_steps`: consecutive points are exactly one apart (a
// 4-connected pixel path), so the chord-length parameters are uniform,
// i / (n - 1), and need no square roots.
void fit_points(std::span<const Vec2> pts, bool linear, double target, FittedCurve& f, bool unit_steps);

// Where a closed run of points is first cut: the point farthest from the
// first (the first of equals), or n / 2 when none is farther than 0.
int farthest_from_first(std::span<const Vec2> pts);

struct Violation {
    int index = -1;  // the worst interior point, -1 when none exceeds its tolerance
    double distance = 0.0;
};

// Among the interior points whose true (nearest-point) distance to the curve
// exceeds tolerance(i), the one farthest from it. The parametric distance,
// an upper bound, spares the nearest-point search for points that fit.
// With first_only, the first violating point found (enough to know that the
// curve does not fit). `min_tolerance`, when given, is a lower bound of every
// tolerance(i): when no parametric distance exceeds it, nothing is looked at.
template <class Tolerance>
Violation worst_violation(const FittedCurve& f, std::span<const Vec2> pts, Tolerance tolerance,
                          bool first_only = false, double min_tolerance = -1.0) {
    Violation v;
    if (f.worst_distance2 <= min_tolerance * min_tolerance && min_tolerance >= 0) return v;
    // The points whose parametric distance exceeds their tolerance, in
    // order, get the nearest-point search. The parametric distances go four
    // at a time, each lane computing C(t_i) as Bezier::eval does (the same
    // operations in the same order: the same bits).
    const Bezier& c = f.bezier;
    auto check = [&](size_t i, double tol) {
        const double d = std::sqrt(nearest_point_near(c, pts[i], f.t[i]).distance2);
        if (d > tol && d > v.distance) {
            v.distance = d;
            v.index = int(i);
            return first_only;
        }
        return false;
    };
    const size_t end = pts.size() > 0 ? pts.size() - 1 : 0;  // interior points: 1 .. end - 1
    size_t i = 1;
    for (; i + 4 <= end; i += 4) {
        Quad t, px, py, tol;
        for (int k = 0; k < 4; ++k) {
            t[k] = f.t[i + size_t(k)];
            px[k] = pts[i + size_t(k)].x;
            py[k] = pts[i + size_t(k)].y;
            tol[k] = tolerance(i + size_t(k));
        }
        const Quad u = 1.0 - t;
        const Quad b0 = u * u * u, b1 = 3 * u * u * t, b2 = 3 * u * t * t, b3 = t * t * t;
        const Quad cx = c.p[0].x * b0 + c.p[1].x * b1 + c.p[2].x * b2 + c.p[3].x * b3;
        const Quad cy = c.p[0].y * b0 + c.p[1].y * b1 + c.p[2].y * b2 + c.p[3].y * b3;
        const Quad dx = px - cx, dy = py - cy;
        const QuadMask outside = !(dx * dx + dy * dy <= tol * tol);
        for (int k = 0; k < 4; ++k)
            if (outside[k] && check(i + size_t(k), tol[k])) return v;
    }
    for (; i < end; ++i) {
        const double tol = tolerance(i);
        if (norm2(pts[i] - c.eval(f.t[i])) <= tol * tol) continue;
        if (check(i, tol)) return v;
    }
    return v;
}

}  // namespace satinflow
