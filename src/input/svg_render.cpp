// SVG to an image through librsvg and Cairo: the document loaded from
// memory with no base file, its page worked out from width, height and
// viewBox, what is drawn on the page measured on coarse renderings, and the
// drawn part rendered at the asked resolution and un-premultiplied into
// 16-bit RGBA.
//
// The drawing is measured by rendering because librsvg's own geometry is
// not its extent: it leaves out markers and filters, takes in elements that
// draw nothing, and for a path without area (a straight line) takes in its
// user-space origin. Every rendering is clipped to the page, as librsvg
// clips some elements itself (those with opacity, for one) and not others.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "input/rsvg_library.hpp"
#include "satinflow/error.hpp"
#include "satinflow/svg.hpp"
#include "util/cairo_library.hpp"

namespace satinflow {
namespace {

constexpr double kMmPerCssPx = 25.4 / 96.0;
constexpr int kMargin = 4;  // transparent pixels round the drawn part
// Measuring renderings are at most this many pixels on a side; the last one
// has the drawing over at least half of it (unless a finer one would be no
// use), so the ink box is good to about 1/500 of its larger side.
constexpr double kMeasureSide = 1024;
constexpr int kMeasurePasses = 8;
// Cairo keeps device coordinates in 24.8 fixed point (about +-8.4 million
// pixels); the page and librsvg's geometry are kept within half of that.
constexpr double kMaxDeviceCoordinate = 4e6;
constexpr double kMaxSide = 32767;  // of a Cairo image surface
// librsvg draws filters, masks and groups with opacity on temporary
// surfaces as large as the whole page at the rendering's scale, whatever
// part of it is rendered: measuring renderings keep the page within this
// many pixels (and within max_pixels), and render_svg refuses a page over
// max_pixels at its resolution.
constexpr double kMeasurePagePixels = 16e6;

struct GObjectUnref {
    void operator()(void* object) const { rsvg_library().object_unref(object); }
};
struct GErrorFree {
    void operator()(GError* error) const { rsvg_library().error_free(error); }
};
struct SurfaceDestroy {
    void operator()(cairo_surface_t* surface) const { cairo().cairo_surface_destroy(surface); }
};
struct ContextDestroy {
    void operator()(cairo_t* cr) const { cairo().cairo_destroy(cr); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDestroy>;

// A box in document millimetres.
struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    double side() const { return std::max(width(), height()); }
    Box grown(double d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
    Box united(const Box& b) const {
        return {std::min(x0, b.x0), std::min(y0, b.y0), std::max(x1, b.x1), std::max(y1, b.y1)};
    }
    Box cut_to(const Box& b) const {
        return {std::max(x0, b.x0), std::max(y0, b.y0), std::min(x1, b.x1), std::min(y1, b.y1)};
    }
    // The farthest this box reaches from the point (x, y) along either axis.
    double reach_from(double x, double y) const {
        return std::max({std::abs(x0 - x), std::abs(x1 - x), std::abs(y0 - y), std::abs(y1 - y)});
    }
};

std::string number(double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.6g", v);
    return s;
}

std::string first_line(const char* message) {
    std::string s = message ? message : "";
    s = s.substr(0, s.find_first_of("\r\n"));
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    return s.empty() ? "unknown error" : s;
}

// Takes the error over and throws its first line.
[[noreturn]] void fail(const std::string& what, GError* error) {
    std::unique_ptr<GError, GErrorFree> owned(error);
    throw InputError("SVG: " + what + ": " + first_line(error ? error->message : nullptr));
}

void check(cairo_status_t status) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("SVG: cairo: ") + cairo().cairo_status_to_string(status));
}

void check_byte_count(uint64_t bytes, const SvgOptions& options) {
    if (bytes > options.max_bytes)
        throw InputError("SVG: " + std::to_string(bytes) + " bytes is over the limit of " +
                         std::to_string(options.max_bytes) + " bytes");
}

bool is_physical(RsvgUnit unit) {
    return unit == RSVG_UNIT_MM || unit == RSVG_UNIT_CM || unit == RSVG_UNIT_IN || unit == RSVG_UNIT_PT ||
           unit == RSVG_UNIT_PC;
}

// A width or height in CSS pixels. em and ex need the root's font size,
// which only librsvg resolves, and only when both width and height are given.
double css_px(const RsvgLength& length) {
    switch (length.unit) {
        case RSVG_UNIT_PX: return length.length;
        case RSVG_UNIT_IN: return length.length * 96.0;
        case RSVG_UNIT_CM: return length.length * 96.0 / 2.54;
        case RSVG_UNIT_MM: return length.length * 96.0 / 25.4;
        case RSVG_UNIT_PT: return length.length * 96.0 / 72.0;
        case RSVG_UNIT_PC: return length.length * 16.0;
        default:
            throw InputError("SVG: a width or height in em or ex needs the other one given too, not as a percentage");
    }
}

// A loaded document with its page (in info) and librsvg's geometry.
struct Document {
    std::unique_ptr<RsvgHandle, GObjectUnref> handle;
    SvgInfo info;
    // The page in CSS pixels, which librsvg lays the document out in: 100%
    // of it is the page's width or height.
    RsvgRectangle viewport{};
    Box page;
    std::optional<Box> geometry;  // librsvg's ink rectangle, when it has one
};

// The page in CSS pixels: both width and height given in units, or one of
// them with the viewBox's aspect ratio, or the viewBox alone. librsvg fits
// a document whose width or height is another percentage of the viewport
// into it scaled, so those are refused.
void lay_out_page(Document& doc) {
    gboolean has_viewbox = FALSE;
    RsvgLength width{}, height{};
    RsvgRectangle viewbox{};
    rsvg_library().handle_get_intrinsic_dimensions(doc.handle.get(), nullptr, &width, nullptr, &height, &has_viewbox, &viewbox);
    // A missing width or height is 100% (SVG 2's auto).
    for (const RsvgLength* length : {&width, &height})
        if (length->unit == RSVG_UNIT_PERCENT && length->length != 1.0)
            throw InputError("SVG: a width or height of " + number(length->length * 100) +
                             "% has no size outside a web page; give it in units or leave it out");
    const bool given_width = width.unit != RSVG_UNIT_PERCENT;
    const bool given_height = height.unit != RSVG_UNIT_PERCENT;
    const bool aspect = has_viewbox && viewbox.width > 0 && viewbox.height > 0;
    double w = 0, h = 0;
    if (given_width && given_height) {
        rsvg_library().handle_get_intrinsic_size_in_pixels(doc.handle.get(), &w, &h);
        doc.info.physical = is_physical(width.unit) && is_physical(height.unit);
    } else if (given_width && aspect) {
        w = css_px(width);
        h = w * viewbox.height / viewbox.width;
        doc.info.physical = is_physical(width.unit);
    } else if (given_height && aspect) {
        h = css_px(height);
        w = h * viewbox.width / viewbox.height;
        doc.info.physical = is_physical(height.unit);
    } else if (aspect) {
        w = viewbox.width;
        h = viewbox.height;
    } else {
        throw InputError("SVG: the document has no size (a width and height, or a viewBox)");
    }
    if (!(std::isfinite(w) && std::isfinite(h) && w > 0 && h > 0))
        throw InputError("SVG: the document's size is " + number(w) + " x " + number(h) + " px, not positive");
    doc.viewport = {0, 0, w, h};
    doc.info.width_mm = w * kMmPerCssPx;
    doc.info.height_mm = h * kMmPerCssPx;
    doc.page = {0, 0, doc.info.width_mm, doc.info.height_mm};
}

Document load(const std::string& bytes, const SvgOptions& options) {
    check_byte_count(bytes.size(), options);
    if (bytes.empty()) throw InputError("SVG: the document is empty");
    const RsvgLibrary& rsvg = rsvg_library();
    Document doc;
    std::unique_ptr<GInputStream, GObjectUnref> stream(
        rsvg.memory_input_stream_new_from_data(bytes.data(), gssize(bytes.size()), nullptr));
    GError* error = nullptr;
    // No base file: librsvg then resolves no reference but data: URLs.
    doc.handle.reset(
        rsvg.handle_new_from_stream_sync(stream.get(), nullptr, RSVG_HANDLE_FLAGS_NONE, nullptr, &error));
    if (!doc.handle) fail("cannot parse", error);
    rsvg.handle_set_dpi(doc.handle.get(), 96.0);
    lay_out_page(doc);
    RsvgRectangle ink{};
    if (!rsvg.handle_get_geometry_for_layer(doc.handle.get(), nullptr, &doc.viewport, &ink, nullptr, &error))
        fail("cannot lay out", error);
    const Box geometry{ink.x * kMmPerCssPx, ink.y * kMmPerCssPx, (ink.x + ink.width) * kMmPerCssPx,
                       (ink.y + ink.height) * kMmPerCssPx};
    if (!(std::isfinite(geometry.x0) && std::isfinite(geometry.y0) && std::isfinite(geometry.x1) &&
          std::isfinite(geometry.y1)))
        throw InputError("SVG: the drawing's coordinates are out of range");
    if (geometry.side() > 0) doc.geometry = geometry;
    return doc;
}

// The document rendered with document point (x0, y0) mm at pixel (0, 0)'s
// corner and `scale` pixels per mm, clipped to the page.
Surface render(const Document& doc, double x0, double y0, double scale, int width, int height) {
    Surface surface(cairo().cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
    check(cairo().cairo_surface_status(surface.get()));
    std::unique_ptr<cairo_t, ContextDestroy> context(cairo().cairo_create(surface.get()));
    cairo_t* cr = context.get();
    check(cairo().cairo_status(cr));
    cairo().cairo_scale(cr, scale, scale);
    cairo().cairo_translate(cr, -x0, -y0);
    cairo().cairo_rectangle(cr, doc.page.x0, doc.page.y0, doc.page.width(), doc.page.height());
    cairo().cairo_clip(cr);
    cairo().cairo_scale(cr, kMmPerCssPx, kMmPerCssPx);  // librsvg draws in CSS pixels
    GError* error = nullptr;
    if (!rsvg_library().handle_render_document(doc.handle.get(), cr, &doc.viewport, &error))
        fail("cannot render", error);
    cairo().cairo_surface_flush(surface.get());
    return surface;
}

// The pixels of a rendering with any coverage (inclusive bounds).
struct Covered {
    bool any = false;
    bool left = false, top = false, right = false, bottom = false;  // on the outermost column or row there
    int i0 = 0, j0 = 0, i1 = -1, j1 = -1;
};

Covered covered(cairo_surface_t* surface) {
    const int width = cairo().cairo_image_surface_get_width(surface), height = cairo().cairo_image_surface_get_height(surface);
    const int stride = cairo().cairo_image_surface_get_stride(surface);
    const unsigned char* data = cairo().cairo_image_surface_get_data(surface);
    Covered c;
    c.i0 = width;
    c.j0 = height;
    for (int j = 0; j < height; ++j) {
        const auto* row = reinterpret_cast<const uint32_t*>(data + ptrdiff_t(j) * stride);
        int first = 0, last = width - 1;
        while (first < width && !(row[first] >> 24)) ++first;
        if (first == width) continue;
        while (!(row[last] >> 24)) --last;
        c.i0 = std::min(c.i0, first), c.i1 = std::max(c.i1, last);
        c.j0 = std::min(c.j0, j), c.j1 = j;
    }
    c.any = c.i1 >= 0;
    c.left = c.any && c.i0 == 0;
    c.top = c.any && c.j0 == 0;
    c.right = c.any && c.i1 == width - 1;
    c.bottom = c.any && c.j1 == height - 1;
    return c;
}

// The covered pixels' box in pixels, each edge moved in by the uncovered
// share of the most covered pixel along it: exact for the straight edges of
// opaque fills along the axes, within a pixel otherwise.
Box pixel_box(cairo_surface_t* surface, const Covered& c) {
    const int stride = cairo().cairo_image_surface_get_stride(surface);
    const unsigned char* data = cairo().cairo_image_surface_get_data(surface);
    const auto alpha = [&](int i, int j) {
        return (reinterpret_cast<const uint32_t*>(data + ptrdiff_t(j) * stride)[i] >> 24) / 255.0;
    };
    double left = 0, right = 0, top = 0, bottom = 0;
    for (int j = c.j0; j <= c.j1; ++j) left = std::max(left, alpha(c.i0, j)), right = std::max(right, alpha(c.i1, j));
    for (int i = c.i0; i <= c.i1; ++i) top = std::max(top, alpha(i, c.j0)), bottom = std::max(bottom, alpha(i, c.j1));
    Box b{double(c.i0), double(c.j0), c.i1 + 1.0, c.j1 + 1.0};
    if (c.i1 > c.i0) b.x0 += 1 - left, b.x1 -= 1 - right;
    if (c.j1 > c.j0) b.y0 += 1 - top, b.y1 -= 1 - bottom;
    return b;
}

// What is drawn, and the size of a pixel of the rendering that found it.
struct Ink {
    Box box;
    double pixel_mm = 0;
};

// Renders librsvg's geometry with room round it, at most `max_scale`
// pixels per mm, then again over what was covered until the drawing spans
// half the rendering; a drawing that reaches the rendering's border inside
// the page is looked for again over a region three times as large.
std::optional<Ink> measure_ink(const Document& doc, double max_scale, double max_page_pixels) {
    if (!doc.geometry) return std::nullopt;
    max_scale = std::min(max_scale, std::sqrt(max_page_pixels / (doc.page.width() * doc.page.height())));
    const Box known = doc.page.united(*doc.geometry);
    Box region = doc.geometry->grown(doc.geometry->side() / 4).cut_to(doc.page);
    std::optional<Ink> found;
    for (int pass = 0; pass < kMeasurePasses; ++pass) {
        if (!(region.width() > 0 && region.height() > 0)) return found;
        const double fit = kMeasureSide / region.side();
        const double scale =
            std::min({fit, max_scale, kMaxDeviceCoordinate / known.united(region).reach_from(region.x0, region.y0)});
        const int width = int(std::clamp(std::ceil(region.width() * scale), 1.0, kMeasureSide));
        const int height = int(std::clamp(std::ceil(region.height() * scale), 1.0, kMeasureSide));
        const Surface surface = render(doc, region.x0, region.y0, scale, width, height);
        const Covered c = covered(surface.get());
        if (!c.any) return found;
        const Box px = pixel_box(surface.get(), c);
        found = Ink{{region.x0 + px.x0 / scale, region.y0 + px.y0 / scale, region.x0 + px.x1 / scale,
                     region.y0 + px.y1 / scale},
                    1 / scale};
        if ((c.left && region.x0 > doc.page.x0) || (c.top && region.y0 > doc.page.y0) ||
            (c.right && region.x1 < doc.page.x1) || (c.bottom && region.y1 < doc.page.y1)) {
            region = region.grown(region.side()).cut_to(doc.page);
            continue;
        }
        if (found->box.side() * scale >= kMeasureSide / 2 || scale < fit) return found;
        region = found->box.grown(1 / scale).cut_to(doc.page);
    }
    return found;
}

SvgInfo info_of(const Document& doc, const std::optional<Box>& ink) {
    SvgInfo info = doc.info;
    if (ink) {
        info.ink_x_mm = ink->x0;
        info.ink_y_mm = ink->y0;
        info.ink_width_mm = ink->width();
        info.ink_height_mm = ink->height();
        info.empty = false;
    }
    return info;
}

std::string pixel_count(double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.0f", v);
    return s;
}

}  // namespace

SvgInfo svg_info(const std::string& bytes, const SvgOptions& options) {
    const Document doc = load(bytes, options);
    const std::optional<Ink> ink = measure_ink(doc, std::numeric_limits<double>::infinity(),
                                               std::min(kMeasurePagePixels, double(options.max_pixels)));
    return info_of(doc, ink ? std::optional<Box>(ink->box) : std::nullopt);
}

RenderedSvg render_svg(const std::string& bytes, double px_per_mm, const SvgOptions& options) {
    if (!(std::isfinite(px_per_mm) && px_per_mm > 0))
        throw InputError("SVG: pixels per mm must be positive and finite, not " + number(px_per_mm));
    const Document doc = load(bytes, options);
    const double page_width = doc.page.width() * px_per_mm, page_height = doc.page.height() * px_per_mm;
    if (std::max(page_width, page_height) > kMaxDeviceCoordinate)
        throw InputError("SVG: the page reaches over " + number(doc.page.side()) + " mm, too far to render at " +
                         number(px_per_mm) + " px/mm");
    if (page_width * page_height > double(options.max_pixels))
        throw InputError("SVG: the page is " + pixel_count(page_width) + " x " +
                         pixel_count(page_height) + " pixels at " + number(px_per_mm) +
                         " px/mm, over the limit of " + std::to_string(options.max_pixels) +
                         " (--max-pixels); fit the page to the drawing or lower the resolution");
    // Measured no finer than the raster, which is cut to what it covers.
    const std::optional<Ink> ink = measure_ink(doc, px_per_mm, double(options.max_pixels));
    if (!ink) throw InputError("SVG: nothing is drawn");
    RenderedSvg out;
    out.px_per_mm = px_per_mm;

    // The window: the ink box with a measuring pixel round it, out to whole
    // pixels, and the margin.
    const Box b = ink->box.grown(ink->pixel_mm);
    const double x0 = std::floor(b.x0 * px_per_mm) - kMargin, y0 = std::floor(b.y0 * px_per_mm) - kMargin;
    const double width = std::ceil(b.x1 * px_per_mm) + kMargin - x0;
    const double height = std::ceil(b.y1 * px_per_mm) + kMargin - y0;
    const Box window{x0 / px_per_mm, y0 / px_per_mm, (x0 + width) / px_per_mm, (y0 + height) / px_per_mm};
    const double reach = doc.page.united(*doc.geometry).united(window).reach_from(window.x0, window.y0);
    if (!std::isfinite(width * height) || reach * px_per_mm > kMaxDeviceCoordinate)
        throw InputError("SVG: the document reaches over " + number(reach) + " mm, too far to render at " +
                         number(px_per_mm) + " px/mm");
    const std::string size = pixel_count(width) + " x " + pixel_count(height) + " pixels";
    if (width * height > double(options.max_pixels))
        throw InputError("SVG: rendering of " + size + " is over the limit of " +
                         std::to_string(options.max_pixels) + " (--max-pixels)");
    if (width > kMaxSide || height > kMaxSide)
        throw InputError("SVG: rendering of " + size + " is over Cairo's limit of 32767 pixels on a side");

    const Surface surface = render(doc, window.x0, window.y0, px_per_mm, int(width), int(height));
    const Covered c = covered(surface.get());
    if (!c.any) throw InputError("SVG: nothing is drawn at " + number(px_per_mm) + " px/mm");
    const Box drawn = pixel_box(surface.get(), c);
    out.info = info_of(doc, Box{window.x0 + drawn.x0 / px_per_mm, window.y0 + drawn.y0 / px_per_mm,
                                window.x0 + drawn.x1 / px_per_mm, window.y0 + drawn.y1 / px_per_mm});
    out.origin_x_mm = (x0 + c.i0 - kMargin) / px_per_mm;
    out.origin_y_mm = (y0 + c.j0 - kMargin) / px_per_mm;

    // The covered pixels and the margin, un-premultiplied.
    Image& img = out.image;
    img.width = c.i1 - c.i0 + 1 + 2 * kMargin;
    img.height = c.j1 - c.j0 + 1 + 2 * kMargin;
    img.channels = 4;
    img.samples.assign(size_t(img.width) * img.height * 4, 0);
    const int stride = cairo().cairo_image_surface_get_stride(surface.get());
    const unsigned char* data = cairo().cairo_image_surface_get_data(surface.get());
    for (int y = 0; y < img.height; ++y) {
        const int j = c.j0 - kMargin + y;
        if (j < 0 || j >= int(height)) continue;
        const auto* row = reinterpret_cast<const uint32_t*>(data + ptrdiff_t(j) * stride);
        for (int x = 0; x < img.width; ++x) {
            const int i = c.i0 - kMargin + x;
            if (i < 0 || i >= int(width)) continue;
            const uint32_t argb = row[i], a = argb >> 24;
            if (a == 0) continue;
            const auto straight = [a](uint32_t premultiplied) {
                return uint16_t(std::min<uint32_t>(65535, (premultiplied * 65535 + a / 2) / a));
            };
            uint16_t* sample = img.samples.data() + (size_t(y) * img.width + x) * 4;
            sample[0] = straight((argb >> 16) & 0xff);
            sample[1] = straight((argb >> 8) & 0xff);
            sample[2] = straight(argb & 0xff);
            sample[3] = uint16_t(a * 257);
        }
    }
    return out;
}

std::string read_svg_file(const std::string& path, const SvgOptions& options) {
    struct FileCloser {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };
    errno = 0;
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        const int err = errno;
        if (err == ENOENT) throw InputError("SVG: file not found: " + path);
        throw InputError("SVG: cannot open " + path + ": " + std::strerror(err ? err : EIO));
    }
    // A regular file's size is known up front; reading is bounded anyway, so
    // the limit holds for pipes and files that grow.
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) {
        const uintmax_t size = std::filesystem::file_size(path, ec);
        if (!ec) check_byte_count(size, options);
    }
    std::string bytes;
    constexpr size_t kChunk = size_t(1) << 20;
    for (;;) {
        const size_t old_size = bytes.size();
        bytes.resize(old_size + kChunk);
        const size_t got = std::fread(bytes.data() + old_size, 1, kChunk, file.get());
        bytes.resize(old_size + got);
        check_byte_count(bytes.size(), options);
        if (got < kChunk) {
            if (std::ferror(file.get())) {
                const int err = errno;
                throw InputError("SVG: cannot read " + path + ": " + std::strerror(err ? err : EIO));
            }
            break;
        }
    }
    return bytes;
}

RenderedSvg render_svg_file(const std::string& path, double px_per_mm, const SvgOptions& options) {
    return render_svg(read_svg_file(path, options), px_per_mm, options);
}

}  // namespace satinflow
