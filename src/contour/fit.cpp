#include "contour/fit.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/bezier_fit.hpp"
#include "geometry/bezier_nearest.hpp"

namespace satinflow {
namespace {

// Pieces spanning fewer pixels than this are never split further.
constexpr int kMinSplit = 4;

struct Span {
    int a = 0;  // first knot
    int b = 0;  // next knot (b > a; indices taken modulo n)
};

// One Newton step towards the nearest point: t - f(t) / f'(t) with
// f = (C(t) - p) . C'(t), clamped to [0, 1].
double newton_step(const Bezier& c, Vec2 p, double t) {
    const Vec2 d = c.eval(t) - p, d1 = c.derivative(t), d2 = c.second_derivative(t);
    const double f = dot(d, d1), df = dot(d1, d1) + dot(d, d2);
    if (std::abs(df) < 1e-12) return t;
    return std::clamp(t - f / df, 0.0, 1.0);
}

class Fitter {
public:
    Fitter(const std::vector<Vec2>& loop, const ContourFitOptions& o) : loop_(loop), o_(o) {}

    // Gathers the pixels a..b (inclusive, cyclic).
    void gather(Span s) {
        pts_.clear();
        int n = int(loop_.size());
        for (int i = s.a; i <= s.b; ++i) pts_.push_back(loop_[i % n]);
    }

    // Fits the gathered points. Cubic pieces start from chord-length
    // parameters, improved by Newton steps towards the nearest points while
    // that lowers the error, which matters for strongly curved pieces.
    Bezier fit() {
        const size_t n = pts_.size();
        t_.resize(n);
        if (o_.linear || n < 3) {
            Bezier c = Bezier::line(pts_.front(), pts_.back());
            for (size_t i = 0; i < n; ++i) t_[i] = nearest_point(c, pts_[i]).t;
            return c;
        }
        auto t = chord_parameters(pts_);
        std::copy(t.begin(), t.end(), t_.begin());
        Bezier c = fit_cubic(pts_, t_);
        double err = param_error(c);
        for (int iter = 0; iter < 3 && err > o_.T; ++iter) {
            std::vector<double> t2 = t_;
            for (size_t i = 1; i + 1 < n; ++i) t2[i] = newton_step(c, pts_[i], t2[i]);
            for (size_t i = 1; i + 1 < n; ++i) t2[i] = std::max(t2[i], t2[i - 1]);
            Bezier d = fit_cubic(pts_, t2);
            std::swap(t_, t2);
            double e2 = param_error(d);
            if (e2 >= err) {
                std::swap(t_, t2);
                break;
            }
            c = d;
            err = e2;
        }
        return c;
    }

    // The worst interior pixel against c, measured by the true (nearest
    // point) distance, among the pixels whose parametric distance, an upper
    // bound, exceeds T: (distance, index); (0, -1) when every pixel fits.
    std::pair<double, int> worst(const Bezier& c) const {
        double best = 0.0;
        int at = -1;
        for (size_t i = 1; i + 1 < pts_.size(); ++i) {
            if (norm2(pts_[i] - c.eval(t_[i])) <= o_.T * o_.T) continue;
            double d = std::sqrt(nearest_point(c, pts_[i]).distance2);
            if (d > o_.T && d > best) { best = d; at = int(i); }
        }
        return {best, at};
    }

    bool fits(const Bezier& c) const { return worst(c).second < 0; }

private:
    double param_error(const Bezier& c) const {
        double e = 0;
        for (size_t i = 0; i < pts_.size(); ++i) e = std::max(e, norm2(pts_[i] - c.eval(t_[i])));
        return std::sqrt(e);
    }

    const std::vector<Vec2>& loop_;
    ContourFitOptions o_;
    std::vector<Vec2> pts_;
    std::vector<double> t_;
};

}  // namespace

double max_distance(const Bezier& c, const std::vector<Vec2>& pts) {
    double e = 0;
    for (auto& p : pts) e = std::max(e, nearest_point(c, p).distance2);
    return std::sqrt(e);
}

ContourFit fit_closed_contour(const std::vector<Vec2>& loop, const ContourFitOptions& o) {
    const int n = int(loop.size());
    ContourFit out;
    out.piece_of.assign(n, 0);
    out.t.assign(n, 0.0);
    if (n == 0) return out;
    if (n < 3) {
        ContourPiece p;
        p.first = 0;
        p.count = n;
        p.bezier = Bezier::line(loop[0], loop[n - 1]);
        out.pieces.push_back(p);
        return out;
    }

    // Initial knots: the first pixel and the pixel farthest from it.
    int far = 0;
    for (int i = 1; i < n; ++i)
        if (norm2(loop[i] - loop[0]) > norm2(loop[far] - loop[0])) far = i;
    if (far == 0) far = n / 2;

    Fitter fitter(loop, o);
    std::vector<int> knots;  // sorted, cyclic; a span runs from knots[i] to knots[i+1] (or n + knots[0])
    // Split: recursive subdivision with an explicit stack, in contour order.
    std::vector<Span> stack{{far, n}, {0, far}};
    while (!stack.empty()) {
        Span s = stack.back();
        stack.pop_back();
        fitter.gather(s);
        Bezier c = fitter.fit();
        if (s.b - s.a + 1 > kMinSplit) {
            int at = fitter.worst(c).second;
            int k = s.a + at;
            if (at > 0 && k > s.a && k < s.b) {
                stack.push_back({k, s.b});
                stack.push_back({s.a, k});
                continue;
            }
        }
        knots.push_back(s.a);
    }
    // Merge: remove a knot while the merged piece still fits, until stable.
    bool changed = true;
    while (changed && knots.size() > 2) {
        changed = false;
        for (size_t i = 0; i < knots.size() && knots.size() > 2; ++i) {
            size_t prev = (i + knots.size() - 1) % knots.size(), next = (i + 1) % knots.size();
            int a = knots[prev], b = knots[next];
            if (b <= a) b += n;
            fitter.gather({a, b});
            Bezier c = fitter.fit();
            if (fitter.fits(c)) {
                knots.erase(knots.begin() + long(i));
                changed = true;
                --i;
            }
        }
    }
    std::sort(knots.begin(), knots.end());

    for (size_t i = 0; i < knots.size(); ++i) {
        int a = knots[i];
        int b = i + 1 < knots.size() ? knots[i + 1] : knots[0] + n;
        fitter.gather({a, b});
        ContourPiece p;
        p.first = a;
        p.count = b - a;
        p.bezier = fitter.fit();
        const int id = int(out.pieces.size());
        for (int j = a; j < b; ++j) {
            out.piece_of[j % n] = id;
            out.t[j % n] = j == a ? 0.0 : nearest_point(p.bezier, loop[j % n]).t;
        }
        out.pieces.push_back(p);
    }
    return out;
}

}  // namespace satinflow
