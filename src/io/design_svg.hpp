// SVG picture of a design, drawn like the thesis's figures of segmented
// shapes (Figs. 4.5, 4.25, 5.10, 5.17): regions in light colours, boundary
// curves, the skeleton, branch points, segment boundaries in red, direction
// lines in blue.
#pragma once

#include <string>

#include "satinflow/design.hpp"

namespace satinflow {

// A standalone SVG document. The viewBox is the working image in pixels
// ("-0.5 -0.5 W H", so coordinates inside are the design's own, pixel centres
// at integers); width and height are in millimetres (W / px_per_mm), which
// makes the physical size explicit. Layers, bottom to top, each a <g> with
// this id: "regions" (one path per region, id "region-<shape>-<region>",
// fill-rule evenodd over its outline loops), "boundary-curves"
// ("bc-<shape>-<curve>"), "skeleton-curves" ("sc-<shape>-<curve>"),
// "branch-points" (circles "bp-<shape>-<node>"), "segment-boundaries"
// (paths "sb-<shape>-<id>", stroke #e00000), "direction-lines" (paths
// "dl-<shape>-<id>", stroke #0050e0). Deterministic: the same design always
// gives the same bytes.
std::string design_to_svg(const Design& design);

}  // namespace satinflow
