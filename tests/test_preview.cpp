// Tests of the stitch plan preview: the PNG is decoded with libpng and its
// pixels are read on and off the thread, for a plan of long stitches in two
// colours.
#include <gtest/gtest.h>

#include <png.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "preview/preview.hpp"
#include "preview/surface_png.hpp"
#include "satinflow/error.hpp"

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

struct Rgba {
    int r, g, b, a;
    bool operator==(const Rgba&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Rgba& c) {
    return os << "(" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ")";
}

struct Picture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    Rgba at(int x, int y) const {
        const uint8_t* p = rgba.data() + (size_t(y) * width + x) * 4;
        return {p[0], p[1], p[2], p[3]};
    }
    // The pixel whose centre is the point (x, y) mm.
    Rgba at_mm(double x, double y, double px_per_mm) const {
        return at(int(std::lround(x * px_per_mm)), int(std::lround(y * px_per_mm)));
    }
};

Picture decode(const std::string& png) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&image, png.data(), png.size()))
        throw std::runtime_error(std::string("libpng: ") + image.message);
    image.format = PNG_FORMAT_RGBA;
    Picture p;
    p.width = int(image.width);
    p.height = int(image.height);
    p.rgba.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, p.rgba.data(), 0, nullptr))
        throw std::runtime_error(std::string("libpng: ") + image.message);
    return p;
}

constexpr Rgba white{255, 255, 255, 255};
const Thread red{200, 30, 30, "red"};
const Thread blue{30, 60, 200, "blue"};

// 30 x 20 mm: a red stitch along y = 5 from x = 2 to 28 and back, then a
// jump across the middle to the blue block, which sews along y = 15.
StitchPlan two_colours() {
    StitchPlan plan;
    plan.width_mm = 30;
    plan.height_mm = 20;
    plan.threads = {red, blue};
    auto add = [&](double x, double y, StitchCommand c) { plan.stitches.push_back({{x, y}, c, StitchRole::satin}); };
    add(2, 5, StitchCommand::jump);
    add(2, 5, StitchCommand::stitch);
    add(28, 5, StitchCommand::stitch);
    add(2, 5, StitchCommand::stitch);
    add(2, 5, StitchCommand::trim);
    add(2, 5, StitchCommand::color_change);
    add(28, 15, StitchCommand::jump);
    add(28, 15, StitchCommand::stitch);
    add(2, 15, StitchCommand::stitch);
    return plan;
}

Rgba rgba(const Thread& t) { return {t.r, t.g, t.b, 255}; }

// Pixels on the jump from (2, 5) to (28, 15) away from both blocks that are
// not white.
int marked_on_jump(const Picture& p, double ppm) {
    int n = 0;
    for (int k = 0; k <= 200; ++k) {
        const double t = 0.2 + 0.6 * k / 200.0;
        n += p.at_mm(2 + 26 * t, 5 + 10 * t, ppm) != white;
    }
    return n;
}

}  // namespace

TEST(Preview, SizeFollowsFrameAndResolution) {
    for (double ppm : {10.0, 20.0, 7.5}) {
        PreviewOptions o;
        o.px_per_mm = ppm;
        const Picture p = decode(preview_png(two_colours(), o));
        EXPECT_EQ(p.width, int(std::ceil(30 * ppm))) << ppm;
        EXPECT_EQ(p.height, int(std::ceil(20 * ppm))) << ppm;
    }
    // A frame that ends inside a pixel gets that pixel.
    StitchPlan part;
    part.width_mm = 10.05;
    part.height_mm = 3.01;
    const Picture q = decode(preview_png(part, {}));
    EXPECT_EQ(q.width, 101);
    EXPECT_EQ(q.height, 31);
    // A frame of whole working pixels keeps exactly that many.
    StitchPlan plan;
    plan.width_mm = 123 / 10.0;
    plan.height_mm = 7 / 10.0;
    const Picture p = decode(preview_png(plan, {}));
    EXPECT_EQ(p.width, 123);
    EXPECT_EQ(p.height, 7);
}

