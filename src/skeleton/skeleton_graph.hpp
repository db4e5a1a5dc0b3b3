// The skeleton as a graph (thesis 3.1.5): end points (one neighbour), branch
// points (three or more; 8-adjacent branch pixels form one junction), the
// pixel chains between them and pure loops. Positions are crop pixels.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"
#include "satinflow/skeleton.hpp"

namespace satinflow {

struct SkeletonGraph {
    std::vector<SkeletonNode> nodes;
    std::vector<SkeletonChain> chains;
};

// A crop-sized index from pixels to skeleton pixels, kept between the builds
// of one shape (the pruning sweeps and the final graph) so that it is
// allocated once; every build leaves it clean (all -1).
struct GraphWorkspace {
    // Per raster pixel, its slot in the graph being built; read only at the
    // skeleton's pixels, which are written first, so it is never cleared.
    std::unique_ptr<int32_t[]> slot_of;
    size_t slot_count = 0;
    std::vector<int32_t> pixels;  // the last graph's pixels (raster indices, in raster order)
    bool has_pixels = false;      // whether a graph was built with this workspace
};

// `skeleton` must be thin (as made by thin_skeleton). An isolated pixel is an
// end node without chains. `only_removed`: pixels were only removed since the
// last graph built with this workspace (as pruning does), so only that
// graph's pixels are looked at, not the whole raster; a workspace that has
// built no graph yet scans the raster.
SkeletonGraph build_skeleton_graph(const Mask& skeleton, GraphWorkspace* workspace = nullptr,
                                   bool only_removed = false);

}  // namespace satinflow
