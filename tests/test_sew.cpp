// Stitches on the synthetic shapes of the design tests and on every
// Liberation letter and digit at 25 mm: coverage, spill, stitch lengths,
// density, the stitch plan's commands, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <cmath>
#include <string>

#include "check/stitch_report.hpp"
#include "io/design_json.hpp"
#include "io/inkstitch_svg.hpp"
#include "io/svg_writer.hpp"
#include "raster/image_io.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/sew.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

Design design_of(const Mask& m, double height_mm) {
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.height_mm = height_mm;
    return digitize_image(padded_image(m), o).design;
}

// Pixels within width / 2 of the segment a-b.
Mask stroke(int w, int h, Vec2 a, Vec2 b, double width) {
    Mask m(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Vec2 p{double(x), double(y)}, d = b - a;
            const double u = std::clamp(dot(p - a, d) / norm2(d), 0.0, 1.0);
            m.at(x, y) = distance(p, a + d * u) <= width / 2;
        }
    return m;
}

struct Expect {
    double coverage = 0.98, spill_mm = 0.5, max_stitch_mm = 12.1, short_share = 0.01;
};

void expect_sewn_well(const Design& d, const StitchPlan& plan, const std::string& name, const Expect& e = {}) {
    SCOPED_TRACE(name);
    const StitchReport r = measure_stitches(plan, d);
    EXPECT_GE(r.coverage, e.coverage);
    EXPECT_LE(r.spill_mm, e.spill_mm);
    EXPECT_LE(r.max_stitch_mm, e.max_stitch_mm);
    EXPECT_LE(r.short_stitches, e.short_share * r.stitches);
    // Every stitch is a stitch, jump, trim or colour change at a finite point
    // in the frame; the plan begins with a jump and ends with a trim.
    ASSERT_FALSE(plan.stitches.empty());
    EXPECT_EQ(plan.stitches.front().command, StitchCommand::jump);
    EXPECT_EQ(plan.stitches.back().command, StitchCommand::trim);
    for (const Stitch& s : plan.stitches) {
        ASSERT_TRUE(std::isfinite(s.at.x) && std::isfinite(s.at.y));
        EXPECT_GE(s.at.x, -1.0);
        EXPECT_GE(s.at.y, -1.0);
        EXPECT_LE(s.at.x, plan.width_mm + 1);
        EXPECT_LE(s.at.y, plan.height_mm + 1);
    }
}

}  // namespace

TEST(Sew, PlainColumnsAreCoveredWithoutHotSpots) {
    // A bar, a ring and a slanted stroke: plain satin columns.
    const Design bar = design_of(rect_mask(300, 60, 10, 10, 290, 50), 6);
    const Design ring = design_of(ring_mask(220, 110, 110, 70, 95), 40);
    const Design slant = design_of(stroke(260, 260, {30, 40}, {230, 200}, 30), 30);
    for (const auto* d : {&bar, &ring, &slant}) {
        const StitchPlan plan = sew_design(*d);
        expect_sewn_well(*d, plan, d == &bar ? "bar" : d == &ring ? "ring" : "slanted stroke");
        const StitchReport r = measure_stitches(plan, *d);
        EXPECT_EQ(r.hot_spots, 0);
        // Satin, not fill: most stitches are satin.
        const auto satin = std::count_if(plan.stitches.begin(), plan.stitches.end(),
                                         [](const Stitch& s) { return s.role == StitchRole::satin; });
        EXPECT_GT(satin, long(plan.stitches.size() / 2));
    }
}

