// Point queries on a skeletonized shape, as the thesis's mouse tool needs
// them (3.2.2, Fig. 3.12): the nearest point on the boundary curves, on the
// skeleton curves and on the skeleton's pixel chains, with the feature points
// on both sides. Curve queries use a bounding-volume tree, not a linear scan.
#pragma once

#include <memory>
#include <optional>

#include "satinflow/geometry.hpp"
#include "satinflow/skeleton.hpp"

namespace satinflow {

struct CurvePoint {
    int curve = -1;  // boundary or skeleton curve ID; -1 when the shape has none
    double t = 0.0;
    Vec2 point;
    double distance = 0.0;
};

struct ChainPoint {
    int chain = -1;
    int index = 0;  // pixel index in the chain
    Pixel pixel;
    double distance = 0.0;
};

struct PointQuery {
    CurvePoint boundary;
    CurvePoint skeleton;
    ChainPoint chain;
    std::optional<FeaturePoint> left, right;  // feature points of that chain pixel
};

class ShapeQuery {
public:
    explicit ShapeQuery(const ShapeSkeleton& shape);
    ~ShapeQuery();
    ShapeQuery(ShapeQuery&&) noexcept;
    ShapeQuery& operator=(ShapeQuery&&) noexcept;

    CurvePoint nearest_boundary(Vec2 p) const;
    CurvePoint nearest_skeleton(Vec2 p) const;
    ChainPoint nearest_chain_pixel(Vec2 p) const;
    PointQuery at(Vec2 p) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace satinflow
