#include "geometry/intersections.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace satinflow {
namespace {

double polish(double a3, double a2, double a1, double a0, double x) {
    for (int i = 0; i < 3; ++i) {
        const double f = ((a3 * x + a2) * x + a1) * x + a0;
        const double df = (3 * a3 * x + 2 * a2) * x + a1;
        if (df == 0 || !std::isfinite(f)) break;
        const double next = x - f / df;
        if (!std::isfinite(next) || std::abs(((a3 * next + a2) * next + a1) * next + a0) >= std::abs(f)) break;
        x = next;
    }
    return x;
}

}  // namespace

std::vector<double> solve_cubic(double a3, double a2, double a1, double a0) {
    std::vector<double> roots;
    const double scale = std::max({std::abs(a3), std::abs(a2), std::abs(a1), std::abs(a0)});
    if (scale == 0 || !std::isfinite(scale)) return roots;
    if (std::abs(a3) <= 1e-12 * scale) {
        // Quadratic or linear.
        if (std::abs(a2) <= 1e-12 * scale) {
            if (a1 != 0) roots.push_back(-a0 / a1);
            return roots;
        }
        const double disc = a1 * a1 - 4 * a2 * a0;
        if (disc < 0) return roots;
        const double q = -0.5 * (a1 + std::copysign(std::sqrt(disc), a1));
        roots.push_back(q / a2);
        if (q != 0) roots.push_back(a0 / q);
        std::sort(roots.begin(), roots.end());
        return roots;
    }
    // x^3 + A x^2 + B x + C = 0 (4.3); x = y - A/3 (4.4) gives
    // y^3 + 3 p y + 2 q = 0 (4.5) with discriminant D = q^2 + p^3 (4.6).
    const double A = a2 / a3, B = a1 / a3, C = a0 / a3;
    const double sq_a = A * A;
    const double p = (1.0 / 3) * (-(1.0 / 3) * sq_a + B);
    const double q = 0.5 * ((2.0 / 27) * A * sq_a - (1.0 / 3) * A * B + C);
    const double p3 = p * p * p;
    const double D = q * q + p3;
    const double sub = A / 3;
    const double eps = 1e-14 * std::max({1.0, std::abs(q * q), std::abs(p3)});
    if (std::abs(D) <= eps) {
        if (std::abs(q) <= 1e-300) {
            roots.push_back(-sub);  // one triple root
        } else {
            const double u = std::cbrt(-q);  // a single and a double root
            roots.push_back(2 * u - sub);
            roots.push_back(-u - sub);
        }
    } else if (D < 0) {
        // Three real roots, by the trigonometric form (4.9).
        const double phi = (1.0 / 3) * std::acos(std::clamp(-q / std::sqrt(-p3), -1.0, 1.0));
        const double t = 2 * std::sqrt(-p);
        roots.push_back(t * std::cos(phi) - sub);
        roots.push_back(-t * std::cos(phi + std::numbers::pi / 3) - sub);
        roots.push_back(-t * std::cos(phi - std::numbers::pi / 3) - sub);
    } else {
        // One real root, u + v (4.7-4.8).
        const double sqrt_d = std::sqrt(D);
        const double u = std::cbrt(sqrt_d - q), v = -std::cbrt(sqrt_d + q);
        roots.push_back(u + v - sub);
    }
    for (double& r : roots) r = polish(a3, a2, a1, a0, r);
    std::sort(roots.begin(), roots.end());
    return roots;
}

std::vector<LineCurveHit> line_curve_intersections(const Bezier& c, Vec2 origin, Vec2 direction) {
    std::vector<LineCurveHit> hits;
    const double len2 = norm2(direction);
    if (len2 == 0) return hits;
    // The line's normal form n . (x - origin) = 0; the curve's polynomial
    // form A t^3 + B t^2 + C t + D (4.1) substituted into it.
    const Vec2 n{-direction.y, direction.x};
    const std::array<Vec2, 4> a = c.power();
    const Vec2 A = a[3], B = a[2], C = a[1], D = a[0] - origin;
    constexpr double kSlack = 1e-9;
    for (double t : solve_cubic(dot(n, A), dot(n, B), dot(n, C), dot(n, D))) {
        if (t < -kSlack || t > 1 + kSlack) continue;
        t = std::clamp(t, 0.0, 1.0);
        LineCurveHit h;
        h.t = t;
        h.point = c.eval(t);
        h.s = dot(h.point - origin, direction) / len2;
        if (!hits.empty() && std::abs(hits.back().t - t) < 1e-12) continue;
        hits.push_back(h);
    }
    return hits;
}

bool line_line_parameters(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double& t, double& s) {
    // Eq. 5.8 (t on p0-p1) and Eq. 5.7 (s on p2-p3), written with cross
    // products: p0 + t (p1 - p0) = p2 + s (p3 - p2).
    const Vec2 r = p1 - p0, q = p3 - p2;
    const double denom = cross(r, q);
    const double scale = norm(r) * norm(q);
    if (scale == 0 || std::abs(denom) <= 1e-12 * scale) return false;
    t = cross(p2 - p0, q) / denom;
    s = cross(p2 - p0, r) / denom;
    return true;
}

}  // namespace satinflow
