// SVG input: renderings checked against the geometry each document draws
// (sizes and units, transforms, styles, strokes, transparency), the ink box,
// sniffing, bad input, and that nothing outside the document is read.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include "satinflow/error.hpp"
#include "satinflow/svg.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

// A document: the root's attributes and its content.
std::string svg(const std::string& attributes, const std::string& content) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" " + attributes +
           ">" + content + "</svg>";
}

// The usual page: 40 x 30 mm, one user unit a millimetre.
std::string page_mm(const std::string& content) {
    return svg("width=\"40mm\" height=\"30mm\" viewBox=\"0 0 40 30\"", content);
}

// Pixels more than half covered, and their box in document mm.
struct Covered {
    int count = 0;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Covered covered(const RenderedSvg& r) {
    Covered c;
    for (int y = 0; y < r.image.height; ++y)
        for (int x = 0; x < r.image.width; ++x)
            if (r.image.pixel(x, y)[3] > 32767) {
                ++c.count;
                c.x0 = std::min(c.x0, r.origin_x_mm + x / r.px_per_mm);
                c.y0 = std::min(c.y0, r.origin_y_mm + y / r.px_per_mm);
                c.x1 = std::max(c.x1, r.origin_x_mm + (x + 1) / r.px_per_mm);
                c.y1 = std::max(c.y1, r.origin_y_mm + (y + 1) / r.px_per_mm);
            }
    return c;
}

// The pixel over a document point (mm); transparent black off the raster.
struct Rgba {
    int r = 0, g = 0, b = 0, a = 0;
};

Rgba at(const RenderedSvg& r, double x_mm, double y_mm) {
    const int x = int(std::floor((x_mm - r.origin_x_mm) * r.px_per_mm));
    const int y = int(std::floor((y_mm - r.origin_y_mm) * r.px_per_mm));
    if (x < 0 || y < 0 || x >= r.image.width || y >= r.image.height) return {};
    const uint16_t* p = r.image.pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
}

void expect_colour(const RenderedSvg& r, double x_mm, double y_mm, int red, int green, int blue) {
    const Rgba p = at(r, x_mm, y_mm);
    EXPECT_EQ(p.a, 65535) << "at " << x_mm << ", " << y_mm;
    EXPECT_NEAR(p.r, red, 300) << "at " << x_mm << ", " << y_mm;
    EXPECT_NEAR(p.g, green, 300) << "at " << x_mm << ", " << y_mm;
    EXPECT_NEAR(p.b, blue, 300) << "at " << x_mm << ", " << y_mm;
}

void expect_box(const Covered& c, double x0, double y0, double x1, double y1, double tolerance) {
    EXPECT_NEAR(c.x0, x0, tolerance);
    EXPECT_NEAR(c.y0, y0, tolerance);
    EXPECT_NEAR(c.x1, x1, tolerance);
    EXPECT_NEAR(c.y1, y1, tolerance);
}

void expect_ink(const SvgInfo& info, double x0, double y0, double x1, double y1, double tolerance) {
    EXPECT_FALSE(info.empty);
    EXPECT_NEAR(info.ink_x_mm, x0, tolerance);
    EXPECT_NEAR(info.ink_y_mm, y0, tolerance);
    EXPECT_NEAR(info.ink_x_mm + info.ink_width_mm, x1, tolerance);
    EXPECT_NEAR(info.ink_y_mm + info.ink_height_mm, y1, tolerance);
}

// The message of the InputError `f` throws, checked to be one line.
std::string input_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(message.rfind("SVG: ", 0), 0u) << message;
        return message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no error";
    return {};
}

class SvgFiles : public test::ScratchFolderTest {};

// An opaque red PNG, `side` pixels square.
std::string red_png(int side) {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, side, side);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    std::string bytes;
    cairo_surface_write_to_png_stream(
        surface,
        [](void* closure, const unsigned char* data, unsigned int length) {
            static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
            return CAIRO_STATUS_SUCCESS;
        },
        &bytes);
    cairo_surface_destroy(surface);
    return bytes;
}

std::string base64(const std::string& bytes) {
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) v |= uint8_t(bytes[i + 2]);
        out += digits[v >> 18];
        out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

bool reddish(const uint16_t* p) { return p[3] > 0 && p[0] > 30000 && p[1] < 20000 && p[2] < 20000; }

}  // namespace

// ---------------------------------------------------------------- sizes and units

