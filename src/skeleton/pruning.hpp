// Branch pruning (thesis 3.1.5, Eq. 3.5): a branch from an end point ep to a
// branch point bp, with no other branch point between, is removed (bp kept)
// when |ep - bp| <= s * r, where r is the radius of the maximal disk at the
// junction: r^2 = max(D(bp), D(bb)), bb the branch pixel next to bp. Repeated
// until nothing changes. Only end branches are ever removed, so the skeleton
// stays connected and no loop opens; a junction whose every branch would go
// keeps its two longest, so a shape never loses its whole skeleton.
#pragma once

#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"
#include "skeleton/feature_transform.hpp"

namespace satinflow {

struct PruneStats {
    int sweeps = 0;
    int branches_removed = 0;
};

// `skeleton` is thin; `distance2` the squared distance to the background.
struct GraphWorkspace;

// `workspace` (optional) is reused by the graph builds of the sweeps, and
// holds the graph of the skeleton as it is left (the last sweep builds it
// anyway): expand(workspace->graph) gives it.
PruneStats prune_branches(Mask& skeleton, const SquaredDistances& distance2, double s,
                          GraphWorkspace* workspace = nullptr);

// The extra pruning of square ends (thesis 4.3.1), one sweep: at a junction
// with at least three branches, its two shortest end branches are removed
// when both satisfy Eq. 3.5 with scale s (the thesis uses sqrt 2).
// A `workspace` that has built a graph must hold the graph of the skeleton
// as it is on entry (as prune_branches leaves it), which spares building
// it; it holds the graph of the skeleton as it is left.
PruneStats prune_square_ends(Mask& skeleton, const SquaredDistances& distance2, double s,
                             GraphWorkspace* workspace = nullptr);

}  // namespace satinflow
