// Segmentation and direction lines on synthetic shapes with a known answer
// (thesis chapters 4 and 5): a rectangle, T, Y, L, ring, disk, star, X and Q,
// and junctions where the tangent at the branch point misleads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "direction/anchors.hpp"
#include "geometry/intersections.hpp"
#include "satinflow/check.hpp"
#include "satinflow/digitize.hpp"
#include "segment/regions.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

struct Segment {
    Vec2 a, b;
};

double distance_to_segment(Vec2 p, Segment s) {
    const Vec2 d = s.b - s.a;
    const double u = std::clamp(dot(p - s.a, d) / std::max(1e-12, norm2(d)), 0.0, 1.0);
    return distance(p, s.a + d * u);
}

// Pixels whose centre is within width / 2 of one of the segments.
Mask strokes(int w, int h, const std::vector<Segment>& segs, double width) {
    Mask m(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (const auto& s : segs)
                if (distance_to_segment({double(x), double(y)}, s) <= width / 2) {
                    m.at(x, y) = 1;
                    break;
                }
    return m;
}

// Morphological closing with a disk of radius r: fills the concave corners
// with fillets of that radius.
Mask close_mask(const Mask& m, int r) {
    auto morph = [&](const Mask& in, bool dilate) {
        Mask out(in.width, in.height);
        for (int y = 0; y < in.height; ++y)
            for (int x = 0; x < in.width; ++x) {
                bool hit = !dilate;
                for (int dy = -r; dy <= r && hit != dilate; ++dy)
                    for (int dx = -r; dx <= r; ++dx) {
                        if (dx * dx + dy * dy > r * r) continue;
                        const int xx = x + dx, yy = y + dy;
                        const bool v = xx >= 0 && yy >= 0 && xx < in.width && yy < in.height && in.at(xx, yy);
                        if (dilate && v) { hit = true; break; }
                        if (!dilate && !v) { hit = false; break; }
                    }
                out.at(x, y) = hit;
            }
        return out;
    };
    return morph(morph(m, true), false);
}

// Pixels inside a polygon (even-odd rule at pixel centres).
Mask polygon(int w, int h, const std::vector<Vec2>& pts) {
    Mask m(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool in = false;
            for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
                const Vec2 a = pts[i], b = pts[j];
                if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) in = !in;
            }
            m.at(x, y) = in;
        }
    return m;
}

DigitizeResult digitize(const Mask& m, ContinuityRule rule = ContinuityRule::global) {
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.design.continuity = rule;
    o.colors.min_area_mm2 = 0;  // tiny test shapes are not specks here
    return digitize_image(padded_image(m), o);
}

const ShapeDesign& only_shape(const DigitizeResult& r) {
    EXPECT_EQ(r.design.shapes.size(), 1u);
    return r.design.shapes.at(0);
}

// The errors that must never occur.
void expect_clean(const DigitizeResult& r) {
    const QualityReport q = check_design(r.design);
    EXPECT_EQ(q.error3_crossings, 0);
    EXPECT_EQ(q.error4_regions_without_lines, 0);
    EXPECT_EQ(q.ends_off_boundary, 0);
}

// Padded images put mask pixel (x, y) at working pixel (x + 1, y + 1).
Vec2 at_mask(double x, double y) { return {x + 1, y + 1}; }

// The region label at a mask position.
int region_at(const ShapeDesign& s, Vec2 mask_pos) {
    const Vec2 p = at_mask(mask_pos.x, mask_pos.y);
    const int x = int(std::lround(p.x)) - s.origin.x, y = int(std::lround(p.y)) - s.origin.y;
    return s.labels.at(size_t(y) * s.width + x);
}

double line_angle_deg(const DirectionLine& l) {
    const Vec2 d = l.b.pos - l.a.pos;
    double a = std::atan2(d.y, d.x) * 180 / std::numbers::pi;
    if (a < 0) a += 180;
    if (a >= 180) a -= 180;
    return a;  // [0, 180)
}

