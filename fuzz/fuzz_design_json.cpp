// fuzz_design_json: the bytes are a design file (docs/design-json.md), read
// as `satinflow check DESIGN.json` reads it: parsed, then design_from_json,
// which promises InputError for anything broken or malicious, never a crash
// or an allocation sized by an unchecked field. A design it accepts goes
// through everything satinflow makes of a design (fuzz_support.hpp): the
// check, the file round trip (written, read back: the same design), the
// design SVG, the stitch report and machine files of its stitches; then it
// is sewn anew (with the Ink/Stitch SVG, which lays out columns as sewing
// does) and its new stitches go through the same.
//
// Legitimate outcomes: text that is not JSON (the reader's caller says so),
// InputError from design_from_json, or from the steps after it where their
// headers allow one (the stitch report of a design whose labels or scale it
// cannot use, machine files of a design wider than the formats hold).
//
// Mutation: most design files a byte-level mutation makes are no longer
// JSON or no longer pass the reader's checks, so three in four mutations
// are made on the parsed document instead (LLVMFuzzerCustomMutator below):
// a number, string, array or member of it changed, then written out again.
//
// A file can hold any geometry within the types: coordinates of 1e300, a
// millimetre of 1e-300 pixels. Only the check and the stitch report read
// such files today; sewing them and laying out their columns for the
// Ink/Stitch SVG (for which no command takes a design file) take work in
// proportion to the outlines' lengths, and are tried only on designs within
// the bounds the pipeline itself produces (plausible() below), so that a
// hang there is a finding and not a design of a million kilometres.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "io/design_json.hpp"

using namespace satinflow;

