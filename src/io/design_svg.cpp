// Design SVG writer. Numbers go through svg_number (3 decimals, independent
// of the locale); the only text from outside, the source name, is escaped
// for XML and cleaned of bytes XML cannot hold.
#include "io/design_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "io/svg_writer.hpp"

namespace satinflow {

namespace {

// Light fills for the regions, indexed by region id, so that neighbouring
// regions (consecutive ids, mostly) differ.
constexpr std::array<std::string_view, 10> region_palette = {
    "#fde2e4", "#e2ece9", "#dfe7fd", "#fff1c1", "#e8dff5",
    "#d7f9f1", "#fce1c8", "#e4f1c5", "#f6dfeb", "#dbeef7",
};

constexpr std::string_view segment_boundary_colour = "#e00000";
constexpr std::string_view direction_line_colour = "#0050e0";

// One closed subpath per outline loop; evenodd makes the holes' loops holes.
void region_path(SvgWriter& w, int shape, const Region& r) {
    w << "<path id=\"region-" << shape << "-" << r.id << "\" fill=\""
      << region_palette[size_t(std::max(r.id, 0)) % region_palette.size()] << "\" d=\"";
    bool first_loop = true;
    for (const auto& loop : r.outline) {
        if (loop.empty()) continue;
        if (!first_loop) w << " ";
        first_loop = false;
        w << "M";
        w.point(loop[0]);
        for (size_t k = 1; k < loop.size(); ++k) {
            w << " L";
            w.point(loop[k]);
        }
        w << "Z";
    }
    w << "\"><title>region " << r.id << "</title></path>\n";
}

void straight_path(SvgWriter& w, std::string_view id_prefix, int shape, int id, std::string_view colour,
                   Vec2 a, Vec2 b, std::string_view title) {
    w << "<path id=\"" << id_prefix << shape << "-" << id << "\" stroke=\"" << colour << "\" d=\"M";
    w.point(a) << " L";
    w.point(b) << "\"><title>" << title << "</title></path>\n";
}

const char* line_kind_title(DirectionLineKind k) {
    switch (k) {
        case DirectionLineKind::skeleton_curve: return "at a skeleton curve";
        case DirectionLineKind::segment_boundary: return "at a segment boundary";
        case DirectionLineKind::joint: return "at a joint";
        case DirectionLineKind::no_skeleton: return "without skeleton";
        case DirectionLineKind::region_fill: return "filling a region";
        case DirectionLineKind::manual: return "placed by hand";
    }
    return "";
}

}  // namespace

std::string design_to_svg(const Design& d) {
    const int W = std::max(d.working_width, 1);
    const int H = std::max(d.working_height, 1);
    // Line widths grow with the picture so that large designs stay legible.
    const double stroke = std::max(0.6, std::hypot(double(W), double(H)) / 700.0);
    // Only a positive px_per_mm gives a physical size (a Design read from a
    // file always has one); otherwise the size is left in user units.
    const bool physical = std::isfinite(d.px_per_mm) && d.px_per_mm > 0;
    const std::string unit = physical ? "mm" : "";
    const double per = physical ? d.px_per_mm : 1.0;
    const std::string source = xml_text(d.source);

    SvgWriter w;
    w << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << W / per << unit
      << "\" height=\"" << H / per << unit << "\" viewBox=\"-0.5 -0.5 " << W << " " << H << "\">\n";
    w << "<title>satinflow design of " << source << "</title>\n";
    w << "<desc>source: " << source << "; working image " << W << " x " << H
      << " px; px_per_mm: " << (physical ? svg_number(d.px_per_mm) : std::string("unknown"))
      << " (working pixels per millimetre); size " << W / per << " x " << H / per
      << (physical ? " mm" : " px") << "</desc>\n";
    w << "<rect id=\"background\" x=\"-0.5\" y=\"-0.5\" width=\"" << W << "\" height=\"" << H
      << "\" fill=\"#ffffff\"/>\n";

    w << "<g id=\"regions\" fill-rule=\"evenodd\" stroke=\"none\">\n";
    for (const ShapeDesign& s : d.shapes)
        for (const Region& r : s.regions) region_path(w, s.index, r);
    w << "</g>\n";

    w << "<g id=\"boundary-curves\" fill=\"none\" stroke=\"#202020\" stroke-width=\"" << 0.8 * stroke
      << "\" stroke-linecap=\"round\">\n";
    for (const ShapeDesign& s : d.shapes)
        for (const DesignBoundaryCurve& bc : s.boundary_curves) {
            w << "<path id=\"bc-" << s.index << "-" << bc.id << "\" d=\"";
            w.cubic(bc.bezier);
            w << "\"/>\n";
        }
    w << "</g>\n";

    w << "<g id=\"skeleton-curves\" fill=\"none\" stroke=\"#909090\" stroke-width=\"" << 0.6 * stroke
      << "\" stroke-linecap=\"round\">\n";
    for (const ShapeDesign& s : d.shapes)
        for (const DesignSkeletonCurve& sc : s.skeleton_curves) {
            w << "<path id=\"sc-" << s.index << "-" << sc.id << "\" d=\"";
            w.cubic(sc.bezier);
            w << "\"/>\n";
        }
    w << "</g>\n";

    w << "<g id=\"branch-points\" fill=\"#404040\" stroke=\"none\">\n";
    for (const ShapeDesign& s : d.shapes)
        for (const DesignNode& n : s.nodes) {
            if (n.kind != NodeKind::branch) continue;
            w << "<circle id=\"bp-" << s.index << "-" << n.id << "\" cx=\"" << n.position.x << "\" cy=\""
              << n.position.y << "\" r=\"" << 1.5 * stroke << "\"/>\n";
        }
    w << "</g>\n";

    w << "<g id=\"segment-boundaries\" fill=\"none\" stroke-width=\"" << 1.5 * stroke
      << "\" stroke-linecap=\"round\">\n";
    for (const ShapeDesign& s : d.shapes)
        for (const SegmentBoundary& sb : s.segment_boundaries)
            straight_path(w, "sb-", s.index, sb.id, segment_boundary_colour, sb.a.pos, sb.b.pos,
                          "segment boundary " + std::to_string(sb.id));
    w << "</g>\n";

    w << "<g id=\"direction-lines\" fill=\"none\" stroke-width=\"" << 1.2 * stroke
      << "\" stroke-linecap=\"round\">\n";
    for (const ShapeDesign& s : d.shapes)
        for (const DirectionLine& dl : s.direction_lines)
            straight_path(w, "dl-", s.index, dl.id, direction_line_colour, dl.a.pos, dl.b.pos,
                          "direction line " + std::to_string(dl.id) + " " + line_kind_title(dl.kind));
    w << "</g>\n";

    w << "</svg>\n";
    return w.take();
}

}  // namespace satinflow
