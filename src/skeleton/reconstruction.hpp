// Reconstruction error: the share of the shape not covered by the union of
// the skeleton's inscribed disks {p : |p - k|^2 < D(k)}, D(k) the squared
// distance of skeleton pixel k to the background.
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow {

double reconstruction_error(const Mask& shape, const Mask& skeleton,
                            const std::vector<int32_t>& distance2);

}  // namespace satinflow