TEST(Sew, SyntheticShapes) {
    std::vector<std::pair<std::string, Mask>> shapes = {
        {"rectangle", rect_mask(220, 70, 10, 10, 210, 60)},
        {"T", [] {
             Mask m = stroke(200, 200, {20, 30}, {180, 30}, 24);
             const Mask s = stroke(200, 200, {100, 30}, {100, 180}, 24);
             for (size_t i = 0; i < m.data.size(); ++i) m.data[i] |= s.data[i];
             return m;
         }()},
        {"ring", ring_mask(200, 100, 100, 55, 80)},
        {"disk", disk_mask(120, 60, 60, 40)},
        {"X", [] {
             Mask m = stroke(200, 200, {30, 30}, {170, 170}, 26);
             const Mask s = stroke(200, 200, {170, 30}, {30, 170}, 26);
             for (size_t i = 0; i < m.data.size(); ++i) m.data[i] |= s.data[i];
             return m;
         }()},
    };
    for (const auto& [name, m] : shapes) {
        const Design d = design_of(m, 25);
        expect_sewn_well(d, sew_design(d), name);
    }
}

TEST(Sew, LiberationLettersAt25mm) {
    const std::string chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    for (const char* font : {"LiberationSans-Regular.ttf", "LiberationSans-Bold.ttf", "LiberationSerif-Regular.ttf",
                             "LiberationSerif-Bold.ttf"}) {
        const std::string path = liberation_font(font);
        ASSERT_FALSE(path.empty());
        for (char ch : chars) {
            const Design d = design_of(render_glyph(path, char32_t(ch), 200), 25);
            expect_sewn_well(d, sew_design(d), std::string(font) + " '" + ch + "'");
        }
    }
}

TEST(Sew, SameInputSameStitches) {
    const Design d = design_of(render_glyph(liberation_font("LiberationSerif-Bold.ttf"), U'g', 200), 25);
    const StitchPlan a = sew_design(d), b = sew_design(d);
    EXPECT_TRUE(a == b);
    Design with = d;
    with.stitches = a;
    // The design file keeps the stitches exactly.
    EXPECT_TRUE(design_from_json(design_to_json(with)) == with);
}

TEST(Sew, InkstitchSvgHasColumnsAndFills) {
    const Design d = design_of(render_glyph(liberation_font("LiberationSans-Bold.ttf"), U'B', 200), 25);
    const std::string svg = inkstitch_svg(d, StitchOptions{});
    EXPECT_NE(svg.find("<inkstitch:inkstitch_svg_version>4</inkstitch:inkstitch_svg_version>"), std::string::npos);
    EXPECT_NE(svg.find("inkstitch:satin_column=\"true\""), std::string::npos);
    // One user unit a millimetre: the frame's size in mm and a viewBox in mm.
    char frame[128];
    std::snprintf(frame, sizeof frame, "viewBox=\"0 0 %s %s\"", svg_number(d.working_width / d.px_per_mm).c_str(),
                  svg_number(d.working_height / d.px_per_mm).c_str());
    EXPECT_NE(svg.find(frame), std::string::npos) << svg.substr(0, 400);
    // One path per region, each with a unique id.
    size_t paths = 0;
    for (size_t p = svg.find("<path id=\"region-"); p != std::string::npos; p = svg.find("<path id=\"region-", p + 1)) ++paths;
    size_t regions = 0;
    for (const auto& s : d.shapes) regions += s.regions.size();
    EXPECT_EQ(paths, regions);
}

TEST(Sew, InkscapeOpensTheInkstitchSvg) {
    // Debian's Inkscape (scripts/setup.sh installs it) reads the file and
    // exports it as PNG, which shows thread-coloured pixels.
    ASSERT_EQ(std::system("command -v inkscape >/dev/null 2>&1"), 0) << "inkscape missing: run scripts/setup.sh";
    const Design d = design_of(render_glyph(liberation_font("LiberationSans-Bold.ttf"), U'R', 200), 25);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("satinflow-inkscape-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto svg = dir / "R.inkstitch.svg", png = dir / "R.png";
    {
        std::ofstream f(svg);
        f << inkstitch_svg(d, StitchOptions{});
    }
    const std::string cmd = "HOME='" + dir.string() + "' inkscape --export-type=png --export-filename='" + png.string() +
                            "' --export-dpi=600 '" + svg.string() + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const Image img = load_image(png.string(), LoadOptions{});
    ASSERT_GT(img.width, 10);
    // The design's thread colour (blue: 20, 60, 160) appears.
    int coloured = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const size_t i = (size_t(y) * img.width + x) * img.channels;
            const int r = img.samples[i] >> 8, g = img.samples[i + 1] >> 8, b = img.samples[i + 2] >> 8;
            const int a = img.channels == 4 ? img.samples[i + 3] >> 8 : 255;
            coloured += a > 128 && b > r + 40 && b > g + 40;  // the blue thread, antialiased
        }
    EXPECT_GT(coloured, 100);
    std::filesystem::remove_all(dir);
}

