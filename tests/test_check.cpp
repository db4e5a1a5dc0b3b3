// Tests of the quality check (`check_design`) on designs built by hand: each
// count of the error table against a case whose answer is known, the
// crossing count against brute force (exact integer arithmetic where the
// segments are degenerate on purpose), and the JSON and text forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "geometry/crossings.hpp"
#include "geometry/segment_crossings.hpp"
#include "check/quality_json.hpp"
#include "satinflow/check.hpp"

using namespace satinflow;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// The rectangle 0..100 x 0..40: boundary curves top (0), right (1), bottom
// (2), left (3); skeleton curve 0 along y = 20 from x = 10 to 90; segment
// boundary 0 across it at x = 50; regions 0 (left) and 1 (right) with one
// vertical direction line each, at x = 25 and x = 75.
LineEnd on_curve(int id, double t, Vec2 pos) { return LineEnd{EndOn::boundary_curve, id, t, pos}; }
LineEnd on_sb(int id, double t, Vec2 pos) { return LineEnd{EndOn::segment_boundary, id, t, pos}; }

// The end on the rectangle's border at p (a point of the border).
LineEnd border(Vec2 p) {
    if (p.y == 0) return on_curve(0, p.x / 100, p);
    if (p.x == 100) return on_curve(1, p.y / 40, p);
    if (p.y == 40) return on_curve(2, (100 - p.x) / 100, p);
    if (p.x == 0) return on_curve(3, (40 - p.y) / 40, p);
    ADD_FAILURE() << "not on the border: " << p.x << ", " << p.y;
    return {};
}

DirectionLine line(int id, int region, LineEnd a, LineEnd b) {
    DirectionLine dl;
    dl.id = id;
    dl.region = region;
    dl.a = a;
    dl.b = b;
    dl.anchor = (a.pos + b.pos) * 0.5;
    dl.skeleton_curve = -1;
    return dl;
}

// A direction line whose ends are given by position only (for the crossing
// tests, which look at nothing else).
DirectionLine line(int id, Vec2 a, Vec2 b) { return line(id, 0, on_curve(0, 0, a), on_curve(0, 0, b)); }

ShapeDesign rectangle() {
    ShapeDesign s;
    const Vec2 c[4] = {{0, 0}, {100, 0}, {100, 40}, {0, 40}};
    s.contours.push_back(DesignContour{false, {0, 1, 2, 3}});
    for (int i = 0; i < 4; ++i) s.boundary_curves.push_back({i, 0, Bezier::line(c[i], c[(i + 1) % 4])});
    s.nodes.push_back(DesignNode{0, NodeKind::end, {10, 20}, 20, {0}});
    s.nodes.push_back(DesignNode{1, NodeKind::end, {90, 20}, 20, {0}});
    DesignSkeletonCurve sc;
    sc.id = 0;
    sc.chain = 0;
    sc.bezier = Bezier::line({10, 20}, {90, 20});
    sc.from = 0;
    sc.to = 1;
    sc.length = 80;
    s.skeleton_curves.push_back(sc);

    SegmentBoundary sb;
    sb.id = 0;
    sb.skeleton_curve = 0;
    sb.skeleton_t = 0.5;
    sb.skeleton_point = {50, 20};
    sb.a = border({50, 0});
    sb.b = border({50, 40});
    s.segment_boundaries.push_back(sb);

    for (int r = 0; r < 2; ++r) {
        const double x = r == 0 ? 25 : 75;
        DirectionLine dl = line(r, r, border({x, 0}), border({x, 40}));
        dl.skeleton_curve = 0;
        dl.skeleton_t = (x - 10) / 80;
        dl.anchor = {x, 20};
        s.direction_lines.push_back(dl);
        Region reg;
        reg.id = r;
        reg.area = 2000;
        reg.skeleton_curves = {0};
        reg.segment_boundaries = {0};
        reg.neighbours = {1 - r};
        reg.direction_lines = {r};
        s.regions.push_back(reg);
    }
    return s;
}

Design design_of(std::vector<ShapeDesign> shapes) {
    Design d;
    d.source = "test";
    for (std::size_t i = 0; i < shapes.size(); ++i) shapes[i].index = int(i);
    d.shapes = std::move(shapes);
    return d;
}

// A shape with only direction lines (for the crossing counts).
Design lines_design(const std::vector<std::pair<Vec2, Vec2>>& lines) {
    ShapeDesign s;
    for (const auto& [a, b] : lines) s.direction_lines.push_back(line(int(s.direction_lines.size()), a, b));
    return design_of({s});
}

int crossings_of(const std::vector<std::pair<Vec2, Vec2>>& lines) {
    return check_design(lines_design(lines)).error3_crossings;
}

std::vector<Finding> findings(const QualityReport& r, const std::string& what) {
    std::vector<Finding> out;
    for (const Finding& f : r.findings)
        if (f.what == what) out.push_back(f);
    return out;
}

int count(const QualityReport& r, const std::string& what) { return int(findings(r, what).size()); }

}  // namespace

