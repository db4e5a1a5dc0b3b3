// The nearest point on a cubic Bezier curve (thesis 3.2.1): the condition
// [C(t) - Q] . C'(t) = 0 written as a fifth-degree polynomial in Bernstein form,
// its roots found by recursive de Casteljau subdivision of the control
// polygon, compared with the curve's two ends.
#pragma once

#include <span>
#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

struct NearestPoint {
    double t = 0.0;
    Vec2 point;
    double distance2 = 0.0;
};

NearestPoint nearest_point(const Bezier& c, Vec2 q);

// The nearest point by Newton's method on [C(t) - Q] . C'(t) from a close
// first guess t0 (a fitted parameter), where the root it settles on is
// certified to be the minimum (the only root of the condition, or
// |C(t) - Q|^2 - |C(r) - Q|^2 shown not negative on [0, 1]); falls back to
// nearest_point where it is not, as when an end of the curve is nearer.
NearestPoint nearest_point_near(const Bezier& c, Vec2 q, double t0);

// t[i] = nearest_point_near(c, q[i], t0[i]).t for every i (the same bits),
// faster: four points' iterations run side by side.
void nearest_parameters_near(const Bezier& c, std::span<const Vec2> q, std::span<const double> t0,
                             std::span<double> t);

// Roots in [0, 1] of the polynomial with Bernstein coefficients `coef`
// (degree = coef.size() - 1), ascending.
std::vector<double> bernstein_roots(const std::vector<double>& coef);

}  // namespace satinflow
