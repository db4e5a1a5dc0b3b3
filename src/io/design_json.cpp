// Design file writer and reader. The writer maps every field of design.hpp to
// a key of the same name (except where docs/design-json.md says otherwise),
// keys in name order as nlohmann::json keeps them, doubles in a form that
// parses back to the same bits, so the file depends on the design alone. It
// is one description of the document (DesignDocument) written either as
// text while it is produced (JsonWriter: the file) or as nlohmann::json
// values (JsonBuilder: design_to_json), the text being the values' dump(1).
//
// The reader walks the expected structure only, checks each value's type and
// range before using it, and checks each id against the size of the array it
// refers to, so every id in a Design it returns can be used as an index.
#include "io/design_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string_view>

#include "io/atomic_file.hpp"
#include "io/json_builder.hpp"
#include "io/json_writer.hpp"
#include "satinflow/error.hpp"

namespace satinflow {

using nlohmann::json;

// ------------------------------------------------------------------ names

namespace {

const char* node_kind_name(NodeKind k) { return k == NodeKind::branch ? "branch" : "end"; }

const char* end_on_name(EndOn on) {
    return on == EndOn::segment_boundary ? "segment_boundary" : "boundary_curve";
}

const char* line_kind_name(DirectionLineKind k) {
    switch (k) {
        case DirectionLineKind::skeleton_curve: return "skeleton_curve";
        case DirectionLineKind::segment_boundary: return "segment_boundary";
        case DirectionLineKind::joint: return "joint";
        case DirectionLineKind::no_skeleton: return "no_skeleton";
        case DirectionLineKind::region_fill: return "region_fill";
        case DirectionLineKind::manual: return "manual";
    }
    return "skeleton_curve";
}

const char* continuity_name(ContinuityRule r) {
    return r == ContinuityRule::tangent ? "tangent" : "global";
}

// ------------------------------------------------------------------ writer

const char* const command_names[] = {"stitch", "jump", "trim", "color_change"};
const char* const role_names[] = {"satin", "underlay", "fill", "running", "travel", "lock", "jump"};

// The document, member by member in name order, written to W: JsonWriter
// (the file's text) or JsonBuilder (nlohmann::json values). Doubles go as
// they are (null where not finite, which JSON cannot hold).
template <class W>
class DesignDocument {
public:
    explicit DesignDocument(W& w) : w_(w) {}

    void design(const Design& d) {
        const SkeletonOptions& so = d.skeleton_options;
        const DesignOptions& o = d.options;
        w_.begin_object();
        w_.key("design_options").begin_object();
        w_.key("continuity").value(continuity_name(o.continuity));
        w_.key("joint_angle_deg").value(o.joint_angle_deg);
        w_.key("long_curve_px").value(o.long_curve_px);
        w_.key("long_cut_curve_px").value(o.long_cut_curve_px);
        w_.end_object();
        w_.key("format").value("satinflow-design");
        w_.key("image").begin_object();
        w_.key("height").value(d.image_height);
        w_.key("width").value(d.image_width);
        w_.end_object();
        w_.key("layers").begin_array();
        for (const ColorLayer& l : d.layers) {
            w_.begin_object();
            w_.key("from_image").value(l.from_image);
            w_.key("id").value(l.id);
            w_.key("thread");
            thread(l.thread);
            w_.end_object();
        }
        w_.end_array();
        w_.key("px_per_mm").value(d.px_per_mm);
        w_.key("scale").value(d.scale);
        w_.key("shapes").begin_array();
        for (const ShapeDesign& s : d.shapes) shape(s);
        w_.end_array();
        w_.key("skeleton_options").begin_object();
        w_.key("T").value(so.T);
        w_.key("linear").value(so.linear);
        w_.key("mapping").value(so.mapping);
        w_.key("s").value(so.s);
        w_.key("square_end_s").value(so.square_end_s);
        w_.key("vector_T").value(so.vector_T);
        w_.end_object();
        w_.key("source").value(d.source);
        w_.key("specks").begin_object();
        w_.key("hole_pixels").value(d.specks.hole_pixels);
        w_.key("holes").value(d.specks.holes);
        w_.key("min_area_mm2").value(d.min_area_mm2);
        w_.key("shape_pixels").value(d.specks.shape_pixels);
        w_.key("shapes").value(d.specks.shapes);
        w_.end_object();
        // The stitch plan, once the design is sewn.
        if (!d.stitches.stitches.empty() || !d.stitches.threads.empty()) {
            w_.key("stitches");
            stitches(d.stitches);
        }
        w_.key("units").value("px");
        w_.key("version").value(design_json_version);
        w_.key("working").begin_object();
        w_.key("height").value(d.working_height);
        w_.key("width").value(d.working_width);
        w_.end_object();
        w_.end_object();
    }

private:
    void vec(Vec2 v) { w_.pair(v.x, v.y); }
    void bezier(const Bezier& b) {
        w_.begin_array();
        for (const Vec2& p : b.p) vec(p);
        w_.end_array();
    }
    template <class T>
    void ints(const std::vector<T>& values) {
        w_.begin_array();
        for (const T& v : values) w_.value(v);
        w_.end_array();
    }
    void end(const LineEnd& e) {
        w_.begin_object();
        w_.key("id").value(e.id);
        w_.key("on").value(end_on_name(e.on));
        w_.key("t").value(e.t);
        w_.key("x").value(e.pos.x);
        w_.key("y").value(e.pos.y);
        w_.end_object();
    }
    // Row-major runs of equal labels; a run may continue into the next row.
    void labels(const ShapeDesign& s) {
        w_.begin_object();
        w_.key("height").value(s.height);
        w_.key("origin").begin_array().value(s.origin.x).value(s.origin.y).end_array();
        w_.key("runs").begin_array();
        size_t k = 0;
        while (k < s.labels.size()) {
            const size_t start = k;
            while (k < s.labels.size() && s.labels[k] == s.labels[start]) ++k;
            w_.begin_array().value(s.labels[start]).value(k - start).end_array();
        }
        w_.end_array();
        w_.key("width").value(s.width);
        w_.end_object();
    }
    void thread(const Thread& t) {
        w_.begin_object();
        w_.key("b").value(t.b);
        w_.key("g").value(t.g);
        w_.key("name").value(t.name);
        w_.key("r").value(t.r);
        w_.end_object();
    }
    void stitches(const StitchPlan& p) {
        w_.begin_object();
        w_.key("commands").begin_array();
        for (const Stitch& st : p.stitches)
            w_.begin_array()
                .value(command_names[int(st.command)])
                .value(role_names[int(st.role)])
                .value(st.at.x)
                .value(st.at.y)
                .end_array();
        w_.end_array();
        w_.key("height_mm").value(p.height_mm);
        w_.key("threads").begin_array();
        for (const Thread& t : p.threads) thread(t);
        w_.end_array();
        w_.key("width_mm").value(p.width_mm);
        w_.end_object();
    }

