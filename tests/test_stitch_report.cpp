// Tests of the stitch report on hand-made designs (rectangles as label
// images) and plans: coverage, spill, stitch lengths, density and commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "check/stitch_report.hpp"
#include "satinflow/error.hpp"

using namespace satinflow;

namespace {

// A rectangle of shape pixels x0..x1, y0..y1 (working pixels, inclusive) in
// a crop with 2 pixels of background around it.
ShapeDesign rectangle(int x0, int y0, int x1, int y1, int index = 0) {
    ShapeDesign s;
    s.index = index;
    s.origin = {x0 - 2, y0 - 2};
    s.width = x1 - x0 + 5;
    s.height = y1 - y0 + 5;
    s.labels.assign(size_t(s.width) * s.height, -1);
    for (int y = 2; y < s.height - 2; ++y)
        for (int x = 2; x < s.width - 2; ++x) s.labels[size_t(y) * s.width + x] = 0;
    s.area = int64_t(x1 - x0 + 1) * (y1 - y0 + 1);
    return s;
}

// At 10 px/mm: the rectangle of pixel centres 1.0..5.9 x 1.0..3.9 mm, whose
// pixels cover 0.95..5.95 x 0.95..3.95 mm (1500 pixels).
Design rect_design() {
    Design d;
    d.px_per_mm = 10;
    d.working_width = 80;
    d.working_height = 50;
    d.shapes = {rectangle(10, 10, 59, 39)};
    return d;
}

StitchPlan plan_of(const std::vector<Vec2>& points) {
    StitchPlan p;
    p.threads = {{0, 0, 0, "black"}};
    for (Vec2 q : points) p.stitches.push_back({q, StitchCommand::stitch, StitchRole::satin});
    return p;
}

// Satin across the rectangle from x = 0.95 to x_end mm, needle points 0.2 mm
// apart, alternating between its top and bottom edges.
StitchPlan satin(double x_end) {
    std::vector<Vec2> pts;
    for (int k = 0; 0.95 + 0.2 * k <= x_end + 1e-9; ++k) pts.push_back({0.95 + 0.2 * k, k % 2 ? 3.95 : 0.95});
    return plan_of(pts);
}

double spill_of(Vec2 needle, const Design& d) { return measure_stitches(plan_of({needle}), d).spill_mm; }

}  // namespace

TEST(StitchReport, OneStitchCoversItsBandExactly) {
    // px (20.6, 20.5) to (40, 20.5), radius 2 px: rows 20 and 21 (0.5 px off)
    // reach x 18.66..41.94, columns 19..41; rows 19 and 22 (1.5 px off)
    // reach 19.28..41.32, columns 20..41. 2 * 23 + 2 * 22 = 90 pixels.
    const StitchReport r = measure_stitches(plan_of({{2.06, 2.05}, {4.0, 2.05}}), rect_design());
    EXPECT_DOUBLE_EQ(r.coverage, 90.0 / 1500.0);
    // Only shape pixels count: the same stitch along the rectangle's top
    // edge (row 10, 0.5 px below the stitch) covers rows 10 and 11 only.
    const StitchReport edge = measure_stitches(plan_of({{2.06, 0.95}, {4.0, 0.95}}), rect_design());
    EXPECT_DOUBLE_EQ(edge.coverage, (23.0 + 22.0) / 1500.0);
}

TEST(StitchReport, SatinOverTheRectangleCoversIt) {
    const StitchReport full = measure_stitches(satin(5.95), rect_design());
    EXPECT_GT(full.coverage, 0.99);
    EXPECT_LE(full.coverage, 1.0);
    EXPECT_NEAR(full.spill_mm, 0.0, 1e-9);  // needle points on the edges
    // Over the left half: columns up to about x = 3.55 + 0.2 mm.
    const StitchReport half = measure_stitches(satin(3.55), rect_design());
    EXPECT_GT(half.coverage, 0.5);
    EXPECT_LT(half.coverage, 0.6);
    // No thread, no coverage; jumps and stitches after a trim lay none.
    StitchPlan jumps = satin(5.95);
    for (size_t i = 0; i < jumps.stitches.size(); ++i)
        jumps.stitches[i].command = i % 2 ? StitchCommand::jump : StitchCommand::trim;
    EXPECT_EQ(measure_stitches(jumps, rect_design()).coverage, 0.0);
    EXPECT_EQ(measure_stitches(StitchPlan{}, rect_design()).coverage, 0.0);
}

