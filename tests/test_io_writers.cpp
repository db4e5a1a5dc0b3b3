// Tests of the skeleton command's writers: the JSON data file and summary,
// the SVG picture, atomic file writing and directory creation. The input is a
// small SkeletonResult built by hand (a 3x3 square in a 7x7 crop).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/skeleton_json.hpp"
#include "io/skeleton_svg.hpp"
#include "satinflow/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace satinflow;
using satinflow::test::count_of;
using satinflow::test::read_text;

namespace {

// The data file read back as values (what the checks below look into).
json skeleton_to_json(const SkeletonResult& r) { return json::parse(skeleton_data_file(r)); }

// One shape: the square x 12..14, y 22..24 of a 40x40 working image (input
// 20x20, scale 2), cropped at origin (10, 20) with 2 px of background.
SkeletonResult make_result() {
    SkeletonResult r;
    r.source = "square.png";
    r.image_width = 20;
    r.image_height = 20;
    r.working_width = 40;
    r.working_height = 40;
    r.scale = 2.0;
    r.load_ms = 1.25;
    r.mask_ms = 0.5;
    r.components_ms = 0.25;
    r.wall_ms = 10.0;

    ShapeSkeleton s;
    s.index = 0;
    s.origin = {10, 20};
    s.mask = Mask(7, 7);
    for (int y = 2; y <= 4; ++y)
        for (int x = 2; x <= 4; ++x) s.mask.at(x, y) = 1;
    s.area = 9;
    s.holes = 0;

    // The ring of background pixels around the square, clockwise on screen
    // from the top-left corner: 16 pixels, two curves of 8.
    Contour c;
    c.hole = false;
    std::vector<Pixel> ring;
    for (int x = 11; x <= 15; ++x) ring.push_back({x, 21});
    for (int y = 22; y <= 25; ++y) ring.push_back({15, y});
    for (int x = 14; x >= 11; --x) ring.push_back({x, 25});
    for (int y = 24; y >= 22; --y) ring.push_back({11, y});
    for (size_t k = 0; k < ring.size(); ++k)
        c.pixels.push_back({ring[k], int(k / 8), double(k % 8) / 8.0});
    c.curves = {0, 1};
    s.contours.push_back(c);

    BoundaryCurve b0;
    b0.id = 0;
    b0.contour = 0;
    b0.bezier = Bezier{{Vec2{11, 21}, Vec2{14, 21}, Vec2{15, 22}, Vec2{15, 25}}};
    b0.first = 0;
    b0.count = 8;
    BoundaryCurve b1;
    b1.id = 1;
    b1.contour = 0;
    b1.bezier = Bezier{{Vec2{15, 25}, Vec2{12, 25}, Vec2{11, 24}, Vec2{11, 21}}};
    b1.first = 8;
    b1.count = 8;
    s.boundary_curves = {b0, b1};

    s.feature.assign(49, 0);
    s.medial_axis = {{12, 23}, {13, 23}, {14, 23}};
    s.skeleton_pixels = {{12, 23}, {13, 23}, {14, 23}};

    SkeletonNode n0;
    n0.id = 0;
    n0.kind = NodeKind::end;
    n0.pixels = {{12, 23}};
    n0.position = {12, 23};
    n0.chains = {0};
    SkeletonNode n1 = n0;
    n1.id = 1;
    n1.pixels = {{14, 23}};
    n1.position = {14, 23};
    s.nodes = {n0, n1};

    SkeletonChain ch;
    ch.id = 0;
    ch.pixels = {{12, 23}, {13, 23}, {14, 23}};
    ch.from = 0;
    ch.to = 1;
    s.chains = {ch};

    SkeletonCurve sc;
    sc.id = 0;
    sc.chain = 0;
    sc.bezier = Bezier::line({12, 23}, {14, 23});
    sc.first = 0;
    sc.t = {0.0, 0.5, 1.0};
    sc.radius = {std::sqrt(2.0), 2.0, std::sqrt(2.0)};
    s.curves = {sc};

    MappingSample m;
    m.t = 0.5;
    m.pixel = {13, 23};
    m.left = FeaturePoint{{13, 21}, 0, 1.0 / 3.0};
    m.right = std::nullopt;
    s.mapping = {{m}};

    BoundaryMapping bm;
    bm.skeleton_curve = 0;
    bm.t_min = bm.t_max = 0.5;
    bm.q_min = bm.q_max = 1.0 / 3.0;
    bm.samples = 1;
    s.boundary_mapping = {{bm}, {}};

    s.skeleton_vanished = false;
    s.end_points = 2;
    s.branch_points = 0;
    s.components = 1;
    s.cycles = 0;
    s.reconstruction_error = 0.123456;
    s.times.contour_ms = 1.0;
    s.times.feature_transform_ms = 2.0;
    s.times.medial_axis_ms = 3.0;
    s.times.thinning_ms = 4.0;
    s.times.pruning_ms = 5.0;
    s.times.vectorization_ms = 6.0;
    s.times.mapping_ms = 7.0;

    r.shapes.push_back(std::move(s));
    return r;
}

// The repository root, for docs/; empty when it cannot be found.
fs::path source_dir() {
#ifdef SATINFLOW_SOURCE_DIR
    return fs::path(SATINFLOW_SOURCE_DIR);
#else
    if (fs::exists("docs/skeleton.schema.json")) return fs::current_path();
    return {};
#endif
}

// A fresh scratch folder per test, removed afterwards.
class TempDir : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("satinflow-io-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    // Entries of the folder whose names start with '.' (temporary files).
    int hidden_entries() const {
        int n = 0;
        for (auto& e : fs::directory_iterator(dir_)) n += e.path().filename().string()[0] == '.';
        return n;
    }
    fs::path dir_;
};

}  // namespace

