// The design (segmentation and direction lines) on real inputs: every letter
// and digit of Liberation Sans and Serif, regular and bold, and the MPEG-7
// silhouettes. Checked independently of the quality check where a property
// is simple: regions cover the shape exactly, every end lies on what it
// names, every region has a line, lines stay inside the shape.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/design_json.hpp"
#include "raster/image_io.hpp"
#include "satinflow/check.hpp"
#include "satinflow/digitize.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

DigitizeResult digitize_mask(const Mask& m, const DigitizeOptions& o = {}) {
    DigitizeOptions opt = o;
    opt.pipeline.threads = 1;
    return digitize_image(padded_image(m), opt);
}

Vec2 end_point_of(const ShapeDesign& s, const LineEnd& e) {
    if (e.on == EndOn::boundary_curve) return s.boundary_curves.at(e.id).bezier.eval(e.t);
    const auto& sb = s.segment_boundaries.at(e.id);
    return sb.a.pos + (sb.b.pos - sb.a.pos) * e.t;
}

// Properties every design must have; returns the number of problems (and
// reports each through gtest).
void expect_sound(const DigitizeResult& r, const std::string& name) {
    SCOPED_TRACE(name);
    // The design file reads back to the same design.
    EXPECT_TRUE(design_from_json(design_to_json(r.design)) == r.design);
    const QualityReport q = check_design(r.design);
    EXPECT_EQ(q.error3_crossings, 0);
    EXPECT_EQ(q.error4_regions_without_lines, 0);
    EXPECT_EQ(q.ends_off_boundary, 0);
    for (const auto& f : q.findings)
        if (f.what != "error6") ADD_FAILURE() << f.what << ": " << f.detail;
    ASSERT_EQ(r.design.shapes.size(), r.skeleton.shapes.size());
    for (size_t k = 0; k < r.design.shapes.size(); ++k) {
        const ShapeDesign& s = r.design.shapes[k];
        const ShapeSkeleton& sk = r.skeleton.shapes[k];
        // Regions cover the shape exactly.
        ASSERT_EQ(s.labels.size(), size_t(sk.mask.width) * sk.mask.height);
        std::vector<int64_t> area(s.regions.size(), 0);
        for (int y = 0; y < sk.mask.height; ++y)
            for (int x = 0; x < sk.mask.width; ++x) {
                const int v = s.labels[size_t(y) * sk.mask.width + x];
                if (!sk.mask.at(x, y)) {
                    EXPECT_EQ(v, -1) << "label outside the shape at " << x << "," << y;
                    continue;
                }
                ASSERT_GE(v, 0) << "unlabelled shape pixel at " << x << "," << y;
                ASSERT_LT(v, int(s.regions.size()));
                ++area[v];
            }
        ASSERT_FALSE(s.regions.empty());
        for (const auto& reg : s.regions) {
            EXPECT_EQ(reg.area, area[reg.id]);
            EXPECT_GT(reg.area, 0);
            EXPECT_FALSE(reg.direction_lines.empty()) << "region " << reg.id;
            EXPECT_FALSE(reg.outline.empty());
        }
        // Ends lie on what they name.
        for (const auto& sb : s.segment_boundaries)
            for (const LineEnd* e : {&sb.a, &sb.b}) {
                EXPECT_EQ(e->on, EndOn::boundary_curve);
                EXPECT_LT(distance(end_point_of(s, *e), e->pos), 1e-6) << "segment boundary " << sb.id;
            }
        for (const auto& l : s.direction_lines) {
            for (const LineEnd* e : {&l.a, &l.b})
                EXPECT_LT(distance(end_point_of(s, *e), e->pos), 1e-6) << "direction line " << l.id;
            // The line's middle is in the shape (within a pixel) and in its region.
            const Vec2 m = (l.a.pos + l.b.pos) * 0.5;
            bool inside = false, in_region = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int x = int(std::lround(m.x)) + dx - sk.origin.x, y = int(std::lround(m.y)) + dy - sk.origin.y;
                    if (x < 0 || y < 0 || x >= sk.mask.width || y >= sk.mask.height) continue;
                    inside = inside || sk.mask.at(x, y);
                    in_region = in_region || s.labels[size_t(y) * sk.mask.width + x] == l.region;
                }
            EXPECT_TRUE(inside) << "direction line " << l.id << " middle outside the shape";
            EXPECT_TRUE(in_region) << "direction line " << l.id << " middle not in region " << l.region;
        }
    }
}

}  // namespace

TEST(Design, LiberationLettersAndDigits) {
    const std::string chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    for (const char* font : {"LiberationSans-Regular.ttf", "LiberationSans-Bold.ttf", "LiberationSerif-Regular.ttf",
                             "LiberationSerif-Bold.ttf"}) {
        const std::string path = liberation_font(font);
        ASSERT_FALSE(path.empty()) << font << " missing (Debian fonts-liberation)";
        for (char ch : chars) {
            const Mask m = render_glyph(path, char32_t(ch), 200);
            expect_sound(digitize_mask(m), std::string(font) + " '" + ch + "'");
        }
    }
}

TEST(Design, Mpeg7Silhouettes) {
    int n = 0;
    for (const auto& p : shared_images()) {
        DigitizeOptions o;
        o.pipeline.threads = 1;
        expect_sound(digitize_file(p.string(), o), p.filename().string());
        ++n;
    }
    EXPECT_GT(n, 10);
}
