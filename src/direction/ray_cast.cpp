#include "direction/ray_cast.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/intersections.hpp"
#include "segment/segment_boundaries.hpp"

namespace satinflow {

RayCaster::RayCaster(const SkeletonView& view, const CurveIndex& boundary,
                     const std::vector<SegmentBoundary>& segment_boundaries, double search_px)
    : view_(view), boundary_(boundary), sbs_(segment_boundaries), search_px_(search_px) {}

LineEnd RayCaster::nearest_boundary(Vec2 q) const { return nearest_boundary_end(boundary_, q); }

std::optional<LineEnd> RayCaster::cast(Vec2 p, Vec2 dir) const {
    const double len = norm(dir);
    if (!(len > 0)) return std::nullopt;
    dir = dir / len;
    const ShapeSkeleton& s = view_.shape();
    const double limit = double(s.mask.width + s.mask.height) + 4;

    // Extend with the feature transform: inside the shape, a step as long as
    // the distance to the background (less a pixel) cannot leave it.
    Vec2 x = p;
    double travelled = 0;
    while (travelled < limit) {
        const Pixel q{int(std::lround(x.x)), int(std::lround(x.y))};
        if (!view_.inside(q)) break;
        const double step = std::max(0.5, view_.radius(q) - 1.0);
        x = x + dir * step;
        travelled += step;
    }

    // The nearest crossing with a boundary curve near the exit point.
    LineEnd best;
    double best_s = 1e300;
    for (double radius = search_px_; radius <= 8 * search_px_ && best.id < 0; radius *= 2) {
        for (int id : boundary_.near(x, radius)) {
            for (const auto& h : line_curve_intersections(boundary_.curves()[id], p, dir)) {
                if (h.s <= 1e-9 || h.s >= best_s) continue;
                best_s = h.s;
                best.on = EndOn::boundary_curve;
                best.id = id;
                best.t = h.t;
                best.pos = h.point;
            }
        }
    }
    if (best.id < 0) {
        best = nearest_boundary(x);
        best_s = dot(best.pos - p, dir);
    }
    // A segment boundary met first ends the half-line there.
    for (const auto& sb : sbs_) {
        double t = 0, u = 0;
        if (!line_line_parameters(p, p + dir, sb.a.pos, sb.b.pos, t, u)) continue;
        if (t <= 1e-9 || t >= best_s || u < 0 || u > 1) continue;
        best_s = t;
        best.on = EndOn::segment_boundary;
        best.id = sb.id;
        best.t = u;
        best.pos = sb.a.pos + (sb.b.pos - sb.a.pos) * u;
    }
    return best;
}

}  // namespace satinflow