// ---------------------------------------------------------------- JSON

TEST(SkeletonJson, Header) {
    json j = skeleton_to_json(make_result());
    EXPECT_EQ(j["format"], "satinflow-skeleton");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["source"], "square.png");
    EXPECT_EQ(j["units"], "pixel");
    EXPECT_EQ(j["image"], (json{{"width", 20}, {"height", 20}}));
    EXPECT_EQ(j["working"], (json{{"width", 40}, {"height", 40}, {"scale", 2.0}}));
    ASSERT_TRUE(j["shapes"].is_array());
    ASSERT_EQ(j["shapes"].size(), 1u);
    EXPECT_EQ(j.size(), 7u);  // format version source image working units shapes
}

TEST(SkeletonJson, ShapeFields) {
    json s = skeleton_to_json(make_result())["shapes"][0];
    for (const char* key :
         {"index", "origin", "area", "holes", "skeleton_vanished", "end_points", "branch_points",
          "components", "cycles", "reconstruction_error", "contours", "boundary_curves",
          "medial_axis", "skeleton_pixels", "nodes", "chains", "skeleton_curves", "mapping",
          "boundary_mapping"})
        EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(s.size(), 19u);
    EXPECT_FALSE(s.contains("times_ms"));  // timings only in the summary
    EXPECT_EQ(s["index"], 0);
    EXPECT_EQ(s["origin"], json::parse("[10,20]"));
    EXPECT_EQ(s["area"], 9);
    EXPECT_EQ(s["holes"], 0);
    EXPECT_EQ(s["skeleton_vanished"], false);
    EXPECT_EQ(s["end_points"], 2);
    EXPECT_EQ(s["branch_points"], 0);
    EXPECT_EQ(s["components"], 1);
    EXPECT_EQ(s["cycles"], 0);
    EXPECT_DOUBLE_EQ(s["reconstruction_error"].get<double>(), 0.1235);

    const json& c = s["contours"][0];
    EXPECT_EQ(c["hole"], false);
    EXPECT_EQ(c["curves"], json::parse("[0,1]"));
    ASSERT_EQ(c["pixels"].size(), 16u);
    EXPECT_EQ(c["pixels"][0], json::parse("[11,21,0,0.0]"));
    EXPECT_EQ(c["pixels"][3], json::parse("[14,21,0,0.375]"));
    EXPECT_EQ(c["pixels"][8], json::parse("[15,25,1,0.0]"));
    EXPECT_EQ(c["pixels"][9], json::parse("[14,25,1,0.125]"));

    ASSERT_EQ(s["boundary_curves"].size(), 2u);
    const json& b1 = s["boundary_curves"][1];
    EXPECT_EQ(b1["id"], 1);
    EXPECT_EQ(b1["contour"], 0);
    EXPECT_EQ(b1["first"], 8);
    EXPECT_EQ(b1["count"], 8);
    EXPECT_EQ(b1["control_points"], json::parse("[[15,25],[12,25],[11,24],[11,21]]"));

    EXPECT_EQ(s["medial_axis"], json::parse("[[12,23],[13,23],[14,23]]"));
    EXPECT_EQ(s["skeleton_pixels"], json::parse("[[12,23],[13,23],[14,23]]"));

    const json& ch = s["chains"][0];
    EXPECT_EQ(ch["id"], 0);
    EXPECT_EQ(ch["from"], 0);
    EXPECT_EQ(ch["to"], 1);
    EXPECT_EQ(ch["loop"], false);
    EXPECT_EQ(ch["pixels"].size(), 3u);

    const json& sc = s["skeleton_curves"][0];
    EXPECT_EQ(sc["id"], 0);
    EXPECT_EQ(sc["chain"], 0);
    EXPECT_EQ(sc["first"], 0);
    EXPECT_EQ(sc["t"], json::parse("[0.0,0.5,1.0]"));
    EXPECT_EQ(sc["radius"], json::parse("[1.4142,2.0,1.4142]"));
    // Line control points at the thirds: 12.6667 and 13.3333 after rounding.
    EXPECT_EQ(sc["control_points"], json::parse("[[12,23],[12.6667,23],[13.3333,23],[14,23]]"));

    const json& bm0 = s["boundary_mapping"][0];
    ASSERT_EQ(bm0.size(), 1u);
    EXPECT_EQ(bm0[0]["skeleton_curve"], 0);
    EXPECT_EQ(bm0[0]["t"], json::parse("[0.5,0.5]"));
    EXPECT_EQ(bm0[0]["q"], json::parse("[0.3333,0.3333]"));
    EXPECT_EQ(bm0[0]["samples"], 1);
    EXPECT_EQ(s["boundary_mapping"][1], json::array());
}