TEST(SvgRender, RectInMillimetreViewBox) {
    const RenderedSvg r = render_svg(page_mm("<rect x=\"5\" y=\"5\" width=\"10\" height=\"20\"/>"), 10);
    EXPECT_DOUBLE_EQ(r.px_per_mm, 10);
    EXPECT_NEAR(r.info.width_mm, 40, 1e-9);
    EXPECT_NEAR(r.info.height_mm, 30, 1e-9);
    EXPECT_TRUE(r.info.physical);
    // The rect's edges lie on pixel edges: 100 x 200 pixels, 4 more on every side.
    EXPECT_EQ(r.image.channels, 4);
    EXPECT_EQ(r.image.width, 108);
    EXPECT_EQ(r.image.height, 208);
    EXPECT_NEAR(r.origin_x_mm, 4.6, 1e-9);
    EXPECT_NEAR(r.origin_y_mm, 4.6, 1e-9);
    const Covered c = covered(r);
    EXPECT_EQ(c.count, 100 * 200);
    expect_box(c, 5, 5, 15, 25, 1e-9);
    expect_colour(r, 10, 15, 0, 0, 0);
    // The margin is transparent.
    for (int x = 0; x < r.image.width; ++x)
        for (int y : {0, 3, r.image.height - 4, r.image.height - 1}) EXPECT_EQ(r.image.pixel(x, y)[3], 0);
    for (int y = 0; y < r.image.height; ++y)
        for (int x : {0, 3, r.image.width - 4, r.image.width - 1}) EXPECT_EQ(r.image.pixel(x, y)[3], 0);
}

TEST(SvgRender, ResolutionScalesTheRaster) {
    const std::string doc = page_mm("<circle cx=\"20\" cy=\"15\" r=\"6\"/>");
    for (double ppm : {2.5, 10.0, 33.0}) {
        const RenderedSvg r = render_svg(doc, ppm);
        const Covered c = covered(r);
        const double area = M_PI * 36 * ppm * ppm;
        EXPECT_NEAR(c.count, area, 2 * M_PI * 6 * ppm + 4) << ppm;
        expect_box(c, 14, 9, 26, 21, 1.01 / ppm);
        EXPECT_LE(std::abs(r.image.width - (12 * ppm + 8)), 2) << ppm;
    }
}

TEST(SvgRender, InchesAreMillimetresTimes25Point4) {
    // 200 x 100 user units on a 2 x 1 inch page: a unit is 0.254 mm.
    const RenderedSvg r = render_svg(svg("width=\"2in\" height=\"1in\" viewBox=\"0 0 200 100\"",
                                         "<rect x=\"50\" y=\"25\" width=\"100\" height=\"50\"/>"),
                                     10);
    EXPECT_NEAR(r.info.width_mm, 50.8, 1e-9);
    EXPECT_NEAR(r.info.height_mm, 25.4, 1e-9);
    EXPECT_TRUE(r.info.physical);
    const Covered c = covered(r);
    expect_box(c, 12.7, 6.35, 38.1, 19.05, 0.1);
    EXPECT_NEAR(c.count, 254 * 127, 2 * (254 + 127));
}

TEST(SvgRender, CentimetresWithoutViewBox) {
    // No viewBox: user units are CSS pixels, and lengths may carry units.
    const RenderedSvg r = render_svg(
        svg("width=\"4cm\" height=\"3cm\"", "<rect x=\"0.5cm\" y=\"5mm\" width=\"1cm\" height=\"2cm\"/>"), 10);
    EXPECT_NEAR(r.info.width_mm, 40, 1e-9);
    EXPECT_NEAR(r.info.height_mm, 30, 1e-9);
    EXPECT_TRUE(r.info.physical);
    const Covered c = covered(r);
    expect_box(c, 5, 5, 15, 25, 0.1);
    EXPECT_NEAR(c.count, 100 * 200, 600);
}

TEST(SvgInfo, PointsAndPicasArePhysical) {
    const SvgInfo info = svg_info(svg("width=\"72pt\" height=\"6pc\"", "<rect width=\"48\" height=\"24\"/>"));
    EXPECT_NEAR(info.width_mm, 25.4, 1e-9);
    EXPECT_NEAR(info.height_mm, 25.4, 1e-9);
    EXPECT_TRUE(info.physical);
    // User units are CSS pixels: 48 of them are half an inch.
    expect_ink(info, 0, 0, 12.7, 6.35, 0.01);
}

TEST(SvgInfo, UnitlessAndPixelSizesAre96PerInch) {
    for (const char* size : {"width=\"96\" height=\"48\"", "width=\"96px\" height=\"48px\""}) {
        const SvgInfo info = svg_info(svg(size, "<rect x=\"48\" y=\"0\" width=\"48\" height=\"24\"/>"));
        EXPECT_NEAR(info.width_mm, 25.4, 1e-9) << size;
        EXPECT_NEAR(info.height_mm, 12.7, 1e-9) << size;
        EXPECT_FALSE(info.physical) << size;
        expect_ink(info, 12.7, 0, 25.4, 6.35, 0.01);
    }
}

