// Which two skeleton curves continue each other at a branch point (thesis
// 4.2, Fig. 4.1): those are merged, every other curve there gets a segment
// boundary. The thesis compares the tangents at the branch point, which the
// skeleton's bend into a junction can mislead (its errors 1 and 2, Table
// 6.2). The global rule compares the chains' directions over a stretch past
// the junction's maximal disk, and their widths there.
#pragma once

#include <utility>
#include <vector>

#include "satinflow/design.hpp"
#include "segment/skeleton_view.hpp"

namespace satinflow {

struct BranchDirection {
    Vec2 direction;      // unit, pointing away from the node
    double width = 0.0;  // mean radius over the stretch measured (global rule)
};

BranchDirection branch_direction(const SkeletonView& view, const BranchEnd& b, ContinuityRule rule);

// Indices (into view.branches(node)) of the most continuous pair; {-1, -1}
// for nodes with fewer than two branches.
std::pair<int, int> most_continuous_pair(const SkeletonView& view, int node, ContinuityRule rule);

}  // namespace satinflow