TEST(CheckDesign, CleanDesignHasNoErrors) {
    const QualityReport r = check_design(design_of({rectangle()}));
    EXPECT_EQ(r.error3_crossings, 0);
    EXPECT_EQ(r.error4_regions_without_lines, 0);
    EXPECT_EQ(r.error6_misoriented, 0);
    EXPECT_EQ(r.ends_off_boundary, 0);
    EXPECT_TRUE(r.findings.empty()) << r.findings.front().detail;
    EXPECT_EQ(r.regions, 2);
    EXPECT_EQ(r.segment_boundaries, 1);
    EXPECT_EQ(r.direction_lines, 2);
    EXPECT_EQ(r.branch_points, 0);
    EXPECT_EQ(r.overlapping_disks, 0);
    EXPECT_EQ(r.shapes, 1);
    EXPECT_EQ(r.category, "special shape");
}

TEST(CheckCrossings, TwoCrossingDirectionLines) {
    ShapeDesign s = rectangle();
    s.direction_lines.push_back(line(2, 0, border({20, 0}), border({30, 40})));
    const QualityReport r = check_design(design_of({s}));
    EXPECT_EQ(r.error3_crossings, 1);
    EXPECT_EQ(r.error6_misoriented, 0);
    EXPECT_EQ(r.ends_off_boundary, 0);
    ASSERT_EQ(r.findings.size(), 1u);
    EXPECT_EQ(r.findings[0].shape, 0);
    EXPECT_EQ(r.findings[0].what, "error3");
    EXPECT_EQ(r.findings[0].detail, "direction line 0 crosses direction line 2 at (25, 20)");
}

TEST(CheckCrossings, LineEndingOnSegmentBoundaryDoesNotCross) {
    ShapeDesign s = rectangle();
    s.direction_lines.push_back(line(2, 0, border({40, 0}), on_sb(0, 0.5, {50, 20})));
    QualityReport r = check_design(design_of({s}));
    EXPECT_EQ(r.error3_crossings, 0);
    EXPECT_EQ(r.ends_off_boundary, 0);

    // Extended past the segment boundary it crosses it.
    s.direction_lines.back().b.pos = {50.5, 21};
    r = check_design(design_of({s}));
    EXPECT_EQ(r.error3_crossings, 1);
    ASSERT_EQ(count(r, "error3"), 1);
    EXPECT_EQ(r.findings[0].detail, "segment boundary 0 crosses direction line 2 at (50, 20)");
}

TEST(CheckCrossings, RoundedEndsOnASlantedSegmentBoundary) {
    // Ends computed as lerp(a, b, t) on a slanted cut are off its line by
    // rounding only: never a crossing, while 1e-4 px past it always is.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    int touching = 0, past = 0;
    for (int k = 0; k < 2000; ++k) {
        ShapeDesign s;
        SegmentBoundary sb;
        sb.id = 0;
        sb.a = on_curve(0, 0, {300 * u(rng) + 0.1, 300 * u(rng) + 0.3});
        sb.b = on_curve(0, 0, {300 * u(rng) + 0.7, 300 * u(rng) + 0.9});
        s.segment_boundaries.push_back(sb);
        const double t = 0.05 + 0.9 * u(rng);
        const Vec2 end = sb.a.pos + (sb.b.pos - sb.a.pos) * t;
        const Vec2 start{300 * u(rng), 300 * u(rng)};
        s.direction_lines.push_back(line(0, 0, on_curve(0, 0, start), on_sb(0, t, end)));
        touching += check_design(design_of({s})).error3_crossings;
        const Vec2 dir = (end - start) / distance(end, start);
        // Only where the line is not nearly parallel is 1e-4 px along it
        // clearly beyond the cut.
        if (std::fabs(cross(dir, (sb.b.pos - sb.a.pos) / distance(sb.a.pos, sb.b.pos))) < 0.05) continue;
        s.direction_lines[0].b.pos = end + dir * 1e-4;
        past += 1 - check_design(design_of({s})).error3_crossings;
    }
    EXPECT_EQ(touching, 0);
    EXPECT_EQ(past, 0);
}

TEST(CheckCrossings, TouchesDoNotCount) {
    // T-touches from either side, an L corner, a shared end point.
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{10, 30}, {25, 30}}}), 0);
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25, 30}, {40, 35}}}), 0);
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25, 40}, {40, 40}}}), 0);
    EXPECT_EQ(crossings_of({{{0, 0}, {10, 10}}, {{10, 10}, {20, 0}}}), 0);
    // Segment boundaries touch as well as direction lines.
    ShapeDesign s = rectangle();
    s.segment_boundaries.push_back(s.segment_boundaries[0]);
    s.segment_boundaries[1].id = 1;
    s.segment_boundaries[1].a = on_sb(0, 0.25, {50, 10});
    s.segment_boundaries[1].b = border({70, 0});
    EXPECT_EQ(check_design(design_of({s})).error3_crossings, 0);
    // Short of the other boundary, or through it by 0.01 px.
    s.segment_boundaries[1].a.pos = {50.01, 10};
    EXPECT_EQ(check_design(design_of({s})).error3_crossings, 0);
    s.segment_boundaries[1].a.pos = {49.99, 10};
    EXPECT_EQ(check_design(design_of({s})).error3_crossings, 1);
}