TEST(SvgInfo, ViewBoxAloneIsInCssPixels) {
    const SvgInfo info = svg_info(svg("viewBox=\"0 0 96 192\"", "<rect width=\"96\" height=\"96\"/>"));
    EXPECT_NEAR(info.width_mm, 25.4, 1e-9);
    EXPECT_NEAR(info.height_mm, 50.8, 1e-9);
    EXPECT_FALSE(info.physical);
    expect_ink(info, 0, 0, 25.4, 25.4, 0.01);
    // 100% is as good as missing.
    const SvgInfo full =
        svg_info(svg("width=\"100%\" height=\"100%\" viewBox=\"0 0 96 192\"", "<rect width=\"96\" height=\"96\"/>"));
    EXPECT_NEAR(full.width_mm, 25.4, 1e-9);
    EXPECT_NEAR(full.height_mm, 50.8, 1e-9);
    expect_ink(full, 0, 0, 25.4, 25.4, 0.01);
    expect_box(
        covered(render_svg(svg("height=\"100%\" viewBox=\"0 0 96 192\"", "<rect width=\"96\" height=\"96\"/>"), 10)), 0,
        0, 25.4, 25.4, 1e-9);
}

TEST(SvgRender, OneSideGivenTheOtherFromTheViewBox) {
    // 80 mm wide, the viewBox 2:1, so 40 mm tall; a unit is 0.8 mm.
    const std::string doc =
        svg("width=\"80mm\" viewBox=\"0 0 100 50\"", "<rect x=\"50\" y=\"25\" width=\"50\" height=\"25\"/>");
    const SvgInfo info = svg_info(doc);
    EXPECT_NEAR(info.width_mm, 80, 1e-9);
    EXPECT_NEAR(info.height_mm, 40, 1e-9);
    EXPECT_TRUE(info.physical);
    expect_ink(info, 40, 20, 80, 40, 0.05);
    expect_box(covered(render_svg(doc, 5)), 40, 20, 80, 40, 0.21);
    const SvgInfo tall = svg_info(svg("height=\"2in\" viewBox=\"0 0 100 50\"", "<rect width=\"100\" height=\"50\"/>"));
    EXPECT_NEAR(tall.width_mm, 101.6, 1e-9);
    EXPECT_NEAR(tall.height_mm, 50.8, 1e-9);
    expect_ink(tall, 0, 0, 101.6, 50.8, 0.1);
}

TEST(SvgRender, ViewBoxOfAnotherAspectIsCentred) {
    // preserveAspectRatio's default, xMidYMid meet: a unit is 1 mm, the
    // 40 x 30 viewBox centred across the 80 mm width.
    const SvgInfo info = svg_info(svg("width=\"80mm\" height=\"30mm\" viewBox=\"0 0 40 30\"",
                                      "<rect x=\"0\" y=\"0\" width=\"40\" height=\"30\"/>"));
    expect_ink(info, 20, 0, 60, 30, 0.05);
}

// ---------------------------------------------------------------- drawing

TEST(SvgRender, GroupTransformsAndNesting) {
    const std::string doc = page_mm(
        // rotate(90) takes (x, y) to (-y, x): the rect to x in [-4, 0], y in [0, 10]; then moved by (20, 10).
        "<g transform=\"translate(20,10)\"><g transform=\"rotate(90)\"><rect width=\"10\" height=\"4\" "
        "fill=\"#ff0000\"/></g></g>"
        // Scaled 2x about the origin: x in [2, 8], y in [2, 6].
        "<g transform=\"scale(2)\"><rect x=\"1\" y=\"1\" width=\"3\" height=\"2\" fill=\"#0000ff\"/></g>"
        // Three levels deep: moved by (24, 14), then 2x: x in [30, 36], y in [20, 26].
        "<g transform=\"translate(24,12)\"><g transform=\"translate(0,2)\"><g transform=\"scale(2)\">"
        "<rect x=\"3\" y=\"3\" width=\"3\" height=\"3\" fill=\"#00ff00\"/></g></g></g>");
    const RenderedSvg r = render_svg(doc, 10);
    expect_colour(r, 18, 15, 65535, 0, 0);
    EXPECT_EQ(at(r, 15.5, 15).a, 0);  // beside the rotated rect
    expect_colour(r, 5, 4, 0, 0, 65535);
    expect_colour(r, 33, 23, 0, 65535, 0);
    EXPECT_EQ(covered(r).count, 40 * 100 + 60 * 40 + 60 * 60);
    expect_ink(r.info, 2, 2, 36, 26, 0.05);
}

