// Intersections used by segmentation and direction lines: the real roots of
// a cubic by Schwarze's method (thesis 4.2.2, Eqs. 4.2-4.9), a line with a
// cubic Bezier curve (4.2.2), and two line segments (5.5.1, Eqs. 5.7-5.8).
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

// Real roots of a3 x^3 + a2 x^2 + a1 x + a0 = 0, ascending, each polished by
// Newton steps (lower degrees when leading coefficients vanish; none for the
// zero polynomial). At most three.
std::vector<double> solve_cubic(double a3, double a2, double a1, double a0);

struct LineCurveHit {
    double t = 0.0;  // on the curve, [0, 1]
    double s = 0.0;  // on the line: point = origin + s * direction
    Vec2 point;
};

// Where the infinite line origin + s * direction meets the curve, t in [0, 1],
// ascending in t.
std::vector<LineCurveHit> line_curve_intersections(const Bezier& c, Vec2 origin, Vec2 direction);

// The parameters (t on p0-p1, s on p2-p3) where the two lines through the
// segments meet (Eqs. 5.7-5.8); false when they are parallel.
bool line_line_parameters(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double& t, double& s);

}  // namespace satinflow
