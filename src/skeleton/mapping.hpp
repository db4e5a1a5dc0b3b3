// The boundary-skeleton mapping (thesis 3.2.2): for every pixel of every
// skeleton curve, its parameter t and the feature points on both sides, each
// with its boundary curve ID and parameter q; then the same organised per
// boundary curve (which skeleton curves and t ranges map to it).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "satinflow/skeleton.hpp"

namespace satinflow {

// The parameter q of every traced boundary pixel on its curve, by crop index
// (a hash table: boundary pixels are few next to the crop's).
class BoundaryParameters {
public:
    // Takes (crop index >= 0, q) in contour order; a pixel traced twice keeps
    // its last entry, as the curve ID array does.
    explicit BoundaryParameters(std::vector<std::pair<int32_t, double>> entries);
    // 0 for an index without an entry.
    double at(int32_t index) const;

private:
    std::vector<int32_t> index_;  // per slot: the crop index, -1 when empty
    std::vector<double> q_;       // per slot: its q
    int bits_ = 1;                // 2^bits_ slots
};

// Needs shape.feature, curves, boundary_curves and contours; fills
// shape.mapping and shape.boundary_mapping. `curve_of` gives, per crop pixel,
// the curve ID of a traced boundary pixel (-1 elsewhere).
void build_mapping(ShapeSkeleton& shape, const std::vector<int32_t>& curve_of,
                   const BoundaryParameters& q_of);

}  // namespace satinflow