int count_kind(const ShapeDesign& s, DirectionLineKind k) {
    return int(std::count_if(s.direction_lines.begin(), s.direction_lines.end(),
                             [&](const DirectionLine& l) { return l.kind == k; }));
}

}  // namespace

TEST(Intersections, CubicRootsAgreeWithTheirDefinition) {
    // Closed-form cases: (x - 1)(x - 2)(x - 3), a double root, one real
    // root, and lower degrees.
    auto r = solve_cubic(1, -6, 11, -6);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_NEAR(r[0], 1, 1e-12);
    EXPECT_NEAR(r[1], 2, 1e-12);
    EXPECT_NEAR(r[2], 3, 1e-12);
    r = solve_cubic(1, -5, 8, -4);  // (x - 1)(x - 2)^2
    ASSERT_GE(r.size(), 2u);
    EXPECT_NEAR(r.front(), 1, 1e-9);
    EXPECT_NEAR(r.back(), 2, 1e-6);
    r = solve_cubic(1, 0, 1, -2);  // x^3 + x - 2: only x = 1
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(r[0], 1, 1e-12);
    r = solve_cubic(0, 1, -3, 2);  // quadratic
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], 1, 1e-12);
    EXPECT_NEAR(r[1], 2, 1e-12);
    EXPECT_TRUE(solve_cubic(0, 0, 0, 1).empty());
    // Random cubics with known roots.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int i = 0; i < 2000; ++i) {
        double a = u(rng), b = u(rng), c = u(rng), k = u(rng);
        if (std::abs(k) < 0.1) k = 1;
        std::vector<double> want{a, b, c};
        std::sort(want.begin(), want.end());
        if (want[1] - want[0] < 1e-2 || want[2] - want[1] < 1e-2) continue;
        // k (x - a)(x - b)(x - c)
        const auto got = solve_cubic(k, -k * (a + b + c), k * (a * b + b * c + a * c), -k * a * b * c);
        ASSERT_EQ(got.size(), 3u) << i;
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(got[j], want[j], 1e-7 * std::max(1.0, std::abs(want[j])));
    }
}

TEST(Intersections, LineMeetsCubicWhereItsPointsLie) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-50, 50);
    for (int i = 0; i < 500; ++i) {
        const Bezier c{{Vec2{u(rng), u(rng)}, Vec2{u(rng), u(rng)}, Vec2{u(rng), u(rng)}, Vec2{u(rng), u(rng)}}};
        const Vec2 o{u(rng), u(rng)}, d{u(rng), u(rng)};
        const auto hits = line_curve_intersections(c, o, d);
        for (const auto& h : hits) {
            EXPECT_NEAR(distance(c.eval(h.t), h.point), 0, 1e-12);
            // On the line: the distance from the point to the line.
            EXPECT_NEAR(cross(d, h.point - o) / norm(d), 0, 1e-6);
            EXPECT_NEAR(distance(o + d * h.s, h.point), 0, 1e-6);
        }
        // Dense sampling finds no sign change of the line's side that the
        // hits miss.
        auto side = [&](double t) { return cross(d, c.eval(t) - o); };
        int changes = 0;
        for (int k = 0; k < 4000; ++k)
            if ((side(k / 4000.0) > 0) != (side((k + 1) / 4000.0) > 0)) ++changes;
        EXPECT_GE(int(hits.size()), changes) << i;
    }
    // A segment crossing at a known point.
    double t = 0, s = 0;
    ASSERT_TRUE(line_line_parameters({0, 0}, {4, 4}, {0, 4}, {4, 0}, t, s));
    EXPECT_NEAR(t, 0.5, 1e-15);
    EXPECT_NEAR(s, 0.5, 1e-15);
    EXPECT_FALSE(line_line_parameters({0, 0}, {1, 1}, {0, 1}, {1, 2}, t, s));
}

