// The stitch report: how a stitch plan sews its design. Coverage and spill
// compare the thread with the design's shapes; the rest measures the plan
// alone (stitch lengths, density, commands, thread and time).
//
// Stitch segments are those the preview draws (preview/stitch_segments.hpp):
// from a stitch or a jump's end to the next stitch, never across a trim or
// colour change. Needle points are the positions of the stitch commands.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "satinflow/design.hpp"
#include "satinflow/stitch.hpp"

namespace satinflow {

struct StitchReport {
    // Share of the shapes' pixels whose centre lies within a stitch
    // segment's band (the thread: 0.4 mm wide, round ends); 0 without shapes.
    double coverage = 0;
    // Largest distance of a needle point outside every shape to the nearest
    // shape (a shape pixel covers the unit square around its centre); 0 when
    // none is outside or there is no shape.
    double spill_mm = 0;
    // Stitch segment lengths: extremes and percentiles (linear between the
    // sorted lengths); all 0 without segments.
    double min_stitch_mm = 0, max_stitch_mm = 0, p01_stitch_mm = 0, p99_stitch_mm = 0;
    int short_stitches = 0;  // segments under 0.3 mm, except those ending in a lock stitch
    int hot_spots = 0;       // needle points with 6 or more others within 0.5 mm (lock stitches left out)
    int warm_spots = 0;      // with 3 or more (so the hot spots are warm too)
    int stitches = 0;        // stitch commands
    int jumps = 0;           // runs of consecutive jump commands
    int trims = 0;
    int color_changes = 0;
    double thread_mm = 0;       // total length of the stitch segments
    double sewing_minutes = 0;  // stitches at 800 a minute
};

// Throws InputError when the design's px_per_mm is not in (0, 1e6], a
// shape's label image does not match its size, the shapes' crops reach more
// than 2^30 pixels from the origin or together span a box of more than
// design_max_total_label_pixels (io/design_json.hpp), or a stitch position
// is not finite or beyond 1000 km.
StitchReport measure_stitches(const StitchPlan& plan, const Design& design);

// Keys: coverage, spill_mm, min_stitch_mm, max_stitch_mm, p01_stitch_mm,
// p99_stitch_mm, short_stitches, hot_spots, warm_spots, stitches, jumps,
// trims, color_changes, thread_mm, sewing_minutes.
nlohmann::json stitch_report_to_json(const StitchReport& report);

// A few lines for people.
std::string stitch_report_text(const StitchReport& report);

}  // namespace satinflow
