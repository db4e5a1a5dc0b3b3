// Regions (the shape split by its segment boundaries): a label image over the
// shape's crop and, per region, its area, pixel-corner outline, skeleton
// curves, segment boundaries and neighbours.
//
// Each segment boundary is drawn as an 8-connected digital line (extended to
// the background past each end), so it separates 4-connected pixel sets; the
// shape's other pixels are labelled by 4-connected components, the line's
// pixels then join the region next to them. Slivers smaller than
// `min_region_px` join the neighbour they share most border with.
#pragma once

#include <vector>

#include "satinflow/design.hpp"
#include "segment/skeleton_view.hpp"

namespace satinflow {

struct RegionMap {
    std::vector<int32_t> labels;  // crop-sized, -1 outside the shape
    std::vector<Region> regions;  // direction_lines left empty
};

RegionMap build_regions(const SkeletonView& view, const std::vector<SegmentBoundary>& boundaries,
                        int min_region_px = 6);

// The pixel-corner outlines of the pixels labelled `label`, in working-image
// coordinates: outer loops first, then holes.
// Only the window [x0, x1) x [y0, y1) of the label image is read (the
// region's bounding box; -1 for x1 / y1: the whole width / height).
std::vector<std::vector<Vec2>> region_outline(const std::vector<int32_t>& labels, int width, int height,
                                              int label, Pixel origin, int x0 = 0, int y0 = 0, int x1 = -1,
                                              int y1 = -1);

}  // namespace satinflow
