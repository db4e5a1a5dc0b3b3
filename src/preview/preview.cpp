// Draws a stitch plan with Cairo into an ARGB32 image surface and encodes it
// as PNG in memory (surface_png.hpp).
#include "preview/preview.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

#include "color/lab.hpp"
#include "io/atomic_file.hpp"
#include "preview/clip_segment.hpp"
#include "preview/stitch_segments.hpp"
#include "preview/surface_png.hpp"
#include "satinflow/error.hpp"
#include "util/cairo_library.hpp"
#include "util/parallel.hpp"

namespace satinflow {

namespace {

struct Rgb {
    double r, g, b;
};

constexpr Rgb no_thread{0.25, 0.25, 0.25};
constexpr Rgb jump_colour{0.75, 0.15, 0.15};
constexpr Rgb needle_colour{0.1, 0.1, 0.1};
constexpr double needle_radius_mm = 0.05;  // at least a pixel

// The shading: a darker rim, the thread's colour, a lighter sheen along the
// middle where the round thread catches the light.
constexpr double rim_darken = 0.72;       // rim = colour * this
constexpr double body_width = 0.78;       // of the thread width
constexpr double sheen_width = 0.22;      // of the thread width
constexpr double sheen_lighten = 0.45;    // sheen = colour + (1 - colour) * this

Rgb thread_colour(const StitchPlan& plan, std::size_t block) {
    if (plan.threads.empty()) return no_thread;
    const Thread& t = plan.threads[std::min(block, plan.threads.size() - 1)];
    return {t.r / 255.0, t.g / 255.0, t.b / 255.0};
}

// White fabric, unless a thread would hardly show on it (a white or a very
// pale thread): then a dark grey one.
Rgb fabric_colour(const StitchPlan& plan) {
    for (const Thread& t : plan.threads)
        if (to_lab(Rgb8{t.r, t.g, t.b}).l > 90) return {0.23, 0.23, 0.25};
    return {1, 1, 1};
}

Rgb darker(Rgb c) { return {c.r * rim_darken, c.g * rim_darken, c.b * rim_darken}; }
Rgb lighter(Rgb c) {
    auto l = [](double v) { return v + (1.0 - v) * sheen_lighten; };
    return {l(c.r), l(c.g), l(c.b)};
}

struct SurfaceFree {
    void operator()(cairo_surface_t* s) const { cairo().cairo_surface_destroy(s); }
};
struct ContextFree {
    void operator()(cairo_t* c) const { cairo().cairo_destroy(c); }
};

void check(cairo_status_t status) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("preview: cairo: ") + cairo().cairo_status_to_string(status));
}

// Finite and near enough that differences of positions cannot overflow.
bool plausible(Vec2 p) { return std::abs(p.x) <= 1e9 && std::abs(p.y) <= 1e9; }

// Picture side in pixels for a frame side in mm; the tolerance keeps a frame
// of exactly n working pixels at n (mm = n / px_per_mm rounds either way).
double side_px(double mm, double px_per_mm) { return std::max(1.0, std::ceil(mm * px_per_mm - 1e-6)); }

void stroke_segment(cairo_t* cr, const StitchSegment& s, Rgb c, double width) {
    cairo().cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo().cairo_set_line_width(cr, width);
    cairo().cairo_move_to(cr, s.a.x, s.a.y);
    cairo().cairo_line_to(cr, s.b.x, s.b.y);
    cairo().cairo_stroke(cr);
}


}  // namespace

