// The thread as it lies: the stitch segments of a plan, shared by the
// preview (which draws them) and the stitch report (which measures them), so
// both mean the same thread.
//
// A segment joins two consecutive entries of the plan whose second is a
// stitch command and whose first is a stitch or a jump: the needle sews on
// from where a jump left it (as the stitch generator's length rules assume),
// but the jump itself is no segment. A stitch right after a trim or a colour
// change only starts a new run, as does the plan's first stitch.
#pragma once

#include <cstddef>

#include "satinflow/stitch.hpp"

namespace satinflow {

struct StitchSegment {
    Vec2 a, b;            // mm
    std::size_t thread;   // colour block: color_change commands before it
    StitchRole role;      // the role of the stitch that ends it
};

// Calls f(StitchSegment) for every segment in sewing order.
template <class F>
void for_each_stitch_segment(const StitchPlan& plan, F&& f) {
    std::size_t thread = 0;
    const Stitch* prev = nullptr;
    for (const Stitch& s : plan.stitches) {
        if (s.command == StitchCommand::color_change) ++thread;
        if (s.command == StitchCommand::stitch && prev &&
            (prev->command == StitchCommand::stitch || prev->command == StitchCommand::jump))
            f(StitchSegment{prev->at, s.at, thread, s.role});
        prev = &s;
    }
}

}  // namespace satinflow
