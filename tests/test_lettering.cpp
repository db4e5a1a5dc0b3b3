// Lettering: the rendering size chosen from the ink's height or width, and
// letters sewn in reading order.
#include <gtest/gtest.h>

#include "satinflow/digitize.hpp"
#include "satinflow/sew.hpp"
#include "satinflow/text.hpp"

namespace satinflow {
namespace {

// Rows and columns holding a pixel over half.
std::pair<int, int> ink_extent(const Image& im) {
    int y0 = im.height, y1 = -1, x0 = im.width, x1 = -1;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            if (im.pixel(x, y)[0] > 32767) y0 = std::min(y0, y), y1 = std::max(y1, y), x0 = std::min(x0, x), x1 = std::max(x1, x);
    return {x1 - x0 + 1, y1 - y0 + 1};
}

TEST(Lettering, SizeFromTheInkHeightOrWidth) {
    for (double h : {60.0, 100.0, 250.0}) {
        TextOptions o;
        o.height_px = h;
        o.min_em_px = 8;
        const RenderedText t = render_text("Satin Hq", o);
        EXPECT_NEAR(ink_extent(t.image).second, h, 2.0) << h;
    }
    TextOptions o;
    o.width_px = 400;
    const RenderedText t = render_text("Satin", o);
    EXPECT_NEAR(ink_extent(t.image).first, 400, 3.0);
    // Small text is rendered at min_em_px at least.
    o = {};
    o.height_px = 20;
    const RenderedText small = render_text("Satin", o);
    EXPECT_EQ(small.em_px, 96);
    EXPECT_GT(ink_extent(small.image).second, 60);
}

// The order in which a stitch plan first reaches each shape.
std::vector<int> sewing_order(const Design& d) {
    std::vector<int> order;
    for (const Stitch& s : d.stitches.stitches) {
        if (s.command != StitchCommand::stitch || s.role == StitchRole::travel || s.role == StitchRole::lock) continue;
        const Vec2 p = s.at * d.px_per_mm;
        for (const auto& sh : d.shapes) {
            const int x = int(std::lround(p.x)) - sh.origin.x, y = int(std::lround(p.y)) - sh.origin.y;
            if (x < 0 || y < 0 || x >= sh.width || y >= sh.height || sh.labels[size_t(y) * sh.width + x] < 0) continue;
            if (std::find(order.begin(), order.end(), sh.index) == order.end()) order.push_back(sh.index);
        }
    }
    return order;
}

TEST(Lettering, LettersSewnInReadingOrder) {
    // Two lines; the lower-left letter comes first in raster order of the
    // image for neither line's order to be an accident.
    TextOptions to;
    to.height_px = 200;
    const RenderedText t = render_text("TLVH\nXWEZ", to);
    DigitizeOptions o;
    o.one_layer = true;
    Design d = digitize_image(t.image, o).design;
    ASSERT_EQ(d.shapes.size(), 8u);
    StitchOptions so;
    so.order = ShapeOrder::reading;
    d.stitches = sew_design(d, so);
    const std::vector<int> order = sewing_order(d);
    ASSERT_EQ(order.size(), 8u);
    // Expected: by line (top first), then by the shape's horizontal middle.
    std::vector<int> want(8);
    for (int k = 0; k < 8; ++k) want[k] = k;
    std::sort(want.begin(), want.end(), [&](int a, int b) {
        const auto& A = d.shapes[a];
        const auto& B = d.shapes[b];
        const bool top_a = A.origin.y + A.height / 2 < t.image.height / 2, top_b = B.origin.y + B.height / 2 < t.image.height / 2;
        if (top_a != top_b) return top_a;
        return A.origin.x + A.width / 2.0 < B.origin.x + B.width / 2.0;
    });
    EXPECT_EQ(order, want);
}

}  // namespace
}  // namespace satinflow
