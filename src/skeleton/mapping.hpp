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

// The curve ID and parameter q of every traced boundary pixel, by crop index:
// a crop-sized array of entry numbers, the entries in contour order. The
// mapping looks up the feature points of neighbouring skeleton pixels, which
// are neighbouring boundary pixels: their numbers share cache lines, and so
// do their entries (a hash table would scatter them).
class BoundaryParameters {
public:
    // Takes entries in contour order and a crop-sized array that is -1 at
    // every crop index without an entry (the curve ID array, whose traced
    // pixels are then overwritten with their entry numbers: no crop-sized
    // fill); a pixel traced twice keeps its last entry, as the curve ID
    // array does.
    BoundaryParameters(std::vector<BoundaryEntry> entries, std::vector<int32_t> minus_one_elsewhere);
    // The entry of a crop index (0 <= index < crop_pixels); one with curve -1
    // and q 0 for an index without one.
    const BoundaryEntry& at(int32_t index) const {
        const int32_t k = entry_of_[size_t(index)];
        return k >= 0 ? entries_[size_t(k)] : none_;
    }

private:
    std::vector<BoundaryEntry> entries_;
    std::vector<int32_t> entry_of_;  // per crop pixel: its entry, -1 for none
    BoundaryEntry none_;
};

// Needs shape.feature, curves, boundary_curves and contours; fills
// shape.mapping and shape.boundary_mapping.
void build_mapping(ShapeSkeleton& shape, const BoundaryParameters& traced);

}  // namespace satinflow
