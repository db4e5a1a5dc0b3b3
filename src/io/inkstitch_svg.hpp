// The design as an SVG that Ink/Stitch (the Inkscape extension) can keep
// editing (embroidery.md, "Ink/Stitch SVG"): one user unit a millimetre,
// every satin region a satin column (two rails running the same way and
// rungs from the direction lines, never exactly two rungs), every other
// region a tatami fill at its stitch angle, the stitch parameters as
// inkstitch: attributes, one layer per shape, and the version stamp.
#pragma once

#include <string>

#include "satinflow/design.hpp"
#include "satinflow/sew.hpp"

namespace satinflow {

std::string inkstitch_svg(const Design& design, const StitchOptions& options);

}  // namespace satinflow
