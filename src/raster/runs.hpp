// Horizontal runs of equal pixels and their connected components by
// union-find: labelling at the cost of one pass over the pixels plus work per
// run, used to split a mask into shapes and to check a medial axis's topology.
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow {

struct Run {
    int y = 0, x0 = 0, x1 = 0;  // row and inclusive columns
};

struct Runs {
    std::vector<Run> runs;          // in raster order
    std::vector<size_t> row_begin;  // runs of row y: [row_begin[y], row_begin[y + 1])
};

// The maximal runs of pixels that are nonzero (set = true) or zero (set = false).
Runs runs_of(const Mask& m, bool set);

// For every run, the index of the first run (in raster order) of its
// component. Runs of neighbouring rows join when they overlap (4-connectivity)
// or also when they touch diagonally (8-connectivity).
std::vector<uint32_t> label_runs(const Runs& r, bool eight_connected);

}  // namespace satinflow
