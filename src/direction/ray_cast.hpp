// A half-line from a point inside the shape to the first thing it meets: a
// boundary curve or a segment boundary (thesis 5.2.3 and 5.5). The half-line
// is first extended to the boundary with the feature transform (Fig. 5.8,
// here as steps as long as the distance to the background allows), then
// intersected exactly with the boundary curves near where it left the shape
// (the line-cubic intersection of 4.2.2) and with the segment boundaries
// (the line-line intersection of Eqs. 5.7-5.8).
#pragma once

#include <optional>
#include <vector>

#include "geometry/curve_index.hpp"
#include "satinflow/design.hpp"
#include "segment/skeleton_view.hpp"

namespace satinflow {

class RayCaster {
public:
    // `search_px`: how far from the exit point boundary curves are looked for
    // (the contour fit threshold T plus a margin).
    RayCaster(const SkeletonView& view, const CurveIndex& boundary,
              const std::vector<SegmentBoundary>& segment_boundaries, double search_px);

    // The first boundary curve or segment boundary the half-line from p in
    // direction dir meets; nullopt when dir is zero.
    std::optional<LineEnd> cast(Vec2 p, Vec2 dir) const;

    // The end on the boundary nearest to q (the closest-curve method of 4.4).
    LineEnd nearest_boundary(Vec2 q) const;

private:
    const SkeletonView& view_;
    const CurveIndex& boundary_;
    const std::vector<SegmentBoundary>& sbs_;
    double search_px_;
};

}  // namespace satinflow
