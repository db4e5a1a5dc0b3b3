// Direction lines edited by hand (edit.hpp): a set line passes through its
// centre at its angle and ends on the boundary or on a segment boundary of
// its region (checked against the curves themselves); adds and deletes keep
// ids equal to indices and the regions' lists in step; a refused edit leaves
// the design as it was; the edited design sews, differently.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "satinflow/digitize.hpp"
#include "satinflow/edit.hpp"
#include "satinflow/error.hpp"
#include "satinflow/sew.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

DigitizeResult digitize_mask(const Mask& m) {
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.px_per_mm = 4;
    return digitize_image(padded_image(m), o);
}

// A T: a bar and a stem, so there is a segment boundary between two regions.
Mask t_shape() {
    Mask m(160, 160);
    for (int y = 20; y < 60; ++y)
        for (int x = 20; x < 140; ++x) m.at(x, y) = 1;
    for (int y = 60; y < 140; ++y)
        for (int x = 65; x < 95; ++x) m.at(x, y) = 1;
    return m;
}

Vec2 end_point(const ShapeDesign& s, const LineEnd& e) {
    if (e.on == EndOn::boundary_curve) return s.boundary_curves.at(size_t(e.id)).bezier.eval(e.t);
    const SegmentBoundary& sb = s.segment_boundaries.at(size_t(e.id));
    return sb.a.pos + (sb.b.pos - sb.a.pos) * e.t;
}

// Each line's ends lie on what they name, its ids are indices, and each
// region lists exactly its lines.
void expect_consistent(const ShapeDesign& s) {
    std::vector<std::vector<int>> by_region(s.regions.size());
    for (size_t i = 0; i < s.direction_lines.size(); ++i) {
        const DirectionLine& l = s.direction_lines[i];
        EXPECT_EQ(l.id, int(i));
        for (const LineEnd* e : {&l.a, &l.b}) EXPECT_LT(distance(end_point(s, *e), e->pos), 1e-6) << "line " << i;
        ASSERT_GE(l.region, 0);
        ASSERT_LT(l.region, int(s.regions.size()));
        by_region[size_t(l.region)].push_back(l.id);
    }
    for (size_t r = 0; r < s.regions.size(); ++r) EXPECT_EQ(s.regions[r].direction_lines, by_region[r]) << "region " << r;
}

// The distance from p to the straight line through a and b.
double off_line(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    return std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / norm(d);
}

TEST(EditDirectionLines, SetLinePassesThroughItsCentreAtItsAngleAndEndsOnTheBoundary) {
    DigitizeResult r = digitize_mask(t_shape());
    ASSERT_EQ(r.design.shapes.size(), 1u);
    ASSERT_GE(r.design.shapes[0].regions.size(), 2u);
    ASSERT_FALSE(r.design.shapes[0].direction_lines.empty());
    // Across the stem, tilted by 30 degrees from the horizontal.
    const Vec2 center{80, 110};
    edit_direction_lines(r.design, r.skeleton, {{EditOp::set, 0, 0, center, 30}});
    const ShapeDesign& s = r.design.shapes[0];
    const DirectionLine& l = s.direction_lines[0];
    EXPECT_EQ(l.kind, DirectionLineKind::manual);
    EXPECT_EQ(l.skeleton_curve, -1);
    EXPECT_EQ(l.anchor, center);
    EXPECT_LT(off_line(center, l.a.pos, l.b.pos), 1e-6);
    const Vec2 d = l.b.pos - l.a.pos;
    EXPECT_NEAR(std::atan2(d.y, d.x) * 180 / std::numbers::pi, 30, 1e-6);
    // The stem is 30 px wide (pixels 65..94, boundary through the background
    // pixels next to it): the line crosses it at 30 degrees, about 31 / cos 30.
    EXPECT_NEAR(norm(d), 31 / std::cos(std::numbers::pi / 6), 3);
    EXPECT_EQ(l.region, s.labels[size_t(110 - s.origin.y) * size_t(s.width) + size_t(80 - s.origin.x)]);
    expect_consistent(s);
}