TEST(Preview, ThreadColoursOnTheStitchesWhiteElsewhere) {
    PreviewOptions o;
    o.px_per_mm = 20;  // the 0.4 mm thread is 8 pixels wide
    const Picture p = decode(preview_png(two_colours(), o));
    // 0.1 mm off the middle of each stitch: the thread's own colour (the
    // sheen is narrower, the darker rim farther out).
    for (double x : {5.0, 15.0, 25.0}) {
        EXPECT_EQ(p.at_mm(x, 5.1, 20), rgba(red)) << x;
        EXPECT_EQ(p.at_mm(x, 4.9, 20), rgba(red)) << x;
        EXPECT_EQ(p.at_mm(x, 15.1, 20), rgba(blue)) << x;
        EXPECT_EQ(p.at_mm(x, 14.9, 20), rgba(blue)) << x;
    }
    // Along the middle: lighter than the thread, still its hue.
    const Rgba sheen = p.at_mm(15, 5, 20);
    EXPECT_GT(sheen.r, red.r);
    EXPECT_GT(sheen.g, red.g);
    EXPECT_GT(sheen.r, sheen.g);
    // At the edge of the thread: darker than the thread.
    const Rgba rim = p.at_mm(15, 5.175, 20);
    EXPECT_LT(rim.r, red.r);
    // Off the thread: white, also just past the round end of the stitch.
    EXPECT_EQ(p.at_mm(15, 10, 20), white);
    EXPECT_EQ(p.at_mm(15, 5.4, 20), white);
    EXPECT_EQ(p.at_mm(28.4, 5, 20), white);
    EXPECT_EQ(p.at_mm(1.6, 15, 20), white);
    EXPECT_NE(p.at_mm(28.1, 5, 20), white);  // the round cap
    EXPECT_EQ(p.at(0, 0), white);
    EXPECT_EQ(p.at(p.width - 1, p.height - 1), white);
}

TEST(Preview, LaterBlocksPastTheLastThreadKeepIt) {
    StitchPlan plan = two_colours();
    plan.threads = {red};
    PreviewOptions o;
    o.px_per_mm = 20;
    const Picture p = decode(preview_png(plan, o));
    EXPECT_EQ(p.at_mm(15, 15.1, 20), rgba(red));
}

TEST(Preview, JumpsOnlyWhenAsked) {
    PreviewOptions o;
    o.px_per_mm = 10;
    EXPECT_EQ(marked_on_jump(decode(preview_png(two_colours(), o)), 10), 0);
    o.show_jumps = true;
    const int marked = marked_on_jump(decode(preview_png(two_colours(), o)), 10);
    EXPECT_GT(marked, 20);
    EXPECT_LT(marked, 190);  // dashed: gaps stay white
}

TEST(Preview, NeedlePointsOnlyWhenAsked) {
    PreviewOptions o;
    o.px_per_mm = 20;
    const Picture plain = decode(preview_png(two_colours(), o));
    o.show_needle_points = true;
    const Picture dots = decode(preview_png(two_colours(), o));
    for (auto [x, y] : {std::pair{28.0, 5.0}, {28.0, 15.0}, {2.0, 15.0}}) {
        const Rgba d = dots.at_mm(x, y, 20);
        EXPECT_LT(d.r, 40) << x << "," << y;
        EXPECT_LT(d.b, 40) << x << "," << y;
        EXPECT_NE(plain.at_mm(x, y, 20), d) << x << "," << y;
    }
    EXPECT_EQ(dots.at_mm(15, 5.1, 20), rgba(red));  // between needle points
}