    void shape(const ShapeDesign& s) {
        w_.begin_object();
        w_.key("area").value(s.area);
        w_.key("boundary_curves").begin_array();
        for (const DesignBoundaryCurve& bc : s.boundary_curves) {
            w_.begin_object();
            w_.key("contour").value(bc.contour);
            w_.key("control_points");
            bezier(bc.bezier);
            w_.key("id").value(bc.id);
            w_.end_object();
        }
        w_.end_array();
        w_.key("clusters").begin_array();
        for (const BranchCluster& c : s.clusters) {
            w_.begin_object();
            w_.key("id").value(c.id);
            w_.key("nodes");
            ints(c.nodes);
            w_.end_object();
        }
        w_.end_array();
        w_.key("contours").begin_array();
        for (const DesignContour& c : s.contours) {
            w_.begin_object();
            w_.key("curves");
            ints(c.curves);
            w_.key("hole").value(c.hole);
            w_.end_object();
        }
        w_.end_array();
        w_.key("direction_lines").begin_array();
        for (const DirectionLine& dl : s.direction_lines) {
            w_.begin_object();
            w_.key("a");
            end(dl.a);
            w_.key("anchor");
            vec(dl.anchor);
            w_.key("b");
            end(dl.b);
            w_.key("id").value(dl.id);
            w_.key("kind").value(line_kind_name(dl.kind));
            w_.key("region").value(dl.region);
            w_.key("skeleton_curve").value(dl.skeleton_curve);
            w_.key("skeleton_t").value(dl.skeleton_t);
            w_.end_object();
        }
        w_.end_array();
        w_.key("holes").value(s.holes);
        w_.key("index").value(s.index);
        w_.key("labels");
        labels(s);
        w_.key("layer").value(s.layer);
        w_.key("merges").begin_array();
        for (const CurveMerge& m : s.merges) {
            w_.begin_object();
            w_.key("curve_a").value(m.curve_a);
            w_.key("curve_b").value(m.curve_b);
            w_.key("node").value(m.node);
            w_.end_object();
        }
        w_.end_array();
        w_.key("nodes").begin_array();
        for (const DesignNode& n : s.nodes) {
            w_.begin_object();
            w_.key("curves");
            ints(n.curves);
            w_.key("id").value(n.id);
            w_.key("kind").value(node_kind_name(n.kind));
            w_.key("position");
            vec(n.position);
            w_.key("radius").value(n.radius);
            w_.end_object();
        }
        w_.end_array();
        w_.key("regions").begin_array();
        for (const Region& r : s.regions) {
            w_.begin_object();
            w_.key("area").value(r.area);
            w_.key("direction_lines");
            ints(r.direction_lines);
            w_.key("id").value(r.id);
            w_.key("neighbours");
            ints(r.neighbours);
            w_.key("outline").begin_array();
            for (const auto& loop : r.outline) {
                w_.begin_array();
                for (const Vec2& p : loop) vec(p);
                w_.end_array();
            }
            w_.end_array();
            w_.key("segment_boundaries");
            ints(r.segment_boundaries);
            w_.key("skeleton_curves");
            ints(r.skeleton_curves);
            w_.end_object();
        }
        w_.end_array();
        w_.key("segment_boundaries").begin_array();
        for (const SegmentBoundary& sb : s.segment_boundaries) {
            w_.begin_object();
            w_.key("a");
            end(sb.a);
            w_.key("b");
            end(sb.b);
            w_.key("cluster").value(sb.cluster);
            w_.key("id").value(sb.id);
            w_.key("node").value(sb.node);
            w_.key("skeleton_curve").value(sb.skeleton_curve);
            w_.key("skeleton_point");
            vec(sb.skeleton_point);
            w_.key("skeleton_t").value(sb.skeleton_t);
            w_.end_object();
        }
        w_.end_array();
        w_.key("skeleton_curves").begin_array();
        for (const DesignSkeletonCurve& sc : s.skeleton_curves) {
            w_.begin_object();
            w_.key("chain").value(sc.chain);
            w_.key("control_points");
            bezier(sc.bezier);
            w_.key("from").value(sc.from);
            w_.key("id").value(sc.id);
            w_.key("length").value(sc.length);
            w_.key("radius_from").value(sc.radius_from);
            w_.key("radius_to").value(sc.radius_to);
            w_.key("to").value(sc.to);
            w_.end_object();
        }
        w_.end_array();
        w_.key("skeleton_vanished").value(s.skeleton_vanished);
        w_.end_object();
    }