TEST(EditDirectionLines, LineStopsAtTheSegmentBoundaryOfItsRegion) {
    DigitizeResult r = digitize_mask(t_shape());
    const ShapeDesign before = r.design.shapes[0];
    ASSERT_FALSE(before.segment_boundaries.empty());
    // Vertical in the stem: one end on the boundary (the stem's foot), the
    // other on the cut between stem and bar.
    edit_direction_lines(r.design, r.skeleton, {{EditOp::add, 0, -1, {80, 120}, -90}});
    const ShapeDesign& s = r.design.shapes[0];
    ASSERT_EQ(s.direction_lines.size(), before.direction_lines.size() + 1);
    const DirectionLine& l = s.direction_lines.back();
    EXPECT_EQ(l.id, int(s.direction_lines.size()) - 1);
    EXPECT_EQ(l.kind, DirectionLineKind::manual);
    const bool a_on_cut = l.a.on == EndOn::segment_boundary, b_on_cut = l.b.on == EndOn::segment_boundary;
    EXPECT_NE(a_on_cut, b_on_cut);
    expect_consistent(s);
}

TEST(EditDirectionLines, DeleteRenumbersAndRegionsFollow) {
    DigitizeResult r = digitize_mask(t_shape());
    const ShapeDesign before = r.design.shapes[0];
    ASSERT_GE(before.direction_lines.size(), 3u);
    edit_direction_lines(r.design, r.skeleton, {{EditOp::remove, 0, 1, {}, 0}});
    const ShapeDesign& s = r.design.shapes[0];
    ASSERT_EQ(s.direction_lines.size(), before.direction_lines.size() - 1);
    EXPECT_EQ(s.direction_lines[0].a, before.direction_lines[0].a);
    EXPECT_EQ(s.direction_lines[1].a, before.direction_lines[2].a);  // line 2 is now line 1
    expect_consistent(s);
}

TEST(EditDirectionLines, RefusedEditLeavesTheDesignAsItWas) {
    DigitizeResult r = digitize_mask(t_shape());
    const Design before = r.design;
    const std::vector<std::vector<DirectionLineEdit>> bad = {
        {{EditOp::set, 1, 0, {80, 110}, 0}},                                     // no shape 1
        {{EditOp::set, 0, 999, {80, 110}, 0}},                                   // no line 999
        {{EditOp::remove, 0, -1, {}, 0}},                                        // no line -1
        {{EditOp::add, 0, -1, {5, 5}, 0}},                                       // outside the shape
        {{EditOp::add, 0, -1, {80, 110}, std::nan("")}},                         // no angle
        {{EditOp::remove, 0, 0, {}, 0}, {EditOp::add, 0, -1, {150, 150}, 0}},  // the second one fails
    };
    for (size_t k = 0; k < bad.size(); ++k) {
        EXPECT_THROW(edit_direction_lines(r.design, r.skeleton, bad[k]), InputError) << k;
        EXPECT_EQ(r.design, before) << k;
    }
    try {
        edit_direction_lines(r.design, r.skeleton, bad.back());
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("edit 1: ", 0), 0u) << e.what();
    }
}

TEST(EditDirectionLines, FarCentresAreOutsideTheShape) {
    // A centre may be any finite number: one 2^32 pixels past a shape pixel
    // (the same pixel modulo an int) or past what an int holds is outside.
    DigitizeResult r = digitize_mask(t_shape());
    for (Vec2 c : {Vec2{80 + 4294967296.0, 110}, Vec2{80, 110 - 4294967296.0}, Vec2{2147483648.0, 110},
                   Vec2{-2147483649.0, 110}, Vec2{80, -1e300}}) {
        try {
            edit_direction_lines(r.design, r.skeleton, {{EditOp::add, 0, -1, c, 90}});
            ADD_FAILURE() << "accepted " << c.x << " " << c.y;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("not inside shape"), std::string::npos) << e.what();
        }
    }
}

TEST(EditDirectionLines, EditedDesignSewsDifferently) {
    DigitizeResult r = digitize_mask(t_shape());
    const StitchPlan before = sew_design(r.design);
    // Every line of the bar turned by 45 degrees.
    std::vector<DirectionLineEdit> edits;
    const ShapeDesign& s = r.design.shapes[0];
    for (const DirectionLine& l : s.direction_lines) {
        const Vec2 c = (l.a.pos + l.b.pos) * 0.5;
        if (c.y < 60) edits.push_back({EditOp::set, 0, l.id, c, 45});
    }
    ASSERT_FALSE(edits.empty());
    edit_direction_lines(r.design, r.skeleton, edits);
    EXPECT_TRUE(r.design.stitches.stitches.empty());
    const StitchPlan after = sew_design(r.design);
    EXPECT_NE(after.stitches, before.stitches);
    size_t stitches = 0;
    for (const Stitch& st : after.stitches) stitches += st.command == StitchCommand::stitch;
    EXPECT_GT(stitches, 100u);
    expect_consistent(r.design.shapes[0]);
}

}  // namespace
