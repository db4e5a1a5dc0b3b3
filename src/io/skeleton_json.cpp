// The skeleton data file, written as text while it is produced, and the
// summary, built as nlohmann::json values. Positions are working-image pixels
// (x = column, y = row, pixel centres at integer coordinates). Members come
// sorted by name, so either text depends on nothing but its content.
#include "io/skeleton_json.hpp"

#include <cmath>

#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"

namespace satinflow {

using nlohmann::json;

double rounded4(double v) {
    if (!std::isfinite(v)) return std::nan("");
    // Beyond this, 4 decimals are below a double's resolution anyway (and the
    // scaling below could overflow).
    if (std::fabs(v) >= 1e11) return v;
    double r = std::round(v * 1e4) / 1e4;
    if (r == 0.0) r = 0.0;  // no "-0.0"
    return r;
}

json json_number(double v) {
    const double r = rounded4(v);
    if (std::isnan(r)) return nullptr;
    return r;
}

namespace {

// The data file, member by member in the order nlohmann::json keeps them
// (by name), so that the text is what building it as values and dump(1)
// would give.
class DataFile {
public:
    explicit DataFile(JsonWriter& w) : w_(w) {}

    void result(const SkeletonResult& r) {
        w_.begin_object();
        w_.key("format").value("satinflow-skeleton");
        w_.key("image").begin_object();
        w_.key("height").value(r.image_height);
        w_.key("width").value(r.image_width);
        w_.end_object();
        w_.key("shapes").begin_array();
        for (const ShapeSkeleton& s : r.shapes) shape(s);
        w_.end_array();
        w_.key("source").value(r.source);
        w_.key("units").value("pixel");
        w_.key("version").value(skeleton_json_version);
        w_.key("working").begin_object();
        w_.key("height").value(r.working_height);
        w_.key("scale").value(rounded4(r.scale));
        w_.key("width").value(r.working_width);
        w_.end_object();
        w_.end_object();
    }

private:
    void number(double v) { w_.value(rounded4(v)); }
    void pixel(Pixel p) { w_.pair(p.x, p.y); }
    void vec(Vec2 v) { w_.pair(rounded4(v.x), rounded4(v.y)); }
    void pixels(const std::vector<Pixel>& ps) {
        w_.begin_array();
        for (const Pixel& p : ps) pixel(p);
        w_.end_array();
    }
    void bezier(const Bezier& b) {
        w_.begin_array();
        for (const Vec2& p : b.p) vec(p);
        w_.end_array();
    }
    void doubles(const std::vector<double>& values) {
        w_.begin_array();
        for (double v : values) number(v);
        w_.end_array();
    }
    void ints(const std::vector<int>& values) {
        w_.begin_array();
        for (int v : values) w_.value(v);
        w_.end_array();
    }
    void feature(const std::optional<FeaturePoint>& f) {
        if (!f) {
            w_.null();
            return;
        }
        w_.begin_object();
        w_.key("curve").value(f->curve);
        w_.key("pos");
        vec(f->pos);
        w_.key("q");
        number(f->q);
        w_.end_object();
    }

