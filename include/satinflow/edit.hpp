// Editing a design by hand: direction lines moved, rotated, added or
// deleted, as a digitizer adjusts them after the automatic placement (the
// thesis notes users still do). The ends of an edited line are found as the
// automatic lines' are (5.5): half-lines from its centre to the first
// boundary curve or segment boundary.
#pragma once

#include <vector>

#include "satinflow/design.hpp"
#include "satinflow/pipeline.hpp"

namespace satinflow {

enum class EditOp {
    set,     // line `line` of shape `shape` now passes through `center` at `angle_deg`
    add,     // a new line of shape `shape` through `center` at `angle_deg`, appended
    remove,  // line `line` of shape `shape` deleted (the lines after it move down by one)
};

struct DirectionLineEdit {
    EditOp op = EditOp::set;
    int shape = -1;
    int line = -1;  // set, remove
    Vec2 center;    // set, add: working-image pixels
    // set, add: the direction from end a to end b, degrees from +x towards
    // +y (on screen, y down: clockwise).
    double angle_deg = 0;
};

// Applies the edits in order (a line number refers to the design as the
// earlier edits left it). `skeleton` is the skeleton the design was built
// from: skeleton.shapes[i] belongs to design.shapes[i]. Edited and added
// lines are of kind `manual`, with no skeleton curve. Any stitch plan is
// cleared (the lines changed). Throws InputError, naming the edit by its
// index, for a shape or line out of range, a centre outside the shape or a
// line that meets nothing; the design is then unchanged.
void edit_direction_lines(Design& design, const SkeletonResult& skeleton, const std::vector<DirectionLineEdit>& edits);

}  // namespace satinflow
