// The integer medial axis with the boundary-curve-ID condition (thesis 3.1.4,
// Fig. 3.6). For each pair (x, y) of 4-neighbours with at least one in the
// shape, with feature points fx, fy: when |fx - fy|^2 > 1 and fx, fy lie on
// different boundary curves, the pixel nearer the bisector of fx fy is marked,
// decided by the sign of (fx - fy) . (fx + fy - x - y): >= 0 marks x, <= 0
// marks y (both on 0). Only shape pixels are marked. The result depends only
// on the input mask, never on scan order.
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow {

// `feature` as feature_transform gives it (a background pixel is its own
// feature point); `curve_of` gives the boundary curve ID of every background
// pixel that can be a feature point (-1 elsewhere). Returns a mask of medial
// axis pixels.
Mask integer_medial_axis(const Mask& shape, const std::vector<int32_t>& feature,
                         const std::vector<int32_t>& curve_of);

}  // namespace satinflow
