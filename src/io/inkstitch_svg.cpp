#include "io/inkstitch_svg.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "io/svg_writer.hpp"
#include "stitch/column.hpp"
#include "stitch/fill.hpp"

namespace satinflow {
namespace {

std::string hex_colour(const Thread& t) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", t.r, t.g, t.b);
    return buf;
}

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0 ? v / n : Vec2{0, 0};
}

void polyline(SvgWriter& w, const std::vector<Vec2>& pts, double ppm) {
    for (size_t i = 0; i < pts.size(); ++i) {
        w << (i == 0 ? "M " : " L ");
        w.point(pts[i] / ppm);
    }
}

// The satin column's rails (concatenated section pieces) and its rungs: one
// where two sections meet, extended a little past both rails, leaving out
// rungs of zero length (a cap's point); a third is added when there would
// be exactly two.
void satin_path(SvgWriter& w, const Column& c, double ppm) {
    std::vector<Vec2> a, b;
    std::vector<std::pair<Vec2, Vec2>> rungs;
    for (size_t i = 0; i < c.sections.size(); ++i) {
        const auto& s = c.sections[i];
        a.insert(a.end(), s.rail_a.begin() + (a.empty() ? 0 : 1), s.rail_a.end());
        b.insert(b.end(), s.rail_b.begin() + (b.empty() ? 0 : 1), s.rail_b.end());
        if (distance(s.rail_a.front(), s.rail_b.front()) > 1.0) rungs.push_back({s.rail_a.front(), s.rail_b.front()});
    }
    if (!c.sections.empty() && !c.ring) {
        const auto& s = c.sections.back();
        if (distance(s.rail_a.back(), s.rail_b.back()) > 1.0) rungs.push_back({s.rail_a.back(), s.rail_b.back()});
    }
    if (rungs.size() == 2) {
        const auto& s = c.sections[c.sections.size() / 2];
        rungs.push_back({s.rail_a[s.rail_a.size() / 2], s.rail_b[s.rail_b.size() / 2]});
    }
    polyline(w, a, ppm);
    w << " ";
    polyline(w, b, ppm);
    const double extend = 0.3 * ppm;
    for (auto [p, q] : rungs) {
        const Vec2 d = unit(q - p);
        w << " ";
        polyline(w, {p - d * extend, q + d * extend}, ppm);
    }
}

}  // namespace

std::string inkstitch_svg(const Design& d, const StitchOptions& o) {
    const double ppm = d.px_per_mm;
    const double wmm = d.working_width / ppm, hmm = d.working_height / ppm;
    SvgWriter w;
    w << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
         "xmlns:inkstitch=\"http://inkstitch.org/namespace\" width=\""
      << wmm << "mm\" height=\"" << hmm << "mm\" viewBox=\"0 0 " << wmm << " " << hmm << "\">\n"
      << "<metadata><inkstitch:inkstitch_svg_version>4</inkstitch:inkstitch_svg_version></metadata>\n"
      << "<title>" << xml_text(d.source) << " (" << ppm << " px/mm)</title>\n";
    // Ink/Stitch sews in document order and changes thread where the colour
    // changes: shapes come layer by layer.
    for (const auto& s : d.shapes) {
        const bool layered = s.layer >= 0 && s.layer < int(d.layers.size());
        const std::string colour = hex_colour(layered ? d.layers[s.layer].thread : o.thread);
        w << "<g inkscape:groupmode=\"layer\" inkscape:label=\"shape " << s.index << "\" id=\"shape-" << s.index << "\">\n";
        for (const auto& r : s.regions) {
            const std::optional<Column> col = build_column(s, r);
            const bool satin = col && col->width_px >= o.min_satin_width_mm * ppm &&
                               (col->width_px <= o.max_satin_width_mm * ppm || o.wide == WideRegion::split_satin);
            w << "<path id=\"region-" << s.index << "-" << r.id << "\" ";
            if (satin) {
                w << "style=\"fill:none;stroke:" << colour << ";stroke-width:0.1\" inkstitch:satin_column=\"true\" "
                  << "inkstitch:zigzag_spacing_mm=\"" << o.zigzag_spacing_mm << "\" inkstitch:pull_compensation_mm=\""
                  << o.pull_compensation_mm << "\" inkstitch:short_stitch_distance_mm=\"" << o.short_stitch_distance_mm
                  << "\" inkstitch:short_stitch_inset=\"" << 100 * o.short_stitch_inset << "\" ";
                const double width_mm = col->width_px / ppm;
                const bool centre = width_mm < o.center_walk_below_mm, zz = width_mm >= o.zigzag_underlay_above_mm;
                w << "inkstitch:center_walk_underlay=\"" << (centre ? "true" : "false") << "\" inkstitch:contour_underlay=\""
                  << (centre ? "false" : "true") << "\" inkstitch:zigzag_underlay=\"" << (zz ? "true" : "false") << "\" d=\"";
                satin_path(w, *col, ppm);
            } else {
                const Vec2 dir = region_direction(s, r);
                // Ink/Stitch measures the angle counter-clockwise on screen (y up).
                const double angle = std::atan2(-dir.y, dir.x) * 180 / std::numbers::pi;
                w << "style=\"fill:" << colour << ";stroke:none\" inkstitch:fill_method=\"tatami_fill\" inkstitch:angle=\""
                  << angle << "\" inkstitch:row_spacing_mm=\"" << o.fill_row_spacing_mm
                  << "\" inkstitch:max_stitch_length_mm=\"" << o.fill_stitch_mm << "\" inkstitch:fill_underlay=\"true\" d=\"";
                for (const auto& loop : r.outline) {
                    polyline(w, loop, ppm);
                    w << " Z ";
                }
            }
            w << "\"/>\n";
        }
        w << "</g>\n";
    }
    w << "</svg>\n";
    return w.take();
}

}  // namespace satinflow
