// Tests of the geometry helpers against independent truths: exact cubics for
// the fit, polynomials built from known roots for the root finder, dense
// sampling for the nearest point, and the linear scan for the curve index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "geometry/bezier_fit.hpp"
#include "geometry/bezier_nearest.hpp"
#include "geometry/curve_fit.hpp"
#include "geometry/curve_index.hpp"
#include "satinflow/geometry.hpp"

using namespace satinflow;

namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec2 random_point(std::mt19937& rng, double lo, double hi) {
    const double x = uniform(rng, lo, hi);
    return {x, uniform(rng, lo, hi)};
}

Bezier random_curve(std::mt19937& rng, double lo, double hi) {
    Bezier c;
    for (auto& p : c.p) p = random_point(rng, lo, hi);
    return c;
}

double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

// Power-basis coefficients a (a[k] multiplies t^k) to Bernstein coefficients
// of the same degree: b_i = sum_{k <= i} C(i, k) / C(n, k) a_k.
std::vector<double> power_to_bernstein(const std::vector<double>& a) {
    const int n = int(a.size()) - 1;
    std::vector<double> b(a.size(), 0.0);
    for (int i = 0; i <= n; ++i) {
        for (int k = 0; k <= i; ++k) b[i] += binomial(i, k) / binomial(n, k) * a[k];
    }
    return b;
}

// Product of two power-basis polynomials.
std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& factor) {
    std::vector<double> r(a.size() + factor.size() - 1, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (std::size_t j = 0; j < factor.size(); ++j) r[i + j] += a[i] * factor[j];
    }
    return r;
}

std::vector<double> from_roots(const std::vector<double>& roots, double lead) {
    std::vector<double> a{lead};
    for (double r : roots) a = multiply(a, {-r, 1.0});
    return a;
}

double curve_scale(const Bezier& c) {
    Box b = c.hull_box();
    return std::fmax(1.0, std::fmax(b.hi.x - b.lo.x, b.hi.y - b.lo.y));
}

// ---------------------------------------------------------------- fitting

TEST(BezierFit, ChordParameters) {
    std::vector<Vec2> pts{{0, 0}, {3, 4}, {3, 4}, {6, 8}};
    EXPECT_EQ(chord_parameters(pts), (std::vector<double>{0.0, 0.5, 0.5, 1.0}));

    std::vector<Vec2> same(5, Vec2{2, 3});
    EXPECT_EQ(chord_parameters(same), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));

    std::vector<Vec2> one{{7, 7}};
    EXPECT_EQ(chord_parameters(one), (std::vector<double>{0.0}));
    EXPECT_TRUE(chord_parameters(std::vector<Vec2>{}).empty());
}

TEST(BezierFit, ReproducesExactCubic) {
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 200; ++trial) {
        const Bezier truth = random_curve(rng, -50, 50);
        const int n = 4 + trial % 20;
        std::vector<double> t{0.0, 1.0};
        while (int(t.size()) < n) t.push_back(uniform(rng, 0.0, 1.0));
        std::sort(t.begin(), t.end());
        std::vector<Vec2> pts;
        for (double s : t) pts.push_back(truth.eval(s));
        const Bezier fit = fit_cubic(pts, t);
        for (int i = 0; i < 4; ++i) {
            EXPECT_NEAR(fit.p[i].x, truth.p[i].x, 1e-9) << "trial " << trial << " point " << i;
            EXPECT_NEAR(fit.p[i].y, truth.p[i].y, 1e-9) << "trial " << trial << " point " << i;
        }
    }
}

TEST(BezierFit, StraightPointsGiveStraightCurve) {
    std::mt19937 rng(99);
    const Vec2 a{1, 2}, dir{3, -1};
    std::vector<Vec2> pts;
    std::vector<double> s{0.0, 1.0};
    for (int i = 0; i < 15; ++i) s.push_back(uniform(rng, 0.0, 1.0));
    std::sort(s.begin(), s.end());
    for (double v : s) pts.push_back(a + dir * (10.0 * v * v));  // uneven spacing
    const Bezier fit = fit_cubic(pts, chord_parameters(pts));
    for (const Vec2& p : fit.p) EXPECT_NEAR(cross(p - a, dir), 0.0, 1e-9);
    EXPECT_EQ(fit.p[0], pts.front());
    EXPECT_EQ(fit.p[3], pts.back());
}

TEST(BezierFit, DegenerateInputsGiveSegment) {
    const std::vector<Vec2> two{{0, 0}, {3, 6}};
    const Bezier seg = fit_cubic(two, std::vector<double>{0.0, 1.0});
    const Bezier line = Bezier::line({0, 0}, {3, 6});
    EXPECT_EQ(seg.p, line.p);

    const std::vector<Vec2> one{{5, -1}};
    const Bezier point = fit_cubic(one, std::vector<double>{0.0});
    for (const Vec2& p : point.p) EXPECT_EQ(p, (Vec2{5, -1}));

    // Parameters only at the ends: the inner basis functions vanish there.
    const std::vector<Vec2> three{{0, 0}, {0, 0}, {4, 4}};
    const Bezier flat = fit_cubic(three, std::vector<double>{0.0, 0.0, 1.0});
    EXPECT_EQ(flat.p, Bezier::line({0, 0}, {4, 4}).p);
}