std::string preview_png(const StitchPlan& plan, const PreviewOptions& options) {
    const double ppm = options.px_per_mm, tw = options.thread_width_mm;
    if (!(std::isfinite(ppm) && ppm > 0 && ppm <= 1e6))
        throw InputError("preview: px_per_mm must be positive and at most 1e6");
    if (!(std::isfinite(tw) && tw > 0 && tw <= 100))
        throw InputError("preview: thread_width_mm must be positive and at most 100");
    if (!(std::isfinite(plan.width_mm) && std::isfinite(plan.height_mm) && plan.width_mm >= 0 &&
          plan.height_mm >= 0))
        throw InputError("preview: the plan's frame must be finite and not negative");
    for (const Stitch& s : plan.stitches)
        if (!plausible(s.at)) throw InputError("preview: a stitch position is not finite or beyond 1000 km");

    const double w = side_px(plan.width_mm, ppm), h = side_px(plan.height_mm, ppm);
    if (w * h > max_preview_pixels || w > 32767 || h > 32767)
        throw InputError("preview: a " + std::to_string(int64_t(std::min(w, 1e15))) + " x " +
                         std::to_string(int64_t(std::min(h, 1e15))) + " pixel picture is too large");

    std::unique_ptr<cairo_surface_t, SurfaceFree> surface(
        cairo().cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(w), int(h)));
    check(cairo().cairo_surface_status(surface.get()));
    {
        std::unique_ptr<cairo_t, ContextFree> context(cairo().cairo_create(surface.get()));
        check(cairo().cairo_status(context.get()));
        const Rgb fabric = fabric_colour(plan);
        cairo().cairo_set_source_rgb(context.get(), fabric.r, fabric.g, fabric.b);
        cairo().cairo_paint(context.get());
        check(cairo().cairo_status(context.get()));
    }
    cairo().cairo_surface_flush(surface.get());

    // Everything is cut to the picture plus a margin wider than a round cap,
    // so Cairo only sees coordinates near the picture (its fixed point is
    // small) and far-off thread costs nothing.
    const double margin = std::max(tw, needle_radius_mm) + 2.0 / ppm;
    Box view;
    view.add({-0.5 / ppm - margin, -0.5 / ppm - margin});
    view.add({(w - 0.5) / ppm + margin, (h - 0.5) / ppm + margin});

    // The picture is drawn in bands of rows, each by a context of its own
    // on the same pixels and clipped to its rows (so bands can be drawn at
    // once, on threads): every band sees the same shapes at the same
    // coordinates in the same order and keeps the pixels in its rows, which
    // are then what one context would have made of them. A segment whose
    // strokes cannot reach a band's rows is left out there.
    const int rows = int(h), columns = int(w);
    const int bands = std::clamp(options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency()), 1,
                                 std::max(1, rows / 64));
    unsigned char* pixels = cairo().cairo_image_surface_get_data(surface.get());
    const int stride = cairo().cairo_image_surface_get_stride(surface.get());
    const double reach_px = std::max(tw, needle_radius_mm) * ppm + 2.0;  // of a stroke from its line, in pixels
    parallel_for(size_t(bands), bands, [&](size_t band) {
        const int y0 = int(int64_t(rows) * int64_t(band) / bands), y1 = int(int64_t(rows) * int64_t(band + 1) / bands);
        std::unique_ptr<cairo_surface_t, SurfaceFree> part(
            cairo().cairo_image_surface_create_for_data(pixels, CAIRO_FORMAT_ARGB32, columns, rows, stride));
        check(cairo().cairo_surface_status(part.get()));
        std::unique_ptr<cairo_t, ContextFree> context(cairo().cairo_create(part.get()));
        cairo_t* cr = context.get();
        check(cairo().cairo_status(cr));
        cairo().cairo_rectangle(cr, 0, y0, columns, y1 - y0);
        cairo().cairo_clip(cr);
        // Whether a line between rows ya and yb (mm) can touch the band.
        auto reaches = [&](double ya, double yb) {
            const double lo = std::min(ya, yb) * ppm + 0.5 - reach_px, hi = std::max(ya, yb) * ppm + 0.5 + reach_px;
            return hi >= y0 && lo <= y1;
        };

        // Millimetres to Cairo's pixel space, whose pixel centres are at + 0.5.
        cairo().cairo_translate(cr, 0.5, 0.5);
        cairo().cairo_scale(cr, ppm, ppm);
        cairo().cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        cairo().cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

        // Each segment gets all three passes before the next, so later stitches
        // lie over earlier ones as on the fabric.
        for_each_stitch_segment(plan, [&](StitchSegment s) {
            if (!clip_segment(s.a, s.b, view) || !reaches(s.a.y, s.b.y)) return;
            const Rgb c = thread_colour(plan, s.thread);
            stroke_segment(cr, s, darker(c), tw);
            stroke_segment(cr, s, c, tw * body_width);
            stroke_segment(cr, s, lighter(c), tw * sheen_width);
        });

        // Overlays in pixel units, so they stay thin and legible at any scale.
        const double px = 1.0 / ppm;
        if (options.show_jumps) {
            const double dash[] = {4 * px, 3 * px};
            cairo().cairo_set_dash(cr, dash, 2, 0);
            cairo().cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
            cairo().cairo_set_line_width(cr, px);
            cairo().cairo_set_source_rgb(cr, jump_colour.r, jump_colour.g, jump_colour.b);
            // From the previous entry's point (trims and colour changes stand at
            // the needle's position); a plan's leading jump has nowhere to start.
            for (size_t i = 1; i < plan.stitches.size(); ++i) {
                Vec2 a = plan.stitches[i - 1].at, b = plan.stitches[i].at;
                if (plan.stitches[i].command != StitchCommand::jump || !clip_segment(a, b, view) || !reaches(a.y, b.y))
                    continue;
                cairo().cairo_move_to(cr, a.x, a.y);
                cairo().cairo_line_to(cr, b.x, b.y);
                cairo().cairo_stroke(cr);
            }
            cairo().cairo_set_dash(cr, nullptr, 0, 0);
        }
        if (options.show_needle_points) {
            const double r = std::max(px, needle_radius_mm);
            cairo().cairo_set_source_rgb(cr, needle_colour.r, needle_colour.g, needle_colour.b);
            for (const Stitch& s : plan.stitches) {
                if (s.command != StitchCommand::stitch || view.distance2(s.at) > 0 || !reaches(s.at.y, s.at.y))
                    continue;
                cairo().cairo_new_sub_path(cr);
                cairo().cairo_arc(cr, s.at.x, s.at.y, r, 0, 2 * std::numbers::pi);
                cairo().cairo_fill(cr);
            }
        }
        check(cairo().cairo_status(cr));
        cairo().cairo_surface_flush(part.get());
    });
    cairo().cairo_surface_mark_dirty(surface.get());  // drawn through the bands' surfaces

    return surface_png(surface.get());
}

void write_preview(const std::string& path, const StitchPlan& plan, const PreviewOptions& options) {
    write_file_atomic(path, preview_png(plan, options));
}

}  // namespace satinflow