namespace {

constexpr double max_frame_px = 4096;  // working image side
constexpr double max_frame_mm = 1000;  // as the server's --max-design-mm
constexpr double slack_px = 64;        // geometry may reach this far beyond the frame

bool near_frame(const Design& d, Vec2 p) {
    return p.x >= -slack_px && p.y >= -slack_px && p.x <= d.working_width + slack_px &&
           p.y <= d.working_height + slack_px;
}

bool near_frame(const Design& d, const Bezier& b) {
    for (const Vec2& p : b.p)
        if (!near_frame(d, p)) return false;
    return true;
}

bool small_radius(double r) { return std::fabs(r) <= max_frame_px; }

// A design of the size and with the geometry the pipeline makes: a frame of
// at most max_frame_px pixels and max_frame_mm millimetres a side, and every
// point, crop and radius within reach of it.
bool plausible(const Design& d) {
    if (d.working_width > max_frame_px || d.working_height > max_frame_px) return false;
    if (!(d.px_per_mm >= 0.5 && d.px_per_mm <= 100)) return false;
    if (std::max(d.working_width, d.working_height) / d.px_per_mm > max_frame_mm) return false;
    for (const ShapeDesign& s : d.shapes) {
        const double x0 = s.origin.x, y0 = s.origin.y;  // ints whose sums may overflow
        if (x0 < -slack_px || y0 < -slack_px || x0 + s.width > d.working_width + slack_px ||
            y0 + s.height > d.working_height + slack_px)
            return false;
        for (const auto& c : s.boundary_curves)
            if (!near_frame(d, c.bezier)) return false;
        for (const auto& n : s.nodes)
            if (!near_frame(d, n.position) || !small_radius(n.radius)) return false;
        for (const auto& c : s.skeleton_curves)
            if (!near_frame(d, c.bezier) || !small_radius(c.radius_from) || !small_radius(c.radius_to) ||
                !small_radius(c.length / 16))
                return false;
        for (const auto& b : s.segment_boundaries)
            if (!near_frame(d, b.skeleton_point) || !near_frame(d, b.a.pos) || !near_frame(d, b.b.pos) ||
                !std::isfinite(b.skeleton_t) || std::fabs(b.skeleton_t) > 2)
                return false;
        for (const auto& l : s.direction_lines)
            if (!near_frame(d, l.anchor) || !near_frame(d, l.a.pos) || !near_frame(d, l.b.pos) ||
                std::fabs(l.skeleton_t) > 2)
                return false;
        for (const auto& r : s.regions)
            for (const auto& loop : r.outline)
                for (const Vec2& p : loop)
                    if (!near_frame(d, p)) return false;
    }
    return true;
}

using nlohmann::json;

// Every value of the document down to a depth of 64 (a deeper document is
// not a design file; the reader refuses it at its root).
void collect(json& j, std::vector<json*>& out, int depth) {
    out.push_back(&j);
    if (depth == 64 || !j.is_structured()) return;
    for (auto& item : j) collect(item, out, depth + 1);
}

// A value a field may be checked against: limits, signs, extremes.
json edge_number(std::minstd_rand& rng, const json& old) {
    const double v = old.is_number() ? old.get<double>() : 0;
    switch (rng() % 14) {
        case 0: return 0;
        case 1: return -1;
        case 2: return 1;
        case 3: return std::numeric_limits<int>::max();
        case 4: return int64_t(std::numeric_limits<int>::max()) + 1;
        case 5: return std::numeric_limits<int64_t>::min();
        case 6: return std::numeric_limits<uint64_t>::max();
        case 7: return 1e300;
        case 8: return -1e-300;
        case 9: return -0.0;
        case 10: return v * 2;
        case 11: return -v;
        case 12: return v + (old.is_number_integer() ? 1.0 : 0.5);
        default: return std::ldexp(v, int(rng() % 64) - 32);
    }
}

void mutate(json& root, std::minstd_rand& rng) {
    std::vector<json*> nodes;
    collect(root, nodes, 0);
    json& j = *nodes[rng() % nodes.size()];
    static const char* const names[] = {"boundary_curve", "segment_boundary", "branch", "end", "skeleton_curve",
                                        "joint", "no_skeleton", "region_fill", "manual", "global", "tangent",
                                        "stitch", "jump", "trim", "color_change", "satin", "lock", "", "px"};
    if (j.is_number() || j.is_boolean() || j.is_null()) {
        j = rng() % 8 ? edge_number(rng, j) : json(bool(rng() % 2));
    } else if (j.is_string()) {
        j = names[rng() % std::size(names)];
    } else if (j.is_array() && !j.empty()) {
        const size_t k = rng() % j.size();
        switch (rng() % 4) {
            case 0: j.erase(k); break;
            case 1: j.insert(j.begin() + std::ptrdiff_t(k), j[k]); break;
            case 2: j[k] = j[rng() % j.size()]; break;
            default: std::swap(j[k], j[rng() % j.size()]); break;
        }
    } else if (j.is_object() && !j.empty() && rng() % 4 == 0) {
        auto it = j.begin();
        std::advance(it, std::ptrdiff_t(rng() % j.size()));
        j.erase(it);
    }
}

}  // namespace

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned int seed) {
    std::minstd_rand rng(seed);
    if (rng() % 4 != 0) {
        json j = json::parse(data, data + size, nullptr, false);
        if (!j.is_discarded()) {
            for (unsigned n = 1 + rng() % 3; n > 0; --n) mutate(j, rng);
            const std::string text = j.dump();
            if (text.size() <= max_size) {
                std::memcpy(data, text.data(), text.size());
                return text.size();
            }
        }
    }
    return LLVMFuzzerMutate(data, size, max_size);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // Not JSON: read_design_file reports it as InputError before the reader.
    const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
    if (j.is_discarded()) return 0;
    Design d;
    if (!fuzz::accepted([&] { d = design_from_json(j); })) return 0;

    const StitchOptions stitch = fuzz::stitch_variant(fuzz::input_hash(data, size));
    const bool sewable = plausible(d);
    fuzz::check_design_outputs(d, stitch, sewable);
    if (!sewable) return 0;
    d.stitches = sew_design(d, stitch);
    fuzz::check_design_outputs(d, stitch);
    return 0;
}
