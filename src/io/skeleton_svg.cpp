// SVG writer. Coordinates inside the drawing are working-image pixel
// coordinates with pixel centres at integers; one group translates them by
// half a pixel so that pixel (i, j) covers [i, i+1] x [j, j+1] of the
// viewBox "0 0 width height". Numbers go through std::to_chars, which does
// not depend on the locale.
#include "io/skeleton_svg.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "raster/runs.hpp"

namespace satinflow {

namespace {

// Twelve distinct colours for the boundary curves, indexed by curve ID so
// that consecutive curves along a contour differ.
constexpr std::array<std::string_view, 12> palette = {
    "#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4", "#42d4f4",
    "#f032e6", "#9a6324", "#800000", "#469990", "#808000", "#000075",
};

// The shape's pixels as horizontal runs, one subpath per run.
void shape_layer(SvgWriter& w, const ShapeSkeleton& s) {
    const Mask& m = s.mask;
    const size_t before = w.size();
    w << "<path id=\"shape-" << s.index << "\" d=\"";
    bool any = false;
    for (int y = 0; y < m.height; ++y) {
        const uint8_t* row = m.data.data() + size_t(y) * m.width;
        for (int x = next_pixel(row, 0, m.width, true); x < m.width; x = next_pixel(row, x, m.width, true)) {
            const int start = x;
            x = next_pixel(row, x, m.width, false);
            const int len = x - start;
            if (any) w << " ";
            any = true;
            w << "M" << double(s.origin.x + start) - 0.5 << " " << double(s.origin.y + y) - 0.5
              << "h" << len << "v1h" << -len << "z";
        }
    }
    if (!any) {
        w.truncate(before);
        return;
    }
    w << "\"/>\n";
}

void skeleton_pixels_layer(SvgWriter& w, const ShapeSkeleton& s) {
    if (s.skeleton_pixels.empty()) return;
    w << "<path id=\"sp-" << s.index << "\" d=\"";
    bool first = true;
    for (const Pixel& p : s.skeleton_pixels) {
        if (!first) w << " ";
        first = false;
        w << "M" << double(p.x) - 0.5 << " " << double(p.y) - 0.5 << "h1v1h-1z";
    }
    w << "\"/>\n";
}

void node_layer(SvgWriter& w, const ShapeSkeleton& s, NodeKind kind, double r) {
    for (const SkeletonNode& n : s.nodes) {
        if (n.kind != kind) continue;
        w << "<circle id=\"node-" << s.index << "-" << n.id << "\" cx=\"" << n.position.x
          << "\" cy=\"" << n.position.y << "\" r=\"" << r << "\"/>\n";
    }
}

}  // namespace

std::string skeleton_to_svg(const SkeletonResult& result) {
    const int W = std::max(result.working_width, 1);
    const int H = std::max(result.working_height, 1);
    // Line width grows with the picture so that large images stay legible.
    const double stroke = std::max(0.6, std::hypot(double(W), double(H)) / 700.0);
    const double knot_r = 0.8 * stroke;
    const double node_r = 2.5 * stroke;

    SvgWriter w;
    w << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << W
      << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H << "\">\n";
    w << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H
      << "\" fill=\"#ffffff\"/>\n";
    // Pixel centres at integer coordinates: shift by half a pixel.
    w << "<g transform=\"translate(0.5 0.5)\">\n";

    w << "<g id=\"shape\" fill=\"#d9d9d9\" stroke=\"none\">\n";
    for (const ShapeSkeleton& s : result.shapes) shape_layer(w, s);
    w << "</g>\n";

    w << "<g id=\"boundary-curves\" fill=\"none\" stroke-width=\"" << stroke
      << "\" stroke-linecap=\"round\">\n";
    for (const ShapeSkeleton& s : result.shapes) {
        for (const BoundaryCurve& bc : s.boundary_curves) {
            const size_t colour = size_t(std::max(bc.id, 0)) % palette.size();
            w << "<path id=\"bc-" << s.index << "-" << bc.id << "\" stroke=\""
              << palette[colour] << "\" d=\"";
            w.cubic(bc.bezier);
            w << "\"><title>boundary curve " << bc.id << "</title></path>\n";
        }
    }
    // Knots: where each boundary curve starts.
    w << "<g class=\"knots\" fill=\"#000000\" stroke=\"none\">\n";
    for (const ShapeSkeleton& s : result.shapes)
        for (const BoundaryCurve& bc : s.boundary_curves) {
            w << "<circle cx=\"" << bc.bezier.p[0].x << "\" cy=\"" << bc.bezier.p[0].y
              << "\" r=\"" << knot_r << "\"/>\n";
        }
    w << "</g>\n</g>\n";

    w << "<g id=\"skeleton-pixels\" fill=\"#4a90d9\" fill-opacity=\"0.6\" stroke=\"none\">\n";
    for (const ShapeSkeleton& s : result.shapes) skeleton_pixels_layer(w, s);
    w << "</g>\n";

    w << "<g id=\"skeleton-curves\" fill=\"none\" stroke=\"#000000\" stroke-width=\"" << stroke
      << "\" stroke-linecap=\"round\">\n";
    for (const ShapeSkeleton& s : result.shapes)
        for (const SkeletonCurve& sc : s.curves) {
            w << "<path id=\"sc-" << s.index << "-" << sc.id << "\" d=\"";
            w.cubic(sc.bezier);
            w << "\"><title>skeleton curve " << sc.id << "</title></path>\n";
        }
    w << "</g>\n";

    w << "<g id=\"end-points\" fill=\"#e00000\" stroke=\"none\">\n";
    for (const ShapeSkeleton& s : result.shapes) node_layer(w, s, NodeKind::end, node_r);
    w << "</g>\n";

    w << "<g id=\"branch-points\" fill=\"#00a000\" stroke=\"none\">\n";
    for (const ShapeSkeleton& s : result.shapes) node_layer(w, s, NodeKind::branch, node_r);
    w << "</g>\n";

    w << "</g>\n</svg>\n";
    return w.take();
}

}  // namespace satinflow
