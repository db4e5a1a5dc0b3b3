#include "geometry/curve_fit.hpp"

#include <algorithm>
#include <array>

#include "geometry/bezier_fit.hpp"
#include "geometry/lanes8.hpp"

namespace satinflow {
namespace {

// The curve's points C(t_i) at the interior parameters (into x and y, from
// its polynomial form) and the parametric error max |p_i - C(t_i)| over all
// points; the worst interior point (the first of equals) goes into f. The
// interior points go eight at a time, each lane taking every eighth.
double measure(const Bezier& c, std::span<const Vec2> pts, std::span<const double> t, double* x, double* y,
               FittedCurve& f) {
    const size_t n = pts.size();
    const std::array<Vec2, 4> a = c.power();
    auto at = [&](auto tt, auto& cx, auto& cy) {
        cx = a[0].x + tt * (a[1].x + tt * (a[2].x + tt * a[3].x));
        cy = a[0].y + tt * (a[1].y + tt * (a[2].y + tt * a[3].y));
    };
    Oct e8{}, best8 = Oct{} - 1.0, worst8 = Oct{} - 1.0, index8 = {1, 2, 3, 4, 5, 6, 7, 8};
    OctMask nan8{};
    size_t i = 1;
    for (; i + 8 < n; i += 8) {
        Oct cx, cy;
        at(load8(&t[i]), cx, cy);
        store8(x + i, cx);
        store8(y + i, cy);
        const Oct dx = xs8(&pts[i]) - cx, dy = ys8(&pts[i]) - cy;
        const Oct d = dx * dx + dy * dy;
        e8 = e8 < d ? d : e8;  // std::max(e, d): a NaN does not count
        const OctMask better = d > best8;
        best8 = better ? d : best8;
        worst8 = better ? index8 : worst8;
        nan8 |= d != d;
        index8 += 8.0;
    }
    double e = 0;
    int worst = -1;
    double best = -1;
    bool nan = false;
    for (int lane = 0; lane < 8; ++lane) {
        e = std::max(e, e8[lane]);
        nan = nan || nan8[lane] != 0;
        if (best8[lane] > best || (best8[lane] == best && worst8[lane] >= 0 && worst8[lane] < worst)) {
            best = best8[lane];
            worst = int(worst8[lane]);
        }
    }
    auto d2_at = [&](size_t k) {
        double cx, cy;
        at(t[k], cx, cy);
        return norm2(pts[k] - Vec2{cx, cy});
    };
    for (; i + 1 < n; ++i) {
        at(t[i], x[i], y[i]);
        const double d = norm2(pts[i] - Vec2{x[i], y[i]});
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

// One Newton step towards the nearest point for every interior parameter,
// t_i - f(t_i) / f'(t_i) with f = (C(t) - p) . C'(t), clamped to [0, 1] (t_i
// kept where f' is about 0); (x, y) hold the curve points C(t_i). Eight
// points at a time where it can. Returns whether some interior parameter is
// below the one before it.
bool newton_steps(const Bezier& c, std::span<const Vec2> pts, const double* x, const double* y,
                  std::span<const double> t, std::vector<double>& next) {
    const size_t n = pts.size();
    const std::array<Vec2, 4> a = c.power();
    // C'(t) = a1 + t (2 a2 + 3 a3 t), C''(t) = 2 a2 + 6 a3 t.
    const Vec2 a2 = a[2] * 2.0, a3 = a[3] * 3.0, s3 = a[3] * 6.0;
    auto step = [&](auto tt, auto cx, auto cy, auto px, auto py) {
        using V = decltype(tt);
        const V dx = cx - px, dy = cy - py;
        const V d1x = a[1].x + tt * (a2.x + tt * a3.x), d1y = a[1].y + tt * (a2.y + tt * a3.y);
        const V d2x = a2.x + tt * s3.x, d2y = a2.y + tt * s3.y;
        const V fv = dx * d1x + dy * d1y;
        const V df = (d1x * d1x + d1y * d1y) + (dx * d2x + dy * d2y);
        V r = tt - fv / df;
        const V zero = V{} + 0.0, one = V{} + 1.0;
        r = r < zero ? zero : r;
        r = one < r ? one : r;
        return (df < 1e-12) & (df > -1e-12) ? tt : r;
    };
    next.resize(n);
    next[0] = t[0];
    next[n - 1] = t[n - 1];
    size_t i = 1;
    // (Each block compared with itself shifted by one, the last parameter
    // before it in front.)
    OctMask drops{};
    Oct last = Oct{} + next[0];
    for (; i + 8 < n; i += 8) {
        const Oct r = step(load8(&t[i]), load8(x + i), load8(y + i), xs8(&pts[i]), ys8(&pts[i]));
        drops |= r < __builtin_shufflevector(last, r, 7, 8, 9, 10, 11, 12, 13, 14);
        store8(&next[i], r);
        last = r;
    }
    bool drop = false;
    for (int k = 0; k < 8; ++k) drop = drop || drops[k] != 0;
    for (; i + 1 < n; ++i) {
        next[i] = step(t[i], x[i], y[i], pts[i].x, pts[i].y);
        drop = drop || next[i] < next[i - 1];
    }
    return drop;
}

// Per-thread buffers of the fits, kept between calls.
struct Scratch {
    std::vector<double> x, y, trial_x, trial_y;  // curve points at the parameters
    std::vector<double> t2;                      // a trial's parameters
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

// Chord-length parameters into t; for points a unit apart they are i / (n - 1).
void start_parameters(std::span<const Vec2> pts, bool unit_steps, std::vector<double>& t) {
    const size_t n = pts.size();
    if (!unit_steps || n < 2) {
        chord_parameters(pts, t);
        return;
    }
    t.resize(n);
    const double step = 1.0 / double(n - 1);
    t[0] = 0.0;
    for (size_t i = 1; i + 1 < n; ++i) t[i] = double(i) * step;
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
    sc.x.resize(n);
    sc.y.resize(n);
    if (linear || n < 3) {
        f.bezier = Bezier::line(pts.front(), pts.back());
        f.t.resize(n);
        const Vec2 d = pts.back() - pts.front();
        const double len2 = norm2(d);
        for (size_t i = 0; i < n; ++i)
            f.t[i] = len2 > 0 ? std::clamp(dot(pts[i] - pts.front(), d) / len2, 0.0, 1.0) : 0.0;
        f.param_error = measure(f.bezier, pts, f.t, sc.x.data(), sc.y.data(), f);
        return;
    }
    start_parameters(pts, unit_steps, f.t);
    f.bezier = fit_cubic(pts, f.t);
    f.param_error = measure(f.bezier, pts, f.t, sc.x.data(), sc.y.data(), f);
    // Reparameterising helps a near miss only: a fit several times worse than
    // the target will be split anyway (Schneider's rule of thumb: 4x).
    if (f.param_error > 4 * target) return;
    sc.trial_x.resize(n);
    sc.trial_y.resize(n);
    std::vector<double>& t2 = sc.t2;
    FittedCurve trial;  // the worst point of a trial fit
    for (int iter = 0; iter < 3 && f.param_error > target; ++iter) {
        // Kept nondecreasing, the running maximum in a register, from the
        // first parameter below its predecessor on (before it nothing
        // changes; usually there is none).
        if (newton_steps(f.bezier, pts, sc.x.data(), sc.y.data(), f.t, t2)) {
            size_t first_drop = 1;
            while (first_drop + 1 < n && !(t2[first_drop] < t2[first_drop - 1])) ++first_drop;
            double running = t2[first_drop - 1];
            for (size_t i = first_drop; i + 1 < n; ++i) {
                running = std::max(t2[i], running);
                t2[i] = running;
            }
        }
        const Bezier c = fit_cubic(pts, t2);
        const double e = measure(c, pts, t2, sc.trial_x.data(), sc.trial_y.data(), trial);
        if (e >= f.param_error) break;
        f.bezier = c;
        f.t.swap(t2);
        sc.x.swap(sc.trial_x);
        sc.y.swap(sc.trial_y);
        f.param_error = e;
        f.worst = trial.worst;
        f.worst_distance2 = trial.worst_distance2;
    }
}

int farthest_from_first(std::span<const Vec2> pts) {
    int far = 0;
    double far2 = 0;
    for (size_t i = 1; i < pts.size(); ++i) {
        const double d2 = norm2(pts[i] - pts[0]);
        if (d2 > far2) {
            far = int(i);
            far2 = d2;
        }
    }
    return far == 0 ? int(pts.size() / 2) : far;
}

}  // namespace satinflow
