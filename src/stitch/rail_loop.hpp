// A region's outline loop as a rail: resampled at about a pixel, lightly
// smoothed (the pixel staircase would make a ragged satin edge), with arc
// length, so that points can be found by position along it and positions of
// points near it.
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

class RailLoop {
public:
    RailLoop() = default;
    // A closed polygon (pixels); smoothing keeps its corners within half a pixel.
    explicit RailLoop(const std::vector<Vec2>& polygon);

    double length() const { return length_; }
    bool empty() const { return pts_.size() < 3; }
    // The point at arc position s (taken modulo the length).
    Vec2 at(double s) const;
    // The arc position of the loop point nearest to p.
    double project(Vec2 p) const;
    // Points from arc position s0 to s1 going forward (s1 < s0 wraps), with
    // s1 given as s0 + distance: `forward` false walks backward.
    std::vector<Vec2> piece(double from, double to, bool forward) const;
    // Forward distance from a to b along the loop, in [0, length).
    double forward_distance(double a, double b) const;

private:
    std::vector<Vec2> pts_;
    std::vector<double> s_;  // arc position of each point; s_[0] = 0
    double length_ = 0;
};

}  // namespace satinflow
