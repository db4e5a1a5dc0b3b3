// Property tests of the whole pipeline (digitize and sew) on thousands of
// generated masks (mask_generators.hpp): random blobs, salt-and-pepper noise,
// thin lines, checkerboards, spirals, one-pixel diagonals, rings, rectangles
// and masks touching the border. For every mask nothing crashes and:
//  - every end of a segment boundary and of a direction line lies on the
//    boundary curve or segment boundary it names (evaluated here);
//  - no two direction lines, and no direction line and segment boundary, of
//    a shape cross (an orientation test of its own, not the pipeline's);
//  - every line names a region of its shape; regions without a line and
//    lines across a segment boundary are counted and stay under 0.1 %;
//  - every needle point is finite and inside the frame, and the stitches
//    cover the shapes (the share of shape pixels under the thread, over all
//    masks, and for every large shape on its own);
//  - the design file reads back to the same design.
// A failure names the generator and the seed and prints the mask.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "check/stitch_report.hpp"
#include "io/design_json.hpp"
#include "mask_generators.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "satinflow/sew.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

Vec2 end_point(const ShapeDesign& s, const LineEnd& e) {
    if (e.on == EndOn::boundary_curve) return s.boundary_curves.at(size_t(e.id)).bezier.eval(e.t);
    const SegmentBoundary& sb = s.segment_boundaries.at(size_t(e.id));
    return sb.a.pos + (sb.b.pos - sb.a.pos) * e.t;
}

