// Nearest point on a cubic Bezier curve. The stationarity condition
// (C(t) - q) . C'(t) = 0 is a quintic in Bernstein form; its roots in [0, 1]
// are isolated by de Casteljau subdivision (Descartes' rule of signs on the
// coefficients: no sign change means no root, one sign change means exactly
// one), and each isolated root is polished by safeguarded Newton steps on its
// piece's polynomial. The quintic path allocates nothing: its buffers are
// fixed-size arrays on the stack, and candidates are compared as they come.
#include "geometry/bezier_nearest.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "geometry/lanes.hpp"

namespace satinflow {
namespace {

constexpr int kMaxDepth = 60;          // subdivision depth limit
constexpr double kMinWidth = 1e-12;    // smallest interval that is still split
constexpr double kDedupe = 1e-9;       // roots closer than this are merged
constexpr double kTolerance = 1e-15;   // polishing stops below this step in t
constexpr int kMaxPolish = 100;        // polishing iteration cap
constexpr long kNodeBudget = 1L << 16; // subdivision node cap per call

// Scratch doubles for a dynamic-degree polynomial of degree n: one
// evaluation row plus two halves per subdivision level.
constexpr std::size_t scratch_size(int n) {
    return std::size_t(kMaxDepth + 2) * 2 * std::size_t(n + 1);
}

// Ascending root list that drops near-duplicates of its last entry (the
// solver emits roots in ascending order).
struct VectorRoots {
    std::vector<double> t;
    void push(double x) {
        if (!t.empty() && x - t.back() < kDedupe) return;
        t.push_back(x);
    }
};

constexpr int kDynamic = -1;

// Root isolation and polishing for one polynomial. N is the degree when it is
// known at compile time (all buffers then live on the stack) or kDynamic (the
// buffers come from a caller's scratch area of scratch_size(n) doubles).
//
// Polishing works on the piece's own coefficients, the polynomial whose sign
// changes were counted, never on the original ones: near a piece's end the
// original can be dominated by rounding (the end may sit on another root),
// while the piece's Bernstein form stays accurate relative to its values.
template <int N, class Sink>
class RootSolver {
    static constexpr bool kFixed = N >= 0;

public:
    RootSolver(const double* coef, int n, double* scratch, Sink& sink)
        : orig_(coef), n_(n), scratch_(scratch), sink_(sink) {}

    void run() {
        const int n = degree();
        bool any_nonzero = false;
        for (int i = 0; i <= n; ++i) {
            if (!std::isfinite(orig_[i])) return;
            any_nonzero = any_nonzero || orig_[i] != 0.0;
        }
        if (!any_nonzero) return;  // identically zero: no isolated roots
        solve(orig_, 0.0, 1.0, 0, kFixed ? nullptr : scratch_ + (n + 1));
    }

private:
    int degree() const {
        if constexpr (kFixed) return N;
        else return n_;
    }

    // Roots of the polynomial with local coefficients c on [a, b], ascending.
    // `work` is the dynamic-degree scratch for this depth and below.
    void solve(const double* c, double a, double b, int depth, double* work) {
        const int n = degree();
        ++nodes_;
        // Exact zeros at the ends are roots there; dividing them out keeps
        // the signs of the other coefficients, whose sign changes bound the
        // number of interior roots (Descartes' rule for Bernstein forms).
        int lo = 0;
        while (lo <= n && c[lo] == 0.0) ++lo;
        if (lo > n) return;  // vanishes on the whole piece
        int hi = n;
        while (c[hi] == 0.0) --hi;
        int changes = 0;
        for (int i = lo + 1, prev = lo; i <= hi; ++i) {
            if (c[i] == 0.0) continue;
            changes += (c[i] > 0.0) != (c[prev] > 0.0);
            prev = i;
        }

        if (lo > 0) sink_.push(a);
        if (changes == 1) {
            // Exactly one simple root inside: start where the chord of the
            // control polygon crosses zero.
            const double k = lo + (hi - lo) * (c[lo] / (c[lo] - c[hi]));
            const double s = polish(c, k / n, c[lo] > 0.0 ? 1 : -1, kTolerance / (b - a));
            sink_.push(a + (b - a) * s);
        } else if (changes >= 2) {
            const double m = 0.5 * (a + b);
            if (depth >= kMaxDepth || b - a < kMinWidth || nodes_ >= kNodeBudget) {
                sink_.push(m);  // a root cluster or a multiple root
            } else if constexpr (kFixed) {
                std::array<double, N + 1> left, right;
                subdivide(c, left.data(), right.data());
                solve(left.data(), a, m, depth + 1, nullptr);
                solve(right.data(), m, b, depth + 1, nullptr);
            } else {
                double* left = work;
                double* right = work + (n + 1);
                subdivide(c, left, right);
                solve(left, a, m, depth + 1, right + (n + 1));
                solve(right, m, b, depth + 1, right + (n + 1));
            }
        }
        if (hi < n) sink_.push(b);
    }

