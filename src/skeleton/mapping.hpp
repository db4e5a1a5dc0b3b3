// The boundary-skeleton mapping (thesis 3.2.2): for every pixel of every
// skeleton curve, its parameter t and the feature points on both sides, each
// with its boundary curve ID and parameter q; then the same organised per
// boundary curve (which skeleton curves and t ranges map to it).
#pragma once

#include "satinflow/skeleton.hpp"

namespace satinflow {

// Needs shape.feature, curves, boundary_curves and contours; fills
// shape.mapping and shape.boundary_mapping. `q_of` holds, per crop pixel, the
// parameter of a traced boundary pixel on its curve; `curve_of` its curve ID.
void build_mapping(ShapeSkeleton& shape, const std::vector<int32_t>& curve_of,
                   const std::vector<double>& q_of);

}  // namespace satinflow