// fit_points against a direct evaluation: its parametric error is the
// largest |p_i - C(t_i)| (Bezier::eval), its worst point the interior point
// where that is largest, its parameters run from 0 to 1 (without decreasing
// on a cubic), and the reparameterisation never leaves a fit worse than the
// first.
TEST(CurveFit, ErrorAndWorstPointAgreeWithDirectEvaluation) {
    std::mt19937 rng(77);
    int reparameterised = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 3 + trial % 61;
        const bool unit = trial % 3 == 0, linear = trial % 7 == 0;
        std::vector<Vec2> pts;
        if (unit) {
            // A 4-connected pixel path (unit steps), turning now and then.
            Pixel p{0, 0};
            int dir = 0;
            const Pixel steps[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
            for (int i = 0; i < n; ++i) {
                pts.push_back(p.vec());
                if (uniform(rng, 0, 1) < 0.3) dir = (dir + (uniform(rng, 0, 1) < 0.5 ? 1 : 3)) % 4;
                p = {p.x + steps[dir].x, p.y + steps[dir].y};
            }
        } else {
            const Bezier c = random_curve(rng, -40, 40);
            for (int i = 0; i < n; ++i) pts.push_back(c.eval(i / double(n - 1)) + random_point(rng, -1.5, 1.5));
        }
        const double target = uniform(rng, 0.5, 3.0);
        FittedCurve f;
        fit_points(pts, linear, target, f, unit);
        ASSERT_EQ(f.t.size(), pts.size());
        EXPECT_EQ(f.t.front(), 0.0);
        EXPECT_EQ(f.t.back(), 1.0);
        // (A straight segment's parameters are projections, which a path
        // that turns back does not keep in order.)
        for (int i = 1; i < n && !linear; ++i) EXPECT_LE(f.t[i - 1], f.t[i]) << "trial " << trial << " i " << i;
        double error = 0, worst = -1;
        for (int i = 0; i < n; ++i) {
            const double d = distance(pts[i], f.bezier.eval(f.t[i]));
            error = std::max(error, d);
            if (i > 0 && i + 1 < n) worst = std::max(worst, d);
        }
        EXPECT_NEAR(f.param_error, error, 1e-9) << "trial " << trial;
        if (n > 2) {
            ASSERT_GT(f.worst, 0) << "trial " << trial;
            ASSERT_LT(f.worst, n - 1) << "trial " << trial;
            EXPECT_NEAR(distance(pts[f.worst], f.bezier.eval(f.t[f.worst])), worst, 1e-9) << "trial " << trial;
            EXPECT_NEAR(std::sqrt(f.worst_distance2), worst, 1e-9) << "trial " << trial;
        } else {
            EXPECT_EQ(f.worst, -1);
        }
        // The first fit alone (a target it meets at once: no reparameterisation).
        FittedCurve first;
        fit_points(pts, linear, 1e9, first, unit);
        EXPECT_LE(f.param_error, first.param_error + 1e-12) << "trial " << trial;
        reparameterised += f.param_error < first.param_error;
    }
    EXPECT_GT(reparameterised, 50);  // the reparameterisation did run
}

TEST(CurveFit, WorstViolationAgainstTheFullSearch) {
    // Against every interior point's distance by the full nearest-point
    // search: the farthest of the points beyond their own tolerance (the
    // first of equals), or with first_only the first of them in order; none
    // when every point is within. Tolerances vary point by point, so that
    // every lane of a block decides for itself, and the counts go from no
    // interior point to several blocks and a rest.
    std::mt19937 rng(79);
    int violations = 0, clean = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const Bezier c = random_curve(rng, -20, 20);
        const size_t n = size_t(trial % 23);
        std::vector<Vec2> pts;
        FittedCurve f;
        f.bezier = c;
        for (size_t i = 0; i < n; ++i) {
            const double t = n > 1 ? double(i) / double(n - 1) : 0.0;
            pts.push_back(c.eval(t) + random_point(rng, -2.5, 2.5));
            f.t.push_back(std::clamp(t + uniform(rng, -0.05, 0.05), 0.0, 1.0));
        }
        std::vector<double> tol(n);
        for (double& x : tol) x = uniform(rng, 0.5, 3.0);
        int worst = -1, first = -1;
        double worst_d = 0;
        for (size_t i = 1; i + 1 < n; ++i) {
            const double d = std::sqrt(nearest_point(c, pts[i]).distance2);
            if (d <= tol[i]) continue;
            if (first < 0) first = int(i);
            if (d > worst_d) worst_d = d, worst = int(i);
        }
        f.worst_distance2 = 1e9;  // (no shortcut)
        const Violation v = worst_violation(f, pts, [&](size_t i) { return tol[i]; });
        EXPECT_EQ(v.index, worst) << "trial " << trial;
        if (worst >= 0) {
            EXPECT_NEAR(v.distance, worst_d, 1e-9) << "trial " << trial;
        }
        const Violation v1 = worst_violation(f, pts, [&](size_t i) { return tol[i]; }, true);
        EXPECT_EQ(v1.index, first) << "trial " << trial;
        (worst >= 0 ? violations : clean) += 1;
    }
    EXPECT_GT(violations, 100);  // both cases are really there
    EXPECT_GT(clean, 100);
}

