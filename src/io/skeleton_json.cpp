// Builds the skeleton data file and the summary as nlohmann::json values.
// Positions are working-image pixels (x = column, y = row, pixel centres at
// integer coordinates). nlohmann::json keeps object keys sorted, so the dump
// of a document depends on nothing but its content.
#include "io/skeleton_json.hpp"

#include <cmath>

namespace satinflow {

using nlohmann::json;

json json_number(double v) {
    if (!std::isfinite(v)) return nullptr;
    // Beyond this, 4 decimals are below a double's resolution anyway (and the
    // scaling below could overflow).
    if (std::fabs(v) >= 1e11) return v;
    double r = std::round(v * 1e4) / 1e4;
    if (r == 0.0) r = 0.0;  // no "-0.0"
    return r;
}

namespace {

json pixel_json(Pixel p) { return json::array({p.x, p.y}); }

json vec_json(Vec2 v) { return json::array({json_number(v.x), json_number(v.y)}); }

json pixels_json(const std::vector<Pixel>& pixels) {
    json a = json::array();
    for (const Pixel& p : pixels) a.push_back(pixel_json(p));
    return a;
}

json bezier_json(const Bezier& b) {
    json a = json::array();
    for (const Vec2& p : b.p) a.push_back(vec_json(p));
    return a;
}

json doubles_json(const std::vector<double>& values) {
    json a = json::array();
    for (double v : values) a.push_back(json_number(v));
    return a;
}

const char* node_kind_name(NodeKind k) { return k == NodeKind::branch ? "branch" : "end"; }

json feature_json(const std::optional<FeaturePoint>& f) {
    if (!f) return nullptr;
    return json{{"pos", vec_json(f->pos)}, {"curve", f->curve}, {"q", json_number(f->q)}};
}

json contour_json(const Contour& c) {
    json pixels = json::array();
    for (const BoundaryPixel& bp : c.pixels)
        pixels.push_back(json::array({bp.pos.x, bp.pos.y, bp.curve, json_number(bp.t)}));
    return json{{"hole", c.hole}, {"pixels", std::move(pixels)}, {"curves", c.curves}};
}

json boundary_curve_json(const BoundaryCurve& bc) {
    return json{{"id", bc.id},
                {"contour", bc.contour},
                {"first", bc.first},
                {"count", bc.count},
                {"control_points", bezier_json(bc.bezier)}};
}

json node_json(const SkeletonNode& n) {
    return json{{"id", n.id},
                {"kind", node_kind_name(n.kind)},
                {"position", vec_json(n.position)},
                {"pixels", pixels_json(n.pixels)},
                {"chains", n.chains}};
}

json chain_json(const SkeletonChain& c) {
    return json{{"id", c.id},
                {"from", c.from},
                {"to", c.to},
                {"loop", c.loop()},
                {"pixels", pixels_json(c.pixels)}};
}

json skeleton_curve_json(const SkeletonCurve& sc) {
    return json{{"id", sc.id},
                {"chain", sc.chain},
                {"first", sc.first},
                {"control_points", bezier_json(sc.bezier)},
                {"t", doubles_json(sc.t)},
                {"radius", doubles_json(sc.radius)}};
}

json mapping_json(const std::vector<std::vector<MappingSample>>& mapping) {
    json per_curve = json::array();
    for (const auto& samples : mapping) {
        json a = json::array();
        for (const MappingSample& s : samples)
            a.push_back(json{{"t", json_number(s.t)},
                             {"pixel", pixel_json(s.pixel)},
                             {"left", feature_json(s.left)},
                             {"right", feature_json(s.right)}});
        per_curve.push_back(std::move(a));
    }
    return per_curve;
}

json boundary_mapping_json(const std::vector<std::vector<BoundaryMapping>>& mapping) {
    json per_curve = json::array();
    for (const auto& entries : mapping) {
        json a = json::array();
        for (const BoundaryMapping& m : entries)
            a.push_back(json{{"skeleton_curve", m.skeleton_curve},
                             {"t", json::array({json_number(m.t_min), json_number(m.t_max)})},
                             {"q", json::array({json_number(m.q_min), json_number(m.q_max)})},
                             {"samples", m.samples}});
        per_curve.push_back(std::move(a));
    }
    return per_curve;
}

json shape_json(const ShapeSkeleton& s) {
    json contours = json::array();
    for (const Contour& c : s.contours) contours.push_back(contour_json(c));
    json boundary_curves = json::array();
    for (const BoundaryCurve& bc : s.boundary_curves) boundary_curves.push_back(boundary_curve_json(bc));
    json nodes = json::array();
    for (const SkeletonNode& n : s.nodes) nodes.push_back(node_json(n));
    json chains = json::array();
    for (const SkeletonChain& c : s.chains) chains.push_back(chain_json(c));
    json curves = json::array();
    for (const SkeletonCurve& sc : s.curves) curves.push_back(skeleton_curve_json(sc));

    return json{{"index", s.index},
                {"origin", pixel_json(s.origin)},
                {"area", s.area},
                {"holes", s.holes},
                {"skeleton_vanished", s.skeleton_vanished},
                {"end_points", s.end_points},
                {"branch_points", s.branch_points},
                {"components", s.components},
                {"cycles", s.cycles},
                {"reconstruction_error", json_number(s.reconstruction_error)},
                {"contours", std::move(contours)},
                {"boundary_curves", std::move(boundary_curves)},
                {"medial_axis", pixels_json(s.medial_axis)},
                {"skeleton_pixels", pixels_json(s.skeleton_pixels)},
                {"nodes", std::move(nodes)},
                {"chains", std::move(chains)},
                {"skeleton_curves", std::move(curves)},
                {"mapping", mapping_json(s.mapping)},
                {"boundary_mapping", boundary_mapping_json(s.boundary_mapping)}};
}

// The header fields shared by both documents.
void put_images(json& j, const SkeletonResult& r) {
    j["source"] = r.source;
    j["image"] = json{{"width", r.image_width}, {"height", r.image_height}};
    j["working"] = json{{"width", r.working_width},
                        {"height", r.working_height},
                        {"scale", json_number(r.scale)}};
}

}  // namespace

json skeleton_to_json(const SkeletonResult& result) {
    json j = json::object();
    j["format"] = "satinflow-skeleton";
    j["version"] = skeleton_json_version;
    put_images(j, result);
    j["units"] = "pixel";
    json shapes = json::array();
    for (const ShapeSkeleton& s : result.shapes) shapes.push_back(shape_json(s));
    j["shapes"] = std::move(shapes);
    return j;
}

json skeleton_summary_json(const SkeletonResult& result) {
    json j = json::object();
    put_images(j, result);
    j["shapes_count"] = result.shapes.size();

    // Per-stage times summed over the shapes (CPU time: shapes may run in
    // parallel, so the sum can exceed the wall time). StageTimes::operator+=
    // lives in the skeleton module; the writers add the fields themselves.
    StageTimes sum;
    json shapes = json::array();
    for (const ShapeSkeleton& s : result.shapes) {
        shapes.push_back(json{{"index", s.index},
                              {"area", s.area},
                              {"holes", s.holes},
                              {"skeleton_pixels", s.skeleton_pixels.size()},
                              {"end_points", s.end_points},
                              {"branch_points", s.branch_points},
                              {"components", s.components},
                              {"cycles", s.cycles},
                              {"reconstruction_error", json_number(s.reconstruction_error)},
                              {"boundary_curves", s.boundary_curves.size()},
                              {"skeleton_curves", s.curves.size()},
                              {"skeleton_vanished", s.skeleton_vanished}});
        sum.contour_ms += s.times.contour_ms;
        sum.feature_transform_ms += s.times.feature_transform_ms;
        sum.medial_axis_ms += s.times.medial_axis_ms;
        sum.thinning_ms += s.times.thinning_ms;
        sum.pruning_ms += s.times.pruning_ms;
        sum.vectorization_ms += s.times.vectorization_ms;
        sum.mapping_ms += s.times.mapping_ms;
    }
    j["shapes"] = std::move(shapes);
    j["times_ms"] = json{{"load", json_number(result.load_ms)},
                         {"mask", json_number(result.mask_ms)},
                         {"components", json_number(result.components_ms)},
                         {"wall", json_number(result.wall_ms)},
                         {"contour", json_number(sum.contour_ms)},
                         {"feature_transform", json_number(sum.feature_transform_ms)},
                         {"medial_axis", json_number(sum.medial_axis_ms)},
                         {"thinning", json_number(sum.thinning_ms)},
                         {"pruning", json_number(sum.pruning_ms)},
                         {"vectorization", json_number(sum.vectorization_ms)},
                         {"mapping", json_number(sum.mapping_ms)},
                         {"skeleton_total", json_number(sum.total_ms())}};
    return j;
}

}  // namespace satinflow
