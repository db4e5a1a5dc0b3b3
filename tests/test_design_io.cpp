// Tests of the design file (src/io/design_json.cpp) and the design picture
// (src/io/design_svg.cpp). The input is a Design built by hand: two shapes
// (a letter-like shape with a hole, three regions, every kind of end and of
// direction line; a shape without a skeleton far out at large coordinates)
// and an empty third one, with doubles chosen to be awkward to print.
#include <gtest/gtest.h>

#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/skeleton_svg.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace satinflow;
using satinflow::test::count_of;
using satinflow::test::read_text;

namespace {

LineEnd on_curve(int id, double t, Vec2 p) { return LineEnd{EndOn::boundary_curve, id, t, p}; }
LineEnd on_boundary(int id, double t, Vec2 p) { return LineEnd{EndOn::segment_boundary, id, t, p}; }

Bezier cubic(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { return Bezier{{a, b, c, d}}; }

// Shape 0: an outer contour of three boundary curves and a hole of two; a
// skeleton of five curves with two branch points in one cluster, two merges;
// two segment boundaries (one cutting its curve, one missing it) cut it into
// three regions; five direction lines of every kind, ends on boundary curves
// and on segment boundaries.
ShapeDesign make_shape0() {
    ShapeDesign s;
    s.index = 0;
    s.area = 1234567;
    s.holes = 1;
    s.skeleton_vanished = false;
    s.contours = {{false, {0, 1, 2}}, {true, {3, 4}}};
    const double third = 1.0 / 3.0;
    s.boundary_curves = {
        {0, 0, cubic({0.1, 0.2}, {third, 1e-300}, {5e-324, -0.0}, {40.5, 0.25})},
        {1, 0, Bezier::line({40.5, 0.25}, {40.5, 30.75})},
        {2, 0, cubic({40.5, 30.75}, {20, 45}, {-1.5, 35}, {0.1, 0.2})},
        {3, 1, cubic({10.5, 10.5}, {20.5, 8}, {25, 15}, {20.5, 20.5})},
        {4, 1, cubic({20.5, 20.5}, {15, 25}, {8, 20}, {10.5, 10.5})},
    };
    s.nodes = {
        {0, NodeKind::end, {3, 3}, 1.0, {0}},
        {1, NodeKind::branch, {12.25, 5}, 4.123105625617661, {0, 1, 3}},
        {2, NodeKind::branch, {30, 6}, 5.5, {1, 2, 4}},
        {3, NodeKind::end, {38, 4}, 0.7071067811865476, {2}},
        {4, NodeKind::end, {6, 30}, 2.0, {4}},
    };
    s.skeleton_curves = {
        {0, 0, Bezier::line({3, 3}, {12.25, 5}), 0, 1, 1.0, 4.123105625617661, 9.463},
        {1, 1, cubic({12.25, 5}, {18, 4}, {24, 4}, {30, 6}), 1, 2, 4.1, 5.5, 17.80000000000001},
        {2, 2, Bezier::line({30, 6}, {38, 4}), 2, 3, 5.5, 0.7071067811865476, 8.246211251235321},
        {3, 3, cubic({12.25, 5}, {8, 15}, {5, 25}, {4, 27}), 1, -1, 4.0, 3.0, third},
        {4, 3, Bezier::line({4, 27}, {6, 30}), -1, 4, 3.0, 2.0, 1e-300},
    };
    s.merges = {{1, 0, 1}, {2, 1, 2}};
    s.clusters = {{0, {1, 2}}};
    SegmentBoundary sb0;
    sb0.id = 0;
    sb0.node = 1;
    sb0.cluster = 0;
    sb0.skeleton_curve = 3;
    sb0.skeleton_t = 0.25;
    sb0.skeleton_point = {9.5, 12.5};
    sb0.a = on_curve(2, third, {2.5, 20});
    sb0.b = on_curve(3, 0.1, {12, 11});
    SegmentBoundary sb1;
    sb1.id = 1;
    sb1.node = 2;
    sb1.cluster = -1;
    sb1.skeleton_curve = 4;
    sb1.skeleton_t = -1.0;  // misses its curve: the midpoint
    sb1.skeleton_point = {23.25, 24.875};
    sb1.a = on_curve(4, 0.9, {10, 12});
    sb1.b = on_curve(2, 0.5, {36.5, 37.75});
    s.segment_boundaries = {sb0, sb1};

    auto line = [](int id, DirectionLineKind kind, int region, int curve, double t, Vec2 anchor,
                   LineEnd a, LineEnd b) {
        DirectionLine dl;
        dl.id = id;
        dl.kind = kind;
        dl.region = region;
        dl.skeleton_curve = curve;
        dl.skeleton_t = t;
        dl.anchor = anchor;
        dl.a = a;
        dl.b = b;
        return dl;
    };
    s.direction_lines = {
        line(0, DirectionLineKind::skeleton_curve, 0, 0, 0.5, {7.5, 4}, on_curve(0, 0.1, {7.5, 0.3}),
             on_curve(3, 0.7, {7.5, 9})),
        line(1, DirectionLineKind::segment_boundary, 1, 3, 0.75, {6, 18}, on_curve(2, 0.9, {1, 18}),
             on_boundary(0, 0.5, {7.25, 16.25})),
        line(2, DirectionLineKind::joint, 0, 1, 1.0, {30, 6}, on_curve(0, 0.8, {30, 0.2}),
             on_curve(1, 0.1, {40.5, 3.3})),
        line(3, DirectionLineKind::region_fill, 2, -1, 0.0, {20, 30}, on_boundary(1, third, {20, 21}),
             on_curve(4, 0.5, {12.5, 22})),
        line(4, DirectionLineKind::no_skeleton, 2, -1, 0.0, {22, 33}, on_boundary(0, 0.0, {2.5, 20}),
             on_boundary(1, 1.0, {36.5, 37.75})),
    };

    Region r0;
    r0.id = 0;
    r0.area = 700;
    r0.outline = {{{-0.5, -0.5}, {41, -0.5}, {41, 12.5}, {-0.5, 12.5}},
                  {{10.5, 4.5}, {11.5, 4.5}, {11.5, 5.5}, {10.5, 5.5}}};  // the hole
    r0.skeleton_curves = {0, 1, 2};
    r0.segment_boundaries = {0, 1};
    r0.neighbours = {1, 2};
    r0.direction_lines = {0, 2};
    Region r1;
    r1.id = 1;
    r1.area = 200;
    r1.outline = {{{-0.5, 12.5}, {9.5, 12.5}, {9.5, 30.5}, {-0.5, 30.5}}};
    r1.skeleton_curves = {3, 4};
    r1.segment_boundaries = {0};
    r1.neighbours = {0};
    r1.direction_lines = {1};
    Region r2;
    r2.id = 2;
    r2.area = 334567;
    r2.outline = {{{9.5, 12.5}, {41, 12.5}, {41, 38.5}, {9.5, 38.5}}};
    r2.segment_boundaries = {1};
    r2.neighbours = {0};
    r2.direction_lines = {3, 4};
    s.regions = {r0, r1, r2};

    // A 6 x 4 crop starting off the image, with runs that continue across
    // rows: -1 -1 0 0 0 0 / 0 0 0 1 1 1 / 1 1 2 2 2 -1 / -1 -1 -1 -1 -1 -1.
    s.origin = {-2, 5};
    s.width = 6;
    s.height = 4;
    s.labels = {-1, -1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, -1, -1, -1, -1, -1, -1, -1};
    return s;
}

// Shape 1: no skeleton, one region with one direction line through its
// middle, at coordinates where a double has little fraction left.
ShapeDesign make_shape1() {
    ShapeDesign s;
    s.index = 1;
    s.area = 6;
    s.holes = 0;
    s.skeleton_vanished = true;
    const double X = 123456789.123456789, Y = 1e15 + 0.5;
    s.contours = {{false, {0}}};
    s.boundary_curves = {{0, 0, cubic({X, Y}, {X + 3, Y}, {X + 3, Y + 2}, {X, Y})}};
    DirectionLine dl;
    dl.id = 0;
    dl.kind = DirectionLineKind::no_skeleton;
    dl.region = 0;
    dl.skeleton_curve = -1;
    dl.skeleton_t = 0.0;
    dl.anchor = {X + 1.5, Y + 1};
    dl.a = on_curve(0, 0.1, {X + 1.5, Y});
    dl.b = on_curve(0, std::nextafter(1.0, 0.0), {X + 1.5, Y + 2});
    s.direction_lines = {dl};
    Region r;
    r.id = 0;
    r.area = 6;
    r.outline = {{{X - 0.5, Y - 0.5}, {X + 2.5, Y - 0.5}, {X + 2.5, Y + 1.5}, {X - 0.5, Y + 1.5}}};
    r.direction_lines = {0};
    s.regions = {r};
    s.origin = {123456787, 2000000000};
    s.width = 3;
    s.height = 2;
    s.labels = {0, 0, 0, 0, 0, 0};
    return s;
}

Design make_design() {
    Design d;
    d.source = "letters/\xc3\xa9t\xc3\xa9 <&\"'>.png";
    d.image_width = 20;
    d.image_height = 19;
    d.working_width = 50;
    d.working_height = 47;
    d.scale = 2.5;
    d.px_per_mm = 300.0 / 25.4;
    d.skeleton_options.T = 1.5;
    d.skeleton_options.linear = true;
    d.skeleton_options.s = 1.2;
    d.skeleton_options.vector_T = -1.0;
    d.skeleton_options.mapping = false;
    d.skeleton_options.square_end_s = std::sqrt(2.0);
    d.options.continuity = ContinuityRule::tangent;
    d.options.long_curve_px = 0.1;
    d.options.long_cut_curve_px = 40.000000000000007;
    d.options.joint_angle_deg = 30.0;
    d.layers = {{0, {20, 60, 160, "satinflow blue"}, false}, {1, {200, 30, 40, "#c81e28"}, true}};
    d.min_area_mm2 = 0.1;
    d.specks = {3, 17, 1, 2};
    d.shapes = {make_shape0(), make_shape1()};
    ShapeDesign empty;  // no regions, a 0 x 0 label image
    empty.index = 2;
    empty.layer = 1;
    d.shapes.push_back(empty);
    return d;
}

// The message of the InputError design_from_json throws, "no error" when it
// accepts the document; any other exception fails the test.
std::string error_of(const json& j) {
    try {
        design_from_json(j);
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return "other exception";
    }
    return "no error";
}

std::string file_error_of(const fs::path& p) {
    try {
        read_design_file(p.string());
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return "other exception";
    }
    return "no error";
}

bool one_line_design_error(const std::string& m) {
    return m.rfind("design file: ", 0) == 0 && m.find('\n') == std::string::npos &&
           m.find('\r') == std::string::npos;
}

// The example design file in docs/design-json.md.
json doc_example() {
    const std::string doc = read_text(fs::path(SATINFLOW_SOURCE_DIR) / "docs" / "design-json.md");
    const std::string mark = "<!-- example: design file -->";
    const size_t at = doc.find(mark);
    if (at == std::string::npos) return nullptr;
    const size_t open = doc.find("```json\n", at);
    const size_t close = doc.find("```", open + 8);
    if (open == std::string::npos || close == std::string::npos) return nullptr;
    return json::parse(doc.substr(open + 8, close - open - 8), nullptr, false);
}

// A fresh scratch folder per test, removed afterwards.
class DesignIo : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("satinflow-design-io-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

}  // namespace

// ---------------------------------------------------------------- round trip

TEST_F(DesignIo, RoundTrip) {
    const Design d = make_design();
    const json j = design_to_json(d);
    const Design back = design_from_json(j);
    EXPECT_TRUE(back == d);
    // operator== takes -0.0 for 0.0; the dumps differ for any changed bit.
    EXPECT_EQ(design_to_json(back).dump(), j.dump());
    const Vec2 p = back.shapes[0].boundary_curves[0].bezier.p[2];
    EXPECT_TRUE(std::signbit(p.y));
    EXPECT_EQ(p.x, 5e-324);
    EXPECT_EQ(back.shapes[0].boundary_curves[0].bezier.p[1].y, 1e-300);
    EXPECT_EQ(back.shapes[0].skeleton_curves[3].length, 1.0 / 3.0);
    EXPECT_EQ(back.options.long_curve_px, 0.1);
    EXPECT_EQ(back.shapes[1].direction_lines[0].b.t, std::nextafter(1.0, 0.0));
    EXPECT_EQ(back.source, d.source);

    // Every field takes part: a change anywhere shows.
    Design other = d;
    other.shapes[0].labels[13] = 2;
    EXPECT_FALSE(design_from_json(design_to_json(other)) == d);
}

TEST_F(DesignIo, Deterministic) {
    const std::string a = design_to_json(make_design()).dump();
    const std::string b = design_to_json(make_design()).dump();
    EXPECT_EQ(a, b);
    EXPECT_EQ(design_to_json(make_design()).dump(1), design_to_json(make_design()).dump(1));
    Design d = make_design();
    d.shapes[1].regions[0].outline[0][2].x += 1e-7;
    EXPECT_NE(design_to_json(d).dump(), a);
}

TEST_F(DesignIo, Layout) {
    const json j = design_to_json(make_design());
    EXPECT_EQ(j["format"], "satinflow-design");
    EXPECT_EQ(j["version"], 2);
    EXPECT_EQ(j["layers"][1], json::parse(R"({"id": 1, "thread": {"r": 200, "g": 30, "b": 40, "name": "#c81e28"}, "from_image": true})"));
    EXPECT_EQ(j["specks"]["shapes"], 3);
    EXPECT_EQ(j["shapes"][2]["layer"], 1);
    EXPECT_EQ(j["units"], "px");
    EXPECT_EQ(j["px_per_mm"].get<double>(), 300.0 / 25.4);
    EXPECT_EQ(j["scale"], 2.5);
    EXPECT_EQ(j["image"], json::parse(R"({"width": 20, "height": 19})"));
    EXPECT_EQ(j["working"], json::parse(R"({"width": 50, "height": 47})"));
    EXPECT_EQ(j["skeleton_options"].size(), 6u);
    EXPECT_EQ(j["skeleton_options"]["linear"], true);
    EXPECT_EQ(j["skeleton_options"]["mapping"], false);
    EXPECT_EQ(j["design_options"]["continuity"], "tangent");
    EXPECT_EQ(j["design_options"].size(), 4u);
    ASSERT_EQ(j["shapes"].size(), 3u);

    const json& s = j["shapes"][0];
    EXPECT_EQ(s["nodes"][0]["kind"], "end");
    EXPECT_EQ(s["nodes"][1]["kind"], "branch");
    const Bezier straight = Bezier::line({40.5, 0.25}, {40.5, 30.75});
    EXPECT_EQ(s["boundary_curves"][1]["control_points"],
              json::array({json::array({40.5, 0.25}), json::array({40.5, straight.p[1].y}),
                           json::array({40.5, straight.p[2].y}), json::array({40.5, 30.75})}));
    EXPECT_EQ(s["segment_boundaries"][0]["a"],
              json::parse(R"({"on": "boundary_curve", "id": 2, "t": 0.3333333333333333,
                              "x": 2.5, "y": 20.0})"));
    EXPECT_EQ(s["direction_lines"][1]["b"],
              json::parse(R"({"on": "segment_boundary", "id": 0, "t": 0.5, "x": 7.25, "y": 16.25})"));
    const char* kinds[] = {"skeleton_curve", "segment_boundary", "joint", "region_fill", "no_skeleton"};
    for (int k = 0; k < 5; ++k) EXPECT_EQ(s["direction_lines"][k]["kind"], kinds[k]);
    EXPECT_EQ(s["labels"], json::parse(R"({"origin": [-2, 5], "width": 6, "height": 4,
        "runs": [[-1, 2], [0, 7], [1, 5], [2, 3], [-1, 7]]})"));
    EXPECT_EQ(s["regions"][0]["outline"].size(), 2u);
    EXPECT_EQ(j["shapes"][2]["labels"]["runs"], json::array());
    // -0.0 keeps its sign in the text.
    EXPECT_NE(j.dump().find("[5e-324,-0.0]"), std::string::npos);
}

// Doubles from random bit patterns (all finite ones, subnormals included)
// come back with the same bits.
TEST_F(DesignIo, RandomDoublesRoundTrip) {
    std::mt19937_64 rng(7);
    Design d = make_design();
    std::vector<Vec2>& loop = d.shapes[1].regions[0].outline[0];
    loop.clear();
    while (loop.size() < 20000) {
        double x = std::bit_cast<double>(rng()), y = std::bit_cast<double>(rng() >> (rng() % 64));
        if (std::isfinite(x) && std::isfinite(y)) loop.push_back({x, y});
    }
    loop.push_back({std::numeric_limits<double>::max(), -std::numeric_limits<double>::denorm_min()});
    loop.push_back({std::numeric_limits<double>::min(), -std::numeric_limits<double>::max()});
    const std::string text = design_to_json(d).dump();
    const Design back = design_from_json(json::parse(text));
    const std::vector<Vec2>& got = back.shapes[1].regions[0].outline[0];
    ASSERT_EQ(got.size(), loop.size());
    size_t differ = 0;
    for (size_t k = 0; k < loop.size(); ++k)
        differ += std::bit_cast<uint64_t>(got[k].x) != std::bit_cast<uint64_t>(loop[k].x) ||
                  std::bit_cast<uint64_t>(got[k].y) != std::bit_cast<uint64_t>(loop[k].y);
    EXPECT_EQ(differ, 0u);
}

TEST_F(DesignIo, NonFiniteWrittenAsNull) {
    Design d = make_design();
    d.shapes[0].nodes[2].radius = std::numeric_limits<double>::quiet_NaN();
    d.shapes[0].direction_lines[3].a.pos.x = -std::numeric_limits<double>::infinity();
    const std::string text = design_to_json(d).dump();
    const json j = json::parse(text);  // valid JSON
    EXPECT_TRUE(j["shapes"][0]["nodes"][2]["radius"].is_null());
    EXPECT_TRUE(j["shapes"][0]["direction_lines"][3]["a"]["x"].is_null());
    EXPECT_EQ(error_of(j), "design file: shapes[0].nodes[2].radius must be a number");
    // A number too large for a double, in a file.
    const fs::path p = dir_ / "inf.json";
    std::string big = design_to_json(make_design()).dump();
    const std::string key = "\"scale\":2.5";
    ASSERT_NE(big.find(key), std::string::npos);
    big.replace(big.find(key), key.size(), "\"scale\":1e999");
    write_file_atomic(p, big);
    const std::string m = file_error_of(p);
    EXPECT_TRUE(one_line_design_error(m)) << m;
}

TEST_F(DesignIo, FileRoundTrip) {
    const Design d = make_design();
    const fs::path p = dir_ / "d.design.json";
    write_design_file(p.string(), d);
    const std::string first = read_text(p);
    EXPECT_EQ(first, design_to_json(d).dump(1) + "\n");
    EXPECT_TRUE(read_design_file(p.string()) == d);
    write_design_file(p.string(), d);
    EXPECT_EQ(read_text(p), first);
    EXPECT_THROW(write_design_file((dir_ / "no" / "x.json").string(), d), OutputError);

    // A source name that is not UTF-8 is written, with U+FFFD for the bad byte.
    Design bad = d;
    bad.source = "a\xff.png";
    write_design_file(p.string(), bad);
    EXPECT_EQ(read_design_file(p.string()).source, "a\xef\xbf\xbd.png");
}

// ---------------------------------------------------------------- schema

// Validates written files and the doc's example against docs/design.schema.json
// with Debian's python3-jsonschema (scripts/setup.sh installs it), and checks
// that the schema rejects broken documents of every kind it can describe.
TEST_F(DesignIo, SchemaValidation) {
    const fs::path root(SATINFLOW_SOURCE_DIR);
    ASSERT_TRUE(fs::exists(root / "docs" / "design.schema.json"));
    if ((root.string() + dir_.string()).find('\'') != std::string::npos)
        GTEST_SKIP() << "quote in a path";
    ASSERT_EQ(std::system("/usr/bin/python3 -c 'import jsonschema' >/dev/null 2>&1"), 0)
        << "/usr/bin/python3 lacks jsonschema: run scripts/setup.sh";

    write_design_file((dir_ / "good.json").string(), make_design());
    // And a design the pipeline made.
    DigitizeOptions options;
    options.pipeline.threads = 1;
    write_design_file((dir_ / "real.json").string(), digitize_file((root / "samples" / "B.png").string(), options).design);
    const json example = doc_example();
    ASSERT_TRUE(example.is_object()) << "no example in docs/design-json.md";
    write_file_atomic(dir_ / "example.json", example.dump());

    // Documents the schema must reject, one per line.
    const json good = design_to_json(make_design());
    std::vector<std::function<void(json&)>> breaks = {
        [](json& j) { j.erase("px_per_mm"); },
        [](json& j) { j["format"] = "satinflow-skeleton"; },
        [](json& j) { j["version"] = 1; },
        [](json& j) { j["units"] = "mm"; },
        [](json& j) { j.erase("layers"); },
        [](json& j) { j["layers"][0]["thread"]["r"] = 256; },
        [](json& j) { j["shapes"][0].erase("layer"); },
        [](json& j) { j["specks"]["shapes"] = -1; },
        [](json& j) { j["extra"] = 1; },
        [](json& j) { j["px_per_mm"] = 0; },
        [](json& j) { j["scale"] = nullptr; },
        [](json& j) { j["design_options"]["continuity"] = "smooth"; },
        [](json& j) { j["skeleton_options"].erase("square_end_s"); },
        [](json& j) { j["shapes"][0]["nodes"][0]["kind"] = "middle"; },
        [](json& j) { j["shapes"][0]["direction_lines"][0]["kind"] = "diagonal"; },
        [](json& j) { j["shapes"][0]["direction_lines"][0]["a"]["on"] = "skeleton"; },
        [](json& j) { j["shapes"][0]["direction_lines"][0]["a"].erase("t"); },
        [](json& j) { j["shapes"][0]["segment_boundaries"][0]["b"]["id"] = -1; },
        [](json& j) { j["shapes"][0]["boundary_curves"][0]["control_points"].erase(3); },
        [](json& j) { j["shapes"][0]["regions"][0]["outline"][0][0] = json::array({1}); },
        [](json& j) { j["shapes"][0]["labels"]["width"] = -1; },
        [](json& j) {
            j["shapes"][0]["labels"]["runs"][0] = json::array({-2, 2});
        },
        [](json& j) { j["shapes"][0]["labels"]["runs"][0][1] = 0; },
        [](json& j) { j["shapes"][0]["area"] = "many"; },
        [](json& j) { j["shapes"][0]["skeleton_vanished"] = 0; },
        [](json& j) { j["shapes"][0]["contours"][0]["curves"] = 0; },
        [](json& j) { j["shapes"][1]["regions"][0]["id"] = 1.5; },
    };
    std::string bad_lines;
    for (auto& f : breaks) {
        json b = good;
        f(b);
        EXPECT_NE(error_of(b), "no error");  // the reader rejects them too
        bad_lines += b.dump() + "\n";
    }
    write_file_atomic(dir_ / "bad.jsonl", bad_lines);

    const std::string script = R"PY(
import json, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
v = jsonschema.Draft202012Validator(schema)
v.validate(json.load(open(sys.argv[2] + "/good.json")))
v.validate(json.load(open(sys.argv[2] + "/real.json")))
v.validate(json.load(open(sys.argv[2] + "/example.json")))
for n, line in enumerate(open(sys.argv[2] + "/bad.jsonl")):
    if v.is_valid(json.loads(line)):
        sys.exit("broken document %d passes the schema" % n)
print("schema ok")
)PY";
    write_file_atomic(dir_ / "check.py", script);
    const std::string cmd = "/usr/bin/python3 '" + (dir_ / "check.py").string() + "' '" +
                            (root / "docs" / "design.schema.json").string() + "' '" + dir_.string() +
                            "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// The example in docs/design-json.md is a design file the reader accepts,
// written exactly as the writer would write it.
TEST_F(DesignIo, DocExample) {
    const json example = doc_example();
    ASSERT_TRUE(example.is_object()) << "no example in docs/design-json.md";
    const Design d = design_from_json(example);
    EXPECT_EQ(design_to_json(d), example);
    ASSERT_EQ(d.shapes.size(), 1u);
    EXPECT_FALSE(d.shapes[0].segment_boundaries.empty());
    EXPECT_FALSE(d.shapes[0].direction_lines.empty());
}

// ---------------------------------------------------------------- errors

// One broken document for every check of the reader, with its message.
TEST_F(DesignIo, BrokenDocuments) {
    const json good = design_to_json(make_design());
    ASSERT_EQ(error_of(good), "no error");
    struct Case {
        std::function<void(json&)> edit;
        std::string message;
    };
    const std::string sh = "design file: shapes[0].";
    std::vector<Case> cases = {
        // Not a design file at all.
        {[](json& j) { j = json::array(); }, "design file: document must be a JSON object"},
        {[](json& j) { j.erase("format"); }, "design file: format must be \"satinflow-design\""},
        {[](json& j) { j["format"] = "satinflow-skeleton"; },
         "design file: format must be \"satinflow-design\""},
        {[](json& j) { j["version"] = 1; },
         "design file: version 1 is not supported (this satinflow reads version 2)"},
        {[](json& j) { j["version"] = "2"; },
         "design file: version \"2\" is not supported (this satinflow reads version 2)"},
        {[](json& j) { j["shapes"][0]["layer"] = 2; }, "design file: shapes[0].layer out of range"},
        {[](json& j) { j["shapes"][0]["layer"] = 1; }, "design file: shapes[1].layer must not be below the shape before it"},
        {[](json& j) { j["layers"][1]["id"] = 0; }, "design file: layers[1].id must equal its index 1"},
        {[](json& j) { j["units"] = "mm"; }, "design file: units must be \"px\""},
        // Missing and unknown keys.
        {[](json& j) { j.erase("shapes"); }, "design file: shapes missing"},
        {[](json& j) { j["shapes"][0]["direction_lines"][2].erase("anchor"); },
         sh + "direction_lines[2].anchor missing"},
        {[](json& j) { j["shapes"][0]["labels"].erase("runs"); }, sh + "labels.runs missing"},
        {[](json& j) { j["skeleton_options"]["Tee"] = 1; },
         "design file: skeleton_options.Tee is not a known key"},
        {[](json& j) { j["shapes"][1]["regions"][0]["bad\nkey"] = 1; },
         "design file: shapes[1].regions[0].bad?key is not a known key"},
        // Wrong types.
        {[](json& j) { j["shapes"] = json::object(); }, "design file: shapes must be an array"},
        {[](json& j) { j["shapes"][0] = 5; }, "design file: shapes[0] must be an object"},
        {[](json& j) { j["px_per_mm"] = "10"; }, "design file: px_per_mm must be a number"},
        {[](json& j) { j["source"] = 3; }, "design file: source must be a string"},
        {[](json& j) { j["skeleton_options"]["linear"] = 1; },
         "design file: skeleton_options.linear must be true or false"},
        {[](json& j) { j["shapes"][0]["area"] = 12.0; }, sh + "area must be an integer"},
        {[](json& j) {
             j["shapes"][0]["nodes"][1]["position"] = json::array({1, 2, 3});
         },
         sh + "nodes[1].position must be [x, y]"},
        {[](json& j) { j["shapes"][0]["nodes"][1]["position"][1] = true; },
         sh + "nodes[1].position[1] must be a number"},
        {[](json& j) { j["shapes"][0]["skeleton_curves"][2]["control_points"].erase(0); },
         sh + "skeleton_curves[2].control_points must be 4 points [x, y]"},
        {[](json& j) { j["shapes"][0]["regions"][0]["outline"][1] = 7; },
         sh + "regions[0].outline[1] must be an array"},
        {[](json& j) { j["shapes"][0]["regions"] = nullptr; }, sh + "regions must be an array"},
        // Enums.
        {[](json& j) { j["shapes"][0]["nodes"][0]["kind"] = "middle"; },
         sh + "nodes[0].kind must be one of \"end\", \"branch\""},
        {[](json& j) { j["design_options"]["continuity"] = 1; },
         "design file: design_options.continuity must be one of \"global\", \"tangent\""},
        {[](json& j) { j["shapes"][0]["direction_lines"][4]["kind"] = "Joint"; },
         sh + "direction_lines[4].kind must be one of \"skeleton_curve\", \"segment_boundary\", "
              "\"joint\", \"no_skeleton\", \"region_fill\", \"manual\""},
        {[](json& j) { j["shapes"][0]["segment_boundaries"][1]["a"]["on"] = "skeleton_curve"; },
         sh + "segment_boundaries[1].a.on must be one of \"boundary_curve\", \"segment_boundary\""},
        // Numbers out of range.
        {[](json& j) { j["px_per_mm"] = 0; }, "design file: px_per_mm must be positive"},
        {[](json& j) { j["scale"] = -2.5; }, "design file: scale must be positive"},
        {[](json& j) { j["working"]["width"] = -1; }, "design file: working.width out of range"},
        {[](json& j) { j["image"]["height"] = 4294967296ull; },
         "design file: image.height out of range"},
        {[](json& j) { j["shapes"][0]["holes"] = -1; }, sh + "holes out of range"},
        {[](json& j) { j["shapes"][0]["area"] = std::numeric_limits<uint64_t>::max(); },
         sh + "area out of range"},
        {[](json& j) { j["shapes"][0]["regions"][2]["area"] = -5; },
         sh + "regions[2].area out of range"},
        {[](json& j) { j["shapes"][0]["skeleton_curves"][0]["chain"] = -2; },
         sh + "skeleton_curves[0].chain out of range"},
        // Own ids.
        {[](json& j) { j["shapes"][1]["index"] = 0; },
         "design file: shapes[1].index must equal its index 1"},
        {[](json& j) { j["shapes"][0]["nodes"][3]["id"] = 2; },
         sh + "nodes[3].id must equal its index 3"},
        {[](json& j) { j["shapes"][0]["regions"][1]["id"] = -1; },
         sh + "regions[1].id must equal its index 1"},
        {[](json& j) { j["shapes"][0]["boundary_curves"][4]["id"] = 0; },
         sh + "boundary_curves[4].id must equal its index 4"},
        {[](json& j) { j["shapes"][0]["skeleton_curves"][1]["id"] = 2; },
         sh + "skeleton_curves[1].id must equal its index 1"},
        {[](json& j) { j["shapes"][0]["clusters"][0]["id"] = 1; },
         sh + "clusters[0].id must equal its index 0"},
        {[](json& j) { j["shapes"][0]["segment_boundaries"][1]["id"] = 0; },
         sh + "segment_boundaries[1].id must equal its index 1"},
        {[](json& j) { j["shapes"][0]["direction_lines"][0]["id"] = 9; },
         sh + "direction_lines[0].id must equal its index 0"},
        // Every reference.
        {[](json& j) { j["shapes"][0]["contours"][1]["curves"][1] = 5; },
         sh + "contours[1].curves[1] out of range"},
        {[](json& j) { j["shapes"][0]["boundary_curves"][3]["contour"] = 2; },
         sh + "boundary_curves[3].contour out of range"},
        {[](json& j) { j["shapes"][0]["nodes"][2]["curves"][0] = -1; },
         sh + "nodes[2].curves[0] out of range"},
        {[](json& j) { j["shapes"][0]["skeleton_curves"][1]["from"] = 5; },
         sh + "skeleton_curves[1].from out of range"},
        {[](json& j) { j["shapes"][0]["skeleton_curves"][3]["to"] = -2; },
         sh + "skeleton_curves[3].to out of range"},
        {[](json& j) { j["shapes"][0]["merges"][1]["node"] = -1; }, sh + "merges[1].node out of range"},
        {[](json& j) { j["shapes"][0]["merges"][0]["curve_a"] = 5; },
         sh + "merges[0].curve_a out of range"},
        {[](json& j) { j["shapes"][0]["merges"][0]["curve_b"] = 2147483648ll; },
         sh + "merges[0].curve_b out of range"},
        {[](json& j) { j["shapes"][0]["clusters"][0]["nodes"][1] = 5; },
         sh + "clusters[0].nodes[1] out of range"},
        {[](json& j) { j["shapes"][0]["segment_boundaries"][0]["node"] = 5; },
         sh + "segment_boundaries[0].node out of range"},
        {[](json& j) { j["shapes"][0]["segment_boundaries"][0]["cluster"] = 1; },
         sh + "segment_boundaries[0].cluster out of range"},
        {[](json& j) { j["shapes"][0]["segment_boundaries"][0]["skeleton_curve"] = -1; },
         sh + "segment_boundaries[0].skeleton_curve out of range"},
        {[](json& j) { j["shapes"][0]["segment_boundaries"][1]["b"]["id"] = 5; },
         sh + "segment_boundaries[1].b.id out of range"},
        // An end's id is checked against what it ends on: 2 would be a boundary curve.
        {[](json& j) { j["shapes"][0]["direction_lines"][3]["a"]["id"] = 2; },
         sh + "direction_lines[3].a.id out of range"},
        {[](json& j) {
             j["shapes"][0]["direction_lines"][0]["a"]["on"] = "segment_boundary";
             j["shapes"][0]["direction_lines"][0]["a"]["id"] = 4;
         },
         sh + "direction_lines[0].a.id out of range"},
        {[](json& j) { j["shapes"][0]["direction_lines"][4]["b"]["id"] = -1; },
         sh + "direction_lines[4].b.id out of range"},
        {[](json& j) { j["shapes"][0]["direction_lines"][1]["region"] = 3; },
         sh + "direction_lines[1].region out of range"},
        {[](json& j) { j["shapes"][0]["direction_lines"][1]["region"] = -1; },
         sh + "direction_lines[1].region out of range"},
        {[](json& j) { j["shapes"][0]["direction_lines"][2]["skeleton_curve"] = 5; },
         sh + "direction_lines[2].skeleton_curve out of range"},
        {[](json& j) { j["shapes"][0]["regions"][0]["skeleton_curves"][2] = 5; },
         sh + "regions[0].skeleton_curves[2] out of range"},
        {[](json& j) { j["shapes"][0]["regions"][0]["segment_boundaries"][0] = 2; },
         sh + "regions[0].segment_boundaries[0] out of range"},
        {[](json& j) { j["shapes"][0]["regions"][1]["neighbours"][0] = 3; },
         sh + "regions[1].neighbours[0] out of range"},
        {[](json& j) { j["shapes"][0]["regions"][2]["direction_lines"][1] = 5; },
         sh + "regions[2].direction_lines[1] out of range"},
        {[](json& j) { j["shapes"][1]["regions"][0]["direction_lines"][0] = 1; },
         "design file: shapes[1].regions[0].direction_lines[0] out of range"},
        // The label image.
        {[](json& j) { j["shapes"][0]["labels"]["runs"][3][0] = 3; },
         sh + "labels.runs[3][0] out of range"},
        {[](json& j) { j["shapes"][0]["labels"]["runs"][0][0] = -2; },
         sh + "labels.runs[0][0] out of range"},
        {[](json& j) { j["shapes"][2]["labels"]["runs"] = json::parse("[[-1, 1]]"); },
         "design file: shapes[2].labels.runs[0][1] out of range"},
        {[](json& j) { j["shapes"][0]["labels"]["runs"][1][1] = 0; },
         sh + "labels.runs[1][1] out of range"},
        {[](json& j) { j["shapes"][0]["labels"]["runs"][4][1] = 6; },
         sh + "labels.runs cover 23 pixels, not width * height = 24"},
        {[](json& j) { j["shapes"][0]["labels"]["runs"][4][1] = 8; },
         sh + "labels.runs[4][1] out of range"},
        {[](json& j) { j["shapes"][0]["labels"]["width"] = -6; }, sh + "labels.width out of range"},
        {[](json& j) { j["shapes"][0]["labels"]["height"] = 1e3; },
         sh + "labels.height must be an integer"},
        {[](json& j) { j["shapes"][0]["labels"]["origin"] = json::array({1}); },
         sh + "labels.origin must be [x, y]"},
        {[](json& j) {
             j["shapes"][0]["labels"]["width"] = 10001;
             j["shapes"][0]["labels"]["height"] = 10000;
         },
         sh + "labels width * height is over 100000000"},
        {[](json& j) {
             j["shapes"][0]["labels"]["width"] = 2147483647;
             j["shapes"][0]["labels"]["height"] = 2147483647;
         },
         sh + "labels width * height is over 100000000"},
        // 10^8 pixels are allowed, but the runs are checked before anything is allocated.
        {[](json& j) {
             j["shapes"][0]["labels"]["width"] = 10000;
             j["shapes"][0]["labels"]["height"] = 10000;
             j["shapes"][0]["labels"]["runs"] = json::parse("[[0, 99999999], [1, 5000000000]]");
         },
         sh + "labels.runs[1][1] out of range"},
        {[](json& j) {
             j["shapes"][0]["labels"]["width"] = 10000;
             j["shapes"][0]["labels"]["height"] = 10000;
             j["shapes"][0]["labels"]["runs"] = json::parse("[[0, 99999999]]");
         },
         sh + "labels.runs cover 99999999 pixels, not width * height = 100000000"},
    };
    // Five label images of 10^8 pixels each, refused before any is read.
    cases.push_back({[](json& j) {
                         json shape = j["shapes"][0];
                         shape["labels"]["width"] = 10000;
                         shape["labels"]["height"] = 10000;
                         j["shapes"] = json::array({shape, shape, shape, shape, shape});
                     },
                     "design file: shapes label images together are over 400000000 pixels"});
    for (size_t k = 0; k < cases.size(); ++k) {
        json j = good;
        cases[k].edit(j);
        const std::string m = error_of(j);
        EXPECT_EQ(m, cases[k].message) << "case " << k;
        EXPECT_TRUE(one_line_design_error(m)) << m;
    }
}

TEST_F(DesignIo, FileErrors) {
    auto starts = [](const std::string& m, const std::string& prefix) {
        return m.rfind(prefix, 0) == 0;
    };
    const fs::path missing = dir_ / "missing.json";
    EXPECT_EQ(file_error_of(missing),
              "design file: cannot open " + missing.string() + ": " + std::strerror(ENOENT));
    EXPECT_EQ(file_error_of(dir_), "design file: " + dir_.string() + " is a directory");

    const std::string good = design_to_json(make_design()).dump(1);
    const std::vector<std::string> not_json = {
        "",
        "not json",
        good.substr(0, good.size() / 2),
        good + " trailing",
        std::string("{\"format\": \"\xff\"}"),
        std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16),
        "[" + std::string(100000, '['),
        "{\"a\": 1e99999999999999999999}",
    };
    for (size_t k = 0; k < not_json.size(); ++k) {
        const fs::path p = dir_ / ("bad" + std::to_string(k) + ".json");
        write_file_atomic(p, not_json[k]);
        const std::string m = file_error_of(p);
        EXPECT_TRUE(starts(m, "design file: " + p.string() + " is not JSON: ")) << k << ": " << m;
        EXPECT_TRUE(one_line_design_error(m)) << m;
    }
    // Deep nesting that is JSON but not a design: neither the parser nor
    // the reader may recurse on it.
    const fs::path deep = dir_ / "deep.json";
    write_file_atomic(deep, "{\"format\": \"satinflow-design\", \"version\": 2, \"shapes\": " +
                                std::string(200000, '[') + std::string(200000, ']') + "}");
    EXPECT_EQ(file_error_of(deep), "design file: units missing");
    // A skeleton data file is named as the wrong format.
    const fs::path skel = dir_ / "skel.json";
    write_file_atomic(skel, R"({"format": "satinflow-skeleton", "version": 1, "shapes": []})");
    EXPECT_EQ(file_error_of(skel), "design file: format must be \"satinflow-design\"");
    // Over the size limit (a sparse file): refused before reading it.
    const fs::path huge = dir_ / "huge.json";
    write_file_atomic(huge, "{");
    fs::resize_file(huge, design_max_file_bytes + 1);
    EXPECT_EQ(file_error_of(huge), "design file: " + huge.string() + " is larger than 1024 MiB");
    fs::remove(huge);
    // UTF-8 in a path stays as it is.
    const fs::path accented = dir_ / "\xc3\xa9t\xc3\xa9.json";
    EXPECT_EQ(file_error_of(accented),
              "design file: cannot open " + accented.string() + ": " + std::strerror(ENOENT));
    // A path with a control character still gives a one-line message.
    const fs::path odd = dir_ / "odd\nname.json";
    EXPECT_TRUE(one_line_design_error(file_error_of(odd)));
}

// Random edits of a valid document: each must give a design that is valid
// (it writes and reads back to itself, and can be drawn) or an InputError.
// A version nested a million arrays deep (2 MB of text) is named by its
// kind, not written out into the message: writing it recursed once per
// level and overflowed the stack (found by fuzz/fuzz_design_json.cpp).
TEST_F(DesignIo, DeeplyNestedValueInMessage) {
    const size_t depth = 1'000'000;
    const std::string text = "{\"format\": \"satinflow-design\", \"version\": " + std::string(depth, '[') +
                             std::string(depth, ']') + "}";
    // Parsed without recursion; never copied here (a copy recurses too).
    const json j = json::parse(text);
    EXPECT_EQ(error_of(j), "design file: version [...] is not supported (this satinflow reads version 2)");
    const json object = {{"format", "satinflow-design"}, {"version", {{"v", 2}}}};
    EXPECT_EQ(error_of(object), "design file: version {...} is not supported (this satinflow reads version 2)");
    const fs::path p = dir_ / "deep.json";
    std::ofstream(p) << text;
    EXPECT_EQ(file_error_of(p), "design file: version [...] is not supported (this satinflow reads version 2)");
}

TEST_F(DesignIo, RandomMutations) {
    const json good = design_to_json(make_design());
    std::vector<json::json_pointer> pointers;
    std::function<void(const json&, const json::json_pointer&)> collect =
        [&](const json& j, const json::json_pointer& p) {
            pointers.push_back(p);
            if (j.is_object())
                for (auto it = j.begin(); it != j.end(); ++it) collect(it.value(), p / it.key());
            else if (j.is_array())
                for (size_t k = 0; k < j.size(); ++k) collect(j[k], p / k);
        };
    collect(good, json::json_pointer());
    ASSERT_GT(pointers.size(), 500u);

    const std::vector<json> replacements = {
        nullptr,
        true,
        false,
        0,
        1,
        -1,
        2,
        3,
        -2,
        7,
        0.5,
        -0.0,
        1e300,
        -1e300,
        4.9e-324,
        2147483647,
        2147483648ll,
        -2147483649ll,
        std::numeric_limits<int64_t>::min(),
        std::numeric_limits<uint64_t>::max(),
        100000000,
        10001,
        "",
        "end",
        "branch",
        "segment_boundary",
        "boundary_curve",
        "joint",
        "tangent",
        json::array(),
        json::array({1, 2}),
        json::array({-1, 30}),
        json::object(),
        json::parse(R"({"on": "segment_boundary", "id": 1, "t": 0.5, "x": 1, "y": 2})"),
    };
    std::mt19937 rng(12345);
    int accepted = 0, rejected = 0;
    for (int iter = 0; iter < 4000; ++iter) {
        json j = good;
        const int edits = 1 + int(rng() % 3);
        for (int e = 0; e < edits; ++e) {
            const json::json_pointer p = pointers[rng() % pointers.size()];
            if (!j.contains(p)) continue;  // an earlier edit removed it
            json& target = j[p];
            switch (rng() % 6) {
                case 0:
                case 1: target = replacements[rng() % replacements.size()]; break;
                case 2: {  // delete it from its parent
                    if (p.empty()) break;
                    json& parent = j[p.parent_pointer()];
                    if (parent.is_object())
                        parent.erase(p.back());
                    else if (parent.is_array() && !parent.empty())
                        parent.erase(size_t(rng() % parent.size()));
                    break;
                }
                case 3:  // a number nudged (integers far from int64 overflow)
                    if (target.is_number_integer()) {
                        const int64_t v = target.get<int64_t>();
                        const bool small = v > -(int64_t(1) << 62) && v < (int64_t(1) << 62);
                        target = small ? v + int64_t(rng() % 5) - 2 : 0;
                    } else if (target.is_number()) {
                        target = target.get<double>() * -3.0;
                    } else {
                        target = int(rng() % 7) - 1;
                    }
                    break;
                case 4:  // an array item repeated, or an extra key
                    if (target.is_array() && !target.empty())
                        target.push_back(target[rng() % target.size()]);
                    else if (target.is_object())
                        target["x" + std::to_string(rng() % 3)] = 1;
                    else
                        target = json::array({target});
                    break;
                case 5:  // a huge value
                    target = (rng() % 2) ? json(std::numeric_limits<int64_t>::max()) : json(1e308);
                    break;
            }
        }
        try {
            const Design d = design_from_json(j);
            ++accepted;
            const Design again = design_from_json(design_to_json(d));
            ASSERT_TRUE(again == d) << j.dump();
            EXPECT_FALSE(design_to_svg(d).empty());
        } catch (const InputError& e) {
            ++rejected;
            ASSERT_TRUE(one_line_design_error(e.what())) << e.what();
        }
    }
    // Both outcomes happen, so the loop tests something.
    EXPECT_GT(accepted, 100);
    EXPECT_GT(rejected, 1000);
}

// Random damage to the bytes of a file: truncation, changed bytes.
TEST_F(DesignIo, RandomFileDamage) {
    const std::string good = design_to_json(make_design()).dump(1);
    std::mt19937 rng(99);
    const fs::path p = dir_ / "damaged.json";
    int rejected = 0;
    for (int iter = 0; iter < 300; ++iter) {
        std::string text = good;
        if (iter % 2) {
            text.resize(rng() % text.size());
        } else {
            for (int k = 0; k < 3; ++k) text[rng() % text.size()] = char(rng() % 256);
        }
        write_file_atomic(p, text);
        try {
            const Design d = read_design_file(p.string());
            EXPECT_TRUE(design_from_json(design_to_json(d)) == d);
        } catch (const InputError& e) {
            ++rejected;
            ASSERT_TRUE(one_line_design_error(e.what())) << e.what();
        }
    }
    EXPECT_GT(rejected, 150);
}

// ---------------------------------------------------------------- SVG

namespace {

// The text of <g id="name">...</g> (groups are not nested in the picture).
std::string group(const std::string& svg, const std::string& id) {
    const size_t at = svg.find("<g id=\"" + id + "\"");
    if (at == std::string::npos) return "";
    return svg.substr(at, svg.find("</g>", at) - at);
}

}  // namespace

TEST_F(DesignIo, SvgLayers) {
    const Design d = make_design();
    const std::string svg = design_to_svg(d);
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    for (const char* id : {"regions", "boundary-curves", "skeleton-curves", "branch-points",
                           "segment-boundaries", "direction-lines"})
        EXPECT_EQ(count_of(svg, std::string("<g id=\"") + id + "\""), 1u) << id;
    EXPECT_EQ(count_of(svg, "<g"), count_of(svg, "</g>"));

    // One path per segment boundary, red, from end a to end b.
    const std::string sbs = group(svg, "segment-boundaries");
    EXPECT_EQ(count_of(sbs, "<path"), 2u);
    EXPECT_EQ(count_of(sbs, "stroke=\"#e00000\""), 2u);
    EXPECT_NE(sbs.find("id=\"sb-0-0\" stroke=\"#e00000\" d=\"M2.5 20 L12 11\""), std::string::npos)
        << sbs;
    EXPECT_EQ(count_of(svg, "#e00000"), 2u);
    // One path per direction line, blue.
    const std::string dls = group(svg, "direction-lines");
    EXPECT_EQ(count_of(dls, "<path"), 6u);
    EXPECT_EQ(count_of(dls, "stroke=\"#0050e0\""), 6u);
    EXPECT_NE(dls.find("id=\"dl-0-1\" stroke=\"#0050e0\" d=\"M1 18 L7.25 16.25\""), std::string::npos)
        << dls;
    EXPECT_EQ(count_of(svg, "#0050e0"), 6u);
    // Regions: one path each, the first with its hole as a second loop.
    const std::string regions = group(svg, "regions");
    EXPECT_NE(regions.find("fill-rule=\"evenodd\""), std::string::npos);
    EXPECT_EQ(count_of(regions, "<path"), 4u);
    EXPECT_NE(regions.find("id=\"region-0-0\""), std::string::npos);
    EXPECT_NE(regions.find("d=\"M-0.5 -0.5 L41 -0.5 L41 12.5 L-0.5 12.5Z M10.5 4.5 L11.5 4.5 L11.5 5.5 "
                           "L10.5 5.5Z\""),
              std::string::npos)
        << regions;
    // Curves and branch points.
    EXPECT_EQ(count_of(group(svg, "boundary-curves"), "<path"), 6u);
    EXPECT_EQ(count_of(group(svg, "skeleton-curves"), "<path"), 5u);
    EXPECT_NE(svg.find("id=\"sc-0-1\" d=\"M12.25 5 C18 4 24 4 30 6\""), std::string::npos);
    const std::string bps = group(svg, "branch-points");
    EXPECT_EQ(count_of(bps, "<circle"), 2u);
    EXPECT_NE(bps.find("id=\"bp-0-1\" cx=\"12.25\" cy=\"5\""), std::string::npos);
}

TEST_F(DesignIo, SvgPhysicalSize) {
    Design d = make_design();
    const std::string svg = design_to_svg(d);
    // 50 x 47 working pixels at 300 dpi.
    EXPECT_NE(svg.find("width=\"" + svg_number(50 / d.px_per_mm) + "mm\" height=\"" +
                       svg_number(47 / d.px_per_mm) + "mm\" viewBox=\"-0.5 -0.5 50 47\""),
              std::string::npos)
        << svg.substr(0, 200);
    EXPECT_NE(svg.find("width=\"4.233mm\" height=\"3.979mm\""), std::string::npos);
    EXPECT_NE(svg.find("px_per_mm: 11.811"), std::string::npos);
    // The source name is escaped.
    EXPECT_NE(
        svg.find(
            "<title>satinflow design of letters/\xc3\xa9t\xc3\xa9 &lt;&amp;&quot;'&gt;.png</title>"),
        std::string::npos);
    d.px_per_mm = 2.0;
    EXPECT_NE(design_to_svg(d).find("width=\"25mm\" height=\"23.5mm\""), std::string::npos);
    d.px_per_mm = 0.0;  // not from a file: no physical size, but a picture
    EXPECT_NE(design_to_svg(d).find("width=\"50\" height=\"47\""), std::string::npos);
}

TEST_F(DesignIo, SvgDeterministic) {
    const std::string a = design_to_svg(make_design());
    EXPECT_EQ(a, design_to_svg(make_design()));
    Design d = make_design();
    d.shapes[0].direction_lines[2].b.pos.x += 1;
    EXPECT_NE(design_to_svg(d), a);
}

// Well-formed XML with unique ids, also for a source name that is not UTF-8
// and holds control characters (Python's XML parser, standard library).
TEST_F(DesignIo, SvgWellFormed) {
    if (dir_.string().find('\'') != std::string::npos) GTEST_SKIP() << "quote in a path";
    ASSERT_EQ(std::system("/usr/bin/python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1"), 0);
    Design d = make_design();
    d.source = std::string("bad\xff\xc3(\x01\0\x7f\xed\xa0\x80.png", 16);
    write_file_atomic(dir_ / "a.svg", design_to_svg(make_design()));
    write_file_atomic(dir_ / "b.svg", design_to_svg(d));
    const std::string script = R"PY(
import sys
import xml.etree.ElementTree as ET
for name in sys.argv[1:]:
    root = ET.parse(name).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg", root.tag
    ids = [e.get("id") for e in root.iter() if e.get("id")]
    assert len(ids) == len(set(ids)), "duplicate ids"
    assert root.get("width").endswith("mm"), root.get("width")
)PY";
    write_file_atomic(dir_ / "check.py", script);
    const std::string cmd = "/usr/bin/python3 '" + (dir_ / "check.py").string() + "' '" +
                            (dir_ / "a.svg").string() + "' '" + (dir_ / "b.svg").string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