TEST(CurveFit, FarthestFromFirstAgainstAScan) {
    // Against the squared distances listed: the first of the farthest, and
    // the middle when every point is where the first is.
    std::mt19937 rng(78);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 1 + trial % 40;
        std::vector<Vec2> pts;
        for (int i = 0; i < n; ++i) pts.push_back(Vec2{double(rng() % 5), double(rng() % 5)});
        int truth = -1;
        double best = 0;
        for (int i = 1; i < n; ++i)
            if (norm2(pts[size_t(i)] - pts[0]) > best) best = norm2(pts[size_t(i)] - pts[0]), truth = i;
        EXPECT_EQ(farthest_from_first(pts), truth < 0 ? n / 2 : truth) << "trial " << trial;
    }
    const std::vector<Vec2> same(6, Vec2{2, 3});
    EXPECT_EQ(farthest_from_first(same), 3);
}

TEST(BezierFit, IsLeastSquaresOptimal) {
    std::mt19937 rng(5);
    std::vector<Vec2> pts;
    for (int i = 0; i < 30; ++i) {
        const double s = i / 29.0;
        pts.push_back(Vec2{10 * s, std::sin(4 * s)} + random_point(rng, -0.05, 0.05));
    }
    const std::vector<double> t = chord_parameters(pts);
    const Bezier fit = fit_cubic(pts, t);
    auto residual = [&](const Bezier& c) {
        double r = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) r += norm2(c.eval(t[i]) - pts[i]);
        return r;
    };
    const double best = residual(fit);
    for (int k = 0; k < 50; ++k) {
        Bezier other = fit;
        other.p[1] += random_point(rng, -1e-3, 1e-3);
        other.p[2] += random_point(rng, -1e-3, 1e-3);
        EXPECT_GT(residual(other), best);
    }
}

// ----------------------------------------------------------- root finding

void expect_roots(const std::vector<double>& coef, std::vector<double> expected, double tol,
                  const char* what) {
    std::sort(expected.begin(), expected.end());
    const std::vector<double> found = bernstein_roots(coef);
    ASSERT_EQ(found.size(), expected.size()) << what;
    for (std::size_t i = 0; i < found.size(); ++i) EXPECT_NEAR(found[i], expected[i], tol) << what;
    EXPECT_TRUE(std::is_sorted(found.begin(), found.end())) << what;
}

TEST(BernsteinRoots, KnownRootsOfRandomPolynomials) {
    std::mt19937 rng(2024);
    for (int trial = 0; trial < 500; ++trial) {
        const int inside = trial % 6;  // 0..5 roots in [0, 1]
        std::vector<double> roots;
        while (int(roots.size()) < inside) {
            const double r = uniform(rng, 0.01, 0.99);
            bool separated = true;
            for (double o : roots) separated = separated && std::fabs(o - r) > 0.03;
            if (separated) roots.push_back(r);
        }
        std::vector<double> a = from_roots(roots, uniform(rng, 0.5, 20.0) * (trial % 2 ? 1 : -1));
        // Extra factors without roots in [0, 1]: real roots outside and
        // complex pairs.
        const int extra = int(rng() % 3);
        for (int e = 0; e < extra; ++e) {
            if (rng() % 2) {
                const double r = rng() % 2 ? uniform(rng, -3.0, -0.1) : uniform(rng, 1.1, 3.0);
                a = multiply(a, {-r, 1.0});
            } else {
                const double re = uniform(rng, -0.5, 1.5), im = uniform(rng, 0.05, 1.0);
                a = multiply(a, {re * re + im * im, -2 * re, 1.0});
            }
        }
        if (a.size() < 2) a = multiply(a, {2.0, 1.0});  // at least degree 1
        expect_roots(power_to_bernstein(a), roots, 1e-9, "random polynomial");
    }
}