TEST(CheckCrossings, CollinearOverlapCounts) {
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25, 5}, {25, 15}}}), 1);
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25, 30}, {25, 50}}}), 1);
    EXPECT_EQ(crossings_of({{{0, 0}, {30, 10}}, {{30, 10}, {-3, -1}}}), 1);
    // End to end, or apart on the same line: no overlap.
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25, 40}, {25, 50}}}), 0);
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25, 41}, {25, 50}}}), 0);
    // Parallel 1e-3 px apart: not collinear.
    EXPECT_EQ(crossings_of({{{25, 0}, {25, 40}}, {{25.001, 5}, {25.001, 15}}}), 0);
    const auto f = findings(check_design(lines_design({{{25, 0}, {25, 40}}, {{25, 30}, {25, 50}}})), "error3");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].detail, "direction line 0 overlaps direction line 1 from (25, 30) to (25, 40)");
}

TEST(CheckCrossings, ThreeMutuallyCrossingLines) {
    EXPECT_EQ(crossings_of({{{0, 0}, {30, 30}}, {{0, 30}, {30, 0}}, {{0, 10}, {30, 12}}}), 3);
    // Through one point: still three pairs.
    EXPECT_EQ(crossings_of({{{0, 0}, {30, 30}}, {{0, 30}, {30, 0}}, {{0, 15}, {30, 15}}}), 3);
    const auto f =
        findings(check_design(lines_design({{{0, 0}, {30, 30}}, {{0, 30}, {30, 0}}, {{0, 10}, {30, 12}}})), "error3");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].detail, "direction line 0 crosses direction line 1 at (15, 15)");
    EXPECT_EQ(f[1].detail, "direction line 0 crosses direction line 2 at (10.71, 10.71)");
    EXPECT_EQ(f[2].detail, "direction line 1 crosses direction line 2 at (18.75, 11.25)");
}

TEST(CheckCrossings, CountedPerShape) {
    ShapeDesign a, b;
    a.direction_lines.push_back(line(0, {0, 0}, {10, 10}));
    b.direction_lines.push_back(line(0, {0, 10}, {10, 0}));
    QualityReport r = check_design(design_of({a, b}));
    EXPECT_EQ(r.error3_crossings, 0);
    a.direction_lines.push_back(line(1, {0, 10}, {10, 0}));
    b.direction_lines.push_back(line(1, {0, 0}, {10, 10}));
    r = check_design(design_of({a, b}));
    EXPECT_EQ(r.error3_crossings, 2);
    const auto f = findings(r, "error3");
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].shape, 0);
    EXPECT_EQ(f[1].shape, 1);
}

namespace {

// Brute force with the textbook parametric intersection, for segments in
// general position: crossing parameters interior by more than the
// tolerance along each segment.
int brute_force_general(const std::vector<StraightSegment>& s) {
    int n = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j) {
            const Vec2 d1 = s[i].b - s[i].a, d2 = s[j].b - s[j].a, w = s[j].a - s[i].a;
            const double den = cross(d1, d2);
            if (den == 0) continue;
            const double t = cross(w, d2) / den, u = cross(w, d1) / den;
            const double e1 = crossing_tolerance_px / norm(d1), e2 = crossing_tolerance_px / norm(d2);
            n += t > e1 && t < 1 - e1 && u > e2 && u < 1 - e2;
        }
    return n;
}

int64_t orient(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
    const int64_t v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return (v > 0) - (v < 0);
}

// Exact brute force for integer coordinates: a proper crossing (each
// segment's ends strictly on both sides of the other's line), or a
// collinear overlap of positive length. Any other contact is at an end.
bool exact_cross(const StraightSegment& p, const StraightSegment& q) {
    const int64_t ax = int64_t(p.a.x), ay = int64_t(p.a.y), bx = int64_t(p.b.x), by = int64_t(p.b.y);
    const int64_t cx = int64_t(q.a.x), cy = int64_t(q.a.y), dx = int64_t(q.b.x), dy = int64_t(q.b.y);
    if ((ax == bx && ay == by) || (cx == dx && cy == dy)) return false;
    const int64_t o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
    const int64_t o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
    if (o1 == 0 && o2 == 0) {
        const int64_t ux = bx - ax, uy = by - ay, len2 = ux * ux + uy * uy;
        const int64_t u0 = (cx - ax) * ux + (cy - ay) * uy, u1 = (dx - ax) * ux + (dy - ay) * uy;
        return std::max<int64_t>(0, std::min(u0, u1)) < std::min(len2, std::max(u0, u1));
    }
    return o1 * o2 < 0 && o3 * o4 < 0;
}

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<StraightSegment>& s) {
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < int(s.size()); ++i)
        for (int j = i + 1; j < int(s.size()); ++j)
            if (segment_crossing(s[i], s[j])) out.emplace_back(i, j);
    return out;
}

