// The option table: each name with its range and where it goes.
#include "request_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "api_error.hpp"

namespace satinflow::server {
namespace {

// One value as given: a form field's text, or a JSON member.
struct Value {
    std::string_view name;
    std::string_view text;
    const nlohmann::json* json = nullptr;
};

[[noreturn]] void bad(const Value& v, const std::string& what) {
    throw ApiError(400, "option " + std::string(v.name) + ": " + what);
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
    return s;
}

std::string shown(std::string_view s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
    return s.size() > 40 ? out + "..." : out;
}

// "s", shown; built by appending (GCC 12 warns wrongly on `"\"" + s`).
std::string in_quotes(std::string_view s) {
    std::string out = "\"";
    out += shown(s);
    out += '"';
    return out;
}

std::string text_of(const Value& v) {
    if (!v.json) return std::string(v.text);
    if (v.json->is_string()) return v.json->get<std::string>();
    bad(v, "expected a string");
}

double number(const Value& v, double lo, double hi) {
    double x = 0;
    if (v.json && v.json->is_number()) {
        x = v.json->get<double>();
    } else {
        if (v.json && !v.json->is_string()) bad(v, "expected a number");
        const std::string s = text_of(v);
        const std::string_view t = trimmed(s);
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
        if (t.empty() || ec != std::errc() || end != t.data() + t.size())
            bad(v, in_quotes(t) + " is not a number");
    }
    if (!std::isfinite(x) || x < lo || x > hi) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%g is not in [%g, %g]", x, lo, hi);
        bad(v, buf);
    }
    return x;
}

int whole(const Value& v, int lo, int hi) {
    const double x = number(v, lo, hi);
    if (x != std::floor(x)) bad(v, "expected a whole number");
    return int(x);
}

bool flag(const Value& v) {
    if (v.json && v.json->is_boolean()) return v.json->get<bool>();
    if (v.json && !v.json->is_string()) bad(v, "expected true or false");
    const std::string s = text_of(v);
    const std::string_view t = trimmed(s);
    if (t == "true" || t == "1" || t == "on") return true;
    if (t == "false" || t == "0" || t == "off") return false;
    bad(v, in_quotes(t) + " is not true or false");
}

std::string choice(const Value& v, std::initializer_list<std::string_view> choices) {
    const std::string s = text_of(v);
    std::string list;
    for (std::string_view c : choices) {
        if (s == c) return s;
        list += (list.empty() ? "" : ", ") + std::string(c);
    }
    bad(v, in_quotes(s) + " is not one of " + list);
}

// A string of the given characters, 1 to `max` of them.
std::string word(const Value& v, size_t max, bool spaces, const char* what) {
    const std::string s = text_of(v);
    bool ok = !s.empty() && s.size() <= max;
    for (char c : s)
        ok = ok && ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || (spaces && c == ' '));
    if (!ok) bad(v, what);
    return s;
}

using Setter = void (*)(RequestOptions&, const Value&);

enum class Scope {
    any,        // digitize (image or lettering)
    lettering,  // lettering only
    sewing,     // digitize, and re-sewing a kept design
};

struct Entry {
    const char* name;
    Setter set;
    Scope scope = Scope::any;
};

constexpr Scope sewing = Scope::sewing;