TEST(BernsteinRoots, NoRoots) {
    expect_roots({1.0, 2.0, 0.5, 3.0}, {}, 0, "positive coefficients");
    expect_roots(power_to_bernstein(multiply({1.0, 1.0}, {-2.0, 1.0})), {}, 0, "(t+1)(t-2)");
    expect_roots(power_to_bernstein({1.0, -1.0, 1.0}), {}, 0, "t^2-t+1");
    expect_roots({0.0, 0.0, 0.0, 0.0}, {}, 0, "zero polynomial");
    expect_roots({3.0}, {}, 0, "nonzero constant");
    expect_roots({0.0}, {}, 0, "zero constant");
    expect_roots({}, {}, 0, "no coefficients");
    // Sign changes in the control polygon but none in the function.
    expect_roots({1.0, -0.5, 1.0}, {}, 0, "positive with a negative middle coefficient");
}

TEST(BernsteinRoots, RootsAtTheEnds) {
    expect_roots({-1.0, 1.0}, {0.5}, 1e-15, "line");
    expect_roots({0.0, 1.0}, {0.0}, 0.0, "root at 0");
    expect_roots({1.0, 0.0}, {1.0}, 0.0, "root at 1");
    // t (t - 1) (t - 0.25): end coefficients are exactly zero.
    const std::vector<double> c = power_to_bernstein({0.0, 0.25, -1.25, 1.0});
    ASSERT_EQ(c.front(), 0.0);
    ASSERT_EQ(c.back(), 0.0);
    expect_roots(c, {0.0, 0.25, 1.0}, 1e-12, "t(t-1)(t-0.25)");
    // Double zero at t = 0: t^2 (1 - t).
    expect_roots({0.0, 0.0, 1.0 / 3.0, 0.0}, {0.0, 1.0}, 0.0, "t^2(1-t)");
    // A root exactly at the first subdivision point.
    expect_roots(power_to_bernstein(from_roots({0.5}, 1.0)), {0.5}, 0.0, "t - 0.5");
}

TEST(BernsteinRoots, MultipleRoots) {
    // Double root at a dyadic point: exactly representable.
    expect_roots(power_to_bernstein(from_roots({0.5, 0.5, 0.125}, 1.0)), {0.125, 0.5}, 1e-9,
                 "(t-0.5)^2 (t-0.125)");
    // Double root at 0.3 with a simple root at 0.7: rounding may split the
    // double root into two close roots or make it miss zero; whatever is
    // reported must be near the true roots, and 0.7 must be there.
    const std::vector<double> found =
        bernstein_roots(power_to_bernstein(from_roots({0.3, 0.3, 0.7}, 1.0)));
    bool has_simple = false;
    for (double r : found) {
        EXPECT_TRUE(std::fabs(r - 0.3) < 1e-6 || std::fabs(r - 0.7) < 1e-9) << r;
        has_simple = has_simple || std::fabs(r - 0.7) < 1e-9;
    }
    EXPECT_TRUE(has_simple);
    // Triple root.
    const std::vector<double> triple = bernstein_roots(power_to_bernstein(from_roots({0.6, 0.6, 0.6}, 1.0)));
    ASSERT_FALSE(triple.empty());
    for (double r : triple) EXPECT_NEAR(r, 0.6, 1e-5);
}

TEST(BernsteinRoots, HigherDegree) {
    std::vector<double> roots;
    for (int i = 0; i < 10; ++i) roots.push_back(0.05 + 0.1 * i);
    expect_roots(power_to_bernstein(from_roots(roots, 1.0)), roots, 1e-9, "degree 10");
}

// ---------------------------------------------------------- nearest point

struct LocalMin {
    double t, d2;
    Vec2 point;
};

// The local minima of the squared distance over a dense sample that may be
// the best one, each refined by golden-section search between its
// neighbouring samples.
std::vector<LocalMin> sampled_minima(const Bezier& c, Vec2 q, int kSamples = 20001) {
    std::vector<double> d(kSamples);
    auto f = [&](double t) { return norm2(c.eval(t) - q); };
    for (int i = 0; i < kSamples; ++i) d[i] = f(double(i) / (kSamples - 1));
    // Between samples the function changes by about the largest step between
    // neighbours, so minima sampled well above the lowest sample can be
    // skipped (this keeps plateaus such as point curves cheap).
    double lowest = d[0], largest_step = 0.0;
    for (int i = 1; i < kSamples; ++i) {
        lowest = std::min(lowest, d[i]);
        largest_step = std::max(largest_step, std::fabs(d[i] - d[i - 1]));
    }
    std::vector<LocalMin> minima;
    for (int i = 0; i < kSamples; ++i) {
        const bool left_ok = i == 0 || d[i] <= d[i - 1];
        const bool right_ok = i == kSamples - 1 || d[i] <= d[i + 1];
        if (!left_ok || !right_ok || d[i] > lowest + 4 * largest_step) continue;
        double lo = double(std::max(i - 1, 0)) / (kSamples - 1);
        double hi = double(std::min(i + 1, kSamples - 1)) / (kSamples - 1);
        const double g = (std::sqrt(5.0) - 1) / 2;
        double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
        double f1 = f(x1), f2 = f(x2);
        for (int it = 0; it < 64; ++it) {
            if (f1 <= f2) {
                hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
            } else {
                lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
            }
        }
        double t = 0.5 * (lo + hi);
        double best = f(t);
        const double ti = double(i) / (kSamples - 1);
        if (d[i] < best) { t = ti; best = d[i]; }
        minima.push_back({t, best, c.eval(t)});
    }
    return minima;
}