std::vector<std::pair<int, int>> grid_pairs(const std::vector<StraightSegment>& s) {
    std::vector<std::pair<int, int>> out;
    for (const CrossingPair& c : find_crossings(s)) out.emplace_back(c.i, c.j);
    return out;
}

Design segments_design(const std::vector<StraightSegment>& s) {
    // Half as segment boundaries, half as direction lines: one item list.
    ShapeDesign shape;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (i % 2 == 0) {
            SegmentBoundary sb;
            sb.id = int(shape.segment_boundaries.size());
            sb.a.pos = s[i].a;
            sb.b.pos = s[i].b;
            shape.segment_boundaries.push_back(sb);
        } else {
            shape.direction_lines.push_back(line(int(shape.direction_lines.size()), s[i].a, s[i].b));
        }
    }
    return design_of({shape});
}

}  // namespace

TEST(CheckCrossings, RandomSegmentsMatchBruteForce) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pos(0, 200), len(-15, 15);
    for (int round = 0; round < 5; ++round) {
        std::vector<StraightSegment> s;
        for (int i = 0; i < 600; ++i) {
            const Vec2 a{pos(rng), pos(rng)};
            s.push_back({a, a + Vec2{len(rng), len(rng)}});
        }
        // A few long ones across everything.
        for (int i = 0; i < 4; ++i) s.push_back({{pos(rng), 0}, {pos(rng), 200}});
        const int expected = brute_force_general(s);
        EXPECT_GT(expected, 100);
        EXPECT_EQ(check_design(segments_design(s)).error3_crossings, expected);
        EXPECT_EQ(grid_pairs(s), brute_force_pairs(s));
    }
}

TEST(CheckCrossings, DegenerateIntegerSegmentsMatchExactBruteForce) {
    // On a 13 x 13 grid most pairs touch, share ends, or are collinear.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> c(0, 12);
    for (int round = 0; round < 20; ++round) {
        std::vector<StraightSegment> s;
        for (int i = 0; i < 150; ++i) s.push_back({{double(c(rng)), double(c(rng))}, {double(c(rng)), double(c(rng))}});
        // Axis-parallel ones make collinear pairs common.
        for (int i = 0; i < 50; ++i) {
            const double x = c(rng), y0 = c(rng), y1 = c(rng);
            s.push_back(i % 2 ? StraightSegment{{x, y0}, {x, y1}} : StraightSegment{{y0, x}, {y1, x}});
        }
        int expected = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
            for (std::size_t j = i + 1; j < s.size(); ++j) expected += exact_cross(s[i], s[j]);
        EXPECT_EQ(check_design(segments_design(s)).error3_crossings, expected) << "round " << round;
        EXPECT_EQ(grid_pairs(s), brute_force_pairs(s));
    }
}

TEST(CheckCrossings, BoxTestAgreesWithThePairTest) {
    // segments_cross answers far-apart pairs from their boxes alone; it must
    // agree with segment_crossing on every pair, most of all on pairs that
    // nearly touch: collinear continuations, T-touches and near misses with
    // gaps around the tolerance, at several angles and positions.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> pos(-300, 300), ang(0, 2 * std::numbers::pi), len(0.5, 40);
    const double tol = crossing_tolerance_px;
    const double gaps[] = {-3 * tol, -tol, 0, 0.5 * tol, tol, 1.5 * tol, 2 * tol, 3 * tol, 4 * tol, 5 * tol, 1e-4};
    std::vector<StraightSegment> s;
    for (int i = 0; i < 120; ++i) {
        // Every third base axis-parallel: its box is flat, so offsets under
        // the tolerance leave the boxes apart.
        const Vec2 axes[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        const double t = ang(rng);
        const Vec2 a{pos(rng), pos(rng)}, d = i % 3 == 0 ? axes[i / 3 % 4] : Vec2{std::cos(t), std::sin(t)};
        const Vec2 n{-d.y, d.x};
        const StraightSegment base{a, a + d * len(rng)};
        s.push_back(base);
        for (double g : gaps) {
            s.push_back({base.b + d * g, base.b + d * (g + len(rng))});                       // collinear, after a gap
            s.push_back({base.b + d * g + n * 0.01, base.b + d * g - n * 0.01});              // across the end
            s.push_back({base.b + d * g + n * g, base.b + d * (g + len(rng)) + n * g});        // beside, offset
            s.push_back({base.a + n * g, base.a + n * (g + len(rng))});                        // a T at the start
            s.push_back({(base.a + base.b) * 0.5 + n * g, base.b + d * len(rng) + n * g});   // overlapping, offset
        }
    }
    int crossing = 0;
    for (size_t i = 0; i < s.size(); ++i)
        for (size_t j = i + 1; j < s.size(); ++j) {
            const bool want = segment_crossing(s[i], s[j]).has_value();
            crossing += want;
            ASSERT_EQ(segments_cross(s[i].a, s[i].b, s[j].a, s[j].b), want) << i << " " << j;
        }
    EXPECT_GT(crossing, 500);  // the set has crossings and overlaps, not only misses
}

TEST(CheckCrossings, CollinearPiecesWithRounding) {
    // Pieces [t0, t1] of one slanted line, their ends rounded: two overlap
    // exactly when their parameter ranges do (by more than the tolerance).
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    const Vec2 p{13.37, 101.9}, q{417.3, 9.11};
    const double len = distance(p, q);
    std::vector<StraightSegment> s;
    std::vector<std::pair<double, double>> range;
    for (int i = 0; i < 200; ++i) {
        double t0 = u(rng), t1 = u(rng);
        s.push_back({p + (q - p) * t0, p + (q - p) * t1});
        range.emplace_back(std::min(t0, t1), std::max(t0, t1));
    }
    int expected = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j)
            expected += (std::min(range[i].second, range[j].second) - std::max(range[i].first, range[j].first)) *
                            len > 2 * crossing_tolerance_px;
    EXPECT_EQ(check_design(segments_design(s)).error3_crossings, expected);
}