    W& w_;
};

}  // namespace

json design_to_json(const Design& d) {
    JsonBuilder b;
    DesignDocument<JsonBuilder>(b).design(d);
    return b.take();
}

// ------------------------------------------------------------------ reader

namespace {

constexpr int64_t int_max = std::numeric_limits<int>::max();
constexpr int64_t int_min = std::numeric_limits<int>::min();

// Makes text from the document or a path safe for a one-line message:
// control characters become '?', and long text is cut (at a character
// boundary, so UTF-8 stays whole).
std::string printable(std::string_view s, size_t max_len = 40) {
    size_t cut = s.size();
    if (cut > max_len) {
        cut = max_len;
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xc0) == 0x80) --cut;
    }
    std::string out;
    for (char c : s.substr(0, cut)) {
        const auto u = static_cast<unsigned char>(c);
        out += (u < 0x20 || u == 0x7f) ? '?' : c;
    }
    if (cut < s.size()) out += "...";
    return out;
}

// A value of the document for a one-line message: a number, string, true,
// false or null as written; an array or object only by its kind, since
// writing it out recurses as deep as it is nested (a small file can nest
// deep enough to overflow the stack).
std::string shown_value(const json& v) {
    if (v.is_array()) return "[...]";
    if (v.is_object()) return "{...}";
    return printable(v.dump(-1, ' ', true, json::error_handler_t::replace));
}

[[noreturn]] void fail_message(const std::string& what) {
    throw InputError("design file: " + printable(what, 400));
}

// Where an item sits in the document: a chain of keys and indices on the
// stack, spelled out ("shapes[0].nodes[2].id") only when there is an error.
struct Where {
    const Where* parent = nullptr;
    std::string_view key;  // empty: an array index
    size_t index = 0;

    Where() = default;
    Where(const Where& p, std::string_view k) : parent(&p), key(k) {}
    Where(const Where& p, size_t i) : parent(&p), index(i) {}

    std::string str() const {
        if (!parent) return "";
        std::string s = parent->str();
        if (!key.empty()) {
            if (!s.empty()) s += '.';
            s += printable(key);
        } else {
            s += '[' + std::to_string(index) + ']';
        }
        return s;
    }
};

[[noreturn]] void fail(const Where& w, const std::string& what) {
    const std::string at = w.str();
    fail_message((at.empty() ? std::string("document") : at) + " " + what);
}

// The value of a key that expect_object has checked to be there.
const json& field(const json& j, const char* key) { return *j.find(key); }

// j must be an object with exactly these keys.
// `optional`: keys that may be there besides `keys`.
void expect_object(const json& j, const Where& w, std::initializer_list<const char*> keys,
                   std::initializer_list<const char*> optional = {}) {
    if (!j.is_object()) fail(w, "must be an object");
    for (const char* k : keys)
        if (!j.contains(k)) fail(Where(w, k), "missing");
    size_t present = keys.size();
    for (const char* k : optional) present += j.contains(k);
    if (j.size() == present) return;
    for (const auto& item : j.items()) {
        bool known = false;
        for (const char* k : keys) known = known || item.key() == k;
        for (const char* k : optional) known = known || item.key() == k;
        if (!known)
            fail(Where(w, item.key().empty() ? std::string_view("\"\"") : item.key()),
                 "is not a known key");
    }
}

const json& array_of(const json& j, const Where& w) {
    if (!j.is_array()) fail(w, "must be an array");
    return j;
}

int64_t get_integer(const json& j, const Where& w, int64_t lo, int64_t hi) {
    if (!j.is_number_integer()) fail(w, "must be an integer");
    if (j.is_number_unsigned()) {
        const uint64_t u = j.get<uint64_t>();
        if (hi < 0 || u > uint64_t(hi)) fail(w, "out of range");
        return int64_t(u);
    }
    const int64_t v = j.get<int64_t>();
    if (v < lo || v > hi) fail(w, "out of range");
    return v;
}

