// SVG picture of a skeleton result, in the manner of the thesis's Fig. 3.8:
// the shapes in grey, the boundary curves in alternating colours with their
// knots, the skeleton pixels, the skeleton curves, end and branch points.
#pragma once

#include <string>

#include "io/svg_writer.hpp"
#include "satinflow/pipeline.hpp"

namespace satinflow {

// A standalone SVG document of the working image's size. Layers, in drawing
// order: <g id="shape">, "boundary-curves", "skeleton-pixels",
// "skeleton-curves", "end-points", "branch-points". Boundary curves are
// paths with id "bc-<shape>-<curve>", skeleton curves "sc-<shape>-<curve>".
// Deterministic: the same result always gives the same bytes.
std::string skeleton_to_svg(const SkeletonResult& result);


}  // namespace satinflow