const Entry table[] = {
    // What the size is.
    {"width_mm", [](RequestOptions& o, const Value& v) { o.digitize.width_mm = number(v, 1, 10000); }},
    {"height_mm", [](RequestOptions& o, const Value& v) { o.digitize.height_mm = number(v, 1, 10000); }},
    {"dpi", [](RequestOptions& o, const Value& v) { o.digitize.dpi = number(v, 1, 100000); }},
    {"px_per_mm",
     [](RequestOptions& o, const Value& v) {
         o.digitize.px_per_mm = number(v, 0.01, 10000);
         o.px_per_mm_given = true;
     }},
    // Colours.
    {"colors", [](RequestOptions& o, const Value& v) { o.digitize.colors.colors = whole(v, 0, 256); }},
    {"color_tolerance", [](RequestOptions& o, const Value& v) { o.digitize.colors.tolerance = number(v, 1, 100); }},
    {"min_area", [](RequestOptions& o, const Value& v) { o.digitize.colors.min_area_mm2 = number(v, 0, 1e6); }},
    // The skeleton.
    {"T", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.skeleton.T = number(v, 0.1, 1000); }},
    {"s", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.skeleton.s = number(v, 0, 100); }},
    {"linear", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.skeleton.linear = flag(v); }},
    {"scale", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.scale = number(v, 0.01, 64); }},
    {"invert", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.foreground.invert = flag(v); }},
    {"threshold", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.foreground.threshold = number(v, 0, 1); }},
    // The design.
    {"continuity",
     [](RequestOptions& o, const Value& v) {
         o.digitize.design.continuity =
             choice(v, {"global", "tangent"}) == "tangent" ? ContinuityRule::tangent : ContinuityRule::global;
     }},
    {"square_end_s", [](RequestOptions& o, const Value& v) { o.digitize.pipeline.skeleton.square_end_s = number(v, 0, 100); }},
    {"long_curve", [](RequestOptions& o, const Value& v) { o.digitize.design.long_curve_px = number(v, 0, 1e6); }},
    {"long_cut_curve", [](RequestOptions& o, const Value& v) { o.digitize.design.long_cut_curve_px = number(v, 0, 1e6); }},
    {"joint_angle", [](RequestOptions& o, const Value& v) { o.digitize.design.joint_angle_deg = number(v, 0, 180); }},
    // The stitches.
    {"zigzag_spacing", [](RequestOptions& o, const Value& v) { o.stitch.zigzag_spacing_mm = number(v, 0.1, 5); }, sewing},
    {"pull_compensation", [](RequestOptions& o, const Value& v) { o.stitch.pull_compensation_mm = number(v, 0, 2); }, sewing},
    {"short_stitch_distance", [](RequestOptions& o, const Value& v) { o.stitch.short_stitch_distance_mm = number(v, 0, 5); }, sewing},
    {"short_stitch_inset", [](RequestOptions& o, const Value& v) { o.stitch.short_stitch_inset = number(v, 0, 0.5); }, sewing},
    {"underlay",
     [](RequestOptions& o, const Value& v) {
         const std::string u = choice(v, {"auto", "none", "center", "edge", "edge-zigzag"});
         o.stitch.underlay = u == "none"          ? UnderlayChoice::none
                             : u == "center"      ? UnderlayChoice::center_walk
                             : u == "edge"        ? UnderlayChoice::edge_walk
                             : u == "edge-zigzag" ? UnderlayChoice::edge_zigzag
                                                  : UnderlayChoice::automatic;
     }, sewing},
    {"max_satin_width", [](RequestOptions& o, const Value& v) { o.stitch.max_satin_width_mm = number(v, 1, 50); }, sewing},
    {"wide",
     [](RequestOptions& o, const Value& v) {
         o.stitch.wide = choice(v, {"split", "fill"}) == "fill" ? WideRegion::tatami_fill : WideRegion::split_satin;
     }, sewing},
    // The preview.
    {"preview_px_per_mm", [](RequestOptions& o, const Value& v) { o.preview.px_per_mm = number(v, 0.5, 100); }, sewing},
    {"preview_jumps", [](RequestOptions& o, const Value& v) { o.preview.show_jumps = flag(v); }, sewing},
    {"preview_needle_points", [](RequestOptions& o, const Value& v) { o.preview.show_needle_points = flag(v); }, sewing},
    // Names.
    {"name",
     [](RequestOptions& o, const Value& v) {
         o.name = word(v, 32, false, "1 to 32 letters, digits, '-' or '_'");
     }, sewing},
    {"font",
     [](RequestOptions& o, const Value& v) {
         o.font = word(v, 100, true, "an installed font family: 1 to 100 letters, digits, spaces, '-' or '_'");
     },
     Scope::lettering},
};

// `request`: any for an image, lettering for text, sewing for re-sewing.
void set(RequestOptions& o, const Value& v, Scope request) {
    std::string key(v.name);
    for (char& c : key)
        if (c == '-') c = '_';
    for (const Entry& e : table) {
        if (key != e.name) continue;
        if (request == Scope::sewing && e.scope != Scope::sewing)
            bad(v, "not a stitch or preview option: it changes the design (digitize again)");
        if (e.scope == Scope::lettering && request != Scope::lettering)
            bad(v, "only for lettering (a JSON request with \"text\")");
        e.set(o, v);
        return;
    }
    throw ApiError(400, "unknown option " + in_quotes(v.name) + " (see docs/server-api.md)");
}

}  // namespace

void set_option(RequestOptions& options, std::string_view name, std::string_view value, bool lettering) {
    set(options, Value{name, value, nullptr}, lettering ? Scope::lettering : Scope::any);
}

void set_option(RequestOptions& options, std::string_view name, const nlohmann::json& value, bool lettering) {
    set(options, Value{name, {}, &value}, lettering ? Scope::lettering : Scope::any);
}

void set_sewing_option(RequestOptions& options, std::string_view name, const nlohmann::json& value) {
    set(options, Value{name, {}, &value}, Scope::sewing);
}

std::vector<std::string> option_names() {
    std::vector<std::string> names;
    for (const Entry& e : table) names.push_back(e.name);
    return names;
}

nlohmann::json parse_json_request(std::string_view body) {
    try {
        return nlohmann::json::parse(body);
    } catch (const nlohmann::json::exception& e) {
        throw ApiError(400, std::string("malformed JSON: ") + e.what());
    }
}

}  // namespace satinflow::server