TEST(Anchors, FollowTheThesisTable) {
    AnchorRule r;
    r.length = 50;
    r.from_branch = r.to_branch = true;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.5}));
    r.length = 80;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.3, 0.7}));
    r.to_branch = false;
    r.length = 50;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.3}));
    r.from_branch = false;
    r.to_branch = true;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.7}));
    r.to_branch = false;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.5}));
    r.length = 80;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.2, 0.5, 0.8}));
    // Cut by a segment boundary (Fig. 5.4).
    r.cuts = {0.1};
    r.length = 30;
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.7}));
    r.cuts = {0.9};
    EXPECT_EQ(anchor_parameters(r), (std::vector<double>{0.3}));
    r.length = 80;
    r.cuts = {0.2};
    const auto t = anchor_parameters(r);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_NEAR(t[0], 0.4, 1e-12);
    EXPECT_NEAR(t[1], 0.8, 1e-12);
    r.cuts = {0.8};
    const auto t2 = anchor_parameters(r);
    ASSERT_EQ(t2.size(), 2u);
    EXPECT_NEAR(t2[0], 0.2, 1e-12);
    EXPECT_NEAR(t2[1], 0.6, 1e-12);
}

TEST(Segmentation, RectangleIsOneRegionWithLinesAcross) {
    const auto r = digitize(rect_mask(220, 70, 10, 10, 210, 60));
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.regions.size(), 1u);
    EXPECT_TRUE(s.segment_boundaries.empty());
    ASSERT_GE(s.direction_lines.size(), 2u);
    int across = 0;
    for (const auto& l : s.direction_lines) across += std::abs(line_angle_deg(l) - 90) < 10;
    EXPECT_GE(across, 2);
}

TEST(Segmentation, TStemIsCutOffAtTheJunction) {
    // Bar along y = 30, stem down x = 100.
    const Mask m = strokes(200, 200, {{{20, 30}, {180, 30}}, {{100, 30}, {100, 180}}}, 24);
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    expect_clean(r);
    ASSERT_EQ(s.regions.size(), 2u);
    EXPECT_EQ(s.segment_boundaries.size(), 1u);
    // Both ends of the bar together, the stem's foot apart.
    EXPECT_EQ(region_at(s, {25, 30}), region_at(s, {175, 30}));
    EXPECT_NE(region_at(s, {25, 30}), region_at(s, {100, 170}));
    // The cut runs across the stem (roughly horizontal) near the bar.
    const auto& sb = s.segment_boundaries[0];
    const Vec2 d = sb.b.pos - sb.a.pos;
    EXPECT_LT(std::abs(d.y), 0.5 * std::abs(d.x));
    EXPECT_LT(std::abs((sb.a.pos.y + sb.b.pos.y) / 2 - 31 - 30), 25);
}

TEST(Segmentation, YIsTwoRegions) {
    const Mask m = strokes(200, 200, {{{100, 110}, {40, 20}}, {{100, 110}, {160, 20}}, {{100, 110}, {100, 185}}}, 22);
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.regions.size(), 2u);
    EXPECT_EQ(s.segment_boundaries.size(), 1u);
}

TEST(Segmentation, LCornerGetsALineAtTheJoint) {
    const Mask m = strokes(200, 200, {{{30, 20}, {30, 170}}, {{30, 170}, {180, 170}}}, 26);
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.regions.size(), 1u);
    bool near_corner = false;
    for (const auto& l : s.direction_lines)
        if (l.kind == DirectionLineKind::joint) near_corner = near_corner || distance(l.anchor, at_mask(30, 170)) < 25;
    EXPECT_TRUE(near_corner);
}

TEST(Segmentation, RingIsOneRegionWithLinesAllAround) {
    const auto r = digitize(ring_mask(200, 100, 100, 55, 80));
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.regions.size(), 1u);
    // Lines in every quarter, each roughly radial.
    int quarter[4] = {0, 0, 0, 0};
    for (const auto& l : s.direction_lines) {
        const Vec2 m = (l.a.pos + l.b.pos) * 0.5 - at_mask(100, 100);
        const int q = (m.x >= 0 ? 0 : 1) + (m.y >= 0 ? 0 : 2);
        ++quarter[q];
        const Vec2 d = l.b.pos - l.a.pos;
        EXPECT_GT(std::abs(dot(d / norm(d), m / norm(m))), std::cos(30 * std::numbers::pi / 180));
    }
    for (int q = 0; q < 4; ++q) EXPECT_GE(quarter[q], 1) << "quarter " << q;
}

