// The skeleton stage (thesis chapter 3): boundary curves, feature transform,
// integer medial axis, skeleton graph, pruning, vectorization and the
// boundary-skeleton mapping, for one shape.
//
// All positions are in pixels of the working image (after --scale); the
// centre of pixel (column i, row j) is the point (i, j).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"

namespace satinflow {

// A traced boundary pixel (a background pixel 8-adjacent to the shape) with
// the boundary curve it belongs to and its parameter on that curve.
struct BoundaryPixel {
    Pixel pos;
    int curve = -1;
    double t = 0.0;
};

// One closed boundary: the outer one or a hole's, traced in order.
struct Contour {
    bool hole = false;
    std::vector<BoundaryPixel> pixels;
    std::vector<int> curves;  // IDs of its boundary curves, in order
};

// A boundary curve: a cubic Bezier piece of a contour (a straight one in the
// linear variant). Its ID is its index in ShapeSkeleton::boundary_curves.
struct BoundaryCurve {
    int id = -1;
    int contour = -1;
    Bezier bezier;
    int first = 0;  // index of its first pixel in the contour
    int count = 0;  // number of contour pixels it covers (wraps around)
};

enum class NodeKind { end, branch };

// An end point or a junction (adjacent branch pixels form one junction).
struct SkeletonNode {
    int id = -1;
    NodeKind kind = NodeKind::end;
    std::vector<Pixel> pixels;
    Vec2 position;  // mean of its pixels
    std::vector<int> chains;
};

// A pixel chain between two nodes, or a pure loop (from = to = -1).
struct SkeletonChain {
    int id = -1;
    std::vector<Pixel> pixels;  // ordered from `from` to `to`, nodes' pixels included
    int from = -1;
    int to = -1;
    bool loop() const { return from < 0; }
};

// A skeleton curve: a cubic Bezier fitted to a stretch of one chain.
struct SkeletonCurve {
    int id = -1;
    int chain = -1;
    Bezier bezier;
    int first = 0;                 // first chain pixel it covers
    std::vector<double> t;         // parameter of each covered chain pixel
    std::vector<double> radius;    // distance of each covered pixel to the background
};

// A point on the boundary that a skeleton point maps to.
struct FeaturePoint {
    Vec2 pos;
    int curve = -1;  // boundary curve ID
    double q = 0.0;  // parameter on that boundary curve
};

// For a skeleton curve at parameter t: its feature points on both sides
// (left = to the left of the curve's direction, in image coordinates).
struct MappingSample {
    double t = 0.0;
    Pixel pixel;
    std::optional<FeaturePoint> left;
    std::optional<FeaturePoint> right;
};

// The same mapping seen from a boundary curve: a skeleton curve and the
// ranges of t and q that map onto each other.
struct BoundaryMapping {
    int skeleton_curve = -1;
    double t_min = 0, t_max = 0;
    double q_min = 0, q_max = 0;
    int samples = 0;
};

struct StageTimes {
    double contour_ms = 0;
    double feature_transform_ms = 0;
    double medial_axis_ms = 0;
    double thinning_ms = 0;
    double pruning_ms = 0;
    double vectorization_ms = 0;
    double mapping_ms = 0;
    double total_ms() const {
        return contour_ms + feature_transform_ms + medial_axis_ms + thinning_ms + pruning_ms +
               vectorization_ms + mapping_ms;
    }
    StageTimes& operator+=(const StageTimes& o);
};

struct SkeletonOptions {
    double T = 2.0;          // contour fit threshold, pixels
    bool linear = false;     // straight boundary pieces instead of cubic
    double s = 1.2;          // pruning scale of Eq. 3.5
    double vector_T = -1.0;  // skeleton fit threshold (Eq. 3.6); < 0: same as T
    bool mapping = true;     // compute the boundary-skeleton mapping
    // Extra pruning of square ends (thesis 4.3.1) with this scale of Eq. 3.5
    // after the pruning; 0: none. The design pipeline uses sqrt(2).
    double square_end_s = 0.0;
    bool operator==(const SkeletonOptions&) const = default;
};

struct ShapeSkeleton {
    int index = 0;
    int layer = 0;       // its colour layer (digitize); 0 for a one-colour image
    Pixel origin;        // working-image position of the crop's pixel (0, 0)
    Mask mask;           // the shape alone, cropped with 2 px of background around
    size_t area = 0;     // shape pixels
    int holes = 0;

    std::vector<Contour> contours;
    std::vector<BoundaryCurve> boundary_curves;
    // Feature transform over the crop: for each crop pixel, the crop index
    // (y * mask.width + x) of its nearest background pixel.
    std::vector<int32_t> feature;

    std::vector<Pixel> medial_axis;      // integer medial axis with the boundary-ID rule
    std::vector<Pixel> skeleton_pixels;  // thin and pruned
    std::vector<SkeletonNode> nodes;
    std::vector<SkeletonChain> chains;
    std::vector<SkeletonCurve> curves;
    std::vector<std::vector<MappingSample>> mapping;            // per skeleton curve
    std::vector<std::vector<BoundaryMapping>> boundary_mapping;  // per boundary curve

    bool skeleton_vanished = false;  // tiny or round: no chain survived
    int end_points = 0;
    int branch_points = 0;
    int components = 0;  // of the skeleton
    int cycles = 0;      // of the skeleton
    double reconstruction_error = 0.0;
    StageTimes times;

    // Helpers for crop-local arrays.
    int local_index(Pixel p) const { return (p.y - origin.y) * mask.width + (p.x - origin.x); }
    Pixel global_pixel(int local) const {
        return {local % mask.width + origin.x, local / mask.width + origin.y};
    }
};

// Skeleton of one shape. `crop` holds the shape alone (1) with at least
// 2 pixels of background (0) around it; `origin` places it in the image.
ShapeSkeleton skeletonize_shape(Mask crop, Pixel origin, const SkeletonOptions& options,
                                int index = 0);

}  // namespace satinflow