TEST(CheckCrossings, ManyLinesAreFast) {
    // 100000 short lines on a 3000 x 3000 field: the brute force would test
    // 5e9 pairs (a minute or more), the grid about a million.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> pos(0, 3000), len(-5, 5);
    std::vector<StraightSegment> s;
    for (int i = 0; i < 100000; ++i) {
        const Vec2 a{pos(rng), pos(rng)};
        s.push_back({a, a + Vec2{len(rng), len(rng)}});
    }
    std::vector<StraightSegment> sample(s.begin(), s.begin() + 3000);
    EXPECT_EQ(grid_pairs(sample), brute_force_pairs(sample));
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = find_crossings(s).size();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GT(n, 1000u);
    EXPECT_LT(seconds, 5.0);
}

TEST(CheckRegions, RegionWithoutDirectionLine) {
    ShapeDesign s = rectangle();
    s.direction_lines.pop_back();
    QualityReport r = check_design(design_of({s}));
    EXPECT_EQ(r.error4_regions_without_lines, 1);
    ASSERT_EQ(r.findings.size(), 1u);
    EXPECT_EQ(r.findings[0].what, "error4");
    EXPECT_EQ(r.findings[0].detail, "region 1 has no direction line");

    // A line in a region that does not exist covers none.
    s.direction_lines.push_back(line(1, 7, border({75, 0}), border({75, 40})));
    s.direction_lines.push_back(line(2, -1, border({80, 0}), border({80, 40})));
    r = check_design(design_of({s}));
    EXPECT_EQ(r.error4_regions_without_lines, 1);
    EXPECT_EQ(count(r, "bad_region"), 2);
    s.direction_lines[1].region = 1;
    r = check_design(design_of({s}));
    EXPECT_EQ(r.error4_regions_without_lines, 0);
    EXPECT_EQ(count(r, "bad_region"), 1);
    // Out of range is out of range even where a region carries that id.
    s.regions[1].id = 7;
    s.direction_lines[1].region = 7;
    r = check_design(design_of({s}));
    EXPECT_EQ(r.error4_regions_without_lines, 1);
    EXPECT_EQ(count(r, "bad_region"), 2);
}

namespace {

// A direction line through the point of curve 0 at t, `from_normal` degrees
// from its normal.
DirectionLine turned_line(const ShapeDesign& s, int curve, double t, double from_normal, int use_curve) {
    const Bezier& b = s.skeleton_curves[curve].bezier;
    const Vec2 at = b.eval(t), tangent = b.derivative(t) / norm(b.derivative(t));
    const Vec2 normal{-tangent.y, tangent.x};
    const Vec2 dir = normal * std::cos(from_normal * deg) + tangent * std::sin(from_normal * deg);
    DirectionLine dl = line(0, 0, on_curve(0, 0, at - dir * 10), on_curve(0, 0, at + dir * 10));
    dl.anchor = at;
    dl.skeleton_curve = use_curve;
    dl.skeleton_t = t;
    return dl;
}

int misoriented(ShapeDesign s, const DirectionLine& dl) {
    s.direction_lines = {dl};
    return check_design(design_of({s})).error6_misoriented;
}

}  // namespace

