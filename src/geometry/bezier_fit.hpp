// Least-squares cubic Bezier fitting with fixed end points (thesis Eqs.
// 3.3-3.4): P0 and P3 are the first and last data points, P1 and P2 solve the
// 2 x 2 normal equations for the given parameters.
#pragma once

#include <span>
#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

// Chord-length parameters of points in [0, 1].
std::vector<double> chord_parameters(std::span<const Vec2> pts);

// Fit with the given parameters t (same size as pts, t[0] = 0, t.back() = 1).
// Degenerate systems (fewer than 3 points, collinear parameters) fall back to
// the straight segment.
Bezier fit_cubic(std::span<const Vec2> pts, std::span<const double> t);

// The cubic Bernstein basis at one parameter, B_0^3 .. B_3^3.
struct CubicBasis {
    double b0 = 0, b1 = 0, b2 = 0, b3 = 0;
    explicit CubicBasis(double t = 0) {
        const double u = 1.0 - t;
        b0 = u * u * u, b1 = 3.0 * u * u * t, b2 = 3.0 * u * t * t, b3 = t * t * t;
    }
    // The point of c at this parameter, bit for bit what c.eval(t) gives.
    Vec2 point(const Bezier& c) const { return c.p[0] * b0 + c.p[1] * b1 + c.p[2] * b2 + c.p[3] * b3; }
};

// The same fit, also leaving every point's basis in `basis` (same size as
// pts), from which the fitted curve's points follow without recomputing it.
Bezier fit_cubic(std::span<const Vec2> pts, std::span<const double> t, std::span<CubicBasis> basis);

}  // namespace satinflow