TEST(Segmentation, DiskGetsALineThroughItsMiddle) {
    const auto r = digitize(disk_mask(120, 60, 60, 40));
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.regions.size(), 1u);
    ASSERT_GE(s.direction_lines.size(), 1u);
    // Some line passes near the centre and spans most of the diameter.
    bool through = false;
    for (const auto& l : s.direction_lines)
        through = through || (distance_to_segment(at_mask(60, 60), {l.a.pos, l.b.pos}) < 6 &&
                              distance(l.a.pos, l.b.pos) > 60);
    EXPECT_TRUE(through);
}

TEST(Segmentation, ShapesWithoutSkeletonUseTheMidpointRule) {
    // Fig. 5.11: tiny squares and small disks whose skeleton vanishes get
    // one line through their middle, from boundary to boundary.
    int vanished = 0;
    for (int r = 0; r <= 12; ++r)
        for (bool square : {false, true}) {
            const int size = 2 * r + 7;
            // Squares of side 1, 2, 3, ...; disks of radius 1, 2, 3, ...
            const Mask m = square ? rect_mask(size, size, 3, 3, 3 + r, 3 + r) : disk_mask(size, size / 2.0, size / 2.0, r + 1.0);
            const auto res = digitize(m);
            const auto& s = only_shape(res);
            expect_clean(res);
            EXPECT_EQ(s.regions.size(), 1u);
            if (!s.skeleton_curves.empty()) continue;
            ++vanished;
            ASSERT_EQ(count_kind(s, DirectionLineKind::no_skeleton), 1) << "r " << r;
            const auto& l = s.direction_lines[0];
            const Vec2 centre = square ? at_mask(3 + r / 2.0, 3 + r / 2.0) : at_mask(size / 2.0, size / 2.0);
            EXPECT_LT(distance_to_segment(centre, {l.a.pos, l.b.pos}), 2.5) << "r " << r;
            EXPECT_GT(distance(l.a.pos, l.b.pos), square ? 0.5 * (r + 1) : 1.5 * r) << "r " << r;
        }
    EXPECT_GT(vanished, 0);
}

TEST(Segmentation, ClearedSkeletonUsesTheMidpointRule) {
    ShapeSkeleton s = skeletonize_shape(disk_mask(60, 30, 30, 20), {0, 0}, SkeletonOptions{}, 0);
    s.curves.clear();
    s.chains.clear();
    s.nodes.clear();
    s.mapping.clear();
    s.skeleton_vanished = true;
    const ShapeDesign d = design_shape(s, DesignOptions{});
    ASSERT_EQ(d.regions.size(), 1u);
    ASSERT_EQ(d.direction_lines.size(), 1u);
    const auto& l = d.direction_lines[0];
    EXPECT_EQ(l.kind, DirectionLineKind::no_skeleton);
    EXPECT_LT(distance_to_segment({30, 30}, {l.a.pos, l.b.pos}), 1.5);
    EXPECT_GT(distance(l.a.pos, l.b.pos), 38);
}

TEST(Segmentation, StarIsCutOncePerArm) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 10; ++k) {
        const double a = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const double rr = k % 2 == 0 ? 90 : 38;
        pts.push_back({100 + rr * std::cos(a), 105 + rr * std::sin(a)});
    }
    const auto r = digitize(polygon(200, 200, pts));
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.segment_boundaries.size(), 5u);
    EXPECT_EQ(s.regions.size(), 6u);
    // Every arm tip in a region of its own.
    std::vector<int> tips;
    for (int k = 0; k < 10; k += 2) {
        const Vec2 p = pts[k] + (Vec2{100, 105} - pts[k]) * 0.15;
        tips.push_back(region_at(s, p));
    }
    std::sort(tips.begin(), tips.end());
    EXPECT_EQ(std::unique(tips.begin(), tips.end()) - tips.begin(), 5);
}

