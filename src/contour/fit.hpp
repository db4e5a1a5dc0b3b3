// Contour approximation (thesis 3.1.3): split-and-merge knot placement after
// Ramer, with a least-squares cubic Bezier (or a straight segment, the linear
// variant) between consecutive knots, until no traced pixel is farther than T
// from its piece.
#pragma once

#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

struct ContourFitOptions {
    double T = 2.0;       // largest allowed distance of a pixel to its piece
    bool linear = false;  // straight pieces
};

struct ContourPiece {
    int first = 0;  // index of its first pixel (a knot)
    int count = 0;  // pixels from the knot up to, not including, the next knot
    Bezier bezier;  // from pixel `first` to the next knot's pixel
};

struct ContourFit {
    std::vector<ContourPiece> pieces;  // in contour order, covering every pixel once
    std::vector<int> piece_of;         // per pixel: index into pieces
    std::vector<double> t;             // per pixel: parameter of its nearest point on its piece
};

// Fits a closed loop of points (at least 1).
ContourFit fit_closed_contour(const std::vector<Vec2>& loop, const ContourFitOptions& options);

// Largest distance of the points to the curve (the true, nearest-point distance).
double max_distance(const Bezier& c, const std::vector<Vec2>& pts);

}  // namespace satinflow