TEST(SkeletonJson, NodeKindsAndMappingSides) {
    SkeletonResult r = make_result();
    r.shapes[0].nodes[1].kind = NodeKind::branch;
    r.shapes[0].nodes[1].position = {13.5, 23.25};
    r.shapes[0].mapping[0][0].right = FeaturePoint{{13, 25}, 1, 0.75};
    r.shapes[0].mapping[0].push_back(MappingSample{1.0, {14, 23}, std::nullopt, std::nullopt});
    json s = skeleton_to_json(r)["shapes"][0];

    EXPECT_EQ(s["nodes"][0]["kind"], "end");
    EXPECT_EQ(s["nodes"][1]["kind"], "branch");
    EXPECT_EQ(s["nodes"][1]["position"], json::parse("[13.5,23.25]"));
    EXPECT_EQ(s["nodes"][0]["pixels"], json::parse("[[12,23]]"));
    EXPECT_EQ(s["nodes"][0]["chains"], json::parse("[0]"));

    ASSERT_EQ(s["mapping"].size(), 1u);
    const json& m = s["mapping"][0];
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0]["t"], 0.5);
    EXPECT_EQ(m[0]["pixel"], json::parse("[13,23]"));
    EXPECT_EQ(m[0]["left"], json::parse(R"({"pos":[13,21],"curve":0,"q":0.3333})"));
    EXPECT_EQ(m[0]["right"], json::parse(R"({"pos":[13,25],"curve":1,"q":0.75})"));
    EXPECT_TRUE(m[1]["left"].is_null());
    EXPECT_TRUE(m[1]["right"].is_null());
    EXPECT_TRUE(m[1].contains("left"));  // present as null, not missing

    // The original fixture has no right side.
    json m0 = skeleton_to_json(make_result())["shapes"][0]["mapping"][0][0];
    EXPECT_TRUE(m0["right"].is_null());
}

TEST(SkeletonJson, LoopChain) {
    SkeletonResult r = make_result();
    r.shapes[0].chains[0].from = -1;
    r.shapes[0].chains[0].to = -1;
    json ch = skeleton_to_json(r)["shapes"][0]["chains"][0];
    EXPECT_EQ(ch["loop"], true);
    EXPECT_EQ(ch["from"], -1);
    EXPECT_EQ(ch["to"], -1);
}

TEST(SkeletonJson, NumberRounding) {
    EXPECT_EQ(json_number(0.123449).dump(), "0.1234");
    EXPECT_EQ(json_number(0.12345678).dump(), "0.1235");
    EXPECT_EQ(json_number(-2.00004).dump(), "-2.0");
    EXPECT_EQ(json_number(-0.00001).dump(), "0.0");  // no negative zero
    EXPECT_EQ(json_number(-0.0).dump(), "0.0");
    EXPECT_EQ(json_number(1e300).get<double>(), 1e300);
    EXPECT_TRUE(json_number(std::nan("")).is_null());
    EXPECT_TRUE(json_number(INFINITY).is_null());
    EXPECT_EQ(json_number(123456.78905).dump(), "123456.7891");
}

TEST(SkeletonJson, RoundTrip) {
    json j = skeleton_to_json(make_result());
    for (int indent : {-1, 2}) {
        json back = json::parse(j.dump(indent));
        EXPECT_EQ(back, j) << "indent " << indent;
        EXPECT_EQ(back.dump(), j.dump());
    }
    // Every written double survives text and back exactly.
    json back = json::parse(j.dump());
    EXPECT_EQ(back["shapes"][0]["skeleton_curves"][0]["radius"][0].get<double>(), 1.4142);
    EXPECT_EQ(back["shapes"][0]["mapping"][0][0]["left"]["q"].get<double>(), 0.3333);
}

TEST(SkeletonJson, Deterministic) {
    EXPECT_EQ(skeleton_to_json(make_result()).dump(), skeleton_to_json(make_result()).dump());
    // Timings do not reach the data file.
    SkeletonResult a = make_result(), b = make_result();
    b.load_ms = 99;
    b.wall_ms = 1234.5;
    b.shapes[0].times.mapping_ms = 42;
    EXPECT_EQ(skeleton_data_file(a), skeleton_data_file(b));
}

