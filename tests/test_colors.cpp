// Colour logos: thread colours found in flat, anti-aliased and noisy
// images, layers and shapes, the nesting order, specks, and the colour
// changes of the stitch plan and the machine files.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "color/lab.hpp"
#include "color/layer_order.hpp"
#include "color/separation.hpp"
#include "color/specks.hpp"
#include "io/machine/machine_files.hpp"
#include "io/machine/palettes.hpp"
#include "machine_decoders.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "satinflow/sew.hpp"

namespace satinflow {
namespace {

using Inside = std::function<bool(double, double)>;

struct Paint {
    Inside inside;
    Rgb8 colour;
};

Inside disk(double cx, double cy, double r) {
    return [=](double x, double y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r; };
}
Inside ring(double cx, double cy, double r0, double r1) {
    return [=](double x, double y) {
        const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        return d2 <= r1 * r1 && d2 >= r0 * r0;
    };
}
Inside rect(double x0, double y0, double x1, double y1) {
    return [=](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
}

constexpr Rgb8 white{255, 255, 255}, red{220, 30, 40}, blue{30, 60, 200}, green{20, 160, 60}, yellow{250, 210, 0},
    black{0, 0, 0};

// A logo: the paints in order (later ones on top) over the background, each
// pixel the mean of ss x ss samples (ss = 1: no anti-aliasing). `noise`
// adds JPEG-like error: a per 8 x 8 block offset and per-pixel noise, up to
// that many 8-bit steps.
Image logo(int w, int h, Rgb8 background, const std::vector<Paint>& paints, int ss, int noise = 0, bool alpha = false) {
    Image im;
    im.width = w, im.height = h, im.channels = alpha ? 4 : 3;
    im.samples.resize(size_t(w) * h * im.channels);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> pixel_noise(-noise, noise), block_noise(-noise / 2, noise / 2);
    std::vector<int> block(size_t((w + 7) / 8) * ((h + 7) / 8) * 3);
    for (int& b : block) b = noise ? block_noise(rng) : 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sum[3] = {0, 0, 0}, cover = 0;
            for (int j = 0; j < ss; ++j)
                for (int i = 0; i < ss; ++i) {
                    const double sx = x - 0.5 + (i + 0.5) / ss, sy = y - 0.5 + (j + 0.5) / ss;
                    Rgb8 c = background;
                    bool painted = false;
                    for (const Paint& p : paints)
                        if (p.inside(sx, sy)) c = p.colour, painted = true;
                    sum[0] += c.r, sum[1] += c.g, sum[2] += c.b;
                    cover += painted;
                }
            uint16_t* px = im.samples.data() + (size_t(y) * w + x) * im.channels;
            const size_t b = (size_t(y / 8) * ((w + 7) / 8) + x / 8) * 3;
            for (int k = 0; k < 3; ++k) {
                int v = int(std::lround(sum[k] / (ss * ss)));
                if (noise) v += block[b + k] + pixel_noise(rng);
                px[k] = uint16_t(std::clamp(v, 0, 255) * 257);
            }
            if (alpha) {
                // Straight alpha: the colour of what is painted, the coverage as alpha.
                const double a = cover / (ss * ss);
                px[3] = uint16_t(std::lround(a * 65535));
            }
        }
    return im;
}

double delta_e(Rgb8 a, Rgb8 b) { return std::sqrt(delta_e2(to_lab(a), to_lab(b))); }

int64_t count_label(const LabelImage& li, int label) {
    int64_t n = 0;
    for (int16_t l : li.labels) n += l == label;
    return n;
}

// Three shapes apart from each other on white.
std::vector<Paint> three_shapes() {
    return {{rect(10, 10, 50, 40), red}, {disk(90, 30, 22), blue}, {rect(20, 60, 110, 80), green}};
}

TEST(Colors, FlatColoursKeepTheirExactValues) {
    const ColorSeparation sep = separate_colors(logo(130, 95, white, three_shapes(), 1), {});
    ASSERT_EQ(sep.colours.size(), 3u);
    EXPECT_EQ(sep.colours[0], green);  // most pixels first
    EXPECT_EQ(sep.colours[1], blue);
    EXPECT_EQ(sep.colours[2], red);
    EXPECT_EQ(count_label(sep.image, 2), 41 * 31);
    EXPECT_EQ(count_label(sep.image, 0), 91 * 21);
}

TEST(Colors, AntiAliasedEdgesMakeNoColour) {
    const ColorSeparation sep = separate_colors(logo(130, 95, white, three_shapes(), 4), {});
    ASSERT_EQ(sep.colours.size(), 3u);
    EXPECT_EQ(sep.colours[0], green);
    EXPECT_EQ(sep.colours[1], blue);
    EXPECT_EQ(sep.colours[2], red);
    // Each layer covers its shape's true area to within its rim.
    const double disk_area = M_PI * 22 * 22;
    EXPECT_NEAR(double(count_label(sep.image, 1)), disk_area, 2 * M_PI * 22 * 0.5);
    EXPECT_NEAR(double(count_label(sep.image, 2)), 40.0 * 30, 2 * (40 + 30) * 0.5 + 4);
}

TEST(Colors, AntiAliasedEdgeBetweenTwoColoursMakesNoThirdColour) {
    // Red touching blue along a slanted edge: the mixed purple rim is split
    // between them, not a thin layer of its own.
    const Inside slant = [](double x, double y) { return y < 0.6 * x + 10; };
    const std::vector<Paint> paints = {{rect(5, 5, 100, 70), blue}, {[=](double x, double y) { return x >= 5 && x <= 100 && y >= 5 && y <= 70 && slant(x, y); }, red}};
    const ColorSeparation sep = separate_colors(logo(110, 80, white, paints, 4), {});
    ASSERT_EQ(sep.colours.size(), 2u);
    DigitizeOptions o;
    o.pipeline.threads = 1;
    const Design d = digitize_image(logo(110, 80, white, paints, 4), o).design;
    ASSERT_EQ(d.layers.size(), 2u);
    EXPECT_EQ(d.shapes.size(), 2u);
}

TEST(Colors, JpegLikeNoiseMakesNoColour) {
    const ColorSeparation sep = separate_colors(logo(130, 95, white, three_shapes(), 4, 12), {});
    ASSERT_EQ(sep.colours.size(), 3u);
    EXPECT_LT(delta_e(sep.colours[0], green), 3.0);
    EXPECT_LT(delta_e(sep.colours[1], blue), 3.0);
    EXPECT_LT(delta_e(sep.colours[2], red), 3.0);
    // Through the whole pipeline: three shapes, one per layer, no stray layer.
    DigitizeOptions o;
    o.pipeline.threads = 1;
    const Design d = digitize_image(logo(130, 95, white, three_shapes(), 4, 12), o).design;
    ASSERT_EQ(d.layers.size(), 3u);
    ASSERT_EQ(d.shapes.size(), 3u);
    for (const auto& s : d.shapes) EXPECT_EQ(s.holes, 0);
}

TEST(Colors, ForcedNumberOfColours) {
    ColorOptions c;
    c.colors = 2;
    const ColorSeparation sep = separate_colors(logo(130, 95, white, three_shapes(), 4), c);
    ASSERT_EQ(sep.colours.size(), 2u);
    EXPECT_EQ(sep.colours[0], green);
    EXPECT_EQ(sep.colours[1], blue);
    // The red pixels join the nearest of the two.
    EXPECT_EQ(count_label(sep.image, -1) + count_label(sep.image, 0) + count_label(sep.image, 1), 130 * 95);
    EXPECT_GT(count_label(sep.image, 1), 41 * 31);
    // One colour: the foreground rule, one layer in the image's colour.
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.colors.colors = 1;
    const Design d = digitize_image(logo(130, 95, white, three_shapes(), 4), o).design;
    ASSERT_EQ(d.layers.size(), 1u);
    EXPECT_EQ(d.shapes.size(), 3u);
    EXPECT_TRUE(d.layers[0].from_image);
}

TEST(Colors, NestedShapesAreSewnAfterWhatHoldsThem) {
    // A blue disk holding a yellow disk holding a red square; the red one is
    // the largest layer but must still come last.
    const std::vector<Paint> paints = {{disk(60, 60, 50), blue}, {disk(60, 60, 40), yellow}, {rect(35, 35, 85, 85), red}};
    DigitizeOptions o;
    o.pipeline.threads = 1;
    const Design d = digitize_image(logo(121, 121, white, paints, 4), o).design;
    ASSERT_EQ(d.layers.size(), 3u);
    EXPECT_EQ(d.layers[0].thread, (Thread{30, 60, 200, "#1e3cc8"}));
    EXPECT_EQ(d.layers[1].thread, (Thread{250, 210, 0, "#fad200"}));
    EXPECT_EQ(d.layers[2].thread, (Thread{220, 30, 40, "#dc1e28"}));
    ASSERT_EQ(d.shapes.size(), 3u);
    EXPECT_EQ(d.shapes[0].layer, 0);
    EXPECT_EQ(d.shapes[0].holes, 1);  // the blue ring around the yellow
    EXPECT_EQ(d.shapes[1].holes, 1);
    EXPECT_EQ(d.shapes[2].holes, 0);
}

TEST(Colors, ShapeWithHolesKeepsThemAsBackground) {
    // A black ring and a black bar through a white disk-shaped hole: the hole
    // shows the background, which is no layer.
    const std::vector<Paint> paints = {{ring(60, 60, 20, 45), black}};
    DigitizeOptions o;
    o.pipeline.threads = 1;
    const Design d = digitize_image(logo(121, 121, white, paints, 4), o).design;
    ASSERT_EQ(d.layers.size(), 1u);
    EXPECT_EQ(d.layers[0].thread.name, "#000000");
    ASSERT_EQ(d.shapes.size(), 1u);
    EXPECT_EQ(d.shapes[0].holes, 1);
}

TEST(Colors, AlphaIsTheBackground) {
    const ColorSeparation sep = separate_colors(logo(130, 95, black, three_shapes(), 4, 0, true), {});
    ASSERT_EQ(sep.colours.size(), 3u);
    EXPECT_EQ(sep.colours[2], red);
    // No pixel of the transparent black becomes a layer.
    EXPECT_NEAR(double(count_label(sep.image, -1)), 130.0 * 95 - 41 * 31 - M_PI * 22 * 22 - 91 * 21, 300);
}

TEST(Colors, SpecksAreDroppedAndPinholesFilled) {
    // A 3 x 3 blue speck on white, a 3 x 3 red speck inside the green bar,
    // and a 3 x 3 pinhole in the red rectangle. (Smaller ones never get that
    // far: a pixel with no flat pixel of its colour near it takes the colour
    // around it.)
    std::vector<Paint> paints = three_shapes();
    paints.push_back({rect(70, 5, 72, 7), blue});
    paints.push_back({rect(60, 70, 62, 72), red});
    paints.push_back({rect(30, 20, 32, 22), white});
    ColorSeparation sep = separate_colors(logo(130, 95, white, paints, 1), {});
    ASSERT_EQ(sep.colours.size(), 3u);
    const SpeckReport r = drop_specks(sep.image, 10);
    EXPECT_EQ(r.specks, 2);
    EXPECT_EQ(r.speck_pixels, 18);
    EXPECT_EQ(r.pinholes, 1);
    EXPECT_EQ(r.pinhole_pixels, 9);
    EXPECT_EQ(sep.image.at(71, 6), -1);
    EXPECT_EQ(sep.image.at(61, 71), 0);  // green again
    EXPECT_EQ(sep.image.at(31, 21), 2);  // red again
    // Through digitize at 10 px/mm (0.1 mm2 = 10 pixels): reported in the design.
    DigitizeOptions o;
    o.pipeline.threads = 1;
    const Design d = digitize_image(logo(130, 95, white, paints, 1), o).design;
    EXPECT_EQ(d.shapes.size(), 3u);
    EXPECT_EQ(d.specks.shapes, 2);
    EXPECT_EQ(d.specks.holes, 1);
    EXPECT_EQ(d.min_area_mm2, 0.1);
    for (const auto& s : d.shapes) EXPECT_EQ(s.holes, 0);
}

TEST(Colors, LiesInsideOnlyInAHole) {
    Mask ringm(40, 40), inner(40, 40), beside(40, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const double d2 = (x - 20.0) * (x - 20) + (y - 20.0) * (y - 20);
            ringm.at(x, y) = d2 <= 18 * 18 && d2 >= 10 * 10;
            inner.at(x, y) = d2 <= 5 * 5;
        }
    beside.at(1, 1) = 1;
    const ShapeCrop a{{0, 0}, ringm, ringm.count()}, b{{0, 0}, inner, inner.count()}, c{{0, 0}, beside, 1};
    EXPECT_TRUE(lies_inside(b, a));
    EXPECT_FALSE(lies_inside(a, b));
    EXPECT_FALSE(lies_inside(c, a));  // in the ring's box, not in its hole
    // Nesting both ways breaks at the larger layer.
    const std::vector<LayeredCrop> shapes = {{a, 1}, {b, 0}};
    EXPECT_EQ(layer_order(shapes, 2), (std::vector<int>{1, 0}));
    const std::vector<LayeredCrop> both = {{a, 0}, {b, 1}, {a, 1}, {b, 0}};
    EXPECT_EQ(layer_order(both, 2).size(), 2u);
}

TEST(Colors, ColourChangesBetweenLayersInTheMachineFiles) {
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.width_mm = 40;
    Design d = digitize_image(logo(130, 95, white, three_shapes(), 4), o).design;
    d.stitches = sew_design(d);
    ASSERT_EQ(d.stitches.threads.size(), 3u);
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(d.stitches.threads[k], d.layers[k].thread);
    int changes = 0;
    for (const Stitch& s : d.stitches.stitches) changes += s.command == StitchCommand::color_change;
    EXPECT_EQ(changes, 2);
    // Every needle point of a block lies on (or within 3 pixels of) a shape
    // of its layer.
    auto near_layer = [&](Vec2 mm, int layer) {
        const Vec2 p = mm * d.px_per_mm;
        for (const auto& s : d.shapes) {
            if (s.layer != layer) continue;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) {
                    const int x = int(std::lround(p.x)) + dx - s.origin.x, y = int(std::lround(p.y)) + dy - s.origin.y;
                    if (x >= 0 && y >= 0 && x < s.width && y < s.height && s.labels[size_t(y) * s.width + x] >= 0) return true;
                }
        }
        return false;
    };
    int block = 0, off = 0;
    for (const Stitch& s : d.stitches.stitches) {
        if (s.command == StitchCommand::color_change) ++block;
        if (s.command == StitchCommand::stitch && !near_layer(s.at, block)) ++off;
    }
    EXPECT_EQ(off, 0);
    // DST: two colour changes; PES/PEC and JEF: the nearest palette colours.
    const test::DstFile dst = test::decode_dst(dst_bytes(d.stitches, "logo"));
    int dst_changes = 0;
    for (const auto& r : dst.records) dst_changes += r.kind == test::Rec::color_change;
    EXPECT_EQ(dst_changes, 2);
    EXPECT_EQ(dst.co, 2);
    const test::PesFile pes = test::decode_pes(pes_bytes(d.stitches, "logo"));
    ASSERT_EQ(pes.pec.palette.size(), 3u);
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(pes.pec.palette[k], machine::pec_palette_index(d.layers[k].thread));
    const test::JefFile jef = test::decode_jef(jef_bytes(d.stitches));
    ASSERT_EQ(jef.palette.size(), 3u);
    const std::vector<Thread> threads = {d.layers[0].thread, d.layers[1].thread, d.layers[2].thread};
    const std::vector<int> want = machine::jef_palette_indices(threads);
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(int(jef.palette[k]), want[k]);
}

TEST(Colors, LabRoundTrip) {
    for (Rgb8 c : {white, red, blue, green, yellow, black, Rgb8{128, 128, 128}, Rgb8{1, 254, 7}})
        EXPECT_EQ(to_srgb(to_lab(c)), c);
    EXPECT_NEAR(to_lab(white).l, 100.0, 1e-3);
    EXPECT_NEAR(to_lab(black).l, 0.0, 1e-9);
}

}  // namespace
}  // namespace satinflow