TEST(Segmentation, XKeepsTheNearParallelPair) {
    // Two strokes crossing: the skeleton has two branch points in each
    // other's maximal disks; two cuts remain, leaving one stroke whole.
    const Mask m = strokes(200, 200, {{{30, 30}, {170, 170}}, {{170, 30}, {30, 170}}}, 26);
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_EQ(s.regions.size(), 3u);
    EXPECT_EQ(s.segment_boundaries.size(), 2u);
    if (s.segment_boundaries.size() == 2) {
        const Vec2 d0 = s.segment_boundaries[0].b.pos - s.segment_boundaries[0].a.pos;
        const Vec2 d1 = s.segment_boundaries[1].b.pos - s.segment_boundaries[1].a.pos;
        EXPECT_GT(std::abs(dot(d0 / norm(d0), d1 / norm(d1))), 0.9);
    }
}

TEST(Segmentation, QKeepsTheNearParallelPair) {
    Mask m = ring_mask(220, 100, 100, 55, 80);
    const Mask tail = strokes(220, 220, {{{110, 150}, {190, 210}}}, 24);
    for (size_t i = 0; i < m.data.size(); ++i) m.data[i] |= tail.data[i];
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    expect_clean(r);
    EXPECT_GE(s.regions.size(), 2u);
    EXPECT_LE(s.segment_boundaries.size(), 2u);
}

namespace {

// A junction shape and where the arms that continue each other end (two
// points that must share a region) and the odd arm's end.
struct Junction {
    std::string name;
    Mask mask;
    Vec2 through_a, through_b, odd;
    bool symmetric = false;  // an X: either stroke may be the one kept whole
};

std::vector<Junction> misleading_junctions() {
    std::vector<Junction> out;
    const double kPi = std::numbers::pi;
    // T-junctions with fillets of growing radius.
    for (int fillet : {8, 14, 20}) {
        Mask m = strokes(220, 200, {{{20, 40}, {200, 40}}, {{110, 40}, {110, 185}}}, 22);
        out.push_back({"T fillet " + std::to_string(fillet), close_mask(m, fillet), {25, 40}, {195, 40}, {110, 180}});
    }
    // T-junctions with the stem slanted and filleted on its acute side.
    for (int deg : {55, 65, 75}) {
        const double a = deg * kPi / 180;
        const Vec2 foot{110 + 150 * std::cos(a), 40 + 150 * std::sin(a)};
        Mask m = strokes(260, 220, {{{10, 40}, {250, 40}}, {{110, 40}, foot}}, 22);
        out.push_back({"slanted T " + std::to_string(deg), close_mask(m, 16), {15, 40}, {245, 40}, foot - Vec2{std::cos(a), std::sin(a)} * 6.0});
    }
    // A curved bar (an arch) with a stem.
    {
        std::vector<Segment> segs;
        Vec2 prev{};
        for (int k = 0; k <= 24; ++k) {
            const double a = kPi * (0.15 + 0.7 * k / 24.0);
            const Vec2 p{120 - 110 * std::cos(a), 150 - 110 * std::sin(a)};
            if (k > 0) segs.push_back({prev, p});
            prev = p;
        }
        segs.push_back({{120, 40}, {120, 190}});
        const double a0 = kPi * 0.15, a1 = kPi * 0.85;
        out.push_back({"arch", close_mask(strokes(240, 200, segs, 20), 14),
                       {120 - 110 * std::cos(a0), 150 - 110 * std::sin(a0)},
                       {120 - 110 * std::cos(a1), 150 - 110 * std::sin(a1)}, {120, 185}});
    }
    // X-junctions with fillets, the strokes crossing at 60 and 75 degrees.
    for (int deg : {60, 75}) {
        const double a = deg * kPi / 180 / 2;
        const Vec2 c{130, 130}, d1{std::cos(a), std::sin(a)}, d2{std::cos(a), -std::sin(a)};
        Mask m = strokes(260, 260, {{c - d1 * 120.0, c + d1 * 120.0}, {c - d2 * 120.0, c + d2 * 120.0}}, 22);
        out.push_back({"X fillet " + std::to_string(deg), close_mask(m, 12), c - d1 * 112.0, c + d1 * 112.0,
                       c + d2 * 112.0, true});
    }
    return out;
}

// Whether the design keeps the continuing arms together and the odd arm apart.
bool pairs_continuing_arms(const ShapeDesign& s, const Junction& j) {
    const int a = region_at(s, j.through_a), b = region_at(s, j.through_b), c = region_at(s, j.odd);
    if (a == b && c != a) return true;
    if (!j.symmetric) return false;
    // The other stroke kept whole instead.
    const Vec2 centre = (j.through_a + j.through_b) * 0.5;
    const int d = region_at(s, centre * 2.0 - j.odd);
    return c == d && a != c && b != c && a != b;
}

}  // namespace