    // De Casteljau split at the middle into the two halves' coefficients;
    // `right` doubles as the triangle's working row.
    void subdivide(const double* c, double* left, double* right) const {
        const int n = degree();
        for (int i = 0; i <= n; ++i) right[i] = c[i];
        left[0] = c[0];
#pragma GCC unroll 16
        for (int r = 1; r <= n; ++r) {
#pragma GCC unroll 16
            for (int i = 0; i + r <= n; ++i) right[i] = 0.5 * (right[i] + right[i + 1]);
            left[r] = right[0];
        }
    }

    // Value and first two derivatives of a piece's polynomial.
    struct Jet {
        double value, slope, curvature;
    };

    Jet evaluate(const double* c, double s) const {
        if constexpr (kFixed) {
            std::array<double, N + 1> row;
            return casteljau(c, row.data(), s);
        } else {
            return casteljau(c, scratch_, s);
        }
    }

    Jet casteljau(const double* c, double* row, double s) const {
        const int n = degree();
        for (int i = 0; i <= n; ++i) row[i] = c[i];
        if (n == 0) return {row[0], 0.0, 0.0};
        const double u = 1.0 - s;
#pragma GCC unroll 16
        for (int r = n; r >= 3; --r) {
#pragma GCC unroll 16
            for (int i = 0; i < r; ++i) row[i] = u * row[i] + s * row[i + 1];
        }
        double curvature = 0.0;
        if (n >= 2) {
            curvature = double(n) * (n - 1) * (row[2] - 2.0 * row[1] + row[0]);
            row[0] = u * row[0] + s * row[1];
            row[1] = u * row[1] + s * row[2];
        }
        return {u * row[0] + s * row[1], n * (row[1] - row[0]), curvature};
    }

    // The single sign change in (0, 1) of the piece with coefficients c,
    // starting from s; sign_lo is its sign just right of 0. Newton steps,
    // replaced by bisection whenever they leave the bracket or shrink too
    // slowly. A Newton step ends the search once it, or the error it leaves
    // (|p'' / 2p'| h^2 for a small step h), is below tol.
    double polish(const double* c, double s, int sign_lo, double tol) const {
        double lo = 0.0, hi = 1.0;
        if (!(s > lo && s < hi)) s = 0.5;
        double step = 1.0, prev_step = 1.0;
        double width_mark = 1.0;
        int stalled = 0;
        for (int it = 0; it < kMaxPolish; ++it) {
            const Jet p = evaluate(c, s);
            if (p.value == 0.0) return s;
            if ((p.value > 0.0) == (sign_lo > 0)) lo = s; else hi = s;
            const double h = p.value / p.slope;
            const double newton = s - h;
            if (newton >= lo && newton <= hi &&
                (std::fabs(h) <= tol ||
                 (std::fabs(h) < 1e-6 && std::fabs(p.curvature) * (h * h) <= 2.0 * tol * std::fabs(p.slope)))) {
                return newton;
            }
            // Guaranteed progress: bisect when the bracket has not halved
            // for a few iterations.
            if (hi - lo <= 0.5 * width_mark) {
                width_mark = hi - lo;
                stalled = 0;
            } else {
                ++stalled;
            }
            double next = newton;
            if (!(next > lo && next < hi) || stalled >= 4 ||
                std::fabs(2.0 * p.value) > std::fabs(prev_step * p.slope)) {
                next = 0.5 * (lo + hi);
            }
            prev_step = step;
            step = next - s;
            if (std::fabs(step) <= tol || hi - lo <= tol) return next;
            s = next;
        }
        return s;
    }

