// Tatami fill (embroidery.md): parallel rows along the stitch direction,
// 0.25 mm apart, 3 mm stitches staggered over four phases from row to row,
// rows sewn back and forth; a gap between two pieces of a row that the
// region does not join is crossed by a jump.
#pragma once

#include <vector>

#include "satinflow/sew.hpp"
#include "stitch/satin.hpp"

namespace satinflow {

// `outline`: the region's closed loops (pixels); `direction`: the stitch
// direction. Points reached by a jump have the role `jump`.
NeedlePath tatami_fill(const std::vector<std::vector<Vec2>>& outline, Vec2 direction, const StitchOptions& options,
                       double px_per_mm);

// The axial mean of the region's direction lines (their angle doubled,
// averaged, halved); (1, 0) when it has none.
Vec2 region_direction(const ShapeDesign& shape, const Region& region);

}  // namespace satinflow