// Checks a nearest point of q on c against the sampled minima.
void check_nearest(const NearestPoint& np, const Bezier& c, Vec2 q, const char* kind, int trial,
                   int samples = 20001) {
    const std::vector<LocalMin> minima = sampled_minima(c, q, samples);
    ASSERT_FALSE(minima.empty());
    double ref = minima[0].d2;
    for (const LocalMin& m : minima) ref = std::min(ref, m.d2);

    const double scale = std::max({curve_scale(c), norm(q - c.p[0]), 1.0});
    const double tol = 1e-9 * scale;
    SCOPED_TRACE(::testing::Message() << kind << " trial " << trial);
    ASSERT_GE(np.t, 0.0);
    ASSERT_LE(np.t, 1.0);
    EXPECT_EQ(np.point, c.eval(np.t));
    EXPECT_EQ(np.distance2, norm2(np.point - q));
    // Never worse than sampling, and not better than the refined minima
    // by more than rounding.
    EXPECT_LE(std::sqrt(np.distance2), std::sqrt(ref) + tol);
    EXPECT_GE(std::sqrt(np.distance2), std::sqrt(ref) - tol);

    // The parameter found is that of a best minimum, unless several minima
    // are equally near or the minimum is flat: then every parameter between
    // it and the sampled one must be (near-)optimal too.
    bool matched = false;
    const double band = std::sqrt(ref) + tol;
    for (const LocalMin& m : minima) {
        if (matched || std::sqrt(m.d2) > band) continue;
        if (std::fabs(m.t - np.t) < 1e-7) {
            matched = true;
            continue;
        }
        bool flat = true;
        for (int k = 1; k < 100 && flat; ++k) {
            const double t = m.t + (np.t - m.t) * (k / 100.0);
            flat = norm(c.eval(t) - q) <= band;
        }
        matched = flat;
    }
    EXPECT_TRUE(matched) << "t " << np.t << " point " << np.point.x << "," << np.point.y;
}

TEST(NearestPoint, AgreesWithDenseSampling) {
    std::mt19937 rng(77);
    for (int trial = 0; trial < 2000; ++trial) {
        Bezier c;
        const char* kind = "random";
        const double s = std::pow(10.0, uniform(rng, -2.0, 3.0));
        switch (trial % 8) {
            case 0:
            case 1:
            case 2:
                c = random_curve(rng, -s, s);
                break;
            case 3: {  // collinear control points, possibly retracing
                kind = "collinear";
                const Vec2 a = random_point(rng, -s, s), dir = random_point(rng, -1, 1);
                for (auto& p : c.p) p = a + dir * uniform(rng, -s, s);
                break;
            }
            case 4: {  // cusp (C'(1/2) = 0) or loop, under a random affine map
                kind = "cusp/loop";
                const bool cusp = rng() % 2;
                const Vec2 base[4] = {{0, 0}, cusp ? Vec2{1, 1} : Vec2{1.5, 1},
                                      cusp ? Vec2{0, 1} : Vec2{-0.5, 1}, {1, 0}};
                const Vec2 ex = random_point(rng, -s, s), ey = random_point(rng, -s, s);
                const Vec2 o = random_point(rng, -s, s);
                for (int i = 0; i < 4; ++i) c.p[i] = o + ex * base[i].x + ey * base[i].y;
                break;
            }
            case 5: {  // all control points equal, or closed (P0 == P3)
                kind = "degenerate";
                c = random_curve(rng, -s, s);
                if (rng() % 2) c.p[1] = c.p[2] = c.p[3] = c.p[0];
                else c.p[3] = c.p[0];
                break;
            }
            case 6: {  // segment-like: inner points on the thirds or coincident with ends
                kind = "segment";
                const Vec2 a = random_point(rng, -s, s), b = random_point(rng, -s, s);
                c = rng() % 2 ? Bezier::line(a, b) : Bezier{{a, a, b, b}};
                break;
            }
            default:
                kind = "small perturbation";
                c = random_curve(rng, -s, s);
                c.p[1] = c.p[0] + random_point(rng, -1e-9 * s, 1e-9 * s);
                break;
        }
        Vec2 q;
        switch ((trial / 8) % 6) {
            case 0:
            case 1:
                q = random_point(rng, -2 * s, 2 * s);
                break;
            case 2:  // on the curve
                q = c.eval(uniform(rng, 0.0, 1.0));
                break;
            case 3:  // far away
                q = random_point(rng, -1.0, 1.0) * (1e4 * s);
                break;
            case 4:  // at an end, or just beyond one
                q = (rng() % 2 ? c.p[0] : c.p[3]) + random_point(rng, -0.1 * s, 0.1 * s) * double(rng() % 2);
                break;
            default:  // near the control polygon's centre
                q = (c.p[0] + c.p[1] + c.p[2] + c.p[3]) * 0.25 + random_point(rng, -0.01 * s, 0.01 * s);
                break;
        }
        check_nearest(nearest_point(c, q), c, q, kind, trial);
        if (HasFatalFailure()) return;
        // From any first guess, Newton's shortcut finds the same minimum.
        check_nearest(nearest_point_near(c, q, uniform(rng, -0.2, 1.2)), c, q, kind, trial);
        if (HasFatalFailure()) return;
    }
}

