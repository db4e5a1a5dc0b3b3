// Sewing a design: satin columns along the direction lines in every region,
// underlays, fills for regions too wide for satin, running stitch for what
// is too thin, and the stitch plan that joins regions and shapes. Every
// length is in millimetres.
#pragma once

#include "satinflow/design.hpp"
#include "satinflow/stitch.hpp"

namespace satinflow {

enum class UnderlayChoice {
    automatic,    // by column width: centre walk, edge walk, edge walk + zig-zag
    none,
    center_walk,
    edge_walk,
    edge_zigzag,  // edge walk and zig-zag
};

enum class WideRegion { split_satin, tatami_fill };

// The order of a layer's shapes: each next the one that starts nearest to
// where the last ended, or reading order (lines top to bottom, each left to
// right: lettering).
enum class ShapeOrder { nearest, reading };

struct StitchOptions {
    double zigzag_spacing_mm = 0.4;         // satin needle points along the longer side
    double pull_compensation_mm = 0.2;      // each satin stitch widened by this in all
    double short_stitch_distance_mm = 0.25;  // closer needle points on a side are pulled in ...
    double short_stitch_inset = 0.15;        // ... by this share of the width
    UnderlayChoice underlay = UnderlayChoice::automatic;
    double center_walk_below_mm = 1.5;      // automatic underlay: centre walk under this width,
    double zigzag_underlay_above_mm = 4.0;  // edge walk up to this, then edge walk and zig-zag
    double max_satin_width_mm = 7.0;        // wider regions are split or filled
    WideRegion wide = WideRegion::split_satin;
    double min_satin_width_mm = 0.3;        // thinner regions get running stitch
    double running_stitch_mm = 2.5;
    double fill_row_spacing_mm = 0.25;
    double fill_stitch_mm = 3.0;
    double min_stitch_mm = 0.3;   // shorter stitches are dropped, except lock stitches
    double max_stitch_mm = 12.1;  // longer stitches are split (DST's limit)
    double jump_mm = 3.0;         // shapes closer than this are joined by a running stitch
    ShapeOrder order = ShapeOrder::nearest;
    // The thread of a design without colour layers (a design file written
    // by hand); digitize gives every design its layers.
    Thread thread{20, 60, 160, "satinflow blue"};
};

// The stitch plan of a design, layer by layer (one thread each), in the
// design's frame. For designs as digitize makes them: the work grows with
// the length of the regions' outlines in pixels, and a design read from a
// file whose geometry lies far outside its working image (which no command
// sews today) can ask for billions of points; such a design needs a size
// check before it is given here (docs/fuzzing.md, open findings).
StitchPlan sew_design(const Design& design, const StitchOptions& options = {});

}  // namespace satinflow
