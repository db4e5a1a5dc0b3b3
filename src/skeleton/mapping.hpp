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

// A traced boundary pixel: its crop index, its boundary curve's ID and its
// parameter q on that curve.
struct BoundaryEntry {
    int32_t index = -1;
    int32_t curve = -1;
    double q = 0.0;
};

// The curve ID and parameter q of every traced boundary pixel, by crop index
// (a hash table: boundary pixels are few next to the crop's; the three
// fields of an entry share one slot, so a lookup touches one cache line).
class BoundaryParameters {
public:
    // Takes entries (crop index >= 0) in contour order; a pixel traced twice
    // keeps its last entry, as the curve ID array does.
    explicit BoundaryParameters(std::vector<BoundaryEntry> entries);
    // The entry of a crop index; one with curve -1 and q 0 for an index
    // without one.
    const BoundaryEntry& at(int32_t index) const;

private:
    std::vector<BoundaryEntry> slots_;  // index -1: empty
    int bits_ = 1;                      // 2^bits_ slots
};

// Needs shape.feature, curves, boundary_curves and contours; fills
// shape.mapping and shape.boundary_mapping.
void build_mapping(ShapeSkeleton& shape, const BoundaryParameters& traced);

}  // namespace satinflow