TEST(NearestPoint, NewtonFromAFittedGuessIsExact) {
    // The contour's case: pixels within a few pixels of a gently bent curve,
    // the first guess near their parameter: whether the one-root
    // certificate holds or not, the answer equals the full root search.
    std::mt19937 rng(2718);
    for (int trial = 0; trial < 3000; ++trial) {
        const Vec2 a = random_point(rng, -50, 50), b = a + random_point(rng, -40, 40);
        const Vec2 bend = random_point(rng, -8, 8);
        const Bezier c{{a, a + (b - a) / 3.0 + bend, a + (b - a) * (2.0 / 3.0) + bend, b}};
        const double t0 = uniform(rng, 0.0, 1.0);
        const Vec2 n = random_point(rng, -3, 3);
        const Vec2 q = c.eval(std::clamp(t0 + uniform(rng, -0.05, 0.05), 0.0, 1.0)) + n;
        const NearestPoint full = nearest_point(c, q), near = nearest_point_near(c, q, t0);
        EXPECT_NEAR(std::sqrt(near.distance2), std::sqrt(full.distance2), 1e-9) << "trial " << trial;
        EXPECT_EQ(near.point, c.eval(near.t));
    }
}

TEST(NearestPoint, NewtonOnTheFartherOfTwoMinimaIsNotTaken) {
    // A U-shaped curve and points inside it, where |C(t) - q| has a local
    // minimum on each arm; Newton's method started on the farther arm finds
    // that one, which the minimum certificate must refuse (the full search
    // then finds the nearer arm). Starts on either arm, at either end, and
    // in between; the points to both sides of the axis and on it.
    const Bezier u{{Vec2{0, 0}, Vec2{0, 12}, Vec2{10, 12}, Vec2{10, 0}}};
    int farther_starts = 0;
    for (double x = 0.5; x < 10; x += 0.75) {
        for (double y = 0.5; y < 8; y += 0.75) {
            const Vec2 q{x, y};
            const NearestPoint full = nearest_point(u, q);
            for (double t0 = 0.0; t0 <= 1.0; t0 += 0.05) {
                const NearestPoint near = nearest_point_near(u, q, t0);
                EXPECT_NEAR(near.distance2, full.distance2, 1e-9) << "q " << x << "," << y << " t0 " << t0;
                if ((t0 < 0.5) != (full.t < 0.5)) ++farther_starts;
            }
            std::vector<Vec2> qs(21, q);
            std::vector<double> t0s(21), ts(21);
            for (int k = 0; k <= 20; ++k) t0s[size_t(k)] = 0.05 * k;
            nearest_parameters_near(u, qs, t0s, ts);
            for (int k = 0; k <= 20; ++k)
                EXPECT_NEAR(norm2(u.eval(ts[size_t(k)]) - q), full.distance2, 1e-9) << "q " << x << "," << y;
        }
    }
    EXPECT_GT(farther_starts, 1000);  // the case is really there
}

TEST(NearestPoint, ManyAtOnceGiveTheSameBitsAsOneAtATime) {
    // nearest_parameters_near runs points' iterations side by side: every
    // answer must be what nearest_point_near gives for that point alone,
    // bit for bit, whatever the number of points (lanes left over) and
    // whatever mix of easy points and points solved in full.
    std::mt19937 rng(1414);
    for (int trial = 0; trial < 400; ++trial) {
        const Vec2 a = random_point(rng, -50, 50), b = a + random_point(rng, -40, 40);
        const Vec2 bend = random_point(rng, -15, 15);
        const Bezier c{{a, a + (b - a) / 3.0 + bend, a + (b - a) * (2.0 / 3.0) - bend * 0.5, b}};
        // (From one point to three groups of sixteen lanes and some over.)
        const size_t n = 1 + size_t(trial % 53);
        std::vector<Vec2> q(n);
        std::vector<double> t0(n), t(n);
        for (size_t i = 0; i < n; ++i) {
            t0[i] = uniform(rng, -0.1, 1.1);
            q[i] = c.eval(std::clamp(t0[i] + uniform(rng, -0.1, 0.1), 0.0, 1.0)) + random_point(rng, -6, 6);
        }
        nearest_parameters_near(c, q, t0, t);
        for (size_t i = 0; i < n; ++i)
            ASSERT_EQ(t[i], nearest_point_near(c, q[i], t0[i]).t) << "trial " << trial << " point " << i;
    }
}

