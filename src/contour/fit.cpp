#include "contour/fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "geometry/bezier_nearest.hpp"
#include "geometry/curve_fit.hpp"

namespace satinflow {
namespace {

// Pieces spanning fewer pixels than this are never split further.
constexpr int kMinSplit = 4;

struct Span {
    int a = 0;  // first knot
    int b = 0;  // next knot (b > a; indices taken modulo n)
};

// Fits spans of the loop; the points of the current span are kept.
class Fitter {
public:
    Fitter(const std::vector<Vec2>& loop, const ContourFitOptions& o) : loop_(loop), o_(o) {}

    // Gathers the pixels a..b (inclusive, cyclic) and fits them.
    const FittedCurve& fit(Span s) {
        pts_.clear();
        const int n = int(loop_.size());
        for (int i = s.a; i <= s.b; ++i) pts_.push_back(loop_[i % n]);
        fit_ = fit_points(pts_, o_.linear, o_.T);
        return fit_;
    }
    // Where to split the current span: the interior pixel farthest from its
    // curve point (the parametric distance, as in Ramer's and Schneider's
    // splitting); -1 for a span without interior pixels.
    int split_index() const {
        int at = -1;
        double best = -1;
        for (size_t i = 1; i + 1 < pts_.size(); ++i) {
            double d = norm2(pts_[i] - fit_.bezier.eval(fit_.t[i]));
            if (d > best) { best = d; at = int(i); }
        }
        return at;
    }
    // Whether every pixel of the current span is within T of the curve (the
    // true, nearest-point distance).
    bool fits() const {
        return worst_violation(fit_, pts_, [&](size_t) { return o_.T; }, true).index < 0;
    }

private:
    const std::vector<Vec2>& loop_;
    ContourFitOptions o_;
    std::vector<Vec2> pts_;
    FittedCurve fit_;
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
        fitter.fit(s);
        if (s.b - s.a + 1 > kMinSplit && !fitter.fits()) {
            const int at = fitter.split_index();
            const int k = s.a + at;
            if (at > 0 && k < s.b) {
                stack.push_back({k, s.b});
                stack.push_back({s.a, k});
                continue;
            }
        }
        knots.push_back(s.a);
    }
    // Merge: remove a knot while the merged piece still fits, until stable.
    // A merged span that did not fit is not tried again in a later pass (its
    // knots are the same, so is its fit).
    std::unordered_set<uint64_t> misfits;
    bool changed = true;
    while (changed && knots.size() > 2) {
        changed = false;
        for (size_t i = 0; i < knots.size() && knots.size() > 2; ++i) {
            size_t prev = (i + knots.size() - 1) % knots.size(), next = (i + 1) % knots.size();
            int a = knots[prev], b = knots[next];
            if (b <= a) b += n;
            const uint64_t key = uint64_t(uint32_t(a)) << 32 | uint32_t(b);
            if (misfits.count(key)) continue;
            fitter.fit({a, b});
            if (!fitter.fits()) {
                misfits.insert(key);
            } else {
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
        ContourPiece p;
        p.first = a;
        p.count = b - a;
        const FittedCurve& f = fitter.fit({a, b});
        p.bezier = f.bezier;
        const int id = int(out.pieces.size());
        for (int j = a; j < b; ++j) {
            out.piece_of[j % n] = id;
            out.t[j % n] = j == a ? 0.0 : nearest_point_near(p.bezier, loop[j % n], f.t[j - a]).t;
        }
        out.pieces.push_back(p);
    }
    return out;
}

}  // namespace satinflow