    const double* orig_;
    int n_;
    double* scratch_;  // dynamic degree: evaluation row, then two rows per level
    Sink& sink_;
    long nodes_ = 0;
};

}  // namespace

std::vector<double> bernstein_roots(const std::vector<double>& coef) {
    VectorRoots roots;
    if (coef.empty()) return roots.t;
    const int n = int(coef.size()) - 1;
    std::vector<double> scratch(scratch_size(n));
    RootSolver<kDynamic, VectorRoots>(coef.data(), n, scratch.data(), roots).run();
    return roots.t;
}

namespace {

// Bernstein coefficients of f(t) = (C(t) - q) . C'(t), degree 5:
// sum_i sum_j dot(c_i, d_j) B_i^3 B_j^2, and B_i^3 B_j^2 = C(3,i) C(2,j) / C(5,i+j) B_{i+j}^5,
// with c_i = p_i - q and d_j = 3 (p_{j+1} - p_j). For V = double one point;
// for a Quad or an Oct of them, lane by lane with the same operations in the
// same order: the same bits. Without `Scaled`, coefficient k is left
// C(5, k) times too large (the sums before their division): the same signs,
// which is all a sign count needs, and the same bits once divided.
constexpr double kBinom5[6] = {1, 5, 10, 10, 5, 1};

template <class V, bool Scaled = true>
void nearest_conditions_of(const Bezier& c, V qx, V qy, V (&coef)[6]) {
    const Vec2 dj[3] = {(c.p[1] - c.p[0]) * 3.0, (c.p[2] - c.p[1]) * 3.0, (c.p[3] - c.p[2]) * 3.0};
    constexpr double kBinom3[4] = {1, 3, 3, 1};
    constexpr double kBinom2[3] = {1, 2, 1};
    for (auto& v : coef) v = V{} + 0.0;
    for (int i = 0; i < 4; ++i) {
        const V cx = c.p[i].x - qx, cy = c.p[i].y - qy;
        for (int j = 0; j < 3; ++j) coef[i + j] += (cx * dj[j].x + cy * dj[j].y) * (kBinom3[i] * kBinom2[j]);
    }
    if constexpr (Scaled)
        for (int k = 0; k < 6; ++k) coef[k] /= kBinom5[k];
}

std::array<double, 6> nearest_condition(const Bezier& c, Vec2 q) {
    double coef[6];
    nearest_conditions_of(c, q.x, q.y, coef);
    return {coef[0], coef[1], coef[2], coef[3], coef[4], coef[5]};
}

}  // namespace

NearestPoint nearest_point(const Bezier& c, Vec2 q) {
    const std::array<double, 6> coef = nearest_condition(c, q);
    // The best of t = 0, the roots (visited in ascending order) and t = 1;
    // strict comparison, so ties keep the smaller t.
    struct Best {
        const Bezier& curve;
        Vec2 q;
        NearestPoint result;
        void push(double t) {
            const Vec2 p = curve.eval(t);
            const double d2 = norm2(p - q);
            if (d2 < result.distance2) result = NearestPoint{t, p, d2};
        }
    } best{c, q, NearestPoint{0.0, c.p[0], norm2(c.p[0] - q)}};
    RootSolver<5, Best>(coef.data(), 5, nullptr, best).run();
    best.push(1.0);
    return best.result;
}

namespace {

// The variation-diminishing property: f has at most as many roots in [0, 1]
// as its Bernstein coefficients have sign changes. With a single change from
// - to +, f has exactly one root there and it is the unique minimum of
// |C(t) - q|, both ends included.
bool single_minimum(const std::array<double, 6>& coef) {
    if (!(coef[0] < 0 && coef[5] > 0)) return false;
    int changes = 0;
    for (int k = 1; k < 6; ++k)
        if ((coef[k] > 0) != (coef[k - 1] > 0) || coef[k] == 0) ++changes;
    return changes == 1;
}

// One point's Newton iteration kept inside the bracket [lo, hi] with
// f(lo) < 0 < f(hi), bisecting whenever a step leaves it; it ends when a
// Newton step is below 1e-13 or the bracket is narrower than that.
struct NewtonState {
    double lo = 0.0, hi = 1.0, t = 0.0;
    bool done = false;

