// A shortcut for thinning: when the integer medial axis, with its holes that
// contain no background filled (thesis 3.1, the authors' fill step) and its
// tiny stray fragments dropped, already has the shape's topology (one component, one hole around each hole of the
// shape), thinning it alone gives the skeleton, and the distance-ordered
// thinning of the whole shape can be skipped.
//
// Both checks run on horizontal runs of pixels with union-find, so the cost
// is one pass over the crop plus work per run.
#pragma once

#include "satinflow/image.hpp"

namespace satinflow {

// In `axis`: drops fragments of at most 16 pixels that are ten times smaller
// than its largest component, then fills the holes that contain no
// background pixel of `shape`; returns whether the result is one 8-connected
// component whose holes (4-connected) are exactly `shape_holes` in number,
// each holding background. `shape` has background all along its border.
bool fill_axis_holes(const Mask& shape, int shape_holes, Mask& axis);

}  // namespace satinflow