int get_int(const json& j, const Where& w, int64_t lo = int_min, int64_t hi = int_max) {
    return int(get_integer(j, w, lo, hi));
}

// An id referring to one of `count` items; -1 too where `none` allows it.
int get_ref(const json& j, const Where& w, size_t count, bool none = false) {
    return get_int(j, w, none ? -1 : 0, int64_t(count) - 1);
}

// An object's own id: its index in its array.
int get_own_id(const json& j, const Where& w, size_t index) {
    const int id = get_int(j, w);
    if (id < 0 || size_t(id) != index) fail(w, "must equal its index " + std::to_string(index));
    return id;
}

double get_number(const json& j, const Where& w) {
    if (!j.is_number()) fail(w, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(w, "must be a finite number");
    return v;
}

bool get_bool(const json& j, const Where& w) {
    if (!j.is_boolean()) fail(w, "must be true or false");
    return j.get<bool>();
}

const std::string& get_string(const json& j, const Where& w) {
    if (!j.is_string()) fail(w, "must be a string");
    return j.get_ref<const std::string&>();
}

// Index of the string in `names`.
template <size_t N>
size_t get_enum(const json& j, const Where& w, const char* const (&names)[N]) {
    if (j.is_string()) {
        const std::string& s = j.get_ref<const std::string&>();
        for (size_t k = 0; k < N; ++k)
            if (s == names[k]) return k;
    }
    std::string list;
    for (size_t k = 0; k < N; ++k) list += std::string(k ? ", \"" : "\"") + names[k] + "\"";
    fail(w, "must be one of " + list);
}

Vec2 get_vec(const json& j, const Where& w) {
    if (!j.is_array() || j.size() != 2) fail(w, "must be [x, y]");
    return {get_number(j[0], Where(w, size_t(0))), get_number(j[1], Where(w, size_t(1)))};
}

Bezier get_bezier(const json& j, const Where& w) {
    if (!j.is_array() || j.size() != 4) fail(w, "must be 4 points [x, y]");
    Bezier b;
    for (size_t k = 0; k < 4; ++k) b.p[k] = get_vec(j[k], Where(w, k));
    return b;
}

std::vector<int> get_refs(const json& j, const Where& w, size_t count) {
    array_of(j, w);
    std::vector<int> out;
    out.reserve(j.size());
    for (size_t k = 0; k < j.size(); ++k) out.push_back(get_ref(j[k], Where(w, k), count));
    return out;
}

// The number of items of each array of a shape, known before any item is
// read so that ids can be checked as they come.
struct Counts {
    size_t contours, boundary_curves, nodes, skeleton_curves, clusters, segment_boundaries,
        direction_lines, regions;
};

size_t count_of(const json& shape, const Where& w, const char* key) {
    const json& a = array_of(field(shape, key), Where(w, key));
    // Ids are ints: more items than an int can count cannot be referred to.
    if (a.size() > size_t(int_max)) fail(Where(w, key), "has too many items");
    return a.size();
}

LineEnd get_end(const json& j, const Where& w, const Counts& n) {
    expect_object(j, w, {"on", "id", "t", "x", "y"});
    static const char* const names[] = {"boundary_curve", "segment_boundary"};
    LineEnd e;
    e.on = get_enum(field(j, "on"), Where(w, "on"), names) ? EndOn::segment_boundary
                                                           : EndOn::boundary_curve;
    e.id = get_ref(field(j, "id"), Where(w, "id"),
                   e.on == EndOn::boundary_curve ? n.boundary_curves : n.segment_boundaries);
    e.t = get_number(field(j, "t"), Where(w, "t"));
    e.pos = {get_number(field(j, "x"), Where(w, "x")), get_number(field(j, "y"), Where(w, "y"))};
    return e;
}

// The label image: sizes and run totals are checked before the labels are
// allocated, so a small file cannot ask for a large allocation beyond
// design_max_label_pixels.
void read_labels(const json& j, const Where& w, size_t regions, ShapeDesign& s) {
    expect_object(j, w, {"origin", "width", "height", "runs"});
    const json& o = field(j, "origin");
    const Where wo(w, "origin");
    if (!o.is_array() || o.size() != 2) fail(wo, "must be [x, y]");
    s.origin = {get_int(o[0], Where(wo, size_t(0))), get_int(o[1], Where(wo, size_t(1)))};
    s.width = get_int(field(j, "width"), Where(w, "width"), 0);
    s.height = get_int(field(j, "height"), Where(w, "height"), 0);
    const int64_t total = int64_t(s.width) * s.height;
    if (total > design_max_label_pixels)
        fail(w, "width * height is over " + std::to_string(design_max_label_pixels));

    const Where wr(w, "runs");
    const json& runs = array_of(field(j, "runs"), wr);
    int64_t sum = 0;
    for (size_t k = 0; k < runs.size(); ++k) {
        const Where wk(wr, k);
        const json& run = runs[k];
        if (!run.is_array() || run.size() != 2) fail(wk, "must be [label, count]");
        get_ref(run[0], Where(wk, size_t(0)), regions, true);
        const int64_t count = get_integer(run[1], Where(wk, size_t(1)), 1, total - sum);
        sum += count;
    }
    if (sum != total)
        fail(wr,
             "cover " + std::to_string(sum) + " pixels, not width * height = " + std::to_string(total));
    s.labels.reserve(size_t(total));
    for (const json& run : runs)
        s.labels.insert(s.labels.end(), size_t(run[1].get<int64_t>()), run[0].get<int32_t>());
}

ShapeDesign read_shape(const json& j, const Where& w, size_t index, size_t layers) {
    expect_object(j, w,
                  {"index", "layer", "area", "holes", "skeleton_vanished", "contours", "boundary_curves", "nodes",
                   "skeleton_curves", "merges", "clusters", "segment_boundaries", "direction_lines",
                   "regions", "labels"});
    Counts n{};
    n.contours = count_of(j, w, "contours");
    n.boundary_curves = count_of(j, w, "boundary_curves");
    n.nodes = count_of(j, w, "nodes");
    n.skeleton_curves = count_of(j, w, "skeleton_curves");
    count_of(j, w, "merges");
    n.clusters = count_of(j, w, "clusters");
    n.segment_boundaries = count_of(j, w, "segment_boundaries");
    n.direction_lines = count_of(j, w, "direction_lines");
    n.regions = count_of(j, w, "regions");

    ShapeDesign s;
    s.index = get_own_id(field(j, "index"), Where(w, "index"), index);
    s.layer = get_ref(field(j, "layer"), Where(w, "layer"), layers);
    s.area = get_integer(field(j, "area"), Where(w, "area"), 0, std::numeric_limits<int64_t>::max());
    s.holes = get_int(field(j, "holes"), Where(w, "holes"), 0);
    s.skeleton_vanished = get_bool(field(j, "skeleton_vanished"), Where(w, "skeleton_vanished"));

    {
        const Where wa(w, "contours");
        const json& a = field(j, "contours");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            expect_object(a[k], we, {"hole", "curves"});
            DesignContour c;
            c.hole = get_bool(field(a[k], "hole"), Where(we, "hole"));
            c.curves = get_refs(field(a[k], "curves"), Where(we, "curves"), n.boundary_curves);
            s.contours.push_back(std::move(c));
        }
    }
    {
        const Where wa(w, "boundary_curves");
        const json& a = field(j, "boundary_curves");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            expect_object(a[k], we, {"id", "contour", "control_points"});
            DesignBoundaryCurve bc;
            bc.id = get_own_id(field(a[k], "id"), Where(we, "id"), k);
            bc.contour = get_ref(field(a[k], "contour"), Where(we, "contour"), n.contours);
            bc.bezier = get_bezier(field(a[k], "control_points"), Where(we, "control_points"));
            s.boundary_curves.push_back(bc);
        }
    }
    {
        static const char* const kinds[] = {"end", "branch"};
        const Where wa(w, "nodes");
        const json& a = field(j, "nodes");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            expect_object(a[k], we, {"id", "kind", "position", "radius", "curves"});
            DesignNode nd;
            nd.id = get_own_id(field(a[k], "id"), Where(we, "id"), k);
            nd.kind = get_enum(field(a[k], "kind"), Where(we, "kind"), kinds) ? NodeKind::branch
                                                                              : NodeKind::end;
            nd.position = get_vec(field(a[k], "position"), Where(we, "position"));
            nd.radius = get_number(field(a[k], "radius"), Where(we, "radius"));
            nd.curves = get_refs(field(a[k], "curves"), Where(we, "curves"), n.skeleton_curves);
            s.nodes.push_back(std::move(nd));
        }
    }
    {
        const Where wa(w, "skeleton_curves");
        const json& a = field(j, "skeleton_curves");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            const json& e = a[k];
            expect_object(
                e, we,
                {"id", "chain", "control_points", "from", "to", "radius_from", "radius_to", "length"});
            DesignSkeletonCurve sc;
            sc.id = get_own_id(field(e, "id"), Where(we, "id"), k);
            // Chains live in the skeleton file, not here: no count to check against.
            sc.chain = get_int(field(e, "chain"), Where(we, "chain"), -1);
            sc.bezier = get_bezier(field(e, "control_points"), Where(we, "control_points"));
            sc.from = get_ref(field(e, "from"), Where(we, "from"), n.nodes, true);
            sc.to = get_ref(field(e, "to"), Where(we, "to"), n.nodes, true);
            sc.radius_from = get_number(field(e, "radius_from"), Where(we, "radius_from"));
            sc.radius_to = get_number(field(e, "radius_to"), Where(we, "radius_to"));
            sc.length = get_number(field(e, "length"), Where(we, "length"));
            s.skeleton_curves.push_back(sc);
        }
    }
    {
        const Where wa(w, "merges");
        const json& a = field(j, "merges");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            expect_object(a[k], we, {"node", "curve_a", "curve_b"});
            CurveMerge m;
            m.node = get_ref(field(a[k], "node"), Where(we, "node"), n.nodes);
            m.curve_a = get_ref(field(a[k], "curve_a"), Where(we, "curve_a"), n.skeleton_curves);
            m.curve_b = get_ref(field(a[k], "curve_b"), Where(we, "curve_b"), n.skeleton_curves);
            s.merges.push_back(m);
        }
    }
    {
        const Where wa(w, "clusters");
        const json& a = field(j, "clusters");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            expect_object(a[k], we, {"id", "nodes"});
            BranchCluster c;
            c.id = get_own_id(field(a[k], "id"), Where(we, "id"), k);
            c.nodes = get_refs(field(a[k], "nodes"), Where(we, "nodes"), n.nodes);
            s.clusters.push_back(std::move(c));
        }
    }
    {
        const Where wa(w, "segment_boundaries");
        const json& a = field(j, "segment_boundaries");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            const json& e = a[k];
            expect_object(
                e, we,
                {"id", "node", "cluster", "skeleton_curve", "skeleton_t", "skeleton_point", "a", "b"});
            SegmentBoundary sb;
            sb.id = get_own_id(field(e, "id"), Where(we, "id"), k);
            sb.node = get_ref(field(e, "node"), Where(we, "node"), n.nodes);
            sb.cluster = get_ref(field(e, "cluster"), Where(we, "cluster"), n.clusters, true);
            sb.skeleton_curve =
                get_ref(field(e, "skeleton_curve"), Where(we, "skeleton_curve"), n.skeleton_curves);
            sb.skeleton_t = get_number(field(e, "skeleton_t"), Where(we, "skeleton_t"));
            sb.skeleton_point = get_vec(field(e, "skeleton_point"), Where(we, "skeleton_point"));
            sb.a = get_end(field(e, "a"), Where(we, "a"), n);
            sb.b = get_end(field(e, "b"), Where(we, "b"), n);
            s.segment_boundaries.push_back(sb);
        }
    }
    {
        static const char* const kinds[] = {"skeleton_curve", "segment_boundary", "joint", "no_skeleton",
                                            "region_fill", "manual"};
        static_assert(int(DirectionLineKind::manual) == 5);
        const Where wa(w, "direction_lines");
        const json& a = field(j, "direction_lines");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            const json& e = a[k];
            expect_object(e, we,
                          {"id", "kind", "region", "skeleton_curve", "skeleton_t", "anchor", "a", "b"});
            DirectionLine dl;
            dl.id = get_own_id(field(e, "id"), Where(we, "id"), k);
            dl.kind = DirectionLineKind(get_enum(field(e, "kind"), Where(we, "kind"), kinds));
            dl.region = get_ref(field(e, "region"), Where(we, "region"), n.regions);
            dl.skeleton_curve = get_ref(field(e, "skeleton_curve"), Where(we, "skeleton_curve"),
                                        n.skeleton_curves, true);
            dl.skeleton_t = get_number(field(e, "skeleton_t"), Where(we, "skeleton_t"));
            dl.anchor = get_vec(field(e, "anchor"), Where(we, "anchor"));
            dl.a = get_end(field(e, "a"), Where(we, "a"), n);
            dl.b = get_end(field(e, "b"), Where(we, "b"), n);
            s.direction_lines.push_back(dl);
        }
    }
    {
        const Where wa(w, "regions");
        const json& a = field(j, "regions");
        for (size_t k = 0; k < a.size(); ++k) {
            const Where we(wa, k);
            const json& e = a[k];
            expect_object(e, we,
                          {"id", "area", "outline", "skeleton_curves", "segment_boundaries",
                           "neighbours", "direction_lines"});
            Region r;
            r.id = get_own_id(field(e, "id"), Where(we, "id"), k);
            r.area =
                get_integer(field(e, "area"), Where(we, "area"), 0, std::numeric_limits<int64_t>::max());
            const Where wo(we, "outline");
            const json& loops = array_of(field(e, "outline"), wo);
            r.outline.reserve(loops.size());
            for (size_t l = 0; l < loops.size(); ++l) {
                const Where wl(wo, l);
                const json& loop = array_of(loops[l], wl);
                std::vector<Vec2> points;
                points.reserve(loop.size());
                for (size_t p = 0; p < loop.size(); ++p)
                    points.push_back(get_vec(loop[p], Where(wl, p)));
                r.outline.push_back(std::move(points));
            }
            r.skeleton_curves =
                get_refs(field(e, "skeleton_curves"), Where(we, "skeleton_curves"), n.skeleton_curves);
            r.segment_boundaries = get_refs(field(e, "segment_boundaries"),
                                            Where(we, "segment_boundaries"), n.segment_boundaries);
            r.neighbours = get_refs(field(e, "neighbours"), Where(we, "neighbours"), n.regions);
            r.direction_lines =
                get_refs(field(e, "direction_lines"), Where(we, "direction_lines"), n.direction_lines);
            s.regions.push_back(std::move(r));
        }
    }
    read_labels(field(j, "labels"), Where(w, "labels"), n.regions, s);
    return s;
}

