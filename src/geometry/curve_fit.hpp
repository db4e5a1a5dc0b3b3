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
    for (size_t i = 1; i + 1 < pts.size(); ++i) {
        const double tol = tolerance(i);
        if (norm2(pts[i] - f.bezier.eval(f.t[i])) <= tol * tol) continue;
        const double d = std::sqrt(nearest_point_near(f.bezier, pts[i], f.t[i]).distance2);
        if (d > tol && d > v.distance) {
            v.distance = d;
            v.index = int(i);
            if (first_only) break;
        }
    }
    return v;
}

}  // namespace satinflow
