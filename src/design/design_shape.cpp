// One shape's design from its skeleton: the plain records of the design file
// (boundary and skeleton curves, nodes), then segmentation (chapter 4) and
// direction lines (chapter 5).
#include <algorithm>

#include "direction/direction_lines.hpp"
#include "direction/ray_cast.hpp"
#include "geometry/curve_index.hpp"
#include "satinflow/design.hpp"
#include "segment/regions.hpp"
#include "segment/segment_boundaries.hpp"
#include "segment/skeleton_view.hpp"

namespace satinflow {
namespace {

void copy_skeleton(const ShapeSkeleton& s, const SkeletonView& view, ShapeDesign& d) {
    d.index = s.index;
    d.area = int64_t(s.area);
    d.holes = s.holes;
    d.skeleton_vanished = s.skeleton_vanished;
    for (const auto& c : s.contours) d.contours.push_back({c.hole, c.curves});
    for (const auto& bc : s.boundary_curves) d.boundary_curves.push_back({bc.id, bc.contour, bc.bezier});
    for (const auto& n : s.nodes) {
        DesignNode dn;
        dn.id = n.id;
        dn.kind = n.kind;
        dn.position = n.position;
        for (const Pixel& p : n.pixels) dn.radius = std::max(dn.radius, view.radius(p));
        for (const auto& b : view.branches(n.id)) dn.curves.push_back(b.curve);
        d.nodes.push_back(std::move(dn));
    }
    for (const auto& c : s.curves) {
        DesignSkeletonCurve dc;
        dc.id = c.id;
        dc.chain = c.chain;
        dc.bezier = c.bezier;
        dc.from = view.curve_from(c.id);
        dc.to = view.curve_to(c.id);
        dc.radius_from = c.radius.empty() ? 0 : c.radius.front();
        dc.radius_to = c.radius.empty() ? 0 : c.radius.back();
        dc.length = arc_length(c.bezier);
        d.skeleton_curves.push_back(dc);
    }
    d.origin = s.origin;
    d.width = s.mask.width;
    d.height = s.mask.height;
}

}  // namespace

ShapeDesign design_shape(const ShapeSkeleton& s, const DesignOptions& options, double scale) {
    ShapeDesign d;
    const SkeletonView view(s);
    copy_skeleton(s, view, d);

    std::vector<Bezier> curves;
    for (const auto& bc : s.boundary_curves) curves.push_back(bc.bezier);
    const CurveIndex boundary(std::move(curves));

    // Chapter 4.
    Segmentation seg = place_segment_boundaries(view, boundary, options);
    RegionMap regions = build_regions(view, seg.boundaries);

    // Chapter 5. Boundary curves lie within the fit threshold of the traced
    // pixels, so the curves a half-line meets are near where it left.
    const RayCaster caster(view, boundary, seg.boundaries, 6.0);
    d.direction_lines = place_direction_lines(view, caster, seg, regions, options, scale);

    d.merges = std::move(seg.merges);
    d.clusters = std::move(seg.clusters);
    d.segment_boundaries = std::move(seg.boundaries);
    d.regions = std::move(regions.regions);
    d.labels = std::move(regions.labels);
    return d;
}

}  // namespace satinflow
