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
// The same, into t (its storage reused).
void chord_parameters(std::span<const Vec2> pts, std::vector<double>& t);

// Fit with the given parameters t (same size as pts, t[0] = 0, t.back() = 1).
// Degenerate systems (fewer than 3 points, collinear parameters) fall back to
// the straight segment.
Bezier fit_cubic(std::span<const Vec2> pts, std::span<const double> t);

}  // namespace satinflow