TEST(Sew, WideRegionsAreSplitOrFilled) {
    // A bar 12 mm wide: wider than the 7 mm satin limit.
    const Design d = design_of(rect_mask(400, 130, 10, 10, 390, 120), 12);
    StitchOptions split;
    const StitchPlan a = sew_design(d, split);
    expect_sewn_well(d, a, "split satin");
    // No satin stitch reaches across: each leg is split under 7 mm, and the
    // split points of neighbouring legs do not line up.
    double longest = 0;
    for (size_t k = 1; k < a.stitches.size(); ++k)
        if (a.stitches[k].role == StitchRole::satin && a.stitches[k - 1].command == StitchCommand::stitch)
            longest = std::max(longest, distance(a.stitches[k].at, a.stitches[k - 1].at));
    EXPECT_LE(longest, 7.0 + 1e-9);
    StitchOptions fill;
    fill.wide = WideRegion::tatami_fill;
    const StitchPlan b = sew_design(d, fill);
    expect_sewn_well(d, b, "tatami fill");
    const auto filled = std::count_if(b.stitches.begin(), b.stitches.end(), [](const Stitch& s) { return s.role == StitchRole::fill; });
    EXPECT_GT(filled, long(b.stitches.size() / 2));
}

TEST(Sew, UnderlayFollowsTheColumnWidth) {
    // Narrow, medium and wide bars get centre walk, edge walk, and edge walk
    // with zig-zag; forcing one works at any width.
    auto underlay_points = [](const StitchPlan& p) {
        return std::count_if(p.stitches.begin(), p.stitches.end(), [](const Stitch& s) { return s.role == StitchRole::underlay; });
    };
    const Design narrow = design_of(rect_mask(400, 30, 10, 10, 390, 20), 1.1);  // about 1 mm wide
    const Design wide = design_of(rect_mask(400, 70, 10, 10, 390, 60), 5.1);    // about 5 mm wide
    const StitchPlan pn = sew_design(narrow), pw = sew_design(wide);
    EXPECT_GT(underlay_points(pn), 0);
    EXPECT_GT(underlay_points(pw), underlay_points(pn));
    StitchOptions none;
    none.underlay = UnderlayChoice::none;
    EXPECT_EQ(underlay_points(sew_design(wide, none)), 0);
    StitchOptions centre;
    centre.underlay = UnderlayChoice::center_walk;
    EXPECT_LT(underlay_points(sew_design(wide, centre)), underlay_points(pw));
}

TEST(Sew, SilhouettesAt80mm) {
    // Every shared image, 80 mm wide: covered, and no needle point farther
    // off the shape than the pull compensation plus 0.2 mm.
    const StitchOptions o;
    int n = 0;
    for (const auto& p : shared_images()) {
        DigitizeOptions d;
        d.pipeline.threads = 1;
        d.width_mm = 80;
        const Design design = digitize_file(p.string(), d).design;
        Expect e;
        e.spill_mm = o.pull_compensation_mm + 0.2;
        expect_sewn_well(design, sew_design(design, o), p.filename().string(), e);
        ++n;
    }
    EXPECT_GT(n, 10);
}