TEST(Preview, SameBytesEveryTimeAndWrittenAsIs) {
    PreviewOptions o;
    o.show_jumps = true;
    o.show_needle_points = true;
    const std::string a = preview_png(two_colours(), o), b = preview_png(two_colours(), o);
    ASSERT_GT(a.size(), 8u);
    EXPECT_EQ(a.substr(1, 3), "PNG");
    EXPECT_EQ(a, b);
    o.show_jumps = false;
    EXPECT_NE(preview_png(two_colours(), o), a);

    const fs::path dir = fs::temp_directory_path() / ("satinflow-preview-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "plan.png";
    o.show_jumps = true;
    write_preview(file.string(), two_colours(), o);
    std::ifstream in(file, std::ios::binary);
    const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(back, a);
    EXPECT_THROW(write_preview((dir / "missing" / "plan.png").string(), two_colours(), o), OutputError);
    fs::remove_all(dir);
}

TEST(Preview, EmptyPlanIsASmallBlankPicture) {
    const Picture p = decode(preview_png(StitchPlan{}, {}));
    EXPECT_EQ(p.width, 1);
    EXPECT_EQ(p.height, 1);
    EXPECT_EQ(p.at(0, 0), white);

    StitchPlan framed;
    framed.width_mm = 5;
    framed.height_mm = 4;
    const Picture f = decode(preview_png(framed, {}));
    ASSERT_EQ(f.width, 50);
    ASSERT_EQ(f.height, 40);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) ASSERT_EQ(f.at(x, y), white) << x << "," << y;
}

TEST(Preview, StitchesFarOutsideTheFrameAreCutOff) {
    // Two stitches that leave the frame, to 1000 km and to 10 m along the
    // same directions: the picture is the same.
    auto plan = [](double reach) {
        StitchPlan p = two_colours();
        p.stitches.push_back({{2 - 5 * reach, 15 + 3 * reach}, StitchCommand::stitch, StitchRole::satin});
        p.stitches.push_back({{2 + 4 * reach, 15 + 3 * reach}, StitchCommand::stitch, StitchRole::satin});
        return p;
    };
    PreviewOptions o;
    o.px_per_mm = 20;
    const Picture far = decode(preview_png(plan(2e8), o)), near = decode(preview_png(plan(2e3), o));
    ASSERT_EQ(far.rgba.size(), near.rgba.size());
    int differ = 0;
    for (size_t i = 0; i < far.rgba.size(); ++i) differ += std::abs(far.rgba[i] - near.rgba[i]) > 2;
    EXPECT_EQ(differ, 0);
    EXPECT_EQ(far.at_mm(15, 5.1, 20), rgba(red));
    EXPECT_EQ(far.at_mm(15, 15.1, 20), rgba(blue));
    EXPECT_NE(far.at_mm(1, 15.6, 20), white);  // the far stitch on its way out
    EXPECT_EQ(far.at_mm(15, 19, 20), white);
}

TEST(Preview, RefusesHugePicturesAndBadOptions) {
    StitchPlan plan;
    plan.width_mm = 10001;
    plan.height_mm = 10000;
    PreviewOptions o;
    o.px_per_mm = 1;  // 1.0001e8 pixels
    EXPECT_THROW(preview_png(plan, o), InputError);
    plan.width_mm = 40000;
    plan.height_mm = 1;  // under 1e8 pixels, but too wide for Cairo
    EXPECT_THROW(preview_png(plan, o), InputError);
    plan.width_mm = 100;
    plan.height_mm = 100;
    o.px_per_mm = 1e4;
    EXPECT_THROW(preview_png(plan, o), InputError);
    o.px_per_mm = 0;
    EXPECT_THROW(preview_png(plan, o), InputError);
    o.px_per_mm = 10;
    o.thread_width_mm = -1;
    EXPECT_THROW(preview_png(plan, o), InputError);
    o.thread_width_mm = 0.4;
    EXPECT_NO_THROW(preview_png(plan, o));
    plan.stitches.push_back({{std::nan(""), 1}, StitchCommand::stitch, StitchRole::satin});
    EXPECT_THROW(preview_png(plan, o), InputError);
    plan.stitches.clear();
    plan.height_mm = -1;
    EXPECT_THROW(preview_png(plan, o), InputError);
}

