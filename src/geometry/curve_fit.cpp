#include "geometry/curve_fit.hpp"

#include <algorithm>
#include <limits>

#include "geometry/bezier_fit.hpp"
#include "geometry/lanes.hpp"

namespace satinflow {
namespace {

// One Newton step towards the nearest point: t - f(t) / f'(t) with
// f = (C(t) - p) . C'(t), clamped to [0, 1]; `at` is C(t).
double newton_step(const Bezier& c, Vec2 p, double t, Vec2 at) {
    const Vec2 d = at - p, d1 = c.derivative(t), d2 = c.second_derivative(t);
    const double f = dot(d, d1), df = dot(d1, d1) + dot(d, d2);
    if (std::abs(df) < 1e-12) return t;
    return std::clamp(t - f / df, 0.0, 1.0);
}

// newton_step for the interior points 1..n-2 of a fit, four at a time lane by
// lane where it can (Bezier::derivative and second_derivative written out,
// std::clamp as min(max(.)), in the same order: the same bits). `on` holds
// the curve points C(t_i).
void newton_steps(const Bezier& c, std::span<const Vec2> pts, std::span<const Vec2> on, std::vector<double>& t) {
    const size_t n = pts.size();
    const Quad zero = {0, 0, 0, 0}, one = {1, 1, 1, 1}, tiny = {1e-12, 1e-12, 1e-12, 1e-12};
    size_t i = 1;
    for (; i + 4 < n; i += 4) {
        const Quad tt = {t[i], t[i + 1], t[i + 2], t[i + 3]};
        const DerivativesOf<Quad> d = derivatives_of(c, tt);
        const Quad dx = xs4(on.data() + i) - xs4(pts.data() + i);
        const Quad dy = ys4(on.data() + i) - ys4(pts.data() + i);
        const Quad f = dx * d.d1x + dy * d.d1y;
        const Quad df = (d.d1x * d.d1x + d.d1y * d.d1y) + (dx * d.d2x + dy * d.d2y);
        Quad next = tt - f / df;
        next = next < zero ? zero : next;
        next = one < next ? one : next;
        const QuadMask flat = (df < tiny) & (df > -tiny);  // |df| < 1e-12
        const Quad r = flat ? tt : next;
        for (int k = 0; k < 4; ++k) t[i + size_t(k)] = r[k];
    }
    for (; i + 1 < n; ++i) t[i] = newton_step(c, pts[i], t[i], on[i]);
}

// The parametric error max |p_i - C(t_i)| from the curve's points C(t_i);
// records the worst interior point in f. The interior points go four at a
// time, each lane taking every fourth (the maximum does not depend on the
// order, and each lane keeps its first worst point; the ends are taken
// last).
double parametric_error(std::span<const Vec2> pts, std::span<const Vec2> on, FittedCurve& f) {
    const size_t n = pts.size();
    auto d2_at = [&](size_t i) { return norm2(pts[i] - on[i]); };
    Quad e4 = {0, 0, 0, 0}, best4 = {-1, -1, -1, -1}, worst4 = {-1, -1, -1, -1}, index4 = {1, 2, 3, 4};
    QuadMask nan4 = {0, 0, 0, 0};
    size_t i = 1;
    for (; i + 4 < n; i += 4) {
        const Quad dx = xs4(pts.data() + i) - xs4(on.data() + i);
        const Quad dy = ys4(pts.data() + i) - ys4(on.data() + i);
        const Quad d = dx * dx + dy * dy;
        e4 = e4 < d ? d : e4;  // std::max(e, d)
        const QuadMask better = d > best4;
        best4 = better ? d : best4;
        worst4 = better ? index4 : worst4;
        nan4 |= d != d;
        index4 += 4.0;
    }
    double e = std::max(std::max(e4[0], e4[1]), std::max(e4[2], e4[3]));
    int worst = -1;
    double best = -1;
    for (int lane = 0; lane < 4; ++lane) {
        if (best4[lane] > best || (best4[lane] == best && worst4[lane] >= 0 && worst4[lane] < worst)) {
            best = best4[lane];
            worst = int(worst4[lane]);
        }
    }
    bool nan = (nan4[0] | nan4[1] | nan4[2] | nan4[3]) != 0;
    for (; i + 1 < n; ++i) {
        const double d = d2_at(i);
        e = std::max(e, d);
        if (d > best) {
            best = d;
            worst = int(i);
        } else if (d != d) {
            nan = true;
        }
    }
    e = std::max(e, d2_at(0));
    if (n > 1) e = std::max(e, d2_at(n - 1));
    f.worst = worst;
    f.worst_distance2 = nan ? std::nan("") : worst < 0 ? 0.0 : best;
    return std::sqrt(e);
}

// Per-thread buffers of the fits, kept between calls.
struct Scratch {
    std::vector<CubicBasis> basis;
    std::vector<Vec2> on, trial_on;  // curve points at the parameters
    std::vector<double> t2;          // a trial's parameters
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

// Chord-length parameters into t; for points a unit apart they are i / (n - 1),
// the same bits as chord_parameters gives (its sums of ones are exact).
void start_parameters(std::span<const Vec2> pts, bool unit_steps, std::vector<double>& t) {
    const size_t n = pts.size();
    if (!unit_steps || n < 2 || n - 1 > size_t(std::numeric_limits<int>::max())) {
        t = chord_parameters(pts);
        return;
    }
    t.resize(n);
    const double total = double(n - 1);
    t[0] = 0.0;
    // (A 32-bit counter converts to double two at a time.)
    const int inner_end = int(n - 1);
    for (int i = 1; i < inner_end; ++i) t[size_t(i)] = double(i) / total;
    t[n - 1] = 1.0;
}

}  // namespace

void fit_points(std::span<const Vec2> pts, bool linear, double target, FittedCurve& f, bool unit_steps) {
    f.param_error = 0.0;
    f.worst = -1;
    f.worst_distance2 = 0.0;
    f.bezier = Bezier{};
    const size_t n = pts.size();
    if (n == 0) {
        f.t.clear();
        return;
    }
    Scratch& sc = scratch();
    sc.on.resize(n);
    if (linear || n < 3) {
        f.bezier = Bezier::line(pts.front(), pts.back());
        f.t.resize(n);
        const Vec2 d = pts.back() - pts.front();
        const double len2 = norm2(d);
        for (size_t i = 0; i < n; ++i) {
            f.t[i] = len2 > 0 ? std::clamp(dot(pts[i] - pts.front(), d) / len2, 0.0, 1.0) : 0.0;
            sc.on[i] = f.bezier.eval(f.t[i]);
        }
        f.param_error = parametric_error(pts, sc.on, f);
        return;
    }
    sc.basis.resize(n);
    sc.trial_on.resize(n);
    start_parameters(pts, unit_steps, f.t);
    f.bezier = fit_cubic(pts, f.t, sc.basis);
    for (size_t i = 0; i < n; ++i) sc.on[i] = sc.basis[i].point(f.bezier);
    f.param_error = parametric_error(pts, sc.on, f);
    // Reparameterising helps a near miss only: a fit several times worse than
    // the target will be split anyway (Schneider's rule of thumb: 4x).
    if (f.param_error > 4 * target) return;
    std::vector<double>& t2 = sc.t2;
    FittedCurve trial;  // the worst point of a trial fit
    for (int iter = 0; iter < 3 && f.param_error > target; ++iter) {
        t2 = f.t;
        newton_steps(f.bezier, pts, sc.on, t2);
        // Kept nondecreasing, the running maximum in a register, from the
        // first parameter below its predecessor on (before it nothing
        // changes; usually there is none).
        size_t first_drop = 1;
        while (first_drop + 1 < n && !(t2[first_drop] < t2[first_drop - 1])) ++first_drop;
        double running = t2[first_drop - 1];
        for (size_t i = first_drop; i + 1 < n; ++i) {
            running = std::max(t2[i], running);
            t2[i] = running;
        }
        Bezier c = fit_cubic(pts, t2, sc.basis);
        for (size_t i = 0; i < n; ++i) sc.trial_on[i] = sc.basis[i].point(c);
        double e = parametric_error(pts, sc.trial_on, trial);
        if (e >= f.param_error) break;
        f.bezier = c;
        f.t.swap(t2);
        sc.on.swap(sc.trial_on);
        f.param_error = e;
        f.worst = trial.worst;
        f.worst_distance2 = trial.worst_distance2;
    }
}

FittedCurve fit_points(std::span<const Vec2> pts, bool linear, double target) {
    FittedCurve f;
    fit_points(pts, linear, target, f, false);
    return f;
}

}  // namespace satinflow