    explicit NewtonState(double t0) : t(std::clamp(t0, 0.0, 1.0)) {}
    // Takes f(t) and f'(t).
    void step(double f, double df) {
        if (f < 0) lo = t;
        else if (f > 0) hi = t;
        else {
            done = true;
            return;
        }
        double next = df > 0 ? t - f / df : 0.5 * (lo + hi);
        if (df > 0 && std::abs(next - t) < 1e-13) {
            // Converged. A step this small can round onto the bracket's end
            // (t itself, just made lo or hi): that is no reason to bisect.
            if (next >= lo && next <= hi) t = next;
            done = true;
            return;
        }
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        done = std::abs(next - t) < 1e-13 || hi - lo < 1e-13;
        t = next;
    }
};

constexpr int kNewtonIterations = 60;

// f(t) = (C(t) - q) . C'(t) in the power basis, f_0 + f_1 t + ... + f_5 t^5:
// with C(t) - q = a0 + a1 t + a2 t^2 + a3 t^3 (a0 = P0 - q),
//   f_0 = a0.a1, f_1 = 2 a0.a2 + a1.a1, f_2 = 3 a0.a3 + 3 a1.a2,
//   f_3 = 4 a1.a3 + 2 a2.a2, f_4 = 5 a2.a3, f_5 = 3 a3.a3,
// so only f_0..f_2 depend on the point. f and f' by Horner's scheme are what
// Newton's method needs, far cheaper than the curve and its derivatives.
// V is a double or a lane-full of points, every lane with the same
// operations in the same order: the same bits as one point alone.
struct NewtonPolynomial {
    Vec2 p0, a1, a2, a3;
    double a11, a12_3, f3, f4, f5, g3, g4, g5;  // g_k = k f_k