TEST(Segmentation, GlobalContinuityPairsTheArmsThatContinueEachOther) {
    int tangent_wrong = 0;
    for (const auto& j : misleading_junctions()) {
        SCOPED_TRACE(j.name);
        const auto global = digitize(j.mask, ContinuityRule::global);
        expect_clean(global);
        EXPECT_TRUE(pairs_continuing_arms(only_shape(global), j));
        const auto tangent = digitize(j.mask, ContinuityRule::tangent);
        expect_clean(tangent);
        const bool ok = pairs_continuing_arms(only_shape(tangent), j);
        std::printf("  %-16s tangent rule %s\n", j.name.c_str(), ok ? "pairs them too" : "pairs the wrong arms");
        tangent_wrong += !ok;
    }
    // Where the tangent at the branch point misleads.
    EXPECT_GT(tangent_wrong, 0);
}

TEST(Segmentation, SquareEndsArePrunedBeforeSegmenting) {
    // A bar with square ends: Eq. 3.5 at s = 1.2 keeps a branch to each
    // corner (two branch points); the extra pruning at sqrt 2 removes them.
    const Mask m = rect_mask(240, 60, 10, 10, 230, 50);
    DigitizeOptions plain;
    plain.pipeline.threads = 1;
    plain.pipeline.skeleton.square_end_s = 0;
    const auto before = digitize_image(padded_image(m), plain);
    const auto after = digitize(m);
    auto branch_points = [](const ShapeDesign& s) {
        return std::count_if(s.nodes.begin(), s.nodes.end(), [](const DesignNode& n) {
            return n.kind == NodeKind::branch && !n.curves.empty();
        });
    };
    EXPECT_EQ(branch_points(only_shape(before)), 2);
    EXPECT_EQ(branch_points(only_shape(after)), 0);
    EXPECT_GT(only_shape(before).segment_boundaries.size(), 0u);
    EXPECT_EQ(only_shape(after).segment_boundaries.size(), 0u);
    EXPECT_EQ(only_shape(after).regions.size(), 1u);
}

TEST(Segmentation, PartlyFilledDiskTableIsResolvedClusterByCluster) {
    // One shape with a crossing (two branch points in each other's disks)
    // and, far from it, a T-junction (one branch point on its own).
    const Mask m = strokes(420, 200, {{{20, 100}, {400, 100}}, {{60, 20}, {140, 180}}, {{300, 100}, {300, 185}}}, 22);
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    expect_clean(r);
    ASSERT_EQ(s.clusters.size(), 1u);
    EXPECT_EQ(s.clusters[0].nodes.size(), 2u);
    // The lone branch point merges its bar halves and cuts the stem.
    int lone_cuts = 0, cluster_cuts = 0;
    for (const auto& sb : s.segment_boundaries) (sb.cluster < 0 ? lone_cuts : cluster_cuts) += 1;
    EXPECT_EQ(lone_cuts, 1);
    EXPECT_EQ(cluster_cuts, 2);
    EXPECT_EQ(s.merges.size(), 1u);
    EXPECT_EQ(region_at(s, {250, 100}), region_at(s, {390, 100}));
    EXPECT_NE(region_at(s, {300, 180}), region_at(s, {390, 100}));
}