TEST(SvgRender, CssStylesSetTheFills) {
    const std::string doc = page_mm(
        "<style>.warm { fill: #ff0000 } .cool { fill: #0000ff } #leaf { fill: rgb(0, 255, 0) } "
        "g.dark rect { fill: #333333 }</style>"
        "<rect class=\"warm\" x=\"1\" y=\"1\" width=\"8\" height=\"8\"/>"
        "<rect class=\"cool\" x=\"11\" y=\"1\" width=\"8\" height=\"8\"/>"
        "<rect id=\"leaf\" x=\"21\" y=\"1\" width=\"8\" height=\"8\"/>"
        // A style attribute wins over the class.
        "<rect class=\"warm\" style=\"fill:#ffff00\" x=\"31\" y=\"1\" width=\"8\" height=\"8\"/>"
        "<g class=\"dark\"><rect x=\"1\" y=\"11\" width=\"8\" height=\"8\"/></g>"
        // Inherited from a group's style attribute.
        "<g style=\"fill:#00ffff\"><rect x=\"11\" y=\"11\" width=\"8\" height=\"8\"/></g>");
    const RenderedSvg r = render_svg(doc, 10);
    expect_colour(r, 5, 5, 65535, 0, 0);
    expect_colour(r, 15, 5, 0, 0, 65535);
    expect_colour(r, 25, 5, 0, 65535, 0);
    expect_colour(r, 35, 5, 65535, 65535, 0);
    expect_colour(r, 5, 15, 0x33 * 257, 0x33 * 257, 0x33 * 257);
    expect_colour(r, 15, 15, 0, 65535, 65535);
}

TEST(SvgRender, StrokeOnlyPathsCoverLengthTimesWidth) {
    // A straight stroke 30 mm long, 2 mm wide, butt ends.
    const RenderedSvg line =
        render_svg(page_mm("<path d=\"M5 10 L35 10\" fill=\"none\" stroke=\"#000\" stroke-width=\"2\"/>"), 10);
    EXPECT_NEAR(covered(line).count, 300 * 20, 2 * (300 + 20));
    expect_box(covered(line), 5, 9, 35, 11, 0.1);
    EXPECT_EQ(at(line, 20, 12).a, 0);
    // A circle's outline: 2 pi r long, 1 mm wide; its inside stays empty.
    const RenderedSvg ring = render_svg(
        page_mm("<circle cx=\"20\" cy=\"15\" r=\"10\" fill=\"none\" stroke=\"#000\" stroke-width=\"1\"/>"), 10);
    EXPECT_NEAR(covered(ring).count, 2 * M_PI * 10 * 1 * 100, 2 * 2 * M_PI * 10 * 10);
    EXPECT_EQ(at(ring, 20, 15).a, 0);
    expect_box(covered(ring), 9.5, 4.5, 30.5, 25.5, 0.1);
    // A stroke width in mm on a page whose user units are CSS pixels: from
    // (10, 10) to (30, 10) mm.
    const RenderedSvg mm = render_svg(
        svg("width=\"40mm\" height=\"30mm\"",
            "<path d=\"M 37.795276 37.795276 H 113.385827\" fill=\"none\" stroke=\"#000\" stroke-width=\"2mm\"/>"),
        10);
    EXPECT_NEAR(covered(mm).count, 200 * 20, 2 * (200 + 20));
    expect_box(covered(mm), 10, 9, 30, 11, 0.1);
}

TEST(SvgInfo, InkBoxIsTheDrawingNotThePage) {
    const SvgInfo info =
        svg_info(svg("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
                     "<circle cx=\"30\" cy=\"40\" r=\"10\"/><rect x=\"45\" y=\"45\" width=\"5\" height=\"15\"/>"));
    EXPECT_NEAR(info.width_mm, 100, 1e-9);
    expect_ink(info, 20, 30, 50, 60, 0.02);
    // A stroke reaches half its width past the path.
    expect_ink(
        svg_info(page_mm("<circle cx=\"20\" cy=\"15\" r=\"5\" fill=\"none\" stroke=\"#000\" stroke-width=\"2\"/>")), 14,
        9, 26, 21, 0.02);
    // Straight lines far from the origin (librsvg's own box would reach back to it).
    expect_ink(svg_info(page_mm("<line x1=\"20\" y1=\"20\" x2=\"30\" y2=\"20\" stroke=\"#000\" stroke-width=\"2\"/>"
                                "<path d=\"M25 10 V25\" stroke=\"#000\" stroke-width=\"1\"/>")),
               20, 10, 30, 25, 0.02);
}