double orient(Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// The segments' interiors meet in one point, clear of both segments' ends
// (ends that touch another line, as a direction line ending on a segment
// boundary does, are no crossing).
bool cross_clearly(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    const double eps = 1e-6 * (1 + norm(a1 - a0) * norm(b1 - b0));
    const double d1 = orient(a0, a1, b0), d2 = orient(a0, a1, b1), d3 = orient(b0, b1, a0), d4 = orient(b0, b1, a1);
    return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

struct Totals {
    int masks = 0, designs = 0, no_shape = 0, shapes = 0, lines = 0, segment_boundaries = 0, regions = 0;
    int line_crossings = 0;        // pairs of direction lines that cross: none allowed
    int boundary_crossings = 0;    // a direction line across a segment boundary: rare, counted
    int regions_without_line = 0;  // rare, counted (the stitches still cover them)
    double covered = 0, shape_pixels = 0;  // for the overall coverage
    double worst_large_coverage = 1;
};

// Everything checked for one mask (the messages carry `where`), added to `t`.
void check_mask(const std::string& where, const Mask& m, Totals& t) {
    ++t.masks;
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.px_per_mm = 4;
    DigitizeResult r;
    try {
        r = digitize_image(padded_image(m), o);
    } catch (const InputError& e) {
        // Only a mask without a shape worth sewing may be refused.
        const std::string what = e.what();
        EXPECT_TRUE(what.rfind("no shape", 0) == 0) << where << ": " << what << "\n" << rows_of(m);
        ++t.no_shape;
        return;
    }
    ++t.designs;
    Design& d = r.design;
    for (const ShapeDesign& s : d.shapes) {
        ++t.shapes;
        t.lines += int(s.direction_lines.size());
        t.segment_boundaries += int(s.segment_boundaries.size());
        const std::string at = where + " shape " + std::to_string(s.index);
        for (const SegmentBoundary& sb : s.segment_boundaries)
            for (const LineEnd* e : {&sb.a, &sb.b})
                ASSERT_LT(distance(end_point(s, *e), e->pos), 1e-6) << at << ": segment boundary " << sb.id << "\n"
                                                                     << rows_of(m);
        for (const DirectionLine& l : s.direction_lines) {
            for (const LineEnd* e : {&l.a, &l.b})
                ASSERT_LT(distance(end_point(s, *e), e->pos), 1e-6) << at << ": direction line " << l.id << "\n"
                                                                     << rows_of(m);
            ASSERT_GE(l.region, 0) << at;
            ASSERT_LT(l.region, int(s.regions.size())) << at;
        }
        for (size_t i = 0; i < s.direction_lines.size(); ++i) {
            const DirectionLine& a = s.direction_lines[i];
            for (size_t j = i + 1; j < s.direction_lines.size(); ++j) {
                const DirectionLine& b = s.direction_lines[j];
                const bool cross = cross_clearly(a.a.pos, a.b.pos, b.a.pos, b.b.pos);
                t.line_crossings += cross;
                EXPECT_FALSE(cross)
                    << at << ": direction lines " << i << " and " << j << " cross: (" << a.a.pos.x << ", "
                    << a.a.pos.y << ")-(" << a.b.pos.x << ", " << a.b.pos.y << ") and (" << b.a.pos.x << ", "
                    << b.a.pos.y << ")-(" << b.b.pos.x << ", " << b.b.pos.y << "), kinds " << int(a.kind) << " "
                    << int(b.kind) << " regions " << a.region << " " << b.region << "\n" << rows_of(m);
            }
            for (const SegmentBoundary& sb : s.segment_boundaries) {
                if (!cross_clearly(a.a.pos, a.b.pos, sb.a.pos, sb.b.pos)) continue;
                ++t.boundary_crossings;
                std::printf("  %s: direction line %zu (kind %d) crosses segment boundary %d\n", at.c_str(), i,
                            int(a.kind), sb.id);
            }
        }
        t.regions += int(s.regions.size());
        std::vector<int> lines_in(s.regions.size(), 0);
        for (const DirectionLine& l : s.direction_lines) ++lines_in[size_t(l.region)];
        for (size_t k = 0; k < s.regions.size(); ++k) {
            if (lines_in[k] > 0) continue;
            ++t.regions_without_line;
            std::printf("  %s: region %zu has no direction line\n", at.c_str(), k);
        }
    }

    d.stitches = sew_design(d);
    const double w_mm = d.working_width / d.px_per_mm, h_mm = d.working_height / d.px_per_mm;
    for (const Stitch& st : d.stitches.stitches) {
        ASSERT_TRUE(std::isfinite(st.at.x) && std::isfinite(st.at.y)) << where;
        ASSERT_TRUE(st.at.x >= -0.5 / d.px_per_mm - 1e-9 && st.at.x <= w_mm && st.at.y >= -0.5 / d.px_per_mm - 1e-9 &&
                    st.at.y <= h_mm)
            << where << ": needle point (" << st.at.x << ", " << st.at.y << ") outside the frame";
    }
    const StitchReport rep = measure_stitches(d.stitches, d);
    double area = 0;
    for (const ShapeDesign& s : d.shapes) area += double(s.area);
    t.covered += rep.coverage * area;
    t.shape_pixels += area;
    // One large shape (over 12 x 12 mm of pixels): covered on its own.
    if (d.shapes.size() == 1 && d.shapes[0].area > 48 * 48) {
        EXPECT_GE(rep.coverage, 0.9) << where << ": coverage " << rep.coverage << "\n" << rows_of(m);
        t.worst_large_coverage = std::min(t.worst_large_coverage, rep.coverage);
    }

    // The file's text is written as it is produced; it must be the dump of
    // the document built as values, and read back to the same design.
    const std::string text = design_file(d);
    EXPECT_TRUE(text == design_to_json(d).dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n")
        << where << ": the design file is not the dump of the design's document";
    const Design back = design_from_json(nlohmann::json::parse(text));
    EXPECT_TRUE(back == d) << where << ": the design file does not read back to the same design";
}

// `min_coverage`: of all shape pixels together (strokes thinner than the
// thread, as one-pixel lines at 4 px/mm are, get a running stitch and are
// covered less).
void run(const std::string& name, const Generator& gen, unsigned base, int count, double min_coverage = 0.85) {
    Totals t;
    for (int k = 0; k < count; ++k) {
        const unsigned seed = base + unsigned(k);
        std::mt19937 g(seed);
        const Mask m = gen(g);
        check_mask(name + " seed " + std::to_string(seed), m, t);
        if (::testing::Test::HasFatalFailure()) return;
    }
    const double coverage = t.shape_pixels > 0 ? t.covered / t.shape_pixels : 1;
    std::printf("[ %s ] %d masks, %d designs (%d without a shape), %d shapes, %d regions, %d segment boundaries, %d "
                "direction lines; %d crossing pairs of lines, %d lines across a segment boundary, %d regions without "
                "a line; coverage %.3f overall, %.3f at worst for one large shape\n",
                name.c_str(), t.masks, t.designs, t.no_shape, t.shapes, t.regions, t.segment_boundaries, t.lines,
                t.line_crossings, t.boundary_crossings, t.regions_without_line, coverage, t.worst_large_coverage);
    EXPECT_EQ(t.line_crossings, 0) << name;
    EXPECT_LE(t.boundary_crossings, std::max(1, t.lines / 1000)) << name;
    EXPECT_LE(t.regions_without_line, std::max(1, t.regions / 1000)) << name;
    EXPECT_GE(coverage, min_coverage) << name;
    EXPECT_GT(t.designs, count / 2) << name;
}

TEST(RandomDesigns, Blobs) { run("blobs", gen_blobs, 2100000, 600); }
TEST(RandomDesigns, SaltAndPepper) { run("noise", gen_noise, 2200000, 600); }
TEST(RandomDesigns, ThinLines) { run("lines", gen_lines, 2300000, 600, 0.2); }
TEST(RandomDesigns, Checkerboards) { run("checker", gen_checker, 2400000, 500); }
TEST(RandomDesigns, Spirals) { run("spiral", gen_spiral, 2500000, 300); }
TEST(RandomDesigns, Diagonals) { run("diagonals", gen_diagonals, 2600000, 600, 0.2); }
TEST(RandomDesigns, Rings) { run("rings", gen_rings, 2700000, 600); }
TEST(RandomDesigns, Rectangles) { run("rects", gen_rects, 2800000, 600); }
TEST(RandomDesigns, TouchingTheBorder) { run("border", gen_border, 2900000, 600); }

}  // namespace