TEST(CheckOrientation, AngleFromSkeletonNormal) {
    ShapeDesign s;
    DesignSkeletonCurve c;
    c.id = 0;
    c.bezier = Bezier{{Vec2{0, 0}, Vec2{30, 40}, Vec2{70, -20}, Vec2{100, 30}}};
    s.skeleton_curves.push_back(c);
    for (double t : {0.0, 0.3, 0.77, 1.0}) {
        for (double sign : {1.0, -1.0}) {
            EXPECT_EQ(misoriented(s, turned_line(s, 0, t, sign * 90, 0)), 1) << t;  // along the tangent
            EXPECT_EQ(misoriented(s, turned_line(s, 0, t, sign * 31, 0)), 1) << t;
            EXPECT_EQ(misoriented(s, turned_line(s, 0, t, sign * 29, 0)), 0) << t;
            EXPECT_EQ(misoriented(s, turned_line(s, 0, t, sign * 180, 0)), 0) << t;
            EXPECT_EQ(misoriented(s, turned_line(s, 0, t, sign * 151, 0)), 0) << t;
            EXPECT_EQ(misoriented(s, turned_line(s, 0, t, sign * 149, 0)), 1) << t;
        }
    }
    const DirectionLine dl = turned_line(s, 0, 0.3, 42, 0);
    s.direction_lines = {dl};
    const QualityReport r = check_design(design_of({s}));
    const auto f = findings(r, "error6");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].detail,
              "direction line 0 is 42 deg from the normal of skeleton curve 0 at t = 0.3");
    // The threshold is an option.
    CheckOptions o;
    o.misorientation_deg = 45;
    EXPECT_EQ(check_design(design_of({s}), o).error6_misoriented, 0);
}

TEST(CheckOrientation, NearestCurveWhenNoneIsGiven) {
    // Curve 0 horizontal along y = 20, curve 1 vertical along x = 80.
    ShapeDesign s = rectangle();
    DesignSkeletonCurve v;
    v.id = 1;
    v.bezier = Bezier::line({80, 0}, {80, 40});
    s.skeleton_curves.push_back(v);
    // Near curve 1 a horizontal line is along its normal, a vertical one along
    // its tangent: the reverse of what curve 0 says.
    const auto at = [&](Vec2 anchor, Vec2 dir, int curve) {
        DirectionLine dl = line(0, 0, on_curve(0, 0, anchor - dir), on_curve(0, 0, anchor + dir));
        dl.anchor = anchor;
        dl.skeleton_curve = curve;
        dl.skeleton_t = 0.5;
        return misoriented(s, dl);
    };
    EXPECT_EQ(at({78, 10}, {10, 0}, -1), 0);
    EXPECT_EQ(at({78, 10}, {0, 10}, -1), 1);
    EXPECT_EQ(at({40, 21}, {10, 0}, -1), 1);
    EXPECT_EQ(at({40, 21}, {0, 10}, -1), 0);
    // The curve named by the line wins over the nearest one.
    EXPECT_EQ(at({78, 10}, {10, 0}, 0), 1);
    // A curve that does not exist is no curve.
    EXPECT_EQ(at({78, 10}, {10, 0}, 9), 0);
    // Zero-length lines are not counted, nor lines of shapes without a skeleton.
    EXPECT_EQ(at({78, 10}, {0, 0}, -1), 0);
    s.skeleton_curves.clear();
    EXPECT_EQ(at({78, 10}, {0, 10}, -1), 0);
}

TEST(CheckOrientation, ZeroTangentIsNotCounted) {
    ShapeDesign s;
    DesignSkeletonCurve c;
    c.id = 0;
    c.bezier = Bezier{{Vec2{0, 0}, Vec2{0, 0}, Vec2{50, 0}, Vec2{100, 0}}};  // C'(0) = 0
    s.skeleton_curves.push_back(c);
    DirectionLine dl = line(0, 0, on_curve(0, 0, {-10, 0}), on_curve(0, 0, {10, 0}));
    dl.skeleton_curve = 0;
    dl.skeleton_t = 0.0;
    EXPECT_EQ(misoriented(s, dl), 0);
    dl.skeleton_t = 0.5;
    EXPECT_EQ(misoriented(s, dl), 1);
}

TEST(CheckEnds, OffByMoreThanTheTolerance) {
    // Offsets across the boundary curve (top, y = 0) and across the segment
    // boundary (x = 50), for ends of both kinds of item.
    for (double off : {0.4, 0.6, -0.4, -0.6}) {
        const int expected = std::fabs(off) > 0.5;
        ShapeDesign s = rectangle();
        s.direction_lines[0].a.pos.y += off;
        EXPECT_EQ(check_design(design_of({s})).ends_off_boundary, expected) << off;
        s = rectangle();
        s.segment_boundaries[0].b.pos.y += off;
        EXPECT_EQ(check_design(design_of({s})).ends_off_boundary, expected) << off;
        s = rectangle();
        s.segment_boundaries[0].a.pos.x += off;  // along the curve
        EXPECT_EQ(check_design(design_of({s})).ends_off_boundary, expected) << off;
        s = rectangle();
        s.direction_lines.push_back(line(2, 0, border({40, 0}), on_sb(0, 0.75, {50 + off, 30})));
        EXPECT_EQ(check_design(design_of({s})).ends_off_boundary, expected) << off;
        s.direction_lines.back().b.pos = {50, 30 + off};  // along the segment boundary
        EXPECT_EQ(check_design(design_of({s})).ends_off_boundary, expected) << off;
    }
    // The tolerance is an option.
    ShapeDesign s = rectangle();
    s.direction_lines[0].a.pos.y += 0.6;
    CheckOptions o;
    o.end_tolerance_px = 0.7;
    EXPECT_EQ(check_design(design_of({s}), o).ends_off_boundary, 0);
    const QualityReport r = check_design(design_of({s}));
    ASSERT_EQ(r.findings.size(), 1u);
    EXPECT_EQ(r.findings[0].what, "end_off");
    EXPECT_EQ(r.findings[0].detail, "direction line 0 end a (25, 0.6) is 0.6 px from boundary curve 0 at t = 0.25");
}