Thread get_thread(const json& j, const Where& w) {
    expect_object(j, w, {"r", "g", "b", "name"});
    Thread t;
    t.r = uint8_t(get_int(field(j, "r"), Where(w, "r"), 0, 255));
    t.g = uint8_t(get_int(field(j, "g"), Where(w, "g"), 0, 255));
    t.b = uint8_t(get_int(field(j, "b"), Where(w, "b"), 0, 255));
    t.name = get_string(field(j, "name"), Where(w, "name"));
    return t;
}

StitchPlan read_stitches(const json& j, const Where& w) {
    expect_object(j, w, {"width_mm", "height_mm", "threads", "commands"});
    StitchPlan p;
    p.width_mm = get_number(field(j, "width_mm"), Where(w, "width_mm"));
    p.height_mm = get_number(field(j, "height_mm"), Where(w, "height_mm"));
    const Where wt(w, "threads");
    const json& threads = array_of(field(j, "threads"), wt);
    for (size_t k = 0; k < threads.size(); ++k) p.threads.push_back(get_thread(threads[k], Where(wt, k)));
    const Where wc(w, "commands");
    const json& commands = array_of(field(j, "commands"), wc);
    if (commands.size() > design_max_stitches) fail(wc, "more than " + std::to_string(design_max_stitches) + " commands");
    size_t changes = 0;
    p.stitches.reserve(commands.size());
    for (size_t k = 0; k < commands.size(); ++k) {
        const Where we(wc, k);
        const json& c = commands[k];
        if (!c.is_array() || c.size() != 4) fail(we, "must be [command, role, x, y]");
        Stitch st;
        st.command = StitchCommand(get_enum(c[0], Where(we, 0), command_names));
        st.role = StitchRole(get_enum(c[1], Where(we, 1), role_names));
        st.at = {get_number(c[2], Where(we, 2)), get_number(c[3], Where(we, 3))};
        if (st.command == StitchCommand::color_change) ++changes;
        p.stitches.push_back(st);
    }
    if (!p.stitches.empty() && changes + 1 > p.threads.size())
        fail(wt, "fewer threads than colour blocks (" + std::to_string(changes + 1) + ")");
    return p;
}