    explicit NewtonPolynomial(const Bezier& c) {
        const std::array<Vec2, 4> a = c.power();
        p0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
        a11 = dot(a1, a1);
        a12_3 = 3.0 * dot(a1, a2);
        f3 = 4.0 * dot(a1, a3) + 2.0 * dot(a2, a2);
        f4 = 5.0 * dot(a2, a3);
        f5 = 3.0 * dot(a3, a3);
        g3 = 3.0 * f3, g4 = 4.0 * f4, g5 = 5.0 * f5;
    }
    // A point's coefficients f_0, f_1, f_2.
    template <class V>
    void of_point(V qx, V qy, V (&f)[3]) const {
        const V x = p0.x - qx, y = p0.y - qy;
        f[0] = x * a1.x + y * a1.y;
        f[1] = 2.0 * (x * a2.x + y * a2.y) + a11;
        f[2] = 3.0 * (x * a3.x + y * a3.y) + a12_3;
    }
    // f(t) and f'(t).
    template <class V>
    void terms(const V (&c)[3], V t, V& f, V& df) const {
        f = c[0] + t * (c[1] + t * (c[2] + t * (f3 + t * (f4 + t * f5))));
        df = c[1] + t * (2.0 * c[2] + t * (g3 + t * (g4 + t * g5)));
    }
};

// Newton's iteration from t0 on the bracket [0, 1]; f(0) < 0 < f(1).
double newton_root(const NewtonPolynomial& poly, Vec2 q, double t0) {
    double coef[3];
    poly.of_point(q.x, q.y, coef);
    NewtonState s(t0);
    for (int iter = 0; iter < kNewtonIterations && !s.done; ++iter) {
        double f, df;
        poly.terms(coef, s.t, f, df);
        s.step(f, df);
    }
    return s.t;
}

// Whether r is the only root of f in [0, 1], given f(0) < 0 < f(1) and r
// (close to) a root: f is split at r by de Casteljau, and every coefficient
// of the left piece but its last (f(r), about zero) is negative and every one
// of the right piece but its first is positive. Then f < 0 on [0, r) but
// perhaps one root next to r, and f > 0 on (r, 1] but perhaps one next to r,
// with one sign change in all: one root. This certifies what a sign count of
// the whole polynomial cannot when it has spurious changes.
// V is a double or a lane-full of polynomials (M: their mask type), every
// lane with the same operations in the same order: the same verdict as one
// alone.
template <class V, class M>
M only_roots_at(const V (&coef)[6], V r) {
    V row[6];
    for (int k = 0; k < 6; ++k) row[k] = coef[k];
    const V u = 1.0 - r;
    V left[5];
    left[0] = row[0];
    for (int level = 1; level <= 5; ++level) {
        for (int k = 0; k + level <= 5; ++k) row[k] = u * row[k] + r * row[k + 1];
        if (level < 5) left[level] = row[0];
    }
    // row[k] is now the right piece's coefficient k (row[0] = f(r)).
    const V zero{};
    M ok = left[0] < zero;
    for (int k = 1; k < 5; ++k) ok &= left[k] < zero;
    for (int k = 1; k < 6; ++k) ok &= row[k] > zero;
    return ok;
}

bool only_root_at(const std::array<double, 6>& coef, double r) {
    double c[6];
    for (int k = 0; k < 6; ++k) c[k] = coef[size_t(k)];
    return only_roots_at<double, bool>(c, r);
}

// Whether the polynomial with Bernstein coefficients b (degree 4) stays
// above m on [0, 1]: when every coefficient is, it does; otherwise the two
// halves are looked at (up to `depth` times), as their coefficients bound
// it more tightly.
bool above(const std::array<double, 5>& b, double m, int depth) {
    bool all = true;
    for (double v : b) all = all && v > m;
    if (all) return true;
    if (depth == 0 || !(b[0] > m) || !(b[4] > m)) return false;  // (an end at or below m: so is E there)
    std::array<double, 5> left, right = b;
    left[0] = b[0];
    for (int level = 1; level <= 4; ++level) {
        for (int k = 0; k + level <= 4; ++k) right[size_t(k)] = 0.5 * (right[size_t(k)] + right[size_t(k) + 1]);
        left[size_t(level)] = right[0];
    }
    return above(left, m, depth - 1) && above(right, m, depth - 1);
}

// Whether r, a stationary point of D(t) = |C(t) - q|^2 (to rounding: one
// found by Newton's method), is where D is least on [0, 1], certified where f may
// have other roots: dividing D(t) - D(r) by (t - r) twice leaves
// D(t) - D(r) = (t - r)^2 E(t) + (t - r) D'(r), and when every Bernstein
// coefficient of E (degree 4) is above a margin m, D(t) - D(r) > 0 wherever
// |t - r| > |D'(r)| / m, a rounding-sized distance. (The margin is relative
// to the curve's size, against rounding in the coefficients.)
bool minimum_at(const Bezier& c, Vec2 q, double r) {
    // C(t) - q = a0 + a1 t + a2 t^2 + a3 t^3, D(t) = d0 + d1 t + ... + d6 t^6.
    const std::array<Vec2, 4> a = c.power();
    const Vec2 a0 = a[0] - q, a1 = a[1], a2 = a[2], a3 = a[3];
    const double d[7] = {dot(a0, a0),
                         2.0 * dot(a0, a1),
                         2.0 * dot(a0, a2) + dot(a1, a1),
                         2.0 * (dot(a0, a3) + dot(a1, a2)),
                         2.0 * dot(a1, a3) + dot(a2, a2),
                         2.0 * dot(a2, a3),
                         dot(a3, a3)};
    double b[6], e[5];  // the quotients, power basis
    b[5] = d[6];
    for (int k = 4; k >= 0; --k) b[k] = d[k + 1] + r * b[k + 1];
    e[4] = b[5];
    for (int k = 3; k >= 0; --k) e[k] = b[k + 1] + r * e[k + 1];
    const double margin = 1e-9 * (dot(a1, a1) + dot(a2, a2) + dot(a3, a3));
    // Bernstein coefficient j of E: the sum over i <= j of C(j, i) / C(4, i) e_i.
    constexpr double kBinom[5][5] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}};
    std::array<double, 5> bern;
    for (int j = 0; j <= 4; ++j) {
        double bj = 0.0;
        for (int i = 0; i <= j; ++i) bj += kBinom[j][i] / kBinom[4][i] * e[i];
        bern[size_t(j)] = bj;
    }
    return above(bern, margin, 3);
}

