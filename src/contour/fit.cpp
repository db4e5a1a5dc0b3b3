#include "contour/fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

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

// Fits spans of the loop. The loop is kept twice in a row, so that every
// span's pixels are contiguous.
class Fitter {
public:
    Fitter(const std::vector<Vec2>& loop, const ContourFitOptions& o) : o_(o) {
        twice_.reserve(2 * loop.size());
        twice_.insert(twice_.end(), loop.begin(), loop.end());
        twice_.insert(twice_.end(), loop.begin(), loop.end());
        // A traced contour is 4-connected: its chord-length parameters are
        // uniform (checked, the loop's closing step included).
        unit_steps_ = !loop.empty() && norm2(loop.front() - loop.back()) == 1.0;
        for (size_t i = 1; i < loop.size() && unit_steps_; ++i) unit_steps_ = norm2(loop[i] - loop[i - 1]) == 1.0;
    }

    // Fits the pixels a..b (inclusive, cyclic; a < n, b < a + n).
    const FittedCurve& fit(Span s) {
        span_ = s;
        fit_points(points(), o_.linear, o_.T, fit_, unit_steps_);
        return fit_;
    }
    // Where to split the current span: the interior pixel farthest from its
    // curve point (the parametric distance, as in Ramer's and Schneider's
    // splitting); -1 for a span without interior pixels.
    int split_index() const { return fit_.worst; }
    // Whether every pixel of the current span is within T of the curve (the
    // true, nearest-point distance).
    bool fits() const {
        // The interior pixel farthest from its curve point first: when a
        // span does not fit, it is nearly always a pixel that misses.
        const std::span<const Vec2> pts = points();
        const int w = fit_.worst;
        if (w > 0 && fit_.worst_distance2 > o_.T * o_.T &&
            nearest_point_near(fit_.bezier, pts[size_t(w)], fit_.t[size_t(w)]).distance2 > o_.T * o_.T)
            return false;
        return worst_violation(fit_, pts, [&](size_t) { return o_.T; }, true, o_.T).index < 0;
    }
    // The current fit (valid until the next fit()).
    const FittedCurve& current() const { return fit_; }
    // The count pixels from index first on (cyclic; first < n, count <= n).
    std::span<const Vec2> pixels(int first, int count) const { return {twice_.data() + first, size_t(count)}; }

private:
    std::span<const Vec2> points() const {
        return {twice_.data() + span_.a, size_t(span_.b - span_.a + 1)};
    }

    ContourFitOptions o_;
    std::vector<Vec2> twice_;
    bool unit_steps_ = false;
    Span span_;
    FittedCurve fit_;
};

uint64_t span_key(int a, int b) { return uint64_t(uint32_t(a)) << 32 | uint32_t(b); }

// A set of span keys (never 0: a span's end is after its start), open
// addressing in one array: no allocation an entry, as a node-based set
// would make.
class SpanSet {
public:
    bool contains(uint64_t key) const {
        if (slots_.empty()) return false;
        for (size_t i = slot_of(key);; i = (i + 1) & (slots_.size() - 1)) {
            if (slots_[i] == key) return true;
            if (slots_[i] == 0) return false;
        }
    }
    void insert(uint64_t key) {
        if (2 * (count_ + 1) > slots_.size()) grow();
        size_t i = slot_of(key);
        for (; slots_[i] != 0; i = (i + 1) & (slots_.size() - 1))
            if (slots_[i] == key) return;
        slots_[i] = key;
        ++count_;
    }

private:
    size_t slot_of(uint64_t key) const {
        return size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & (slots_.size() - 1);
    }
    void grow() {
        std::vector<uint64_t> old = std::move(slots_);
        slots_.assign(std::max<size_t>(64, 2 * old.size()), 0);
        count_ = 0;
        for (const uint64_t key : old)
            if (key != 0) insert(key);
    }
    std::vector<uint64_t> slots_;  // a power of two of them, 0 for none
    size_t count_ = 0;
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
    const int far = farthest_from_first(loop);