TEST(StitchReport, CoverageCountsEveryShape) {
    Design d = rect_design();
    d.shapes.push_back(rectangle(70, 10, 79, 39, 1));  // 300 more pixels
    const StitchReport r = measure_stitches(satin(5.95), d);
    EXPECT_GT(r.coverage, 0.99 * 1500 / 1800);
    EXPECT_LT(r.coverage, 1500.0 / 1800 + 1e-12);
}

TEST(StitchReport, SpillIsTheDistanceOutsideTheShape) {
    const Design d = rect_design();
    EXPECT_EQ(spill_of({3.0, 2.0}, d), 0.0);
    EXPECT_NEAR(spill_of({6.95, 2.5}, d), 1.0, 0.1);            // 1 mm right of the edge
    EXPECT_NEAR(spill_of({6.95, 2.5}, d), 1.0, 1e-9);           // exactly, by the pixel squares
    EXPECT_NEAR(spill_of({3.0, -0.05}, d), 1.0, 1e-9);          // 1 mm above
    EXPECT_NEAR(spill_of({5.95 + 0.3, 0.95 - 0.4}, d), 0.5, 1e-9);  // off the corner
    EXPECT_NEAR(spill_of({5.95 + 3, 2.5}, d), 3.0, 1e-9);
    EXPECT_NEAR(spill_of({5.95 + 10, 2.5}, d), 10.0, 1e-9);     // far: every cell is searched
    EXPECT_NEAR(spill_of({1005.95, -997.05}, d), std::hypot(1000.0, 998.0), 1e-6);
    EXPECT_NEAR(spill_of({-20.05, 2.0}, d), 21.0, 1e-9);

    // The largest over all needle points; jump ends are no needle points.
    StitchPlan p = plan_of({{3.0, 2.0}, {6.45, 2.0}, {6.95, 2.5}, {3.0, 2.0}});
    EXPECT_NEAR(measure_stitches(p, d).spill_mm, 1.0, 1e-9);
    p.stitches.push_back({{50, 50}, StitchCommand::jump, StitchRole::jump});
    EXPECT_NEAR(measure_stitches(p, d).spill_mm, 1.0, 1e-9);

    // Next to a second shape a point spills only as far as that one.
    Design two = d;
    two.shapes.push_back(rectangle(70, 10, 79, 39, 1));  // from 6.95 mm on
    EXPECT_EQ(spill_of({7.2, 2.5}, two), 0.0);
    EXPECT_NEAR(spill_of({6.75, 2.5}, two), 0.2, 1e-9);

    EXPECT_EQ(measure_stitches(plan_of({{3.0, 2.0}}), Design{}).spill_mm, 0.0);  // no shape
}

TEST(StitchReport, SpillMatchesABruteForceSearch) {
    // A ring-shaped shape (a hole inside), random needle points near and far.
    Design d;
    d.px_per_mm = 8;
    ShapeDesign s;
    s.origin = {30, 20};
    s.width = 90;
    s.height = 70;
    s.labels.assign(size_t(s.width) * s.height, -1);
    std::vector<Pixel> shape;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const double r = std::hypot(x - 45, (y - 35) * 1.3);
            if (r > 12 && r < 33) {
                s.labels[size_t(y) * s.width + x] = 0;
                shape.push_back({x + s.origin.x, y + s.origin.y});
            }
        }
    d.shapes = {s};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> near(0, 20), far(-300, 300);
    for (int k = 0; k < 300; ++k) {
        const Vec2 q = k < 200 ? Vec2{near(rng), near(rng)} : Vec2{far(rng), far(rng)};
        const Vec2 qp = q * d.px_per_mm;
        double best = 1e300;
        bool inside = false;
        for (Pixel p : shape) {
            inside |= std::floor(qp.x + 0.5) == p.x && std::floor(qp.y + 0.5) == p.y;
            const double dx = std::max(0.0, std::abs(qp.x - p.x) - 0.5), dy = std::max(0.0, std::abs(qp.y - p.y) - 0.5);
            best = std::min(best, std::hypot(dx, dy));
        }
        const double want = inside ? 0.0 : best / d.px_per_mm;
        ASSERT_NEAR(spill_of(q, d), want, 1e-9) << q.x << ", " << q.y;
    }
}

