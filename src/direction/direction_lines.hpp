// Direction lines (thesis chapter 5): at anchors on the skeleton curves
// (5.2), from the boundary to each segment boundary (5.3, Fig. 5.9), at sharp
// joints of skeleton curves (5.4), through the middle of a shape without a
// usable skeleton (Fig. 5.11); each end on a boundary curve or a segment
// boundary (5.5). Crossing lines are removed, the one with most crossings
// first (5.5.2), and a region left without a line gets one through its
// deepest point, so no region is without (the thesis's error 4).
#pragma once

#include <vector>

#include "direction/ray_cast.hpp"
#include "satinflow/design.hpp"
#include "segment/regions.hpp"
#include "segment/segment_boundaries.hpp"

namespace satinflow {

// Fills regions' direction_lines; returns the lines with IDs from 0.
std::vector<DirectionLine> place_direction_lines(const SkeletonView& view, const RayCaster& caster,
                                                 const Segmentation& seg, RegionMap& regions,
                                                 const DesignOptions& options, double scale);

}  // namespace satinflow