// The nearest parameter by Newton's method where f(0) < 0 < f(1) but the
// coefficients' signs change more than once; the full search where the root
// found is certified neither to be the only one nor to be the minimum.
double nearest_parameter_certified(const Bezier& c, const NewtonPolynomial& poly, Vec2 q,
                                   const std::array<double, 6>& coef, double t0) {
    if (coef[0] < 0 && coef[5] > 0) {
        const double r = newton_root(poly, q, t0);
        if (only_root_at(coef, r) || minimum_at(c, q, r)) return r;
    } else {
        // No bracket: Newton's steps from t0 while they go downhill (f' > 0),
        // to an interior stationary point that may be the minimum.
        double t = std::clamp(t0, 0.0, 1.0);
        double point_coef[3];
        poly.of_point(q.x, q.y, point_coef);
        for (int iter = 0; iter < kNewtonIterations; ++iter) {
            double f, df;
            poly.terms(point_coef, t, f, df);
            if (!(df > 0)) break;
            const double next = std::clamp(t - f / df, 0.0, 1.0);
            if (std::abs(next - t) < 1e-13) {
                if (next > 0.0 && next < 1.0 && minimum_at(c, q, next)) return next;
                break;
            }
            t = next;
        }
    }
    return nearest_point(c, q).t;
}

}  // namespace

NearestPoint nearest_point_near(const Bezier& c, Vec2 q, double t0) {
    const std::array<double, 6> coef = nearest_condition(c, q);
    const NewtonPolynomial poly(c);
    const double t =
        single_minimum(coef) ? newton_root(poly, q, t0) : nearest_parameter_certified(c, poly, q, coef, t0);
    const Vec2 p = c.eval(t);
    return NearestPoint{t, p, norm2(p - q)};
}

namespace {

// NewtonStates side by side, L lanes of V (mask type M): step() does, in
// every lane not done, what NewtonState::step does (the same comparisons and
// arithmetic, as selects).
template <class V, class M, int L>
struct NewtonStatesOf {
    V lo, hi, t;
    M done;  // all ones: done (or an unused lane)

    NewtonStatesOf() {
        for (int k = 0; k < L; ++k) {
            lo[k] = 0.0;
            hi[k] = 1.0;
            t[k] = 0.0;
            done[k] = -1;
        }
    }
    void start(int lane, double t0) {
        t[lane] = std::clamp(t0, 0.0, 1.0);
        lo[lane] = 0.0;
        hi[lane] = 1.0;
        done[lane] = 0;
    }
    // Every lane at once, from L consecutive starting values (clamped as
    // std::clamp does).
    void start_all(const double* t0) {
        V v;
        __builtin_memcpy(&v, t0, sizeof v);
        const V zero{}, one = zero + 1.0;
        v = v < zero ? zero : v;
        t = one < v ? one : v;
        lo = zero;
        hi = one;
        done = M{};
    }
    bool all_done() const {
        // The lanes ANDed pairwise by halves (no lane taken out one by one).
        M all = done;
        if constexpr (L == 8) {
            all &= __builtin_shufflevector(all, all, 4, 5, 6, 7, 0, 1, 2, 3);
            all &= __builtin_shufflevector(all, all, 2, 3, 0, 1, 6, 7, 4, 5);
            all &= __builtin_shufflevector(all, all, 1, 0, 3, 2, 5, 4, 7, 6);
        } else {
            static_assert(L == 4);
            all &= __builtin_shufflevector(all, all, 2, 3, 0, 1);
            all &= __builtin_shufflevector(all, all, 1, 0, 3, 2);
        }
        return all[0] != 0;
    }
    void step(V f, V df) {
        const V zero{}, tiny = zero + 1e-13;
        const M active = ~done;
        const M neg = f < zero, pos = f > zero;
        lo = (active & neg) ? t : lo;
        hi = (active & ~neg & pos) ? t : hi;
        // f == 0 (or not a number): done where it stands.
        const M stop = active & ~neg & ~pos;
        const M going = active & ~stop;
        const M df_pos = df > zero;
        const V mid = 0.5 * (lo + hi);
        const V next = df_pos ? t - f / df : mid;
        const V step_size = next - t;
        const M small = (step_size < tiny) & (step_size > -tiny);  // |next - t| < 1e-13
        // Converged: a step this small may round onto the bracket's end.
        const M converged = going & df_pos & small;
        t = (converged & (next >= lo) & (next <= hi)) ? next : t;
        // Otherwise the step, or a bisection where it leaves the bracket.
        const M rest = going & ~converged;
        const V inside = ((next > lo) & (next < hi)) ? next : mid;
        const V moved = inside - t;
        const M settled = ((moved < tiny) & (moved > -tiny)) | (hi - lo < tiny);
        t = rest ? inside : t;
        done |= stop | converged | (rest & settled);
    }
};

// Newton's steps in every group of lanes, the groups side by side, until
// every lane is done (a lane that is done is left as it is by a step).
template <class States, class V, int G>
void newton_steps_of(const NewtonPolynomial& poly, States (&s)[G], const V (&point_coef)[G][3]) {
    auto all_done = [&] {
        bool done = true;
        for (const auto& group : s) done = done && group.all_done();
        return done;
    };
    for (int iter = 0; iter < kNewtonIterations && !all_done(); ++iter) {
        for (int g = 0; g < G; ++g) {
            V f, df;
            poly.terms(point_coef[g], s[g].t, f, df);
            s[g].step(f, df);
        }
    }
}

}  // namespace

