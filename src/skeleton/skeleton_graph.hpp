// The skeleton as a graph (thesis 3.1.5): end points (one neighbour), branch
// points (three or more; 8-adjacent branch pixels form one junction), the
// pixel chains between them and pure loops. Positions are crop pixels.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"
#include "satinflow/skeleton.hpp"

namespace satinflow {

struct SkeletonGraph {
    std::vector<SkeletonNode> nodes;
    std::vector<SkeletonChain> chains;
};

// What one build leaves for the next builds of the same shape (the pruning
// sweeps and the final graph): a rebuild after removals keeps the last
// build's slots and neighbours, and only drops the pixels that are gone,
// instead of scanning the raster again.
struct GraphWorkspace {
    std::vector<int32_t> pixels;  // per slot: the raster index (slots in raster order)
    std::vector<Pixel> where;     // and the coordinates
    // Per slot: the slots of its neighbours in direction order (E, NE, N,
    // NW, W, SW, S, SE; -1 for none), two of them (-1 for fewer), their
    // number, and whether its pixel is still set.
    std::vector<std::array<int32_t, 8>> neighbours;
    std::vector<std::array<int32_t, 2>> two;
    std::vector<uint8_t> degree;
    std::vector<uint8_t> alive;
    std::vector<int> gone, changed;  // a rebuild's scratch
    size_t last_nodes = 0, last_chains = 0;  // the last graph's size
    bool has_pixels = false;         // whether a graph was built with this workspace
};

// `skeleton` must be thin (as made by thin_skeleton). An isolated pixel is an
// end node without chains. `only_removed`: pixels were only removed since the
// last graph built with this workspace (as pruning does), so only that
// graph's pixels are looked at, not the whole raster; a workspace that has
// built no graph yet scans the raster.
SkeletonGraph build_skeleton_graph(const Mask& skeleton, GraphWorkspace* workspace = nullptr,
                                   bool only_removed = false);

}  // namespace satinflow