TEST(SvgInfo, InkBoxLeavesOutWhatIsNotDrawn) {
    const std::string shape = "<rect x=\"10\" y=\"10\" width=\"10\" height=\"5\"/>";
    for (const char* hidden : {"opacity=\"0\"", "fill=\"none\"", "visibility=\"hidden\"", "display=\"none\""}) {
        const SvgInfo info =
            svg_info(page_mm(shape + "<rect x=\"30\" y=\"20\" width=\"5\" height=\"5\" " + hidden + "/>"));
        expect_ink(info, 10, 10, 20, 15, 0.02);
    }
    // Clipped to a 4 x 4 square.
    expect_ink(svg_info(page_mm("<clipPath id=\"c\"><rect x=\"12\" y=\"11\" width=\"4\" height=\"4\"/></clipPath>"
                                "<rect width=\"40\" height=\"30\" clip-path=\"url(#c)\"/>")),
               12, 11, 16, 15, 0.02);
    // Off the page: cut at its edges, with or without opacity.
    expect_ink(svg_info(page_mm(shape + "<rect x=\"35\" y=\"25\" width=\"20\" height=\"20\"/>")), 10, 10, 40, 30, 0.02);
    expect_ink(svg_info(page_mm(shape + "<rect x=\"-5\" y=\"-5\" width=\"10\" height=\"10\" opacity=\"0.5\"/>")), 0, 0,
               20, 15, 0.02);
    const RenderedSvg cut = render_svg(page_mm("<rect x=\"30\" y=\"-10\" width=\"20\" height=\"20\"/>"), 10);
    EXPECT_EQ(covered(cut).count, 100 * 100);
    expect_box(covered(cut), 30, 0, 40, 10, 1e-9);
    EXPECT_TRUE(svg_info(page_mm("<rect x=\"50\" y=\"10\" width=\"5\" height=\"5\"/>")).empty);
    // Nothing at all.
    EXPECT_TRUE(
        svg_info(
            page_mm("<rect x=\"30\" y=\"20\" width=\"5\" height=\"5\" opacity=\"0\"/><rect width=\"0\" height=\"5\"/>"))
            .empty);
}

TEST(SvgInfo, InkBoxTakesInMarkersAndFilters) {
    // A marker's disk of radius 3 at the path's end (28, 20).
    expect_ink(
        svg_info(page_mm("<marker id=\"m\" markerUnits=\"userSpaceOnUse\" markerWidth=\"6\" markerHeight=\"6\" "
                         "refX=\"3\" refY=\"3\" overflow=\"visible\"><circle cx=\"3\" cy=\"3\" r=\"3\"/></marker>"
                         "<path d=\"M10 10 L28 20\" stroke=\"#000\" stroke-width=\"0.1\" marker-end=\"url(#m)\"/>")),
        10 - 0.05, 10 - 0.05, 31, 23, 0.05);
    // A blur spreads past the shape it blurs (up to the filter region, 10% of the box on each side).
    const SvgInfo blurred =
        svg_info(page_mm("<filter id=\"b\"><feGaussianBlur stdDeviation=\"1\"/></filter>"
                         "<rect x=\"10\" y=\"10\" width=\"10\" height=\"10\" filter=\"url(#b)\"/>"));
    EXPECT_LT(blurred.ink_x_mm, 9.5);
    EXPECT_GE(blurred.ink_x_mm, 9 - 0.05);
    EXPECT_GT(blurred.ink_x_mm + blurred.ink_width_mm, 20.5);
    EXPECT_LE(blurred.ink_x_mm + blurred.ink_width_mm, 21 + 0.05);
}

TEST(SvgRender, HalfTransparentColoursAreNotPremultiplied) {
    const RenderedSvg r = render_svg(
        page_mm("<rect x=\"5\" y=\"5\" width=\"10\" height=\"10\" fill=\"#ff8000\" fill-opacity=\"0.5\"/>"), 10);
    const Rgba p = at(r, 10, 10);
    EXPECT_NEAR(p.a, 32768, 300);
    EXPECT_NEAR(p.r, 65535, 300);
    EXPECT_NEAR(p.g, 0x80 * 257, 300);
    EXPECT_EQ(p.b, 0);
    // An anti-aliased edge keeps the colour too.
    const RenderedSvg edge =
        render_svg(page_mm("<rect x=\"5.5\" y=\"5\" width=\"10\" height=\"10\" fill=\"#00c0ff\"/>"), 1);
    const Rgba e = at(edge, 5.5, 10);
    EXPECT_NEAR(e.a, 32768, 300);
    EXPECT_EQ(e.r, 0);
    EXPECT_NEAR(e.g, 0xc0 * 257, 300);
    EXPECT_NEAR(e.b, 65535, 300);
}

TEST(SvgRender, SameDocumentSameRaster) {
    const std::string doc = page_mm("<circle cx=\"20\" cy=\"15\" r=\"7\" fill=\"#804020\" stroke=\"#000\"/>");
    const RenderedSvg a = render_svg(doc, 7.3), b = render_svg(doc, 7.3);
    EXPECT_EQ(a.image.width, b.image.width);
    EXPECT_EQ(a.image.samples, b.image.samples);
    EXPECT_EQ(a.origin_x_mm, b.origin_x_mm);
}

// ---------------------------------------------------------------- sniffing