void nearest_parameters_near(const Bezier& c, std::span<const Vec2> q, std::span<const double> t0,
                             std::span<double> t) {
    // Points with f(0) < 0 < f(1) go through Newton's method several at a
    // time (independent iterations side by side, one a lane); where the
    // coefficients' signs do not show a single minimum, the root found must
    // then pass only_root_at or minimum_at, as in
    // nearest_parameter_certified. The others go through that one by one.
#if defined(__AVX512F__)
    // (Eight lanes only where they are one register: as two AVX halves the
    // state no longer fits the registers.)
    using Lanes = Oct;
    using LaneMask = OctMask;
    constexpr int kLanes = 8;
#else
    using Lanes = Quad;
    using LaneMask = QuadMask;
    constexpr int kLanes = 4;
#endif
    // Two groups of lanes iterate side by side: each step waits on the
    // division and the curve evaluation before it, which the other group's
    // step fills.
    constexpr int kGroups = 2, kPending = kGroups * kLanes;
    size_t pending[kPending];
    std::array<double, 6> pending_coef[kPending];
    bool certify[kPending];
    int count = 0;
    const NewtonPolynomial poly(c);
    auto run = [&]() {
        NewtonStatesOf<Lanes, LaneMask, kLanes> s[kGroups];
        Lanes point_coef[kGroups][3];
        for (int g = 0; g < kGroups; ++g) {
            Lanes qx = s[g].t, qy = s[g].t;
            for (int lane = 0; lane < kLanes && g * kLanes + lane < count; ++lane) {
                const size_t i = pending[g * kLanes + lane];
                s[g].start(lane, t0[i]);
                qx[lane] = q[i].x;
                qy[lane] = q[i].y;
            }
            poly.of_point(qx, qy, point_coef[g]);
        }
        newton_steps_of(poly, s, point_coef);
        for (int k = 0; k < count; ++k) {
            const size_t i = pending[k];
            const double r = s[k / kLanes].t[k % kLanes];
            const bool certified = !certify[k] || only_root_at(pending_coef[k], r) || minimum_at(c, q[i], r);
            t[i] = certified ? r : nearest_point(c, q[i]).t;
        }
        count = 0;
    };
    // A block of points: its lanes' condition coefficients, the bracket
    // f(0) < 0 < f(1) and single_minimum's sign count, lane by lane (a
    // change where a coefficient's sign differs from the one before it, or
    // where it is 0).
    struct Block {
        Lanes qx{}, qy{}, coef[6];
        LaneMask bracket, changes;
        std::array<double, 6> coef_of(int lane) const {
            std::array<double, 6> out;
            for (int k = 0; k < 6; ++k) out[size_t(k)] = coef[k][lane] / kBinom5[k];
            return out;
        }
    };
    auto block_of = [&](size_t first, int lanes, Block& b) {
        for (int k = 0; k < lanes; ++k) {
            b.qx[k] = q[first + size_t(k)].x;
            b.qy[k] = q[first + size_t(k)].y;
        }
        nearest_conditions_of<Lanes, false>(c, b.qx, b.qy, b.coef);
        const Lanes zero{};
        b.bracket = (b.coef[0] < zero) & (b.coef[5] > zero);
        LaneMask changes{}, positive = b.coef[0] > zero;
        for (int k = 1; k < 6; ++k) {
            const LaneMask next = b.coef[k] > zero;
            changes -= (next != positive) | (b.coef[k] == zero);  // a mask is -1 where true
            positive = next;
        }
        b.changes = changes;
    };
    auto all_lanes = [](LaneMask m) {
        bool all = true;
        for (int k = 0; k < kLanes; ++k) all = all && m[k] != 0;
        return all;
    };
    // Point by point: the ones without the bracket at once, the others
    // queued for run().
    auto queue = [&](size_t first, int lanes, const Block& b) {
        for (int lane = 0; lane < lanes; ++lane) {
            const size_t i = first + size_t(lane);
            if (!b.bracket[lane]) {
                t[i] = nearest_parameter_certified(c, poly, q[i], b.coef_of(lane), t0[i]);
                continue;
            }
            certify[count] = b.changes[lane] != 1;
            if (certify[count]) pending_coef[count] = b.coef_of(lane);
            pending[count++] = i;
            if (count == kPending) run();
        }
    };
    size_t first = 0;
    Block blocks[kGroups];
    // Groups of full blocks whose every point has the bracket (nearly all):
    // their lanes go through Newton's method as they are, without the queue.
    for (; first + kPending <= q.size(); first += kPending) {
        bool direct = true;
        for (int g = 0; g < kGroups; ++g) {
            block_of(first + size_t(g * kLanes), kLanes, blocks[g]);
            direct = direct && all_lanes(blocks[g].bracket);
        }
        if (!direct) {
            for (int g = 0; g < kGroups; ++g) queue(first + size_t(g * kLanes), kLanes, blocks[g]);
            continue;
        }
        NewtonStatesOf<Lanes, LaneMask, kLanes> st[kGroups];
        Lanes point_coef[kGroups][3];
        for (int g = 0; g < kGroups; ++g) {
            st[g].start_all(t0.data() + first + size_t(g * kLanes));
            poly.of_point(blocks[g].qx, blocks[g].qy, point_coef[g]);
        }
        newton_steps_of(poly, st, point_coef);
        for (int g = 0; g < kGroups; ++g) {
            // A block whose every lane has a single sign change needs no
            // certificate: its roots go out as they are.
            const size_t at = first + size_t(g * kLanes);
            if (all_lanes(blocks[g].changes == 1)) {
                __builtin_memcpy(t.data() + at, &st[g].t, sizeof(Lanes));
                continue;
            }
            // Otherwise only_root_at for all the lanes at once (their
            // coefficients divided as coef_of divides them).
            Lanes divided[6];
            for (int k = 0; k < 6; ++k) divided[k] = blocks[g].coef[k] / kBinom5[k];
            const LaneMask only_root = only_roots_at<Lanes, LaneMask>(divided, st[g].t);
            for (int lane = 0; lane < kLanes; ++lane) {
                const size_t i = at + size_t(lane);
                const double r = st[g].t[lane];
                const bool certified = blocks[g].changes[lane] == 1 || only_root[lane] != 0 || minimum_at(c, q[i], r);
                t[i] = certified ? r : nearest_point(c, q[i]).t;
            }
        }
    }
    for (; first < q.size(); first += kLanes) {
        const int lanes = int(std::min<size_t>(kLanes, q.size() - first));
        block_of(first, lanes, blocks[0]);
        queue(first, lanes, blocks[0]);
    }
    if (count > 0) run();
}

}  // namespace satinflow