TEST(Segmentation, RegionsKnowTheirCutsAndNeighbours) {
    const Mask m = strokes(200, 200, {{{20, 30}, {180, 30}}, {{100, 30}, {100, 180}}}, 24);
    const auto r = digitize(m);
    const auto& s = only_shape(r);
    ASSERT_EQ(s.regions.size(), 2u);
    ASSERT_EQ(s.segment_boundaries.size(), 1u);
    for (const auto& reg : s.regions) {
        EXPECT_EQ(reg.neighbours, std::vector<int>{1 - reg.id});
        EXPECT_EQ(reg.segment_boundaries, std::vector<int>{0});
        EXPECT_FALSE(reg.skeleton_curves.empty());
        ASSERT_EQ(reg.outline.size(), 1u);  // no holes
        // The outline's area (pixel corners) is the region's pixel count.
        double a2 = 0;
        const auto& o = reg.outline[0];
        for (size_t i = 0; i < o.size(); ++i) a2 += cross(o[i], o[(i + 1) % o.size()]);
        EXPECT_NEAR(std::abs(a2) / 2, double(reg.area), 1e-9);
    }
}

TEST(RegionOutlines, EncloseExactlyTheirRegionsPixels) {
    // Random label images (speckled, so pixels that touch only at a corner,
    // holes and one-pixel parts are common): each region's loops, taken
    // together by the even-odd rule, hold the centre of every pixel with its
    // label and of no other; their signed areas (outer loops positive,
    // holes negative) add up to its pixel count; every side is axis-parallel
    // and every loop closes.
    std::mt19937 rng(23);
    for (int round = 0; round < 300; ++round) {
        const int w = 1 + int(rng() % 23), h = 1 + int(rng() % 23), regions = 1 + int(rng() % 4);
        const Pixel origin{int(rng() % 7) - 3, int(rng() % 7) - 3};
        std::vector<int32_t> labels(size_t(w) * h);
        for (auto& v : labels) v = int32_t(rng() % (regions + 1)) - 1;
        if (round % 2)  // blobs: copy a neighbour's label most of the time
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    if (rng() % 4 && x > 0) labels[size_t(y) * w + x] = labels[size_t(y) * w + x - 1];
                    else if (rng() % 3 && y > 0) labels[size_t(y) * w + x] = labels[size_t(y - 1) * w + x];
                }
        const auto outlines = region_outlines(labels, w, h, regions, origin);
        ASSERT_EQ(int(outlines.size()), regions);
        for (int v = 0; v < regions; ++v) {
            int64_t count = 0;
            for (int32_t l : labels) count += l == v;
            double area = 0;
            for (const auto& loop : outlines[size_t(v)]) {
                ASSERT_GE(loop.size(), 4u);
                for (size_t i = 0; i < loop.size(); ++i) {
                    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
                    EXPECT_TRUE(a.x == b.x || a.y == b.y) << "round " << round << " region " << v;
                    area += cross(a, b) / 2;
                }
            }
            EXPECT_NEAR(area, double(count), 1e-9) << "round " << round << " region " << v;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const Vec2 p{double(x + origin.x), double(y + origin.y)};
                    bool in = false;  // even-odd: a ray to +x
                    for (const auto& loop : outlines[size_t(v)])
                        for (size_t i = 0; i < loop.size(); ++i) {
                            const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
                            if (a.x == b.x && (a.y > p.y) != (b.y > p.y) && a.x > p.x) in = !in;
                        }
                    EXPECT_EQ(in, labels[size_t(y) * w + x] == v)
                        << "round " << round << " region " << v << " pixel " << x << "," << y;
                }
        }
    }
}