TEST(SvgSniff, RecognisesSvgWithItsProlog) {
    const std::string root = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1\" height=\"1\"/>";
    EXPECT_TRUE(is_svg_data(root));
    EXPECT_TRUE(is_svg_data("<svg>"));
    EXPECT_TRUE(is_svg_data("\xEF\xBB\xBF" + root));
    EXPECT_TRUE(is_svg_data("\n\t  " + root));
    EXPECT_TRUE(is_svg_data("<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n" + root));
    EXPECT_TRUE(is_svg_data("\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- Created with a <svg> editor -->\n" + root));
    EXPECT_TRUE(
        is_svg_data("<?xml version=\"1.0\"?>\n<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
                    "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n" +
                    root));
    EXPECT_TRUE(is_svg_data("<!DOCTYPE svg [ <!ENTITY ns \"http://www.w3.org/2000/svg>\"> ]>" + root));
    EXPECT_TRUE(is_svg_data("<?xml-stylesheet href=\"a.css\"?>" + root));
    // A prolog longer than 4 KiB.
    EXPECT_TRUE(is_svg_data("<!--" + std::string(10000, '-').replace(0, 1, " ") + "-->" + root));
    // Text with an <svg> element inside its first 4 KiB.
    EXPECT_TRUE(is_svg_data("<html><body><p>logo</p>" + root + "</body></html>"));
}

TEST(SvgSniff, RejectsOtherData) {
    EXPECT_FALSE(is_svg_data(""));
    EXPECT_FALSE(is_svg_data("hello, world\n"));
    EXPECT_FALSE(is_svg_data("<?xml version=\"1.0\"?><note>svg</note>"));
    EXPECT_FALSE(is_svg_data("<svgfont/>"));
    EXPECT_FALSE(is_svg_data("P6\n2 2\n255\n"));
    // PNG, even with "<svg" in a text chunk.
    std::string png = red_png(4);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_FALSE(is_svg_data(png));
    png.insert(33, "<svg>");
    EXPECT_FALSE(is_svg_data(png));
    // "<svg" past the first 4 KiB of text after something that is not a prolog.
    EXPECT_FALSE(is_svg_data("<html>" + std::string(5000, ' ') + "<svg/>"));
    EXPECT_FALSE(is_svg_data(std::string("\0<svg/>", 7)));
}

// ---------------------------------------------------------------- security

TEST(SvgSecurity, ScriptsAreNotRun) {
    const RenderedSvg r =
        render_svg(page_mm("<script type=\"application/ecmascript\">document.getElementById('r').remove();</script>"
                           "<rect id=\"r\" x=\"5\" y=\"5\" width=\"10\" height=\"10\" fill=\"#0000ff\" "
                           "onload=\"this.setAttribute('fill', 'red')\"/>"),
                   10);
    expect_colour(r, 10, 10, 0, 0, 65535);
    EXPECT_EQ(covered(r).count, 100 * 100);
}

TEST_F(SvgFiles, NothingOutsideTheDocumentIsRead) {
    const std::string png = red_png(16);
    const fs::path red = write("red.png", png);
    write("other.svg", page_mm("<rect id=\"x\" width=\"40\" height=\"30\" fill=\"#ff0000\"/>"));
    write("other.css", "rect.imported { fill: #ff0000 }");
    const std::string file_url = "file://" + red.string();
    // Every reference outside the document points at something red; the
    // blue rect and an image from a data: URL are drawn.
    const std::string doc =
        svg("xmlns:xi=\"http://www.w3.org/2001/XInclude\" width=\"40mm\" height=\"30mm\" viewBox=\"0 0 40 30\"",
            "<style>@import url(other.css);</style>"
            "<rect x=\"2\" y=\"2\" width=\"10\" height=\"10\" fill=\"#0000ff\"/>"
            "<image x=\"15\" y=\"2\" width=\"5\" height=\"5\" href=\"data:image/png;base64," +
                base64(png) +
                "\"/>"
                "<image x=\"0\" y=\"0\" width=\"40\" height=\"30\" href=\"red.png\"/>"
                "<image x=\"0\" y=\"0\" width=\"40\" height=\"30\" xlink:href=\"" +
                red.string() +
                "\"/>"
                "<image x=\"0\" y=\"0\" width=\"40\" height=\"30\" xlink:href=\"" +
                file_url +
                "\"/>"
                "<g xml:base=\"" +
                file_url +
                "\"><image x=\"0\" y=\"0\" width=\"40\" height=\"30\" href=\"red.png\"/></g>"
                "<use href=\"other.svg#x\"/>"
                "<use xlink:href=\"" +
                (dir_ / "other.svg").string() +
                "#x\"/>"
                "<xi:include href=\"other.svg\"/>"
                "<text x=\"1\" y=\"20\" font-size=\"20\" fill=\"#ff0000\"><xi:include href=\"other.css\" "
                "parse=\"text\"/></text>"
                // Black unless the imported style sheet makes it red.
                "<rect class=\"imported\" x=\"25\" y=\"20\" width=\"5\" height=\"5\"/>");
    const fs::path main = write("main.svg", doc);
    for (const RenderedSvg& r : {render_svg_file(main.string(), 4), render_svg(doc, 4)}) {
        expect_colour(r, 7, 7, 0, 0, 65535);
        expect_colour(r, 17.5, 4.5, 65535, 0, 0);  // the data: image
        expect_colour(r, 27.5, 22.5, 0, 0, 0);
        int red_pixels = 0;
        for (int y = 0; y < r.image.height; ++y)
            for (int x = 0; x < r.image.width; ++x) {
                const double x_mm = r.origin_x_mm + (x + 0.5) / r.px_per_mm,
                             y_mm = r.origin_y_mm + (y + 0.5) / r.px_per_mm;
                const bool in_data_image = x_mm > 14.5 && x_mm < 20.5 && y_mm > 1.5 && y_mm < 7.5;
                red_pixels += !in_data_image && reddish(r.image.pixel(x, y));
            }
        EXPECT_EQ(red_pixels, 0);
        // Only the two rects and the data: image are drawn.
        expect_ink(r.info, 2, 2, 30, 25, 0.05);
    }
}