TEST(NearestPoint, RootsAtSubdivisionPoints) {
    // Roots of f exactly or nearly on dyadic parameters, where subdivision
    // puts a piece's end and rounding leaves noisy end coefficients: a cusp
    // at t = 1/2 (f(1/2) = 0 for every query), symmetric arches with queries
    // on the axis, near-cusps at dyadic t, and queries on the normal through
    // a dyadic parameter.
    std::mt19937 rng(4242);
    const double dyadic[] = {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875, 0.0625};
    for (int trial = 0; trial < 12000; ++trial) {
        const double s = std::pow(10.0, uniform(rng, -1.0, 2.0));
        const Vec2 ex = random_point(rng, -s, s), ey = random_point(rng, -s, s);
        const Vec2 o = random_point(rng, -s, s);
        const double td = dyadic[rng() % 8];
        Bezier c;
        Vec2 q;
        const char* kind = "";
        switch (trial % 4) {
            case 0: {
                kind = "cusp";
                const Vec2 base[4] = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
                for (int i = 0; i < 4; ++i) c.p[i] = o + ex * base[i].x + ey * base[i].y;
                q = random_point(rng, -2 * s, 2 * s);
                break;
            }
            case 1: {
                kind = "arch";
                const double w = uniform(rng, 0.2, 3.0), h = uniform(rng, -3.0, 3.0);
                const Vec2 base[4] = {{-1, 0}, {-w, h}, {w, h}, {1, 0}};
                const Vec2 ux = ex / std::max(norm(ex), 1e-300), uy{-ux.y, ux.x};
                for (int i = 0; i < 4; ++i) c.p[i] = o + (ux * base[i].x + uy * base[i].y) * s;
                q = o + uy * (uniform(rng, -3.0, 3.0) * s);
                break;
            }
            case 2: {
                // C'(td) = 0: solve for P2 given the other control points.
                kind = "dyadic cusp";
                c = random_curve(rng, -s, s);
                const double u = 1 - td;
                c.p[2] = (c.p[1] * (2 * td * u) - (c.p[1] - c.p[0]) * (u * u) - c.p[3] * (td * td)) /
                         (2 * td * u - td * td);
                q = random_point(rng, -2 * s, 2 * s);
                break;
            }
            default: {
                kind = "dyadic normal";
                c = random_curve(rng, -s, s);
                const Vec2 d = c.derivative(td);
                q = c.eval(td) + Vec2{-d.y, d.x} * uniform(rng, -2.0, 2.0);
                break;
            }
        }
        check_nearest(nearest_point(c, q), c, q, kind, trial, 2001);
        if (HasFatalFailure()) return;
    }
}