Design read_design(const json& j) {
    const Where root;
    if (!j.is_object()) fail(root, "must be a JSON object");
    // Format and version first, so that another kind of file is named as such
    // rather than by its first missing key.
    if (!j.contains("format") || !j["format"].is_string() || j["format"] != "satinflow-design")
        fail_message("format must be \"satinflow-design\"");
    if (!j.contains("version")) fail(Where(root, "version"), "missing");
    if (!j["version"].is_number_integer() || j["version"] != design_json_version)
        fail_message("version " + shown_value(j["version"]) + " is not supported (this satinflow reads version " +
                     std::to_string(design_json_version) + ")");
    // "stitches" is optional: a design that is not sewn has none.
    expect_object(j, root,
                  {"format", "version", "units", "px_per_mm", "scale", "source", "image", "working",
                   "skeleton_options", "design_options", "layers", "specks", "shapes"},
                  {"stitches"});
    if (field(j, "units") != "px") fail(Where(root, "units"), "must be \"px\"");

    Design d;
    d.px_per_mm = get_number(field(j, "px_per_mm"), Where(root, "px_per_mm"));
    if (d.px_per_mm <= 0) fail(Where(root, "px_per_mm"), "must be positive");
    d.scale = get_number(field(j, "scale"), Where(root, "scale"));
    if (d.scale <= 0) fail(Where(root, "scale"), "must be positive");
    d.source = get_string(field(j, "source"), Where(root, "source"));

    const Where wi(root, "image");
    expect_object(field(j, "image"), wi, {"width", "height"});
    d.image_width = get_int(field(field(j, "image"), "width"), Where(wi, "width"), 0);
    d.image_height = get_int(field(field(j, "image"), "height"), Where(wi, "height"), 0);
    const Where ww(root, "working");
    expect_object(field(j, "working"), ww, {"width", "height"});
    d.working_width = get_int(field(field(j, "working"), "width"), Where(ww, "width"), 0);
    d.working_height = get_int(field(field(j, "working"), "height"), Where(ww, "height"), 0);

    const Where wso(root, "skeleton_options");
    const json& so = field(j, "skeleton_options");
    expect_object(so, wso, {"T", "linear", "s", "vector_T", "mapping", "square_end_s"});
    d.skeleton_options.T = get_number(field(so, "T"), Where(wso, "T"));
    d.skeleton_options.linear = get_bool(field(so, "linear"), Where(wso, "linear"));
    d.skeleton_options.s = get_number(field(so, "s"), Where(wso, "s"));
    d.skeleton_options.vector_T = get_number(field(so, "vector_T"), Where(wso, "vector_T"));
    d.skeleton_options.mapping = get_bool(field(so, "mapping"), Where(wso, "mapping"));
    d.skeleton_options.square_end_s = get_number(field(so, "square_end_s"), Where(wso, "square_end_s"));

    const Where wdo(root, "design_options");
    const json& dop = field(j, "design_options");
    expect_object(dop, wdo, {"continuity", "long_curve_px", "long_cut_curve_px", "joint_angle_deg"});
    static const char* const rules[] = {"global", "tangent"};
    d.options.continuity = get_enum(field(dop, "continuity"), Where(wdo, "continuity"), rules)
                               ? ContinuityRule::tangent
                               : ContinuityRule::global;
    d.options.long_curve_px = get_number(field(dop, "long_curve_px"), Where(wdo, "long_curve_px"));
    d.options.long_cut_curve_px =
        get_number(field(dop, "long_cut_curve_px"), Where(wdo, "long_cut_curve_px"));
    d.options.joint_angle_deg = get_number(field(dop, "joint_angle_deg"), Where(wdo, "joint_angle_deg"));

    const Where wl(root, "layers");
    const json& layers = array_of(field(j, "layers"), wl);
    for (size_t k = 0; k < layers.size(); ++k) {
        const Where we(wl, k);
        expect_object(layers[k], we, {"id", "thread", "from_image"});
        ColorLayer l;
        l.id = get_own_id(field(layers[k], "id"), Where(we, "id"), k);
        l.thread = get_thread(field(layers[k], "thread"), Where(we, "thread"));
        l.from_image = get_bool(field(layers[k], "from_image"), Where(we, "from_image"));
        d.layers.push_back(std::move(l));
    }
    const Where wsp(root, "specks");
    const json& sp = field(j, "specks");
    expect_object(sp, wsp, {"min_area_mm2", "shapes", "shape_pixels", "holes", "hole_pixels"});
    d.min_area_mm2 = get_number(field(sp, "min_area_mm2"), Where(wsp, "min_area_mm2"));
    if (d.min_area_mm2 < 0) fail(Where(wsp, "min_area_mm2"), "must not be negative");
    d.specks.shapes = get_int(field(sp, "shapes"), Where(wsp, "shapes"), 0);
    d.specks.shape_pixels = get_integer(field(sp, "shape_pixels"), Where(wsp, "shape_pixels"), 0, std::numeric_limits<int64_t>::max());
    d.specks.holes = get_int(field(sp, "holes"), Where(wsp, "holes"), 0);
    d.specks.hole_pixels = get_integer(field(sp, "hole_pixels"), Where(wsp, "hole_pixels"), 0, std::numeric_limits<int64_t>::max());

    const Where wsh(root, "shapes");
    const json& shapes = array_of(field(j, "shapes"), wsh);
    // Each label image is limited; so are all together, before any is
    // allocated, so that many shapes cannot add up to an unbounded amount.
    // Ill-typed sizes are left to read_labels to report.
    int64_t label_pixels = 0;
    for (const json& shape : shapes) {
        if (!shape.is_object() || !shape.contains("labels") || !shape["labels"].is_object()) continue;
        const json& l = shape["labels"];
        if (!l.contains("width") || !l.contains("height") || !l["width"].is_number_integer() ||
            !l["height"].is_number_integer())
            continue;
        const int64_t w = l["width"].get<int64_t>(), h = l["height"].get<int64_t>();
        if (w < 0 || h < 0 || w > int_max || h > int_max) continue;
        label_pixels += std::min(w * h, design_max_label_pixels + 1);
        if (label_pixels > design_max_total_label_pixels)
            fail(wsh, "label images together are over " + std::to_string(design_max_total_label_pixels) +
                          " pixels");
    }
    d.shapes.reserve(shapes.size());
    for (size_t k = 0; k < shapes.size(); ++k)
        d.shapes.push_back(read_shape(shapes[k], Where(wsh, k), k, d.layers.size()));
    for (size_t k = 1; k < d.shapes.size(); ++k)
        if (d.shapes[k].layer < d.shapes[k - 1].layer) fail(Where(Where(wsh, k), "layer"), "must not be below the shape before it");
    if (j.contains("stitches")) d.stitches = read_stitches(field(j, "stitches"), Where(root, "stitches"));
    return d;
}

}  // namespace

