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

// Per label 0 .. regions - 1, the pixel-corner outlines of its pixels, in
// working-image coordinates: outer loops first, then holes.
std::vector<std::vector<std::vector<Vec2>>> region_outlines(const std::vector<int32_t>& labels, int width,
                                                            int height, int regions, Pixel origin);

}  // namespace satinflow