TEST(NearestPoint, SimpleCases) {
    const Bezier seg = Bezier::line({0, 0}, {3, 0});
    NearestPoint np = nearest_point(seg, {1, 2});
    EXPECT_NEAR(np.t, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(np.distance2, 4.0, 1e-12);
    np = nearest_point(seg, {-1, 1});
    EXPECT_EQ(np.t, 0.0);
    EXPECT_EQ(np.distance2, 2.0);
    np = nearest_point(seg, {5, 0});
    EXPECT_EQ(np.t, 1.0);
    EXPECT_EQ(np.distance2, 4.0);

    // A point curve: every t is equally near, the smallest wins.
    const Bezier dot{{Vec2{1, 1}, Vec2{1, 1}, Vec2{1, 1}, Vec2{1, 1}}};
    np = nearest_point(dot, {4, 5});
    EXPECT_EQ(np.t, 0.0);
    EXPECT_EQ(np.distance2, 25.0);

    // Symmetric arch, query on the axis below: the apex at t = 1/2.
    const Bezier arch{{Vec2{0, 0}, Vec2{0, 4}, Vec2{4, 4}, Vec2{4, 0}}};
    np = nearest_point(arch, {2, 10});
    EXPECT_NEAR(np.t, 0.5, 1e-12);
    EXPECT_NEAR(np.point.y, 3.0, 1e-12);
}

// ------------------------------------------------------------- curve index

void expect_index_matches(const std::vector<Bezier>& curves, const std::vector<Vec2>& queries) {
    const CurveIndex index(curves);
    for (const Vec2& q : queries) {
        const CurveHit fast = index.nearest(q);
        const CurveHit slow = nearest_curve_brute_force(curves, q);
        ASSERT_EQ(fast.curve, slow.curve) << "query " << q.x << "," << q.y << " of " << curves.size();
        EXPECT_NEAR(fast.nearest.distance2, slow.nearest.distance2,
                    1e-12 * std::max(1.0, slow.nearest.distance2));
        EXPECT_EQ(fast.nearest.t, slow.nearest.t);
    }
}

TEST(CurveIndex, Empty) {
    const CurveIndex index;
    EXPECT_EQ(index.nearest({1, 2}).curve, -1);
    const CurveIndex built(std::vector<Bezier>{});
    EXPECT_EQ(built.nearest({1, 2}).curve, -1);
    EXPECT_EQ(nearest_curve_brute_force({}, {1, 2}).curve, -1);
}

TEST(CurveIndex, MatchesBruteForceOnRandomCurves) {
    std::mt19937 rng(31337);
    for (int n : {1, 2, 10, 500}) {
        std::vector<Bezier> curves;
        for (int i = 0; i < n; ++i) {
            const Vec2 o = random_point(rng, -100, 100);
            const double size = uniform(rng, 0.1, 20.0);
            Bezier c;
            for (auto& p : c.p) p = o + random_point(rng, -size, size);
            if (i % 7 == 3) c.p[1] = c.p[2] = c.p[3] = c.p[0];  // a point
            curves.push_back(c);
        }
        std::vector<Vec2> queries;
        for (int i = 0; i < 1000; ++i) {
            // A quarter of the queries lie on a curve.
            queries.push_back(i % 4 == 0 ? curves[rng() % n].eval(uniform(rng, 0.0, 1.0))
                                         : random_point(rng, -150, 150));
        }
        SCOPED_TRACE(n);
        expect_index_matches(curves, queries);
    }
}

TEST(CurveIndex, TiesGoToTheLowestIndex) {
    // Axis-aligned unit segments on an integer grid, each one twice, in a
    // shuffled order: grid and half-grid queries are equidistant from
    // several curves.
    std::mt19937 rng(8);
    std::vector<Bezier> curves;
    for (int x = 0; x < 12; ++x) {
        for (int y = 0; y < 12; ++y) {
            if ((x + y) % 3 == 0) curves.push_back(Bezier::line({double(x), double(y)}, {x + 1.0, double(y)}));
            if ((x * y) % 4 == 1) curves.push_back(Bezier::line({double(x), double(y)}, {double(x), y + 1.0}));
        }
    }
    const std::size_t unique = curves.size();
    for (std::size_t i = 0; i < unique; ++i) curves.push_back(curves[i]);
    std::shuffle(curves.begin(), curves.end(), rng);

    std::vector<Vec2> queries;
    for (int i = 0; i < 1000; ++i) {
        queries.push_back({0.5 * int(rng() % 30) - 1.5, 0.5 * int(rng() % 30) - 1.5});
    }
    expect_index_matches(curves, queries);

    // The ties are real (duplicated curves always tie), and the hit is the
    // first of the tying curves.
    int ties = 0;
    const CurveIndex index(curves);
    for (const Vec2& q : queries) {
        const CurveHit hit = index.nearest(q);
        for (int i = 0; i < int(curves.size()); ++i) {
            const double d2 = nearest_point(curves[i], q).distance2;
            if (i < hit.curve) {
                EXPECT_GT(d2, hit.nearest.distance2);
            } else if (i > hit.curve) {
                ties += d2 == hit.nearest.distance2;
            }
        }
    }
    EXPECT_GE(ties, 1000);

    // Identical curves: the first one.
    const Bezier c = Bezier::line({0, 0}, {1, 1});
    const CurveIndex twins(std::vector<Bezier>{Bezier::line({5, 5}, {6, 6}), c, c, c});
    EXPECT_EQ(twins.nearest({0, 1}).curve, 1);
}

TEST(CurveIndex, HitIsTheCurvesNearestPoint) {
    std::mt19937 rng(4);
    std::vector<Bezier> curves;
    for (int i = 0; i < 50; ++i) curves.push_back(random_curve(rng, -10, 10));
    const CurveIndex index(curves);
    EXPECT_EQ(index.curves().size(), curves.size());
    for (int i = 0; i < 100; ++i) {
        const Vec2 q = random_point(rng, -12, 12);
        const CurveHit hit = index.nearest(q);
        ASSERT_GE(hit.curve, 0);
        const NearestPoint np = nearest_point(curves[hit.curve], q);
        EXPECT_EQ(hit.nearest.t, np.t);
        EXPECT_EQ(hit.nearest.distance2, np.distance2);
        for (const Bezier& other : curves) EXPECT_GE(nearest_point(other, q).distance2, np.distance2);
    }
}

}  // namespace