TEST(Preview, PaleThreadsOnDarkFabric) {
    StitchPlan plan = two_colours();
    const Picture p = decode(preview_png(plan));
    EXPECT_EQ(p.at(0, 0), white);
    plan.threads[1] = {255, 255, 255, "white"};
    const Picture q = decode(preview_png(plan, {}));
    const Rgba fabric = q.at(0, 0);
    EXPECT_LT(fabric.r, 80);
    EXPECT_EQ(q.at_mm(15, 10, 10), fabric);
    EXPECT_EQ(q.at_mm(15, 14.9, 10), (Rgba{255, 255, 255, 255}));  // the white thread shows
}

// The picture is drawn in bands of rows, one a thread: every thread count
// must give the same bytes. Random stitches cross the bands' edges at every
// angle, some just miss a band with their round caps, some start off the
// picture; jumps and needle points are drawn too.
TEST(Preview, SameBytesOnAnyNumberOfThreads) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-3, 43), y(-3, 33), step(-4, 4);
    for (int trial = 0; trial < 4; ++trial) {
        StitchPlan plan;
        plan.width_mm = 40;
        plan.height_mm = 30;
        plan.threads = {red, blue};
        Vec2 at{x(rng), y(rng)};
        plan.stitches.push_back({at, StitchCommand::jump, StitchRole::jump});
        for (int i = 0; i < 1500; ++i) {
            if (i % 300 == 299) {
                plan.stitches.push_back({at, StitchCommand::color_change, StitchRole::satin});
                at = {x(rng), y(rng)};
                plan.stitches.push_back({at, StitchCommand::jump, StitchRole::jump});
            }
            at = i % 3 ? Vec2{at.x + step(rng), at.y + step(rng)} : Vec2{x(rng), at.y + step(rng) / 8};
            plan.stitches.push_back({at, StitchCommand::stitch, StitchRole::satin});
        }
        PreviewOptions o;
        o.px_per_mm = trial % 2 ? 7.3 : 10;
        o.show_jumps = trial >= 2;
        o.show_needle_points = trial >= 2;
        o.threads = 1;
        const std::string one = preview_png(plan, o);
        for (int threads : {2, 3, 8}) {
            o.threads = threads;
            EXPECT_TRUE(preview_png(plan, o) == one) << "trial " << trial << ", " << threads << " threads";
        }
    }
}

// The PNG writer against Cairo's own: both encodings of random surfaces,
// opaque and not (premultiplied colours, any alpha), decode to the same
// pixels. An opaque picture is written as RGB.
TEST(Preview, PngHoldsTheSurfacesPixelsAsCairoWritesThem) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 6; ++trial) {
        const bool opaque = trial % 2 == 0;
        const int w = 1 + int(rng() % 90), h = 1 + int(rng() % 60);
        cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
        ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
        cairo_surface_flush(s);
        unsigned char* data = cairo_image_surface_get_data(s);
        const int stride = cairo_image_surface_get_stride(s);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const uint32_t a = opaque ? 255 : rng() % 256;
                auto c = [&] { return a == 0 ? 0u : uint32_t(rng() % (a + 1)); };
                const uint32_t r = c(), g = c(), b = c();
                reinterpret_cast<uint32_t*>(data + ptrdiff_t(y) * stride)[x] = a << 24 | r << 16 | g << 8 | b;
            }
        cairo_surface_mark_dirty(s);
        std::string theirs;
        ASSERT_EQ(cairo_surface_write_to_png_stream(
                      s,
                      [](void* closure, const unsigned char* bytes, unsigned int n) {
                          static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(bytes), n);
                          return CAIRO_STATUS_SUCCESS;
                      },
                      &theirs),
                  CAIRO_STATUS_SUCCESS);
        const std::string ours = surface_png(s);
        cairo_surface_destroy(s);
        EXPECT_EQ(uint8_t(ours.at(25)), opaque ? 2 : 6) << "colour type";
        const Picture a = decode(ours), b = decode(theirs);
        EXPECT_EQ(a.width, w);
        EXPECT_EQ(a.height, h);
        EXPECT_TRUE(a.rgba == b.rgba) << "trial " << trial;
    }
}
