// The design (thesis chapters 4 and 5): every shape cut into regions by
// segment boundaries, and direction lines in every region. A Design holds
// exactly what the design file (docs/design-json.md) holds, so a file read
// back is the same design.
//
// Positions are in pixels of the working image (after --scale); the centre of
// pixel (column i, row j) is the point (i, j). `px_per_mm` gives the physical
// size.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "satinflow/colors.hpp"
#include "satinflow/geometry.hpp"
#include "satinflow/skeleton.hpp"
#include "satinflow/stitch.hpp"

namespace satinflow {

// What a line ends on.
enum class EndOn { boundary_curve, segment_boundary };

// One end of a segment boundary or a direction line: a point on a boundary
// curve (t its Bezier parameter) or on a segment boundary (t from 0 at its
// end a to 1 at its end b), with its coordinates.
struct LineEnd {
    EndOn on = EndOn::boundary_curve;
    int id = -1;  // boundary curve ID or segment boundary ID
    double t = 0.0;
    Vec2 pos;
    bool operator==(const LineEnd&) const = default;
};

// A closed boundary of the shape (the outer one or a hole's) and its
// boundary curves in order.
struct DesignContour {
    bool hole = false;
    std::vector<int> curves;
    bool operator==(const DesignContour&) const = default;
};

struct DesignBoundaryCurve {
    int id = -1;
    int contour = -1;
    Bezier bezier;
    bool operator==(const DesignBoundaryCurve& o) const {
        return id == o.id && contour == o.contour && bezier.p == o.bezier.p;
    }
};

// An end point or a branch point of the skeleton (after the extra pruning of
// 4.3.1), with the radius of its maximal disk.
struct DesignNode {
    int id = -1;
    NodeKind kind = NodeKind::end;
    Vec2 position;
    double radius = 0.0;
    std::vector<int> curves;  // skeleton curves that start or end here
    bool operator==(const DesignNode&) const = default;
};

// A skeleton curve; from/to are the nodes at t = 0 and t = 1 (-1 where the
// curve continues into the next curve of its chain).
struct DesignSkeletonCurve {
    int id = -1;
    int chain = -1;
    Bezier bezier;
    int from = -1;
    int to = -1;
    double radius_from = 0.0;  // maximal disk radius at t = 0 and t = 1
    double radius_to = 0.0;
    double length = 0.0;       // arc length, pixels
    bool operator==(const DesignSkeletonCurve& o) const {
        return id == o.id && chain == o.chain && bezier.p == o.bezier.p && from == o.from &&
               to == o.to && radius_from == o.radius_from && radius_to == o.radius_to &&
               length == o.length;
    }
};

// Two skeleton curves judged continuous at a branch point and merged (4.2).
struct CurveMerge {
    int node = -1;
    int curve_a = -1;
    int curve_b = -1;
    bool operator==(const CurveMerge&) const = default;
};

// Branch points that lie in each other's maximal disks, handled as one
// junction (4.3.2).
struct BranchCluster {
    int id = -1;
    std::vector<int> nodes;
    bool operator==(const BranchCluster&) const = default;
};

// A straight cut between two boundary points, placed at a branch point
// across an unmerged skeleton curve (4.2.1).
struct SegmentBoundary {
    int id = -1;
    int node = -1;              // the branch point it was placed at
    int cluster = -1;           // its cluster, -1 for a single branch point
    int skeleton_curve = -1;    // the unmerged curve it cuts
    double skeleton_t = -1.0;   // where it cuts that curve (4.2.2); -1: it misses it
    Vec2 skeleton_point;        // that point (the line's midpoint when it misses)
    LineEnd a, b;               // both on boundary curves
    bool operator==(const SegmentBoundary&) const = default;
};

enum class DirectionLineKind {
    skeleton_curve,    // at an anchor on a skeleton curve (5.2)
    segment_boundary,  // from the boundary to a segment boundary (5.3)
    joint,             // at a sharp joint of two skeleton curves (5.4)
    no_skeleton,       // through the middle of a shape without a usable skeleton (Fig. 5.11)
    region_fill,       // added to a region that had none left (the thesis's error 4)
    manual,            // placed or moved by hand (edit.hpp)
};

struct DirectionLine {
    int id = -1;
    DirectionLineKind kind = DirectionLineKind::skeleton_curve;
    int region = -1;
    int skeleton_curve = -1;  // the curve of its anchor, -1 when none
    double skeleton_t = 0.0;
    Vec2 anchor;              // where its two half-lines start
    LineEnd a, b;
    bool operator==(const DirectionLine&) const = default;
};

// One region: the shape's pixels between segment boundaries.
struct Region {
    int id = -1;
    int64_t area = 0;  // pixels
    // Closed pixel-corner outlines (a point (x, y) is the corner between
    // pixel centres): the outer one first, then the holes.
    std::vector<std::vector<Vec2>> outline;
    std::vector<int> skeleton_curves;
    std::vector<int> segment_boundaries;
    std::vector<int> neighbours;
    std::vector<int> direction_lines;
    bool operator==(const Region&) const = default;
};

struct ShapeDesign {
    int index = 0;
    int layer = 0;  // its colour layer: Design::layers[layer]
    int64_t area = 0;
    int holes = 0;
    bool skeleton_vanished = false;
    std::vector<DesignContour> contours;
    std::vector<DesignBoundaryCurve> boundary_curves;
    std::vector<DesignNode> nodes;
    std::vector<DesignSkeletonCurve> skeleton_curves;
    std::vector<CurveMerge> merges;
    std::vector<BranchCluster> clusters;
    std::vector<SegmentBoundary> segment_boundaries;
    std::vector<DirectionLine> direction_lines;
    std::vector<Region> regions;
    // Region label of every pixel of the crop (row-major, -1 outside the
    // shape); the crop's pixel (0, 0) is the working-image pixel `origin`.
    Pixel origin;
    int width = 0, height = 0;
    std::vector<int32_t> labels;
    bool operator==(const ShapeDesign&) const = default;
};

enum class ContinuityRule {
    global,   // direction over a stretch beyond the junction's disk, and widths
    tangent,  // the thesis's rule: the tangents at the branch point
};

struct DesignOptions {
    ContinuityRule continuity = ContinuityRule::global;
    // Curve lengths (pixels at --scale 1; multiplied by the scale) above which
    // a skeleton curve gets more than one direction line (Figs. 5.3, 5.4).
    double long_curve_px = 60.0;
    double long_cut_curve_px = 40.0;
    // Joints of two skeleton curves whose tangents differ by more than this
    // get a direction line (5.4), degrees.
    double joint_angle_deg = 30.0;
    bool operator==(const DesignOptions&) const = default;
};

struct Design {
    std::string source;
    int image_width = 0, image_height = 0;
    int working_width = 0, working_height = 0;
    double scale = 1.0;       // working pixels per input pixel
    double px_per_mm = 10.0;  // working pixels per millimetre
    SkeletonOptions skeleton_options;
    DesignOptions options;
    // Thread colours in sewing order; shapes are sorted by layer.
    std::vector<ColorLayer> layers;
    double min_area_mm2 = 0;  // specks under this were dropped
    Specks specks;
    std::vector<ShapeDesign> shapes;
    StitchPlan stitches;  // empty until the design is sewn
    bool operator==(const Design&) const = default;
};

// Segmentation and direction lines of one shape. `scale` is the working
// resolution (--scale) the length thresholds are multiplied by.
ShapeDesign design_shape(const ShapeSkeleton& skeleton, const DesignOptions& options, double scale = 1.0);

}  // namespace satinflow