TEST(StitchReport, StitchLengthPercentiles) {
    // Stitches of 0.25, 0.5, ..., 25 mm in a shuffled order, back and forth
    // along a line.
    std::vector<int> order(100);
    for (int k = 0; k < 100; ++k) order[k] = k + 1;
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    std::vector<Vec2> pts{{50, 10}};
    for (size_t i = 0; i < order.size(); ++i)
        pts.push_back({pts.back().x + (i % 2 ? -0.25 : 0.25) * order[i], 10});
    const StitchReport r = measure_stitches(plan_of(pts), Design{});
    EXPECT_NEAR(r.min_stitch_mm, 0.25, 1e-9);
    EXPECT_NEAR(r.max_stitch_mm, 25.0, 1e-9);
    EXPECT_NEAR(r.p01_stitch_mm, 0.25 + 0.99 * 0.25, 1e-9);  // between the 1st and 2nd
    EXPECT_NEAR(r.p99_stitch_mm, 24.75 + 0.01 * 0.25, 1e-9);  // between the 99th and 100th
    EXPECT_NEAR(r.thread_mm, 0.25 * 5050, 1e-6);
    EXPECT_EQ(r.short_stitches, 1);
    EXPECT_EQ(r.stitches, 101);
    EXPECT_DOUBLE_EQ(r.sewing_minutes, 101.0 / 800.0);

    const StitchReport none = measure_stitches(plan_of({{1, 1}}), Design{});
    EXPECT_EQ(none.min_stitch_mm, 0.0);
    EXPECT_EQ(none.max_stitch_mm, 0.0);
    EXPECT_EQ(none.p01_stitch_mm, 0.0);
    EXPECT_EQ(none.p99_stitch_mm, 0.0);
    EXPECT_EQ(none.thread_mm, 0.0);
}

TEST(StitchReport, ShortStitchesExceptLocks) {
    StitchPlan p;
    auto add = [&](double x, StitchCommand c, StitchRole role = StitchRole::satin) {
        p.stitches.push_back({{x, 5}, c, role});
    };
    add(10, StitchCommand::stitch);
    add(10.1, StitchCommand::stitch);                    // 0.1: short
    add(10.39, StitchCommand::stitch);                   // 0.29: short
    add(10.7, StitchCommand::stitch);                    // 0.31
    add(10.8, StitchCommand::stitch, StitchRole::lock);  // 0.1, a lock
    add(10.6, StitchCommand::stitch, StitchRole::lock);  // 0.2, a lock
    add(10.6, StitchCommand::stitch);                    // 0: short
    add(20, StitchCommand::jump, StitchRole::jump);
    add(20.1, StitchCommand::stitch);                    // sewn on from the jump: short
    add(20.1, StitchCommand::trim, StitchRole::jump);
    add(20.2, StitchCommand::stitch);                    // after a trim: starts a run
    add(20.2, StitchCommand::color_change, StitchRole::jump);
    add(20.3, StitchCommand::stitch);                    // after a colour change: the same
    const StitchReport r = measure_stitches(p, Design{});
    EXPECT_EQ(r.short_stitches, 4);
    EXPECT_NEAR(r.thread_mm, 0.1 + 0.29 + 0.31 + 0.1 + 0.2 + 0 + 0.1, 1e-9);
    EXPECT_NEAR(r.max_stitch_mm, 0.31, 1e-9);
    EXPECT_EQ(r.min_stitch_mm, 0.0);
}