TEST(CheckEnds, BadIdsAndParameters) {
    const auto off = [](auto change) {
        ShapeDesign s = rectangle();
        s.direction_lines.push_back(line(2, 0, border({40, 0}), on_sb(0, 0.75, {50, 30})));
        change(s);
        return check_design(design_of({s})).ends_off_boundary;
    };
    EXPECT_EQ(off([](ShapeDesign&) {}), 0);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[0].a.id = 4; }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[0].a.id = -1; }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.segment_boundaries[0].b.id = 17; }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[2].b.id = 1; }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[2].b.id = -1; }), 1);
    // t outside [0, 1], even where the position matches the extended curve.
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[0].a = on_curve(0, -0.01, {-1, 0}); }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[2].b = on_sb(0, 1.01, {50, 40.4}); }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[0].a.t = NAN; }), 1);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[0].a.pos.x = NAN; }), 1);
    // Ends of t = 0 and 1 are in range.
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[2].b = on_sb(0, 1, {50, 40}); }), 0);
    EXPECT_EQ(off([](ShapeDesign& s) { s.direction_lines[0].a = on_curve(1, 0, {100, 0}); }), 0);
    // Both ends of one line count separately.
    EXPECT_EQ(off([](ShapeDesign& s) {
                  s.direction_lines[1].a.id = 9;
                  s.direction_lines[1].b.id = 9;
              }),
              2);
}

namespace {

DesignNode branch(Vec2 p, double r) { return DesignNode{0, NodeKind::branch, p, r, {}}; }

}  // namespace

TEST(CheckComplexity, OverlappingDisks) {
    ShapeDesign a;
    a.nodes = {branch({0, 0}, 5), branch({4, 0}, 1), branch({20, 0}, 3),
               DesignNode{3, NodeKind::end, {1, 0}, 10, {}}};
    QualityReport r = check_design(design_of({a}));
    EXPECT_EQ(r.branch_points, 3);
    EXPECT_EQ(r.overlapping_disks, 1);
    // Exactly on the disk's edge is not inside.
    a.nodes[0].radius = 4;
    EXPECT_EQ(check_design(design_of({a})).overlapping_disks, 0);
    a.nodes[0].radius = 4.001;
    EXPECT_EQ(check_design(design_of({a})).overlapping_disks, 1);
    // The larger disk decides; pairs are counted per shape.
    a.nodes = {branch({0, 0}, 1), branch({3, 0}, 4), branch({6, 0}, 6.5)};
    EXPECT_EQ(check_design(design_of({a})).overlapping_disks, 3);
    ShapeDesign b;
    b.nodes = {branch({0, 0}, 1), branch({50, 0}, 1)};
    r = check_design(design_of({a, b}));
    EXPECT_EQ(r.overlapping_disks, 3);
    EXPECT_EQ(r.branch_points, 5);
}

namespace {

// A design of `shapes` shapes with `branches` branch points (in the first
// shape, far apart) and `overlaps` overlapping pairs (in the second).
Design complexity_design(int shapes, int branches, int overlaps) {
    std::vector<ShapeDesign> s(std::max(shapes, 1));
    int placed = 0;
    for (int k = 0; k < overlaps; ++k, placed += 2) {
        s[shapes > 1 ? 1 : 0].nodes.push_back(branch({100.0 * k, 0}, 2));
        s[shapes > 1 ? 1 : 0].nodes.push_back(branch({100.0 * k + 1, 0}, 2));
    }
    for (; placed < branches; ++placed) s[0].nodes.push_back(branch({100.0 * placed, 500}, 2));
    if (shapes == 0) s.clear();
    return design_of(s);
}

}  // namespace

TEST(CheckComplexity, Category) {
    const auto category = [](int shapes, int branches, int overlaps, bool lettering = false) {
        CheckOptions o;
        o.lettering = lettering;
        const QualityReport r = check_design(complexity_design(shapes, branches, overlaps), o);
        EXPECT_EQ(r.shapes, shapes);
        EXPECT_EQ(r.branch_points, branches);
        EXPECT_EQ(r.overlapping_disks, overlaps);
        return r.category;
    };
    EXPECT_EQ(category(0, 0, 0), "special shape");
    EXPECT_EQ(category(1, 40, 10), "special shape");
    EXPECT_EQ(category(30, 40, 10, true), "lettering");
    EXPECT_EQ(category(1, 0, 0, true), "lettering");
    EXPECT_EQ(category(2, 19, 3), "basic logo");
    EXPECT_EQ(category(24, 0, 0), "basic logo");
    EXPECT_EQ(category(2, 20, 3), "complex logo");
    EXPECT_EQ(category(2, 19, 4), "complex logo");
    EXPECT_EQ(category(25, 0, 0), "complex logo");
}

