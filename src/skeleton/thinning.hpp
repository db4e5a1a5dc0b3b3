// A thin skeleton with the shape's topology. Starting from the whole shape,
// simple pixels (whose removal changes no component and no hole; 8-connected
// shape, 4-connected background) are removed in order of increasing distance
// to the background, except the medial axis pixels, which anchor the result;
// then the remaining set is thinned to one pixel by directional passes that
// remove simple pixels that are not end points. Since only simple pixels are
// ever removed, the components and holes of the skeleton are those of the
// shape, and no spurious cycle can appear (the holes of the medial axis that
// contain no background are filled by construction).
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"
#include "skeleton/feature_transform.hpp"

namespace satinflow {

// The 8-neighbourhood code of (x, y) in m: bit k set when the neighbour in
// direction k is 1, directions counter-clockwise from east on screen:
// 0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE.
uint8_t neighbourhood(const Mask& m, int x, int y);
// Whether a pixel with this neighbourhood is simple.
bool is_simple(uint8_t code);
// Number of neighbours in the neighbourhood (a table: no popcount instruction
// is assumed).
int neighbour_count(uint8_t code);

// Removes simple pixels that are not end points until the set is one pixel
// wide (the second phase of thin_skeleton).
void thin_to_one_pixel(Mask& m);
// The same, looking only at the given pixel indices (and at the neighbours of
// the pixels it removes): for a skeleton changed in a few places. `removed`
// (optional) receives the indices of the pixels it removes.
void thin_to_one_pixel(Mask& m, std::vector<int32_t> pixels, std::vector<int32_t>* removed = nullptr);

// `distance2` is the squared distance to the background of every pixel.
// With `shape_holes` >= 0 (the shape's number of holes), the medial axis is
// thinned on its own when it already has the shape's topology after its
// background-free holes are filled (see axis_topology.hpp), which is the
// common case and much cheaper; -1 always thins the whole shape.
Mask thin_skeleton(const Mask& shape, const Mask& anchors, const SquaredDistances& distance2,
                   int shape_holes = -1);

}  // namespace satinflow
