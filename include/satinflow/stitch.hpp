// The stitch plan: what the machine does, in sewing order, in millimetres.
// Every stage after the design produces or reads this one plain structure:
// the stitch generator makes it, the machine-file writers, the preview and
// the stitch quality report read it.
//
// Coordinates are millimetres in the design's frame: x to the right, y down
// (as in the image), (0, 0) at the centre of the working image's pixel
// (0, 0), so a design point at p pixels is at p / px_per_mm millimetres.
// Writers centre the design and flip y where their format needs it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

enum class StitchCommand {
    stitch,        // move to `at` and put the needle through
    jump,          // move to `at` without sewing
    trim,          // cut the thread (at = the current position)
    color_change,  // stop for the next thread of `threads` (at = the current position)
};

// What a stitch belongs to, for the preview and the report.
enum class StitchRole { satin, underlay, fill, running, travel, lock, jump };

struct Stitch {
    Vec2 at;  // mm
    StitchCommand command = StitchCommand::stitch;
    StitchRole role = StitchRole::satin;
    bool operator==(const Stitch&) const = default;
};

struct Thread {
    uint8_t r = 0, g = 0, b = 0;
    std::string name;
    bool operator==(const Thread&) const = default;
};

struct StitchPlan {
    std::vector<Stitch> stitches;  // sewing order; sewing starts with threads[0]
    std::vector<Thread> threads;   // one per colour block (color_change moves to the next)
    double width_mm = 0, height_mm = 0;  // the design's frame (the working image in mm)
    bool operator==(const StitchPlan&) const = default;
};

}  // namespace satinflow
