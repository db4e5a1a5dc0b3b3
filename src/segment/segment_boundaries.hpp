// Segment boundaries (thesis 4.2-4.4): at every branch point the two most
// continuous skeleton curves are merged and each other curve gets a straight
// cut between two feature points of the branch point's 8 neighbours
// (getSL, Figs. 4.6-4.7), intersected with that curve (4.2.2). Branch points
// inside each other's maximal disks form clusters handled as one junction
// (4.3.2). Ends are placed on the boundary curves by the closest-curve query
// (4.4). Cuts that leave the shape, duplicate another or cross another are
// dropped, so segment boundaries never cross.
#pragma once

#include <vector>

#include "geometry/curve_index.hpp"
#include "satinflow/design.hpp"
#include "segment/skeleton_view.hpp"

namespace satinflow {

struct Segmentation {
    std::vector<CurveMerge> merges;
    std::vector<BranchCluster> clusters;
    std::vector<SegmentBoundary> boundaries;
    // Per segment boundary: the distinct feature points of its branch
    // point's neighbours (the candidates of getSL, used again in 5.3).
    std::vector<std::vector<Vec2>> candidates;
};

// The point on the boundary curves nearest to p as a line end (the
// closest-curve method of 4.4); id -1 when there are no curves.
LineEnd nearest_boundary_end(const CurveIndex& boundary, Vec2 p);

// `boundary` indexes the shape's boundary curves by ID.
Segmentation place_segment_boundaries(const SkeletonView& view, const CurveIndex& boundary,
                                      const DesignOptions& options);

}  // namespace satinflow
