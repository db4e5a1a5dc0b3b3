// Closest-curve queries over many Bezier curves: a bounding-volume tree over
// the curves' control-polygon boxes, searched best first; a query costs about
// O(log n) nearest-point evaluations instead of the thesis's linear scan.
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"
#include "geometry/bezier_nearest.hpp"

namespace satinflow {

struct CurveHit {
    int curve = -1;  // index into the curves given to the index
    NearestPoint nearest;
};

class CurveIndex {
public:
    CurveIndex() = default;
    explicit CurveIndex(std::vector<Bezier> curves);

    // The curve nearest to q (ties: lowest index). curve = -1 when empty.
    CurveHit nearest(Vec2 q) const;
    // Indices of the curves whose control-polygon box comes within `radius`
    // of q (a superset of the curves that do), ascending.
    std::vector<int> near(Vec2 q, double radius) const;
    const std::vector<Bezier>& curves() const { return curves_; }

private:
    struct Node {
        Box box;
        int left = -1, right = -1;  // children, or -1 for a leaf
        int begin = 0, end = 0;     // range in order_ for a leaf
    };
    int build(int begin, int end);
    std::vector<Bezier> curves_;
    std::vector<Box> boxes_;
    std::vector<int> order_;
    std::vector<Node> nodes_;
};

// The brute-force answer, for tests and tiny inputs.
CurveHit nearest_curve_brute_force(const std::vector<Bezier>& curves, Vec2 q);

}  // namespace satinflow