// ---------------------------------------------------------------- bad input

TEST(SvgErrors, BrokenDocuments) {
    EXPECT_NE(input_error([] { svg_info("this is not XML"); }).find("cannot parse"), std::string::npos);
    EXPECT_NE(input_error([] {
                  svg_info("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"><rect");
              }).find("cannot parse"),
              std::string::npos);
    EXPECT_NE(input_error([] {
                  render_svg("<?xml version=\"1.0\"?>\n<note>\n  not svg\n</note>\n", 10);
              }).find("cannot parse"),
              std::string::npos);
    EXPECT_EQ(input_error([] { svg_info(""); }), "SVG: the document is empty");
    EXPECT_EQ(input_error([] { render_svg(page_mm(""), 10); }), "SVG: nothing is drawn");
    EXPECT_EQ(input_error([] { render_svg(page_mm("<rect width=\"5\" height=\"5\" opacity=\"0\"/>"), 10); }),
              "SVG: nothing is drawn");
}

TEST(SvgErrors, DocumentsWithoutASize) {
    const std::string rect = "<rect width=\"5\" height=\"5\"/>";
    for (const char* attributes : {"", "width=\"10mm\"", "height=\"100%\""})
        EXPECT_NE(input_error([&] { svg_info(svg(attributes, rect)); }).find("no size"), std::string::npos)
            << attributes;
    for (const char* attributes : {"width=\"0\" height=\"10\"", "width=\"10mm\" height=\"0mm\"", "viewBox=\"0 0 0 10\"",
                                   "width=\"0mm\" viewBox=\"0 0 10 10\""})
        input_error([&] { svg_info(svg(attributes, rect)); });
    // Other percentages are of a web page's viewport.
    for (const char* attributes :
         {"width=\"50%\" height=\"50%\" viewBox=\"0 0 10 10\"", "width=\"10mm\" height=\"25%\""})
        EXPECT_NE(input_error([&] { svg_info(svg(attributes, rect)); }).find("% has no size outside a web page"),
                  std::string::npos)
            << attributes;
    // em needs the root's font size, which librsvg applies only with both sides given.
    EXPECT_NE(input_error([&] { svg_info(svg("width=\"10em\" viewBox=\"0 0 10 10\"", rect)); }).find("em or ex"),
              std::string::npos);
    const SvgInfo em = svg_info(svg("width=\"10em\" height=\"5em\" style=\"font-size:9.6px\"", rect));
    EXPECT_NEAR(em.width_mm, 25.4, 1e-5);
    EXPECT_NEAR(em.height_mm, 12.7, 1e-5);
    EXPECT_FALSE(em.physical);
}

TEST(SvgErrors, DrawingTooFarForCairo) {
    // Cairo's device coordinates hold about 8 million pixels; a shape 10 km
    // long is refused at 10 px/mm rather than drawn wrong.
    const std::string doc = page_mm("<rect x=\"-1e7\" y=\"5\" width=\"2e7\" height=\"20\"/>");
    EXPECT_NE(input_error([&] { render_svg(doc, 10); }).find("too far to render at 10 px/mm"), std::string::npos);
    expect_ink(svg_info(doc), 0, 5, 40, 25, 0.05);
}

TEST(SvgErrors, HugePageIsRefusedBeforeRendering) {
    const std::string doc = svg("width=\"100000mm\" height=\"100000mm\" viewBox=\"0 0 100000 100000\"",
                                "<rect width=\"100000\" height=\"100000\"/>");
    const SvgInfo info = svg_info(doc);
    EXPECT_NEAR(info.width_mm, 100000, 1e-6);
    expect_ink(info, 0, 0, 100000, 100000, 100);
    const std::string message = input_error([&] { render_svg(doc, 10); });
    EXPECT_NE(message.find("over the limit of 100000000 (--max-pixels)"), std::string::npos) << message;
    // Within the limit but over Cairo's side.
    SvgOptions wide;
    wide.max_pixels = uint64_t(1) << 62;
    EXPECT_NE(input_error([&] { render_svg(doc, 10, wide); }).find("32767"), std::string::npos);
    // A small drawing on the same page: the page counts (librsvg draws
    // filters on page-sized surfaces), but within the limits it renders.
    const std::string dot_doc = svg("width=\"100000mm\" height=\"100000mm\" viewBox=\"0 0 100000 100000\"",
                                    "<circle cx=\"50000\" cy=\"50000\" r=\"2\"/>");
    EXPECT_NE(input_error([&] { render_svg(dot_doc, 10); }).find("the page is 1000000 x 1000000 pixels at 10 px/mm"),
              std::string::npos);
    const RenderedSvg dot = render_svg(dot_doc, 10, wide);
    EXPECT_NEAR(covered(dot).count, M_PI * 400, 100);
    SvgOptions small;
    small.max_pixels = 1000;
    EXPECT_NE(
        input_error([&] { render_svg(page_mm("<rect width=\"10\" height=\"10\"/>"), 10, small); }).find("--max-pixels"),
        std::string::npos);
}

// A blurred dot on a large page: librsvg blurs a surface as large as the
// page at the rendering's scale, so the page is bounded, not the raster
// (found by fuzz/fuzz_svg.cpp: 57 s and 4 GB to measure a 3 mm dot on a
// 100 mm page, 17 s and 800 MB to render one on a 1000 mm page).
TEST(SvgErrors, FilteredDrawingOnALargePageIsBounded) {
    const auto blurred_dot = [](int page_mm) {
        const std::string side = std::to_string(page_mm);
        return svg("width=\"" + side + "mm\" height=\"" + side + "mm\" viewBox=\"0 0 " + side + " " + side + "\"",
                   "<filter id=\"b\"><feGaussianBlur stdDeviation=\"0.3\"/></filter>"
                   "<circle cx=\"20\" cy=\"20\" r=\"1.5\" filter=\"url(#b)\"/>");
    };
    // Measured with the page at 16 million pixels at most: 0.025 mm pixels here.
    const SvgInfo info = svg_info(blurred_dot(100));
    EXPECT_FALSE(info.empty);
    EXPECT_NEAR(info.ink_x_mm + info.ink_width_mm / 2, 20, 0.05);
    EXPECT_GT(info.ink_width_mm, 3);
    EXPECT_LT(info.ink_width_mm, 3 * 1.2 + 0.1);  // the filter region: 10 % of the box on each side
    // At 10 px/mm a 1000 mm page is 10^8 pixels: refused over a lower limit.
    SvgOptions limit;
    limit.max_pixels = 50'000'000;
    EXPECT_NE(input_error([&] { render_svg(blurred_dot(1000), 10, limit); }).find("fit the page to the drawing"),
              std::string::npos);
    const RenderedSvg small_page = render_svg(blurred_dot(100), 10, limit);
    EXPECT_GT(covered(small_page).count, M_PI * 15 * 15 * 0.8);
}

TEST(SvgErrors, BadResolutions) {
    const std::string doc = page_mm("<rect width=\"10\" height=\"10\"/>");
    for (double ppm : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
        EXPECT_NE(input_error([&] { render_svg(doc, ppm); }).find("pixels per mm"), std::string::npos) << ppm;
    EXPECT_NE(input_error([&] { render_svg(doc, 1e300); }).find("too far to render at 1e+300 px/mm"),
              std::string::npos);
}

TEST_F(SvgFiles, FileProblems) {
    EXPECT_NE(input_error([&] { render_svg_file((dir_ / "missing.svg").string(), 10); }).find("not found"),
              std::string::npos);
    EXPECT_EQ(input_error([&] { render_svg_file(write("empty.svg", "").string(), 10); }), "SVG: the document is empty");
    EXPECT_NE(input_error([&] { render_svg_file(dir_.string(), 10); }).find("cannot read"), std::string::npos);
    SvgOptions tight;
    tight.max_bytes = 100;
    const std::string doc = page_mm("<rect width=\"10\" height=\"10\"/><!--" + std::string(200, ' ') + "-->");
    const std::string over = "SVG: " + std::to_string(doc.size()) + " bytes is over the limit of 100 bytes";
    EXPECT_EQ(input_error([&] { render_svg_file(write("big.svg", doc).string(), 10, tight); }), over);
    EXPECT_EQ(input_error([&] { svg_info(doc, tight); }), over);
    EXPECT_EQ(covered(render_svg_file(write("ok.svg", doc).string(), 10)).count, 100 * 100);
}