    void shape(const ShapeSkeleton& s) {
        w_.begin_object();
        w_.key("area").value(s.area);
        w_.key("boundary_curves").begin_array();
        for (const BoundaryCurve& bc : s.boundary_curves) {
            w_.begin_object();
            w_.key("contour").value(bc.contour);
            w_.key("control_points");
            bezier(bc.bezier);
            w_.key("count").value(bc.count);
            w_.key("first").value(bc.first);
            w_.key("id").value(bc.id);
            w_.end_object();
        }
        w_.end_array();
        w_.key("boundary_mapping").begin_array();
        for (const auto& entries : s.boundary_mapping) {
            w_.begin_array();
            for (const BoundaryMapping& m : entries) {
                w_.begin_object();
                w_.key("q").begin_array();
                number(m.q_min);
                number(m.q_max);
                w_.end_array();
                w_.key("samples").value(m.samples);
                w_.key("skeleton_curve").value(m.skeleton_curve);
                w_.key("t").begin_array();
                number(m.t_min);
                number(m.t_max);
                w_.end_array();
                w_.end_object();
            }
            w_.end_array();
        }
        w_.end_array();
        w_.key("branch_points").value(s.branch_points);
        w_.key("chains").begin_array();
        for (const SkeletonChain& c : s.chains) {
            w_.begin_object();
            w_.key("from").value(c.from);
            w_.key("id").value(c.id);
            w_.key("loop").value(c.loop());
            w_.key("pixels");
            pixels(c.pixels);
            w_.key("to").value(c.to);
            w_.end_object();
        }
        w_.end_array();
        w_.key("components").value(s.components);
        w_.key("contours").begin_array();
        for (const Contour& c : s.contours) {
            w_.begin_object();
            w_.key("curves");
            ints(c.curves);
            w_.key("hole").value(c.hole);
            w_.key("pixels").begin_array();
            for (const BoundaryPixel& bp : c.pixels) {
                w_.begin_array().value(bp.pos.x).value(bp.pos.y).value(bp.curve);
                number(bp.t);
                w_.end_array();
            }
            w_.end_array();
            w_.end_object();
        }
        w_.end_array();
        w_.key("cycles").value(s.cycles);
        w_.key("end_points").value(s.end_points);
        w_.key("holes").value(s.holes);
        w_.key("index").value(s.index);
        w_.key("mapping").begin_array();
        for (const auto& samples : s.mapping) {
            w_.begin_array();
            for (const MappingSample& m : samples) {
                w_.begin_object();
                w_.key("left");
                feature(m.left);
                w_.key("pixel");
                pixel(m.pixel);
                w_.key("right");
                feature(m.right);
                w_.key("t");
                number(m.t);
                w_.end_object();
            }
            w_.end_array();
        }
        w_.end_array();
        w_.key("medial_axis");
        pixels(s.medial_axis);
        w_.key("nodes").begin_array();
        for (const SkeletonNode& n : s.nodes) {
            w_.begin_object();
            w_.key("chains");
            ints(n.chains);
            w_.key("id").value(n.id);
            w_.key("kind").value(n.kind == NodeKind::branch ? "branch" : "end");
            w_.key("pixels");
            pixels(n.pixels);
            w_.key("position");
            vec(n.position);
            w_.end_object();
        }
        w_.end_array();
        w_.key("origin");
        pixel(s.origin);
        w_.key("reconstruction_error");
        number(s.reconstruction_error);
        w_.key("skeleton_curves").begin_array();
        for (const SkeletonCurve& sc : s.curves) {
            w_.begin_object();
            w_.key("chain").value(sc.chain);
            w_.key("control_points");
            bezier(sc.bezier);
            w_.key("first").value(sc.first);
            w_.key("id").value(sc.id);
            w_.key("radius");
            doubles(sc.radius);
            w_.key("t");
            doubles(sc.t);
            w_.end_object();
        }
        w_.end_array();
        w_.key("skeleton_pixels");
        pixels(s.skeleton_pixels);
        w_.key("skeleton_vanished").value(s.skeleton_vanished);
        w_.end_object();
    }

    JsonWriter& w_;
};

}  // namespace

std::string skeleton_data_file(const SkeletonResult& result) {
    std::string out;
    JsonWriter w(out, 1);
    DataFile(w).result(result);
    w.flush();
    out.push_back('\n');
    return out;
}

void write_skeleton_data_file(const std::filesystem::path& path, const SkeletonResult& result) {
    AtomicFile file(path);
    // (In parts of about a megabyte: the text of a large image's skeleton
    // runs to tens of megabytes, each of its pages otherwise faulted in.)
    constexpr size_t chunk = size_t(1) << 20;
    std::string out;
    out.reserve(chunk + 4096);
    JsonWriter w(out, 1, [&](std::string_view part) { file.write(part); }, chunk);
    DataFile(w).result(result);
    w.flush();
    out.push_back('\n');
    file.write(out);
    file.commit();
}

namespace {

// The summary's header: the data file's fields of the same names.
void put_images(json& j, const SkeletonResult& r) {
    j["source"] = r.source;
    j["image"] = json{{"width", r.image_width}, {"height", r.image_height}};
    j["working"] = json{{"width", r.working_width}, {"height", r.working_height}, {"scale", json_number(r.scale)}};
}

}  // namespace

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
