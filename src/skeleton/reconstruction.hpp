// Reconstruction error: the share of the shape not covered by the union of
// the skeleton's inscribed disks {p : |p - k|^2 < D(k)}, D(k) the squared
// distance of skeleton pixel k to the background.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "satinflow/image.hpp"
#include "skeleton/feature_transform.hpp"

namespace satinflow {

double reconstruction_error(const Mask& shape, const Mask& skeleton,
                            const SquaredDistances& distance2);

// The same for the skeleton pixels `centres` (crop indices; repeats allowed),
// in any order; an order where consecutive pixels are neighbours (along the
// skeleton's chains) is the fast one.
double reconstruction_error(const Mask& shape, std::span<const int32_t> centres,
                            const SquaredDistances& distance2);

}  // namespace satinflow
