// Read-only views of one shape's skeleton that segmentation and direction
// lines share: the skeleton curves of each chain in order, the branches that
// leave each node, and the feature transform and maximal disk radius at a
// pixel.
#pragma once

#include <vector>

#include "satinflow/skeleton.hpp"

namespace satinflow {

// A branch as seen from a node: the chain leaving it and the skeleton curve
// next to the node, oriented away from it when `at_start` (t = 0 at the node).
struct BranchEnd {
    int node = -1;
    int chain = -1;
    int curve = -1;
    bool at_start = true;
    int far_node = -1;  // the chain's node at its other end
};

class SkeletonView {
public:
    explicit SkeletonView(const ShapeSkeleton& s);

    const ShapeSkeleton& shape() const { return s_; }
    // Curve IDs of a chain, from its `from` node to its `to` node.
    const std::vector<int>& chain_curves(int chain) const { return chain_curves_[chain]; }
    // Branches at a node (a loop through the node appears twice).
    const std::vector<BranchEnd>& branches(int node) const { return branches_[node]; }
    // Nodes at t = 0 and t = 1 of a curve (-1 inside a chain).
    int curve_from(int curve) const { return curve_from_[curve]; }
    int curve_to(int curve) const { return curve_to_[curve]; }

    bool inside(Pixel p) const;  // a shape pixel (working-image coordinates)
    bool in_crop(Pixel p) const;
    // The nearest background pixel of a crop pixel, in working-image coordinates.
    Pixel feature_point(Pixel p) const;
    // Distance to the background: the radius of the maximal disk at p.
    double radius(Pixel p) const;
    // The node's pixel next to the chain of a branch (its first or last pixel).
    Pixel node_pixel(const BranchEnd& b) const;
    // Chain pixels walking away from the node.
    std::vector<Pixel> pixels_from_node(const BranchEnd& b) const;

private:
    const ShapeSkeleton& s_;
    std::vector<std::vector<int>> chain_curves_;
    std::vector<std::vector<BranchEnd>> branches_;
    std::vector<int> curve_from_, curve_to_;
};

// Arc length of a cubic Bezier (Gauss-Legendre quadrature on 8 pieces).
double arc_length(const Bezier& c);

}  // namespace satinflow