// The data file is written as text while it is produced; its bytes must be
// nlohmann::json's own dump(1) of what it holds: members in name order, the
// same layout, numbers and escapes (so reading it back and dumping it again
// gives it back). An unsorted member, a wrong indent or a number written
// another way would differ.
void expect_dump_of_itself(const SkeletonResult& r, const std::string& what) {
    const std::string text = skeleton_data_file(r);
    ASSERT_FALSE(text.empty()) << what;
    EXPECT_EQ(text.back(), '\n') << what;
    const std::string again = json::parse(text).dump(1, ' ', false, json::error_handler_t::replace) + "\n";
    // (Compared by hand: the texts are long, and a failure shows where they part.)
    const auto [at, _] = std::mismatch(text.begin(), text.end(), again.begin(), again.end());
    const size_t first = size_t(at - text.begin());
    EXPECT_TRUE(text == again) << what << ": first difference at byte " << first << " of " << text.size() << ": \""
                               << text.substr(first > 40 ? first - 40 : 0, 80) << "\" against \""
                               << again.substr(first > 40 ? first - 40 : 0, 80) << "\"";
}

// Written to a file in parts: the same bytes (the result here is several
// parts long), and a failure leaves no file.
TEST(SkeletonJson, DataFileWrittenInPartsHasTheSameBytes) {
    SkeletonResult r = make_result();
    r.shapes.assign(3000, r.shapes[0]);
    const std::string text = skeleton_data_file(r);
    ASSERT_GT(text.size(), size_t(3) << 20);
    const fs::path dir = test::fresh_temp_dir("data_file_in_parts");
    write_skeleton_data_file(dir / "a.skeleton.json", r);
    EXPECT_TRUE(read_text(dir / "a.skeleton.json") == text);
    EXPECT_THROW(write_skeleton_data_file(dir / "missing" / "a.skeleton.json", r), OutputError);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    fs::remove_all(dir);
}