namespace {

// A design with many findings of every kind, for the output forms.
Design messy_design() {
    ShapeDesign s = rectangle();
    for (int k = 0; k < 12; ++k)
        s.direction_lines.push_back(line(2 + k, 0, border({2.0 + 3 * k, 0}), border({40.0 - 3 * k, 40})));
    s.direction_lines.push_back(line(14, 5, border({60, 0}), on_sb(0, 0.5, {50.9, 20})));
    s.direction_lines.erase(s.direction_lines.begin() + 1);  // region 1 without its line
    ShapeDesign t = rectangle();
    t.direction_lines[0].skeleton_curve = -1;
    t.direction_lines[0].b = border({0, 5});  // nearly along the skeleton
    return design_of({s, t});
}

}  // namespace

TEST(CheckOutput, JsonHasExactlyTheListedKeys) {
    const QualityReport r = check_design(messy_design());
    const nlohmann::json j = quality_to_json(r);
    std::set<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.insert(k);
    EXPECT_EQ(keys, (std::set<std::string>{"error3_crossings", "error4_regions_without_lines",
                                           "error6_misoriented", "ends_off_boundary", "regions",
                                           "segment_boundaries", "direction_lines", "branch_points",
                                           "category", "overlapping_disks", "shapes", "findings"}));
    EXPECT_EQ(j["error3_crossings"], r.error3_crossings);
    EXPECT_EQ(j["error4_regions_without_lines"], 1);
    EXPECT_EQ(j["error6_misoriented"], r.error6_misoriented);
    EXPECT_EQ(j["ends_off_boundary"], 1);
    EXPECT_EQ(j["regions"], 4);
    EXPECT_EQ(j["segment_boundaries"], 2);
    EXPECT_EQ(j["direction_lines"], 16);
    EXPECT_EQ(j["branch_points"], 0);
    EXPECT_EQ(j["overlapping_disks"], 0);
    EXPECT_EQ(j["shapes"], 2);
    EXPECT_EQ(j["category"], "basic logo");
    ASSERT_EQ(j["findings"].size(), r.findings.size());
    for (std::size_t i = 0; i < r.findings.size(); ++i) {
        const nlohmann::json& f = j["findings"][i];
        EXPECT_EQ(f.size(), 3u);
        EXPECT_EQ(f["shape"], r.findings[i].shape);
        EXPECT_EQ(f["what"], r.findings[i].what);
        EXPECT_EQ(f["detail"], r.findings[i].detail);
    }
}

TEST(CheckOutput, FindingsAreOrdered) {
    const QualityReport r = check_design(messy_design());
    EXPECT_GT(r.error3_crossings, 20);
    EXPECT_GE(r.error6_misoriented, 2);
    std::vector<std::string> kinds;
    for (const Finding& f : r.findings)
        if (kinds.empty() || kinds.back() != std::to_string(f.shape) + f.what)
            kinds.push_back(std::to_string(f.shape) + f.what);
    // Shape 0: crossings, the empty region, then per line the bad region and
    // misorientations, then the end off the segment boundary; shape 1: its
    // misoriented line.
    EXPECT_EQ(kinds, (std::vector<std::string>{"0error3", "0error4", "0error6", "0bad_region", "0end_off",
                                               "1error6"}));
    EXPECT_EQ(r.findings.size(), std::size_t(r.error3_crossings + r.error4_regions_without_lines +
                                             r.error6_misoriented + r.ends_off_boundary + 1));
    const QualityReport again = check_design(messy_design());
    ASSERT_EQ(again.findings.size(), r.findings.size());
    for (std::size_t i = 0; i < r.findings.size(); ++i) EXPECT_EQ(again.findings[i].detail, r.findings[i].detail);
}

TEST(CheckOutput, TextShowsCountsAndTwentyFindings) {
    const QualityReport r = check_design(messy_design());
    const std::string text = quality_to_text(r);
    std::vector<std::string> lines;
    for (std::size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
        lines.push_back(text.substr(at, nl - at));
    ASSERT_EQ(lines.size(), 5u + 20u + 1u) << text;
    EXPECT_NE(lines[0].find(": " + std::to_string(r.error3_crossings)), std::string::npos);
    EXPECT_NE(lines[1].find(": 1"), std::string::npos);
    EXPECT_NE(lines[2].find(": " + std::to_string(r.error6_misoriented)), std::string::npos);
    EXPECT_NE(lines[3].find(": 1"), std::string::npos);
    EXPECT_NE(lines[4].find("basic logo"), std::string::npos);
    EXPECT_NE(lines[5].find(r.findings[0].detail), std::string::npos);
    EXPECT_EQ(lines.back(), "... " + std::to_string(r.findings.size() - 20) + " more");
    // Few findings: all shown, no "more" line.
    const std::string clean = quality_to_text(check_design(design_of({rectangle()})));
    EXPECT_EQ(std::count(clean.begin(), clean.end(), '\n'), 5);
    EXPECT_EQ(clean.find("more"), std::string::npos);
}
