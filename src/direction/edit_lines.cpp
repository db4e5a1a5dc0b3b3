// Direction lines edited by hand: each set or added line is cast from its
// centre both ways, as the automatic lines are (5.5), so it ends on the
// boundary or on a segment boundary of the region it lies in.
#include <cmath>
#include <numbers>
#include <string>

#include "direction/ray_cast.hpp"
#include "geometry/crop_cell.hpp"
#include "geometry/curve_index.hpp"
#include "satinflow/edit.hpp"
#include "satinflow/error.hpp"
#include "segment/skeleton_view.hpp"

namespace satinflow {
namespace {

[[noreturn]] void refuse(size_t k, const std::string& why) {
    throw InputError("edit " + std::to_string(k) + ": " + why);
}

// The region of the pixel at p, -1 outside the shape.
int region_at(const ShapeDesign& d, Vec2 p) {
    const std::optional<Pixel> c = crop_cell(p, d.origin, d.width, d.height);
    return c ? d.labels[size_t(c->y) * size_t(d.width) + size_t(c->x)] : -1;
}

// Ids are indices: after a deletion the lines after it move down by one,
// and each region lists its lines again.
void renumber(ShapeDesign& d) {
    for (Region& r : d.regions) r.direction_lines.clear();
    for (size_t i = 0; i < d.direction_lines.size(); ++i) {
        DirectionLine& l = d.direction_lines[i];
        l.id = int(i);
        if (l.region >= 0 && l.region < int(d.regions.size())) d.regions[size_t(l.region)].direction_lines.push_back(l.id);
    }
}

DirectionLine cast_line(const ShapeDesign& d, const ShapeSkeleton& s, Vec2 center, double angle_deg, size_t k) {
    if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(angle_deg))
        refuse(k, "the centre and the angle must be finite numbers");
    const int region = region_at(d, center);
    if (region < 0) refuse(k, "the centre is not inside shape " + std::to_string(d.index));
    const SkeletonView view(s);
    std::vector<Bezier> curves;
    curves.reserve(s.boundary_curves.size());
    for (const auto& bc : s.boundary_curves) curves.push_back(bc.bezier);
    const CurveIndex boundary(std::move(curves));
    // The search margin the automatic placement uses (design_shape).
    const RayCaster caster(view, boundary, d.segment_boundaries, 6.0);
    const double rad = angle_deg * std::numbers::pi / 180;
    const Vec2 dir{std::cos(rad), std::sin(rad)};
    const auto a = caster.cast(center, -dir), b = caster.cast(center, dir);
    if (!a || !b || distance(a->pos, b->pos) < 0.5) refuse(k, "the line meets no boundary");
    DirectionLine l;
    l.kind = DirectionLineKind::manual;
    l.region = region;
    l.anchor = center;
    l.a = *a;
    l.b = *b;
    return l;
}

}  // namespace

void edit_direction_lines(Design& design, const SkeletonResult& skeleton, const std::vector<DirectionLineEdit>& edits) {
    if (skeleton.shapes.size() != design.shapes.size())
        throw InputError("the skeleton has " + std::to_string(skeleton.shapes.size()) + " shapes, the design " +
                         std::to_string(design.shapes.size()));
    std::vector<ShapeDesign> shapes = design.shapes;  // the design stays as it was if an edit is refused
    for (size_t k = 0; k < edits.size(); ++k) {
        const DirectionLineEdit& e = edits[k];
        if (e.shape < 0 || e.shape >= int(shapes.size()))
            refuse(k, "no shape " + std::to_string(e.shape) + " (the design has " + std::to_string(shapes.size()) + ")");
        ShapeDesign& d = shapes[size_t(e.shape)];
        const ShapeSkeleton& s = skeleton.shapes[size_t(e.shape)];
        auto& lines = d.direction_lines;
        if (e.op != EditOp::add && (e.line < 0 || e.line >= int(lines.size())))
            refuse(k, "shape " + std::to_string(e.shape) + " has no direction line " + std::to_string(e.line) + " (it has " +
                          std::to_string(lines.size()) + ")");
        switch (e.op) {
            case EditOp::set: lines[size_t(e.line)] = cast_line(d, s, e.center, e.angle_deg, k); break;
            case EditOp::add: lines.push_back(cast_line(d, s, e.center, e.angle_deg, k)); break;
            case EditOp::remove: lines.erase(lines.begin() + e.line); break;
        }
        renumber(d);
    }
    design.shapes = std::move(shapes);
    design.stitches = {};
}

}  // namespace satinflow