    Fitter fitter(loop, o);
    std::vector<int> knots;  // sorted, cyclic; a span runs from knots[i] to knots[i+1] (or n + knots[0])
    // Spans whose fit was found not to fit (they are not tried again: the
    // same pixels give the same fit).
    SpanSet misfits;
    // The fits of the spans that are pieces now, kept for the pixels'
    // parameters at the end: by the knot a piece starts at (each knot starts
    // one), the fit's curve, the span's end and its parameters (in `params`).
    struct Fit {
        Bezier bezier;
        int b = 0;
        size_t first = 0;
    };
    std::vector<Fit> fits;
    std::vector<int> fit_at(size_t(n), -1);
    std::vector<double> params;
    // (Room for the leaves of the split and about as many merges.)
    fits.reserve(64);
    knots.reserve(64);
    params.reserve(size_t(2 * n));
    auto keep = [&](int a, int b) {
        const FittedCurve& f = fitter.current();
        fit_at[size_t(a)] = int(fits.size());
        fits.push_back({f.bezier, b, params.size()});
        params.insert(params.end(), f.t.begin(), f.t.end());
    };
    // Split: recursive subdivision with an explicit stack, in contour order.
    std::vector<Span> stack{{far, n}, {0, far}};
    while (!stack.empty()) {
        Span s = stack.back();
        stack.pop_back();
        fitter.fit(s);
        if (s.b - s.a + 1 > kMinSplit && !fitter.fits()) {
            misfits.insert(span_key(s.a, s.b));
            const int at = fitter.split_index();
            const int k = s.a + at;
            if (at > 0 && k < s.b) {
                stack.push_back({k, s.b});
                stack.push_back({s.a, k});
                continue;
            }
        }
        knots.push_back(s.a);
        keep(s.a, s.b);
    }
    // Merge: remove a knot while the merged piece still fits, until stable.
    // A merged span that did not fit, in this phase or when it was split, is
    // not tried again.
    bool changed = true;
    while (changed && knots.size() > 2) {
        changed = false;
        for (size_t i = 0; i < knots.size() && knots.size() > 2; ++i) {
            size_t prev = (i + knots.size() - 1) % knots.size(), next = (i + 1) % knots.size();
            int a = knots[prev], b = knots[next];
            if (b <= a) b += n;
            const uint64_t key = span_key(a, b);
            if (misfits.contains(key)) continue;
            fitter.fit({a, b});
            if (!fitter.fits()) {
                misfits.insert(key);
            } else {
                fit_at[size_t(knots[i])] = -1;  // its piece is part of the new one now
                keep(a, b);
                knots.erase(knots.begin() + long(i));
                changed = true;
                --i;
            }
        }
    }
    std::sort(knots.begin(), knots.end());

    out.pieces.reserve(knots.size());
    std::vector<double> nearest;
    nearest.reserve(size_t(n));
    for (size_t i = 0; i < knots.size(); ++i) {
        int a = knots[i];
        int b = i + 1 < knots.size() ? knots[i + 1] : knots[0] + n;
        ContourPiece p;
        p.first = a;
        p.count = b - a;
        // (A piece's fit is always kept; a fit again is only a safeguard.)
        const int k = fit_at[size_t(a)];
        const bool kept = k >= 0 && fits[size_t(k)].b == b;
        if (!kept) fitter.fit({a, b});
        p.bezier = kept ? fits[size_t(k)].bezier : fitter.current().bezier;
        const double* t0 = kept ? params.data() + fits[size_t(k)].first : fitter.current().t.data();
        const int id = int(out.pieces.size());
        // Every pixel after the knot: the parameter of its nearest point.
        const int inner = b - a - 1;
        nearest.resize(size_t(std::max(inner, 0)));
        if (inner > 0)
            nearest_parameters_near(p.bezier, fitter.pixels(a + 1, inner), std::span(t0 + 1, size_t(inner)), nearest);
        for (int j = a; j < b; ++j) {
            const int at = j < n ? j : j - n;  // j < 2n
            out.piece_of[at] = id;
            out.t[at] = j == a ? 0.0 : nearest[size_t(j - a - 1)];
        }
        out.pieces.push_back(p);
    }
    return out;
}

}  // namespace satinflow