Design design_from_json(const json& document) {
    try {
        return read_design(document);
    } catch (const json::exception& e) {
        // Every access is checked first; this only keeps the promise that a
        // bad file gives InputError should a check have been missed.
        fail_message(std::string("unexpected content: ") + e.what());
    }
}

Design read_design_file(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(status)) fail_message(path + " is a directory");
    const auto too_large = [&] {
        fail_message(path + " is larger than " + std::to_string(design_max_file_bytes >> 20) + " MiB");
    };
    if (std::filesystem::is_regular_file(status)) {
        const auto size = std::filesystem::file_size(path, ec);
        if (!ec && size > design_max_file_bytes) too_large();
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail_message("cannot open " + path + (errno ? std::string(": ") + std::strerror(errno) : ""));
    // Read in pieces up to the limit, so that a device or a pipe without end
    // is refused too.
    std::string text;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, size_t(in.gcount()));
        if (text.size() > design_max_file_bytes) too_large();
    }
    if (in.bad()) fail_message("cannot read " + path);
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        // A parse_error, or out_of_range for a number beyond a double. Keep
        // nlohmann's description, not its "[json.exception...]" prefix.
        std::string what = e.what();
        if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
        fail_message(path + " is not JSON: " + what);
    }
    return design_from_json(j);
}

std::string design_file(const Design& design) {
    std::string out;
    JsonWriter w(out, 1);
    DesignDocument<JsonWriter>(w).design(design);
    w.flush();
    out.push_back('\n');
    return out;
}

void write_design_file(const std::string& path, const Design& design) { write_file_atomic(path, design_file(design)); }

}  // namespace satinflow