TEST(StitchReport, HotAndWarmSpots) {
    // 7 needle points within 0.4 mm of each other: each has 6 others.
    std::vector<Vec2> pts;
    for (int k = 0; k < 7; ++k) pts.push_back({10 + 0.2 * std::cos(k), 10 + 0.2 * std::sin(k)});
    // 4 more: each has 3 others.
    for (int k = 0; k < 4; ++k) pts.push_back({20 + 0.2 * std::cos(k), 10 + 0.2 * std::sin(k)});
    // A grid at 0.6 mm: no point has another within 0.5 mm.
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) pts.push_back({30 + 0.6 * x, 30 + 0.6 * y});
    StitchReport r = measure_stitches(plan_of(pts), Design{});
    EXPECT_EQ(r.hot_spots, 7);
    EXPECT_EQ(r.warm_spots, 11);

    // Six points: 5 others each, warm but not hot.
    pts.erase(pts.begin());
    r = measure_stitches(plan_of(pts), Design{});
    EXPECT_EQ(r.hot_spots, 0);
    EXPECT_EQ(r.warm_spots, 10);

    // A grid at 0.3 mm: inner points have 8 within 0.5 mm (4 at 0.3, 4 at 0.42).
    std::vector<Vec2> dense;
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) dense.push_back({0.3 * x, 0.3 * y});
    r = measure_stitches(plan_of(dense), Design{});
    EXPECT_EQ(r.hot_spots, 9);    // the inner 3 x 3
    EXPECT_EQ(r.warm_spots, 25);  // corners have 3, edges 5

    // Jump ends are no needle points.
    StitchPlan p = plan_of({{5, 5}, {5.1, 5}, {5.2, 5}});
    for (int k = 0; k < 5; ++k) p.stitches.push_back({{5.05, 5}, StitchCommand::jump, StitchRole::jump});
    r = measure_stitches(p, Design{});
    EXPECT_EQ(r.warm_spots, 0);
}

TEST(StitchReport, SpotsMatchABruteForceCount) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 22);  // about 5 others within 0.5 mm
    std::vector<Vec2> pts(3000);
    for (Vec2& p : pts) p = {u(rng), u(rng)};
    for (int k = 0; k < 50; ++k) pts.push_back(pts[size_t(k) * 7]);  // some repeated points
    int hot = 0, warm = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
        int n = 0;
        for (size_t j = 0; j < pts.size(); ++j) n += j != i && distance(pts[i], pts[j]) <= 0.5;
        hot += n >= 6;
        warm += n >= 3;
    }
    ASSERT_GT(hot, 100);
    ASSERT_GT(warm - hot, 100);
    ASSERT_LT(warm, int(pts.size()) - 100);
    const StitchReport r = measure_stitches(plan_of(pts), Design{});
    EXPECT_EQ(r.hot_spots, hot);
    EXPECT_EQ(r.warm_spots, warm);
}

TEST(StitchReport, CommandsAndJumpRuns) {
    StitchPlan p;
    auto add = [&](StitchCommand c) { p.stitches.push_back({{1, 1}, c, StitchRole::satin}); };
    using C = StitchCommand;
    for (C c : {C::stitch, C::jump, C::jump, C::jump, C::stitch, C::jump, C::stitch, C::trim, C::jump, C::jump,
                C::color_change, C::jump, C::stitch, C::trim, C::color_change, C::jump})
        add(c);
    const StitchReport r = measure_stitches(p, Design{});
    EXPECT_EQ(r.jumps, 5);
    EXPECT_EQ(r.trims, 2);
    EXPECT_EQ(r.color_changes, 2);
    EXPECT_EQ(r.stitches, 4);
    EXPECT_DOUBLE_EQ(r.sewing_minutes, 4.0 / 800.0);
}

