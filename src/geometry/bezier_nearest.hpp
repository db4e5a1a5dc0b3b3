// The nearest point on a cubic Bezier curve (thesis 3.2.1): the condition
// [C(t) - Q] . C'(t) = 0 written as a fifth-degree polynomial in Bernstein form,
// its roots found by recursive de Casteljau subdivision of the control
// polygon, compared with the curve's two ends.
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

struct NearestPoint {
    double t = 0.0;
    Vec2 point;
    double distance2 = 0.0;
};

NearestPoint nearest_point(const Bezier& c, Vec2 q);

// Roots in [0, 1] of the polynomial with Bernstein coefficients `coef`
// (degree = coef.size() - 1), ascending.
std::vector<double> bernstein_roots(const std::vector<double>& coef);

}  // namespace satinflow
