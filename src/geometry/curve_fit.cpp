#include "geometry/curve_fit.hpp"

#include <algorithm>

#include "geometry/bezier_fit.hpp"

namespace satinflow {
namespace {

// One Newton step towards the nearest point: t - f(t) / f'(t) with
// f = (C(t) - p) . C'(t), clamped to [0, 1].
double newton_step(const Bezier& c, Vec2 p, double t) {
    const Vec2 d = c.eval(t) - p, d1 = c.derivative(t), d2 = c.second_derivative(t);
    const double f = dot(d, d1), df = dot(d1, d1) + dot(d, d2);
    if (std::abs(df) < 1e-12) return t;
    return std::clamp(t - f / df, 0.0, 1.0);
}

double parametric_error(const Bezier& c, std::span<const Vec2> pts, const std::vector<double>& t) {
    double e = 0;
    for (size_t i = 0; i < pts.size(); ++i) e = std::max(e, norm2(pts[i] - c.eval(t[i])));
    return std::sqrt(e);
}

}  // namespace

FittedCurve fit_points(std::span<const Vec2> pts, bool linear, double target) {
    FittedCurve f;
    const size_t n = pts.size();
    if (n == 0) return f;
    if (linear || n < 3) {
        f.bezier = Bezier::line(pts.front(), pts.back());
        f.t.resize(n);
        const Vec2 d = pts.back() - pts.front();
        const double len2 = norm2(d);
        for (size_t i = 0; i < n; ++i)
            f.t[i] = len2 > 0 ? std::clamp(dot(pts[i] - pts.front(), d) / len2, 0.0, 1.0) : 0.0;
        f.param_error = parametric_error(f.bezier, pts, f.t);
        return f;
    }
    f.t = chord_parameters(pts);
    f.bezier = fit_cubic(pts, f.t);
    f.param_error = parametric_error(f.bezier, pts, f.t);
    // Reparameterising helps a near miss only: a fit several times worse than
    // the target will be split anyway (Schneider's rule of thumb: 4x).
    if (f.param_error > 4 * target) return f;
    std::vector<double> t2;
    for (int iter = 0; iter < 3 && f.param_error > target; ++iter) {
        t2 = f.t;
        for (size_t i = 1; i + 1 < n; ++i) t2[i] = newton_step(f.bezier, pts[i], t2[i]);
        for (size_t i = 1; i + 1 < n; ++i) t2[i] = std::max(t2[i], t2[i - 1]);
        Bezier c = fit_cubic(pts, t2);
        double e = parametric_error(c, pts, t2);
        if (e >= f.param_error) break;
        f.bezier = c;
        f.t.swap(t2);
        f.param_error = e;
    }
    return f;
}

}  // namespace satinflow