TEST(SkeletonJson, DataFileIsTheDumpOfItsValues) {
    expect_dump_of_itself(make_result(), "fixture");
    SkeletonResult odd = make_result();
    odd.source = "a \"quoted\"\\ name\nwith\ttabs, \x01, caf\xc3\xa9 and a broken \xff byte.png";
    odd.shapes[0].reconstruction_error = std::nan("");
    odd.shapes[0].nodes[1].kind = NodeKind::branch;
    odd.shapes[0].mapping[0][0].right = FeaturePoint{{13, 25}, 1, -0.00001};
    odd.shapes[0].skeleton_vanished = true;
    odd.shapes.push_back(odd.shapes[0]);
    odd.shapes[1].contours.clear();
    odd.shapes[1].mapping.assign(2, {});
    expect_dump_of_itself(odd, "odd strings and values");
    EXPECT_NE(skeleton_data_file(odd).find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD for the broken byte
    SkeletonResult empty;
    expect_dump_of_itself(empty, "no shapes");

    // Real skeletons: the sample B, and several shapes, one too small to keep a skeleton.
    PipelineOptions o;
    o.threads = 1;
    expect_dump_of_itself(skeletonize_file(test::sample_image().string(), o), "sample");
    Mask m = test::disk_mask(96, 30, 30, 20);
    const Mask ring = test::ring_mask(96, 66, 62, 8, 22);
    for (size_t i = 0; i < m.data.size(); ++i) m.data[i] |= ring.data[i];
    m.at(90, 5) = 1;
    m.at(91, 5) = 1;
    expect_dump_of_itself(skeletonize_image(test::padded_image(m), o), "disk, ring and a speck");
}

TEST(SkeletonJson, Summary) {
    SkeletonResult r = make_result();
    ShapeSkeleton second = r.shapes[0];
    second.index = 1;
    second.skeleton_vanished = true;
    second.curves.clear();
    r.shapes.push_back(second);

    json j = skeleton_summary_json(r);
    EXPECT_EQ(j["source"], "square.png");
    EXPECT_EQ(j["image"]["width"], 20);
    EXPECT_EQ(j["working"]["height"], 40);
    EXPECT_EQ(j["working"]["scale"], 2.0);
    EXPECT_EQ(j["shapes_count"], 2);
    ASSERT_EQ(j["shapes"].size(), 2u);
    const json& s = j["shapes"][0];
    EXPECT_EQ(s.size(), 12u);
    EXPECT_EQ(s["index"], 0);
    EXPECT_EQ(s["area"], 9);
    EXPECT_EQ(s["holes"], 0);
    EXPECT_EQ(s["skeleton_pixels"], 3);
    EXPECT_EQ(s["end_points"], 2);
    EXPECT_EQ(s["branch_points"], 0);
    EXPECT_EQ(s["components"], 1);
    EXPECT_EQ(s["cycles"], 0);
    EXPECT_EQ(s["reconstruction_error"], 0.1235);
    EXPECT_EQ(s["boundary_curves"], 2);
    EXPECT_EQ(s["skeleton_curves"], 1);
    EXPECT_EQ(s["skeleton_vanished"], false);
    EXPECT_EQ(j["shapes"][1]["skeleton_vanished"], true);
    EXPECT_EQ(j["shapes"][1]["skeleton_curves"], 0);

    const json& t = j["times_ms"];
    EXPECT_EQ(t["load"], 1.25);
    EXPECT_EQ(t["mask"], 0.5);
    EXPECT_EQ(t["components"], 0.25);
    EXPECT_EQ(t["wall"], 10.0);
    // Stage times summed over the two shapes.
    EXPECT_EQ(t["contour"], 2.0);
    EXPECT_EQ(t["feature_transform"], 4.0);
    EXPECT_EQ(t["medial_axis"], 6.0);
    EXPECT_EQ(t["thinning"], 8.0);
    EXPECT_EQ(t["pruning"], 10.0);
    EXPECT_EQ(t["vectorization"], 12.0);
    EXPECT_EQ(t["mapping"], 14.0);
    EXPECT_EQ(t["skeleton_total"], 56.0);
}

TEST(SkeletonJson, EmptyResult) {
    SkeletonResult r;
    r.source = "empty.png";
    json j = skeleton_to_json(r);
    EXPECT_EQ(j["shapes"], json::array());
    json s = skeleton_summary_json(r);
    EXPECT_EQ(s["shapes_count"], 0);
    EXPECT_EQ(s["shapes"], json::array());
    EXPECT_EQ(s["times_ms"]["contour"], 0.0);
}

// ---------------------------------------------------------------- SVG

TEST(SkeletonSvg, Numbers) {
    EXPECT_EQ(svg_number(1.0), "1");
    EXPECT_EQ(svg_number(2.5), "2.5");
    EXPECT_EQ(svg_number(-11.5), "-11.5");
    EXPECT_EQ(svg_number(1234.56789), "1234.568");
    EXPECT_EQ(svg_number(0.1004), "0.1");
    EXPECT_EQ(svg_number(-0.0001), "0");
    EXPECT_EQ(svg_number(1e-9), "0");
    EXPECT_EQ(svg_number(100.0), "100");  // zeros before the point stay
    EXPECT_EQ(svg_number(std::nan("")), "0");
}

// svg_number against its definition: std::to_chars with three fixed
// decimals, trailing zeros and a bare point trimmed, "-0" as "0" (and "0"
// where the number does not fit 64 characters). The values
// its shortcut takes (v * 1000 an integer: whole and half pixels, thousandths)
// and their neighbours one unit in the last place away, which it must not
// take, and random values of every magnitude it is used at.
TEST(SkeletonSvg, NumbersAreFixedThreeDecimalsTrimmed) {
    auto reference = [](double v) -> std::string {
        if (!std::isfinite(v)) return "0";
        char buf[64];  // (a number too long for it, above 1e60, is written "0")
        auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
        if (ec != std::errc()) return "0";
        std::string s(buf, end);
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
        return s == "-0" ? "0" : s;
    };
    std::vector<double> values = {0.0, -0.0, 1e15, -1e15, 999999999999999.9, 1125899906842623.5,
                                  4503599627370495.5, 9007199254740993.0, 1e300, -1e-300,
                                  std::numeric_limits<double>::infinity(), 0.0005, -0.0005, 0.0015, 2.0005};
    for (int64_t k = -2'000'000; k <= 2'000'000; ++k) {
        values.push_back(double(k) / 1000.0);
        if (k % 7 == 0) values.push_back(double(k) * 0.5);
    }
    std::mt19937_64 rng(7);
    for (int i = 0; i < 200'000; ++i) {
        const double scale = std::pow(10.0, std::uniform_int_distribution<int>(-4, 16)(rng));
        values.push_back(std::uniform_real_distribution<double>(-scale, scale)(rng));
    }
    size_t checked = 0;
    for (const double v : values)
        for (const double x : {v, std::nextafter(v, 1e300), std::nextafter(v, -1e300)}) {
            ASSERT_EQ(svg_number(x), reference(x)) << std::setprecision(17) << x;
            ++checked;
        }
    EXPECT_GT(checked, 12'000'000u);
}

TEST(SkeletonSvg, Structure) {
    const std::string svg = skeleton_to_svg(make_result());
    ASSERT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 80);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_NE(svg.find("viewBox=\"0 0 40 40\""), std::string::npos);
    EXPECT_NE(svg.find("width=\"40\" height=\"40\""), std::string::npos);
    EXPECT_NE(svg.find("fill=\"#ffffff\""), std::string::npos);
    EXPECT_EQ(count_of(svg, "<svg"), 1u);
    EXPECT_EQ(count_of(svg, "<g"), count_of(svg, "</g>"));
    // Every path, circle and rect is closed.
    EXPECT_EQ(count_of(svg, "<path") + count_of(svg, "<circle") + count_of(svg, "<rect"),
              count_of(svg, "/>") + count_of(svg, "</path>"));
    EXPECT_EQ(count_of(svg, "\""), 2 * (count_of(svg, "=\"")));  // attribute quotes paired

    // Each layer exactly once, in drawing order.
    size_t last = 0;
    for (const char* layer : {"shape", "boundary-curves", "skeleton-pixels", "skeleton-curves",
                              "end-points", "branch-points"}) {
        const std::string id = std::string("<g id=\"") + layer + "\"";
        EXPECT_EQ(count_of(svg, id), 1u) << layer;
        size_t at = svg.find(id);
        EXPECT_GT(at, last) << layer;
        last = at;
    }

    // One path per boundary curve, with its ID, title and cubic data.
    EXPECT_EQ(count_of(svg, "id=\"bc-"), 2u);
    EXPECT_EQ(count_of(svg, "id=\"bc-0-0\""), 1u);
    EXPECT_EQ(count_of(svg, "id=\"bc-0-1\""), 1u);
    EXPECT_NE(svg.find("d=\"M11 21 C14 21 15 22 15 25\"><title>boundary curve 0</title>"),
              std::string::npos);
    EXPECT_NE(svg.find("<title>boundary curve 1</title>"), std::string::npos);
    EXPECT_EQ(count_of(svg, "id=\"sc-"), 1u);
    EXPECT_NE(svg.find("id=\"sc-0-0\" d=\"M12 23 C12.667 23 13.333 23 14 23\""),
              std::string::npos);

    // The square as three runs of three pixels.
    EXPECT_NE(svg.find("d=\"M11.5 21.5h3v1h-3z M11.5 22.5h3v1h-3z M11.5 23.5h3v1h-3z\""),
              std::string::npos);
    // Three skeleton pixel squares.
    EXPECT_NE(svg.find("d=\"M11.5 22.5h1v1h-1z M12.5 22.5h1v1h-1z M13.5 22.5h1v1h-1z\""),
              std::string::npos);

    // Two end points (r = 2.5 * 0.6), no branch points.
    const size_t ends = svg.find("<g id=\"end-points\"");
    const size_t branches = svg.find("<g id=\"branch-points\"");
    const std::string end_layer = svg.substr(ends, branches - ends);
    const std::string branch_layer = svg.substr(branches);
    EXPECT_EQ(count_of(end_layer, "<circle"), 2u);
    EXPECT_NE(end_layer.find("cx=\"12\" cy=\"23\" r=\"1.5\""), std::string::npos);
    EXPECT_EQ(count_of(branch_layer, "<circle"), 0u);
    // Knots: one per boundary curve.
    EXPECT_EQ(count_of(svg, "<circle"), 4u);
}

