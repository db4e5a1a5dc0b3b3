// A region as a satin column (the Ink/Stitch model of embroidery.md): two
// rails and the rungs between them. The rungs are the region's direction
// lines and segment boundaries: chords of the region's outline that do not
// cross, so for a column they nest, and sorted they run from one end to the
// other. Between two rungs, a section: a piece of each rail. The ends
// beyond the outermost rungs are caps, sewn to a point unless they are flat
// (a segment boundary). A ring (one hole) has its rungs from the outer loop
// to the hole's and no caps.
#pragma once

#include <optional>
#include <vector>

#include "satinflow/design.hpp"

namespace satinflow {

struct ColumnSection {
    std::vector<Vec2> rail_a, rail_b;  // pixels, both from the earlier rung to the later one
};

struct Column {
    std::vector<ColumnSection> sections;  // in sewing order
    double width_px = 0;                  // median rung length
    bool ring = false;
};

// nullopt when the region is not a column (branched, several holes, no rungs).
std::optional<Column> build_column(const ShapeDesign& shape, const Region& region);

}  // namespace satinflow