TEST(StitchReport, JsonKeysAndText) {
    const StitchReport r = measure_stitches(satin(5.95), rect_design());
    const nlohmann::json j = stitch_report_to_json(r);
    std::set<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
    EXPECT_EQ(keys, (std::set<std::string>{"coverage", "spill_mm", "min_stitch_mm", "max_stitch_mm",
                                           "p01_stitch_mm", "p99_stitch_mm", "short_stitches", "hot_spots",
                                           "warm_spots", "stitches", "jumps", "trims", "color_changes",
                                           "thread_mm", "sewing_minutes"}));
    EXPECT_EQ(j["coverage"].get<double>(), r.coverage);
    EXPECT_EQ(j["stitches"].get<int>(), 26);
    EXPECT_TRUE(j["stitches"].is_number_integer());
    EXPECT_TRUE(j["jumps"].is_number_integer());
    EXPECT_EQ(j["thread_mm"].get<double>(), r.thread_mm);
    EXPECT_EQ(j["max_stitch_mm"].get<double>(), r.max_stitch_mm);

    const std::string text = stitch_report_text(r);
    EXPECT_NE(text.find("coverage"), std::string::npos);
    EXPECT_NE(text.find("26 stitches"), std::string::npos);
    EXPECT_NE(text.find("hot spots"), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
}

TEST(StitchReport, RefusesBrokenInput) {
    Design d = rect_design();
    d.px_per_mm = 0;
    EXPECT_THROW(measure_stitches(satin(5.95), d), InputError);
    d = rect_design();
    d.shapes[0].labels.pop_back();
    EXPECT_THROW(measure_stitches(satin(5.95), d), InputError);
    StitchPlan p = satin(5.95);
    p.stitches[3].at.x = std::nan("");
    EXPECT_THROW(measure_stitches(p, rect_design()), InputError);
    p.stitches[3].at.x = 1e12;
    EXPECT_THROW(measure_stitches(p, rect_design()), InputError);
}

// Crops where a design file may put them: near the end of an int (the box's
// end overflowed), or far apart (the mask over their box asked for 10^18
// bytes). Both are refused; found by fuzz/fuzz_design_json.cpp.
TEST(StitchReport, RefusesShapesBeyondTheMaskLimits) {
    Design d = rect_design();
    d.shapes[0].origin.x = std::numeric_limits<int>::max() - 3;
    EXPECT_THROW(measure_stitches(satin(5.95), d), InputError);
    d = rect_design();
    d.shapes[0].origin.y = std::numeric_limits<int>::min();
    EXPECT_THROW(measure_stitches(satin(5.95), d), InputError);
    d = rect_design();
    d.shapes.push_back(rectangle(1'000'000'000, 1'000'000'000, 1'000'000'000, 1'000'000'000, 1));
    EXPECT_THROW(measure_stitches(satin(5.95), d), InputError);
    // Apart but within the limits, the report is made as for each alone.
    d = rect_design();
    d.shapes.push_back(rectangle(20'000, 10, 20'000, 10, 1));
    const StitchReport r = measure_stitches(satin(5.95), d);
    EXPECT_EQ(r.stitches, int(satin(5.95).stitches.size()));
    EXPECT_GT(r.coverage, 0.9);
}

TEST(StitchReport, HundredThousandStitchesQuickly) {
    // A 100 x 60 mm rectangle at 10 px/mm sewn with satin rows, plus noise.
    Design d;
    d.px_per_mm = 10;
    d.shapes = {rectangle(10, 10, 1009, 609)};
    std::vector<Vec2> pts;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (int row = 0; row < 20 && pts.size() < 100000; ++row)
        for (int k = 0; k < 5000; ++k)
            pts.push_back({1.0 + 0.02 * k + jitter(rng), 1.0 + 3 * row + (k % 2 ? 3.0 : 0.0) + jitter(rng)});
    ASSERT_EQ(pts.size(), 100000u);
    const auto t0 = std::chrono::steady_clock::now();
    const StitchReport r = measure_stitches(plan_of(pts), d);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("100k stitches: %.3f s\n", s);
    EXPECT_EQ(r.stitches, 100000);
    EXPECT_GT(r.coverage, 0.95);
    EXPECT_GT(r.hot_spots, 90000);  // 0.02 mm apart: every point is hot
    EXPECT_LT(s, 5.0);              // generous: sanitizer builds and busy machines
}