TEST(SkeletonSvg, BranchPointsAndStrokeScale) {
    SkeletonResult r = make_result();
    r.shapes[0].nodes[1].kind = NodeKind::branch;
    r.working_width = 3000;
    r.working_height = 4000;  // diagonal 5000: stroke 5000 / 700
    const std::string svg = skeleton_to_svg(r);
    const std::string branch_layer = svg.substr(svg.find("<g id=\"branch-points\""));
    EXPECT_EQ(count_of(branch_layer, "<circle"), 1u);
    EXPECT_NE(branch_layer.find("cx=\"14\" cy=\"23\""), std::string::npos);
    EXPECT_NE(svg.find("stroke-width=\"7.143\""), std::string::npos);
    EXPECT_NE(svg.find("viewBox=\"0 0 3000 4000\""), std::string::npos);
}

TEST(SkeletonSvg, DeterministicAndEmpty) {
    EXPECT_EQ(skeleton_to_svg(make_result()), skeleton_to_svg(make_result()));
    SkeletonResult empty;
    empty.working_width = 5;
    empty.working_height = 5;
    const std::string svg = skeleton_to_svg(empty);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_EQ(count_of(svg, "<path"), 0u);
    EXPECT_EQ(count_of(svg, "<g id=\"shape\""), 1u);
    EXPECT_EQ(count_of(svg, "<g"), count_of(svg, "</g>"));
}

TEST(SkeletonSvg, LocaleIndependent) {
    // A locale with a decimal comma must not leak into the numbers.
    const char* names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"};
    std::locale old;
    bool set = false;
    for (const char* n : names) {
        try {
            std::locale::global(std::locale(n));
            set = true;
            break;
        } catch (const std::exception&) {
        }
    }
    const std::string svg = skeleton_to_svg(make_result());
    const std::string j = skeleton_to_json(make_result()).dump();
    std::locale::global(old);
    if (!set) GTEST_SKIP() << "no locale with a decimal comma installed";
    EXPECT_EQ(svg, skeleton_to_svg(make_result()));
    EXPECT_EQ(j, skeleton_to_json(make_result()).dump());
}

// ---------------------------------------------------------------- files

using AtomicWrite = TempDir;

