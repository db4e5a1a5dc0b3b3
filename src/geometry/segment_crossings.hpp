// Error 3 of the thesis's Table 6.2 as geometry: which pairs of straight
// segments (segment boundaries, direction lines) cross.
#pragma once

#include <optional>
#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

// Distance, pixels, within which a meeting point is at an end point (a touch,
// not a crossing), and within which both ends of a segment are on the other
// segment's line (collinear).
inline constexpr double crossing_tolerance_px = 1e-6;

struct StraightSegment {
    Vec2 a, b;
};

// Where two segments cross: one point (from == to), or the stretch they share
// when they are collinear.
struct SegmentCrossing {
    Vec2 from, to;
    bool overlap = false;
};

// Whether p and q cross: they meet at a point farther than
// crossing_tolerance_px, along each, from all four end points, or they are
// collinear (one's ends within the tolerance of the other's line) and share
// more than 2 * crossing_tolerance_px. Segments with a non-finite coordinate
// never cross.
std::optional<SegmentCrossing> segment_crossing(const StraightSegment& p, const StraightSegment& q);

struct CrossingPair {
    int i = -1, j = -1;  // indices into the segments, i < j
    SegmentCrossing at;
};

// Every crossing pair, ordered by (i, j). A uniform grid over the segments'
// boxes keeps this near-linear for segments short relative to their spread.
std::vector<CrossingPair> find_crossings(const std::vector<StraightSegment>& segments);

}  // namespace satinflow
