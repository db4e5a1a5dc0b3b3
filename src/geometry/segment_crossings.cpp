// Segment crossings (error 3 of the thesis's Table 6.2, and their removal in 5.5.2).
//
// The pair test works with the signed distances of each segment's ends from
// the other segment's line. Those are accurate to about 1e-16 times the
// coordinates, far below the 1e-6 px tolerance, so the decisions near the
// tolerance (touches, collinearity) are not rounding noise: an end that lies
// on the other segment (a T-touch, a line ending on a boundary) gives a
// crossing point within rounding of that end, which the tolerance rejects,
// whichever side rounding put it on. Near-parallel pairs that are not
// collinear stay well defined because the crossing parameter along each
// segment is the ratio of its own ends' distances, never a division by the
// small sine of the angle between them.
#include "geometry/segment_crossings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace satinflow {
namespace {

constexpr double tol = crossing_tolerance_px;

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// Segments that can take part in a crossing: finite, and long enough to have
// a point farther than the tolerance from both ends.
bool usable(const StraightSegment& s) {
    return finite(s.a) && finite(s.b) && distance(s.a, s.b) > 2 * tol;
}

// Collinear case: `along` lies on base's line; their shared stretch along base.
std::optional<SegmentCrossing> collinear_overlap(const StraightSegment& base,
                                                 const StraightSegment& along) {
    const Vec2 d = base.b - base.a;
    const double len = norm(d);
    const double u0 = dot(along.a - base.a, d) / len, u1 = dot(along.b - base.a, d) / len;
    const double lo = std::fmax(0.0, std::fmin(u0, u1)), hi = std::fmin(len, std::fmax(u0, u1));
    // A point of the overlap farther than tol from both of its ends (which
    // are end points) exists only when it is longer than 2 tol.
    if (!(hi - lo > 2 * tol)) return std::nullopt;
    return SegmentCrossing{base.a + d * (lo / len), base.a + d * (hi / len), true};
}

bool opposite_or_zero(double s0, double s1) { return !((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0)); }

}  // namespace

std::optional<SegmentCrossing> segment_crossing(const StraightSegment& p, const StraightSegment& q) {
    if (!usable(p) || !usable(q)) return std::nullopt;
    const Vec2 d1 = p.b - p.a, d2 = q.b - q.a;
    const double l1 = norm(d1), l2 = norm(d2);
    // Signed distances of q's ends from p's line and of p's ends from q's.
    const double s0 = cross(d1, q.a - p.a) / l1, s1 = cross(d1, q.b - p.a) / l1;
    const double r0 = cross(d2, p.a - q.a) / l2, r1 = cross(d2, p.b - q.a) / l2;
    if (std::fabs(s0) <= tol && std::fabs(s1) <= tol) return collinear_overlap(p, q);
    if (std::fabs(r0) <= tol && std::fabs(r1) <= tol) return collinear_overlap(q, p);
    if (!opposite_or_zero(s0, s1) || !opposite_or_zero(r0, r1)) return std::nullopt;
    // Not both zero on either side (collinear above), so the divisions are safe.
    const double tq = s0 / (s0 - s1), tp = r0 / (r0 - r1);
    if (!(tq * l2 > tol && (1 - tq) * l2 > tol && tp * l1 > tol && (1 - tp) * l1 > tol))
        return std::nullopt;
    const Vec2 x = p.a + d1 * tp;
    return SegmentCrossing{x, x, false};
}

std::vector<CrossingPair> find_crossings(const std::vector<StraightSegment>& segments) {
    std::vector<int> items;
    for (int i = 0; i < int(segments.size()); ++i)
        if (usable(segments[i])) items.push_back(i);
    std::vector<CrossingPair> out;
    if (items.size() < 2) return out;

    // Boxes grown a little beyond the tolerance, so that collinear pairs
    // within it share a cell.
    const double pad = 4 * tol;
    std::vector<Box> boxes(items.size());
    Box all;
    double extent_sum = 0;
    for (std::size_t k = 0; k < items.size(); ++k) {
        const StraightSegment& s = segments[items[k]];
        boxes[k].add(s.a);
        boxes[k].add(s.b);
        boxes[k].lo -= Vec2{pad, pad};
        boxes[k].hi += Vec2{pad, pad};
        all.add(boxes[k]);
        extent_sum += std::fmax(boxes[k].hi.x - boxes[k].lo.x, boxes[k].hi.y - boxes[k].lo.y);
    }
    const double n = double(items.size());
    const double span = std::fmax(all.hi.x - all.lo.x, all.hi.y - all.lo.y);
    // Cells about the size of a typical segment, no more than 2^20 along a
    // side; coarser while the segments would cover too many cells (a few
    // long diagonal ones), so that the cell lists stay O(n).
    double h = std::fmax(extent_sum / n, span / double(1 << 20));
    const double cap = 8 * n + 64;
    for (;;) {
        double cells = 0;
        for (const Box& b : boxes)
            cells += (std::floor((b.hi.x - all.lo.x) / h) - std::floor((b.lo.x - all.lo.x) / h) + 1) *
                     (std::floor((b.hi.y - all.lo.y) / h) - std::floor((b.lo.y - all.lo.y) / h) + 1);
        if (cells <= cap) break;
        h *= 2;
    }
    const int64_t cols = int64_t(std::floor(span / h)) + 1;
    auto cell = [&](double v, double lo) {
        return std::clamp<int64_t>(int64_t(std::floor((v - lo) / h)), 0, cols - 1);
    };
    struct Range {
        int64_t x0, y0, x1, y1;
    };
    std::vector<Range> ranges(items.size());
    std::vector<std::pair<int64_t, int>> entries;  // (cell key, item)
    for (std::size_t k = 0; k < items.size(); ++k) {
        Range& r = ranges[k];
        r = {cell(boxes[k].lo.x, all.lo.x), cell(boxes[k].lo.y, all.lo.y), cell(boxes[k].hi.x, all.lo.x),
             cell(boxes[k].hi.y, all.lo.y)};
        for (int64_t y = r.y0; y <= r.y1; ++y)
            for (int64_t x = r.x0; x <= r.x1; ++x) entries.emplace_back(y * cols + x, int(k));
    }
    std::sort(entries.begin(), entries.end());

    for (std::size_t g = 0; g < entries.size();) {
        std::size_t e = g;
        while (e < entries.size() && entries[e].first == entries[g].first) ++e;
        const int64_t cx = entries[g].first % cols, cy = entries[g].first / cols;
        for (std::size_t u = g; u < e; ++u) {
            for (std::size_t v = u + 1; v < e; ++v) {
                const Range &a = ranges[entries[u].second], &b = ranges[entries[v].second];
                // Test each pair once: in the first cell both boxes cover.
                if (std::max(a.x0, b.x0) != cx || std::max(a.y0, b.y0) != cy) continue;
                const int i = items[entries[u].second], j = items[entries[v].second];
                if (auto at = segment_crossing(segments[i], segments[j]))
                    out.push_back(CrossingPair{std::min(i, j), std::max(i, j), *at});
            }
        }
        g = e;
    }
    std::sort(out.begin(), out.end(), [](const CrossingPair& x, const CrossingPair& y) {
        return std::pair(x.i, x.j) < std::pair(y.i, y.j);
    });
    return out;
}

}  // namespace satinflow