TEST_F(AtomicWrite, WritesContent) {
    const fs::path p = dir_ / "out.json";
    std::string data = "{\"a\": 1}\n";
    data += std::string("\0binary\xff", 8);
    write_file_atomic(p, data);
    EXPECT_EQ(read_text(p), data);
    EXPECT_EQ(hidden_entries(), 0);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicWrite, EmptyAndLarge) {
    write_file_atomic(dir_ / "empty", "");
    EXPECT_TRUE(fs::exists(dir_ / "empty"));
    EXPECT_EQ(fs::file_size(dir_ / "empty"), 0u);
    std::string big(3 << 20, 'x');
    for (size_t k = 0; k < big.size(); k += 4097) big[k] = char('a' + k % 26);
    write_file_atomic(dir_ / "big", big);
    EXPECT_EQ(read_text(dir_ / "big"), big);
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, InParts) {
    const fs::path p = dir_ / "out.json";
    write_file_atomic(p, "old\n");
    {
        AtomicFile f(p);
        f.write("new ");
        f.write("");
        f.write(std::string(70000, 'x'));
        EXPECT_EQ(read_text(p), "old\n");  // not replaced before the commit
        EXPECT_EQ(hidden_entries(), 1);
        f.commit();
        EXPECT_THROW(f.write("late"), OutputError);
        EXPECT_THROW(f.commit(), OutputError);
    }
    EXPECT_EQ(read_text(p), "new " + std::string(70000, 'x'));
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, UncommittedPartsLeaveNothing) {
    const fs::path p = dir_ / "out.json", q = dir_ / "fresh.json";
    write_file_atomic(p, "old\n");
    try {
        AtomicFile f(p), g(q);
        f.write("half of it");
        g.write("half of it");
        throw std::runtime_error("stage failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(read_text(p), "old\n");
    EXPECT_FALSE(fs::exists(q));
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, ReplacesExisting) {
    const fs::path p = dir_ / "out.svg";
    write_file_atomic(p, "first version, rather long\n");
    write_file_atomic(p, "second\n");
    EXPECT_EQ(read_text(p), "second\n");
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, RelativePath) {
    const fs::path old = fs::current_path();
    fs::current_path(dir_);
    write_file_atomic("plain.txt", "relative\n");
    fs::current_path(old);
    EXPECT_EQ(read_text(dir_ / "plain.txt"), "relative\n");
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, LongName) {
    // A 250-byte name is valid; the temporary name must not exceed the limit.
    const fs::path p = dir_ / std::string(250, 'n');
    write_file_atomic(p, "long\n");
    EXPECT_EQ(read_text(p), "long\n");
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, MissingFolder) {
    const fs::path p = dir_ / "no" / "such" / "x.json";
    try {
        write_file_atomic(p, "data");
        FAIL() << "no exception";
    } catch (const OutputError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + p.string() + ": " + std::strerror(ENOENT));
    }
    EXPECT_THROW(write_file_atomic("/proc/satinflow-test/x", "data"), OutputError);
    EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(AtomicWrite, PathUnderRegularFile) {
    const fs::path file = dir_ / "file";
    write_file_atomic(file, "old");
    EXPECT_THROW(write_file_atomic(file / "x", "new"), OutputError);
    EXPECT_EQ(read_text(file), "old");
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, TargetIsDirectory) {
    // The temporary file is written, the rename fails: it must be removed.
    fs::create_directories(dir_ / "target" / "inside");
    try {
        write_file_atomic(dir_ / "target", "data");
        FAIL() << "no exception";
    } catch (const OutputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cannot write " + (dir_ / "target").string() + ": ", 0),
                  0u)
            << e.what();
    }
    EXPECT_TRUE(fs::is_directory(dir_ / "target" / "inside"));
    EXPECT_EQ(hidden_entries(), 0);
    EXPECT_THROW(write_file_atomic(dir_ / "", "data"), OutputError);
    EXPECT_THROW(write_file_atomic(dir_ / "..", "data"), OutputError);
}

TEST_F(AtomicWrite, WriteFailureKeepsOldFile) {
    // A file size limit makes write() fail with EFBIG, even for root.
    const fs::path p = dir_ / "out.json";
    write_file_atomic(p, "old content");
    rlimit old_limit{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    auto old_handler = signal(SIGXFSZ, SIG_IGN);
    rlimit small = old_limit;
    small.rlim_cur = 64;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    bool threw = false;
    std::string message;
    try {
        write_file_atomic(p, std::string(10000, 'n'));
    } catch (const OutputError& e) {
        threw = true;
        message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old_limit);
    signal(SIGXFSZ, old_handler);
    EXPECT_TRUE(threw);
    EXPECT_EQ(message, "cannot write " + p.string() + ": " + std::strerror(EFBIG));
    EXPECT_EQ(read_text(p), "old content");
    EXPECT_EQ(hidden_entries(), 0);
}

TEST_F(AtomicWrite, UnwritableFolder) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    const fs::path sub = dir_ / "ro";
    fs::create_directories(sub);
    write_file_atomic(sub / "x", "old");
    fs::permissions(sub, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(write_file_atomic(sub / "x", "new"), OutputError);
    fs::permissions(sub, fs::perms::owner_all);
    EXPECT_EQ(read_text(sub / "x"), "old");
}

TEST_F(AtomicWrite, StaleTemporaryFilesOfDeadProcessesAreRemoved) {
    // A process that has ended: its pid names no process any more.
    const pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ASSERT_GT(dead, 0);
    ::waitpid(dead, nullptr, 0);
    const std::string d = std::to_string(dead), me = std::to_string(::getpid());
    for (const std::string& name : std::vector<std::string>{".a.dst.tmp-" + d + "-0", ".b.json.tmp-" + d + "-17",
                                                            ".c.pes.tmp-" + me + "-3", ".d.tmp-" + d, ".e.tmp-x-1",
                                                            "f.tmp-" + d + "-0", ".keep"})
        std::ofstream(dir_ / name) << "x";
    fs::create_directories(dir_ / (".g.tmp-" + d + "-1"));  // not a file
    EXPECT_EQ(remove_stale_temp_files(dir_), 2);
    EXPECT_FALSE(fs::exists(dir_ / (".a.dst.tmp-" + d + "-0")));
    EXPECT_FALSE(fs::exists(dir_ / (".b.json.tmp-" + d + "-17")));
    for (const std::string& name : std::vector<std::string>{".c.pes.tmp-" + me + "-3", ".d.tmp-" + d, ".e.tmp-x-1",
                                                            "f.tmp-" + d + "-0", ".keep", ".g.tmp-" + d + "-1"})
        EXPECT_TRUE(fs::exists(dir_ / name)) << name;
    EXPECT_EQ(remove_stale_temp_files(dir_ / "missing"), 0);
}

using EnsureDirectory = TempDir;

TEST_F(EnsureDirectory, CreatesNested) {
    const fs::path d = dir_ / "a" / "b" / "c";
    ensure_directory(d);
    EXPECT_TRUE(fs::is_directory(d));
    ensure_directory(d);  // already there: fine
    ensure_directory(dir_ / "a" / "b" / "c" / "");
    ensure_directory("");
    EXPECT_TRUE(fs::is_directory(d));
}

TEST_F(EnsureDirectory, FileInTheWay) {
    write_file_atomic(dir_ / "f", "x");
    try {
        ensure_directory(dir_ / "f");
        FAIL() << "no exception";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find((dir_ / "f").string()), std::string::npos);
    }
    EXPECT_THROW(ensure_directory(dir_ / "f" / "sub"), OutputError);
    EXPECT_EQ(read_text(dir_ / "f"), "x");
}

// ---------------------------------------------------------------- schema

// Validates the fixture's data file and the example in docs/skeleton-json.md
// against docs/skeleton.schema.json, where python3 with jsonschema is found.
using Schema = TempDir;

TEST_F(Schema, Validation) {
    const fs::path root = source_dir();
    if ((root.string() + dir_.string()).find('\'') != std::string::npos)
        GTEST_SKIP() << "quote in a path";
    if (root.empty() || !fs::exists(root / "docs" / "skeleton.schema.json"))
        GTEST_SKIP() << "docs/skeleton.schema.json not found";
    if (std::system("python3 -c 'import jsonschema' >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "python3 with jsonschema not available";

    SkeletonResult r = make_result();
    r.shapes[0].nodes[1].kind = NodeKind::branch;
    r.shapes.push_back(r.shapes[0]);
    r.shapes[1].index = 1;
    r.shapes[1].contours[0].hole = true;
    r.shapes[1].chains[0].from = r.shapes[1].chains[0].to = -1;
    r.shapes[1].mapping[0][0].right = FeaturePoint{{13, 25}, 1, 0.75};
    write_file_atomic(dir_ / "data.json", skeleton_data_file(r));

    const std::string script = R"PY(
import json, re, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
v = jsonschema.Draft202012Validator(schema)
v.validate(json.load(open(sys.argv[2])))
doc = open(sys.argv[3]).read()
m = re.search(r"<!-- example: data file -->\s*```json\n(.*?)```", doc, re.S)
assert m, "no data file example in the doc"
v.validate(json.loads(m.group(1)))
# A broken document must fail.
bad = json.load(open(sys.argv[2]))
bad["shapes"][0]["nodes"][0]["kind"] = "middle"
assert not v.is_valid(bad)
print("schema ok")
)PY";
    write_file_atomic(dir_ / "check.py", script);
    const std::string cmd = "python3 '" + (dir_ / "check.py").string() + "' '" +
                            (root / "docs" / "skeleton.schema.json").string() + "' '" +
                            (dir_ / "data.json").string() + "' '" +
                            (root / "docs" / "skeleton-json.md").string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// Parses the SVG with Python's XML parser (standard library), where python3
// is found: the document must be well-formed XML with an <svg> root.
TEST_F(Schema, SvgIsWellFormedXml) {
    if (dir_.string().find('\'') != std::string::npos) GTEST_SKIP() << "quote in a path";
    if (std::system("python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "python3 not available";
    SkeletonResult r = make_result();
    r.shapes[0].nodes[1].kind = NodeKind::branch;
    write_file_atomic(dir_ / "picture.svg", skeleton_to_svg(r));
    const std::string script = R"PY(
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "{http://www.w3.org/2000/svg}svg", root.tag
ids = [e.get("id") for e in root.iter() if e.get("id")]
assert len(ids) == len(set(ids)), "duplicate ids"
)PY";
    write_file_atomic(dir_ / "check_svg.py", script);
    const std::string cmd = "python3 '" + (dir_ / "check_svg.py").string() + "' '" +
                            (dir_ / "picture.svg").string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
