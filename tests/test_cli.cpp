// The command-line program end to end: outputs, the JSON summary, exit codes
// and one-line errors for bad input, also under the sanitizers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <csignal>
#include <fcntl.h>
#include <cstring>
#include <cstdio>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using satinflow::test::CliRun;
using satinflow::test::run_cli;

fs::path temp_dir(std::string name) {
    for (auto& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
    fs::path d = fs::temp_directory_path() / ("satinflow-cli-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

void write_bytes(const fs::path& p, const std::string& bytes) {
    std::ofstream f(p, std::ios::binary);
    f << bytes;
}

// A one-line message on stderr, exit code 2, no output file.
void expect_bad_input(const std::string& name, const fs::path& input, const std::string& extra = "",
                      const std::string& command = "skeleton") {
    fs::path dir = temp_dir(name);
    fs::path out = dir / "out";
    CliRun r = run_cli(command + " " + input.string() + " -o " + out.string() + " " + extra, dir);
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    ASSERT_FALSE(r.err.empty()) << name;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << name << ": not one line: " << r.err;
    EXPECT_EQ(r.err.rfind("satinflow: ", 0), 0u) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out / (input.stem().string() + ".skeleton.json"))) << name;
    EXPECT_FALSE(fs::exists(out / (input.stem().string() + ".design.json"))) << name;
    fs::remove_all(dir);
}

}  // namespace

TEST(Cli, SkeletonOfSampleWritesOutputsAndJsonSummary) {
    fs::path dir = temp_dir("sample");
    fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    CliRun r = run_cli("skeleton " + sample.string() + " -o " + (dir / "out").string() + " --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    auto summary = nlohmann::json::parse(r.out);
    ASSERT_EQ(summary["shapes"].size(), 1u);
    auto& s = summary["shapes"][0];
    for (const char* key : {"holes", "skeleton_pixels", "end_points", "branch_points", "components",
                            "cycles", "reconstruction_error"})
        EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(s["holes"], 2);
    EXPECT_EQ(s["cycles"], 2);
    EXPECT_EQ(s["components"], 1);
    EXPECT_TRUE(fs::exists(dir / "out" / "B.skeleton.svg"));
    auto data = nlohmann::json::parse(slurp(dir / "out" / "B.skeleton.json"));
    EXPECT_EQ(data["format"], "satinflow-skeleton");
    // Determinism: a second run, on other thread counts, gives the same bytes.
    std::string first = slurp(dir / "out" / "B.skeleton.json"), first_svg = slurp(dir / "out" / "B.skeleton.svg");
    CliRun r2 = run_cli("skeleton " + sample.string() + " -o " + (dir / "out2").string() + " --threads 1", dir);
    ASSERT_EQ(r2.code, 0) << r2.err;
    EXPECT_EQ(first, slurp(dir / "out2" / "B.skeleton.json"));
    EXPECT_EQ(first_svg, slurp(dir / "out2" / "B.skeleton.svg"));
    fs::remove_all(dir);
}

// The libraries loaded on first use (src/util/shared_library.hpp) are
// loaded by the runs that use them and by no other: the skeleton command
// draws nothing and sets no text, a PNG's digitize draws the preview, an
// SVG's digitize also reads the SVG, lettering sets text. The loader's own
// account (LD_DEBUG=files) lists every library it opens.
TEST(Cli, LibrariesAreLoadedOnlyByTheRunsThatUseThem) {
    fs::path dir = temp_dir("libraries_on_demand");
    const fs::path root(SATINFLOW_SOURCE_DIR);
    const std::string cli = "LD_DEBUG=files " + satinflow::test::shell_quote(SATINFLOW_CLI) + " ";
    auto loaded = [&](const std::string& args, const std::string& out) {
        const CliRun r = satinflow::test::run_shell(cli + args + " -o " + satinflow::test::shell_quote(dir / out), dir);
        EXPECT_EQ(r.code, 0) << args << ": " << r.err;
        EXPECT_NE(r.err.find("file=libpng16"), std::string::npos) << "no loader output to look at";
        std::set<std::string> names;
        for (const char* lib : {"libcairo", "libharfbuzz", "libfreetype", "libfontconfig", "librsvg", "libcpp-httplib", "libssl"})
            if (r.err.find(std::string("file=") + lib) != std::string::npos) names.insert(lib);
        return names;
    };
    using Names = std::set<std::string>;
    const std::string b = satinflow::test::shell_quote(root / "samples" / "B.png");
    // (The server's library, and with it OpenSSL, is satinflow-serve's alone.)
    EXPECT_EQ(loaded("skeleton " + b, "skeleton"), Names{});
    // (Cairo's own dependencies include FreeType and Fontconfig.)
    const Names png = loaded("digitize " + b, "png");
    EXPECT_TRUE(png.count("libcairo"));
    EXPECT_FALSE(png.count("librsvg") || png.count("libharfbuzz"));
    const Names svg = loaded("digitize " + satinflow::test::shell_quote(root / "samples" / "badge.svg") + " --format dst", "svg");
    EXPECT_TRUE(svg.count("librsvg") && svg.count("libcairo"));
    const Names text = loaded("text B --no-stitches", "text");
    EXPECT_TRUE(text.count("libharfbuzz") && text.count("libfreetype") && text.count("libfontconfig"));
    EXPECT_FALSE(text.count("librsvg") || text.count("libcairo"));
}

// `satinflow serve` is the program satinflow-serve, started in its place:
// it must come up on the port it is given (0: any), answer, and stop on
// SIGTERM with exit code 0.
TEST(Cli, ServeStartsTheServerProgram) {
    fs::path dir = temp_dir("serve");
    const fs::path log = dir / "serve.log";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {  // (only calls that are safe between fork and exec)
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0 || ::dup2(fd, 2) < 0) ::_exit(99);
        ::execl(SATINFLOW_CLI, SATINFLOW_CLI, "serve", "--port", "0", "--workers", "1", static_cast<char*>(nullptr));
        ::_exit(98);
    }
    int port = 0;
    for (int i = 0; i < 200 && port == 0; ++i) {  // up to 20 s (a sanitizer build starts slowly)
        ::usleep(100000);
        const std::string text = slurp(log);
        const size_t at = text.find("serving on http://127.0.0.1:");
        if (at != std::string::npos) port = std::atoi(text.c_str() + at + std::strlen("serving on http://127.0.0.1:"));
    }
    int answer = -1;
    if (port > 0) {
        const std::string cmd = "exec 3<>/dev/tcp/127.0.0.1/" + std::to_string(port) +
                                " && printf 'GET / HTTP/1.0\\r\\n\\r\\n' >&3 && head -c 12 <&3";
        const CliRun r = [&] {
            const fs::path out = dir / "answer.txt";
            const int status = std::system(("bash -c \"" + cmd + "\" > '" + out.string() + "' 2>&1").c_str());
            CliRun run;
            run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            run.out = slurp(out);
            return run;
        }();
        answer = r.out.rfind("HTTP/1.", 0) == 0 && r.out.find(" 200") != std::string::npos ? 200 : 0;
        EXPECT_EQ(answer, 200) << r.out;
    }
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_GT(port, 0) << slurp(log);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << "\n" << slurp(log);
    const std::string text = slurp(log);
    EXPECT_NE(text.find("stopping"), std::string::npos) << text;
}

TEST(Cli, WorkingResolution) {
    // Upsampled twice: the working image is twice the size, the topology the same.
    fs::path dir = temp_dir("scale");
    fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    CliRun r = run_cli("skeleton " + sample.string() + " -o " + (dir / "out").string() + " --scale 2 --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["working"]["width"], 1000);
    EXPECT_EQ(j["working"]["height"], 1000);
    ASSERT_EQ(j["shapes"].size(), 1u);
    EXPECT_EQ(j["shapes"][0]["cycles"], 2);
    EXPECT_EQ(j["shapes"][0]["components"], 1);
    // The area grows by about four.
    EXPECT_NEAR(double(j["shapes"][0]["area"]) / (4 * 37287.0), 1.0, 0.02);
    fs::remove_all(dir);
}

TEST(Cli, BadInputGetsOneLineAndExitCode2) {
    fs::path dir = temp_dir("bad");
    write_bytes(dir / "text.png", "this is not an image\n");
    expect_bad_input("not an image", dir / "text.png");
    std::string png = slurp(fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png");
    write_bytes(dir / "truncated.png", png.substr(0, png.size() / 2));
    expect_bad_input("truncated png", dir / "truncated.png");
    write_bytes(dir / "empty.png", "");
    expect_bad_input("empty file", dir / "empty.png");
    expect_bad_input("missing file", dir / "does-not-exist.png");
    write_bytes(dir / "zero.pgm", "P5\n0 0\n255\n");
    expect_bad_input("zero size", dir / "zero.pgm");
    write_bytes(dir / "huge.pgm", "P5\n100000 100000\n255\n");
    expect_bad_input("over the pixel limit", dir / "huge.pgm");
    write_bytes(dir / "small.pgm", "P5\n8 8\n255\n" + std::string(64, '\0'));
    expect_bad_input("over a configured pixel limit", dir / "small.pgm", "--max-pixels 10");
    // An empty image: one colour everywhere, no shape.
    write_bytes(dir / "blank.pgm", "P5\n16 16\n255\n" + std::string(256, '\xff'));
    expect_bad_input("empty image", dir / "blank.pgm");
    // Bad options.
    expect_bad_input("bad option value", fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png", "--T -3");
    // The same for digitize.
    expect_bad_input("digitize: not an image", dir / "text.png", "", "digitize");
    expect_bad_input("digitize: truncated png", dir / "truncated.png", "", "digitize");
    expect_bad_input("digitize: empty image", dir / "blank.pgm", "", "digitize");
    expect_bad_input("digitize: over the pixel limit", dir / "huge.pgm", "", "digitize");
    expect_bad_input("digitize: bad continuity", fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png",
                     "--continuity sideways", "digitize");
    fs::remove_all(dir);
}

TEST(Cli, SinglePixelAndAllShapeImages) {
    fs::path dir = temp_dir("tiny");
    // One white pixel on black: a shape whose skeleton vanishes, reported.
    std::string px(25, '\0');
    px[12] = '\xff';
    write_bytes(dir / "one.pgm", "P5\n5 5\n255\n" + px);
    CliRun r = run_cli("skeleton " + (dir / "one.pgm").string() + " -o " + (dir / "o1").string() + " --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["shapes"].size(), 1u);
    EXPECT_EQ(j["shapes"][0]["skeleton_vanished"], true);
    // The whole image is the shape: a uniform dark image read with --threshold.
    write_bytes(dir / "dark.pgm", "P5\n6 4\n255\n" + std::string(24, '\x10'));
    r = run_cli("skeleton " + (dir / "dark.pgm").string() + " -o " + (dir / "o2").string() + " --threshold 0.5 --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["shapes"].size(), 1u);
    EXPECT_EQ(j["shapes"][0]["area"], 24);
    EXPECT_EQ(j["shapes"][0]["components"], 1);
    fs::remove_all(dir);
}

TEST(Cli, UnwritableOutputIsExitCode3) {
    fs::path dir = temp_dir("unwritable");
    write_bytes(dir / "file", "x");
    fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    CliRun r = run_cli("skeleton " + sample.string() + " -o " + (dir / "file" / "sub").string(), dir);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    fs::remove_all(dir);
}

TEST(Cli, DigitizeSampleWritesTheDesignAndItsCheck) {
    fs::path dir = temp_dir("digitize");
    const fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    CliRun r = run_cli("digitize " + sample.string() + " -o " + (dir / "a").string() + " --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto q = nlohmann::json::parse(r.out);
    for (const char* key : {"error3_crossings", "error4_regions_without_lines", "error6_misoriented",
                            "ends_off_boundary", "regions", "segment_boundaries", "direction_lines",
                            "branch_points", "category"})
        EXPECT_TRUE(q.contains(key)) << key;
    EXPECT_EQ(q["error3_crossings"], 0);
    EXPECT_EQ(q["error4_regions_without_lines"], 0);
    EXPECT_EQ(q["ends_off_boundary"], 0);
    EXPECT_GE(q["regions"].get<int>(), 2);
    const fs::path design = dir / "a" / "B.design.json";
    ASSERT_TRUE(fs::exists(design));
    ASSERT_TRUE(fs::exists(dir / "a" / "B.design.svg"));
    const auto d = nlohmann::json::parse(slurp(design));
    EXPECT_EQ(d["px_per_mm"], 10.0);

    // check reads it back to the same figures.
    CliRun c = run_cli("check " + design.string() + " --json --strict", dir);
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out), q);
    c = run_cli("check " + design.string(), dir);
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(c.out.find("error 3"), std::string::npos) << c.out;

    // Byte-identical across runs and thread counts.
    r = run_cli("digitize " + sample.string() + " -o " + (dir / "b").string() + " --threads 1", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(design), slurp(dir / "b" / "B.design.json"));
    EXPECT_EQ(slurp(dir / "a" / "B.design.svg"), slurp(dir / "b" / "B.design.svg"));
    // The summary names the physical size.
    EXPECT_NE(r.out.find("px/mm"), std::string::npos) << r.out;
    // Sewn: the machine files, the preview and the Ink/Stitch SVG, byte-identical too.
    for (const char* ext : {".dst", ".pes", ".jef", ".exp", ".csv", ".preview.png", ".inkstitch.svg"}) {
        ASSERT_TRUE(fs::exists(dir / "a" / (std::string("B") + ext))) << ext;
        EXPECT_GT(fs::file_size(dir / "a" / (std::string("B") + ext)), 100u) << ext;
        EXPECT_EQ(slurp(dir / "a" / (std::string("B") + ext)), slurp(dir / "b" / (std::string("B") + ext))) << ext;
    }
    // The check of a sewn design reports its stitches.
    for (const char* key : {"coverage", "spill_mm", "max_stitch_mm", "short_stitches", "hot_spots", "stitches",
                            "jumps", "trims"})
        EXPECT_TRUE(q.contains(key)) << key;
    EXPECT_GT(q["coverage"].get<double>(), 0.98);
    EXPECT_GT(q["stitches"].get<int>(), 100);
    // DST's header counts the stitches.
    const std::string dst = slurp(dir / "a" / "B.dst");
    ASSERT_GE(dst.size(), 512u);
    EXPECT_EQ(dst.substr(0, 3), "LA:");
    // Only the formats asked for.
    r = run_cli("digitize " + sample.string() + " -o " + (dir / "c").string() + " --format dst,pes", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "c" / "B.dst"));
    EXPECT_TRUE(fs::exists(dir / "c" / "B.pes"));
    EXPECT_FALSE(fs::exists(dir / "c" / "B.jef"));
    r = run_cli("digitize " + sample.string() + " -o " + (dir / "d").string() + " --format dst,xyz", dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(fs::exists(dir / "d"));  // refused before anything is written
    fs::remove_all(dir);
}

TEST(Cli, CheckFindsCrossingsAndRejectsBrokenFiles) {
    fs::path dir = temp_dir("check");
    const fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    ASSERT_EQ(run_cli("digitize " + sample.string() + " -o " + dir.string(), dir).code, 0);
    auto d = nlohmann::json::parse(slurp(dir / "B.design.json"));
    // Two direction lines of the shape turned into an X.
    auto& lines = d["shapes"][0]["direction_lines"];
    ASSERT_GE(lines.size(), 2u);
    auto& l0 = lines[0];
    auto& l1 = lines[1];
    const double ax = l0["a"]["x"], ay = l0["a"]["y"], bx = l0["b"]["x"], by = l0["b"]["y"];
    const double mx = (ax + bx) / 2, my = (ay + by) / 2;
    l1["a"]["x"] = mx - (by - ay) / 2;
    l1["a"]["y"] = my + (bx - ax) / 2;
    l1["b"]["x"] = mx + (by - ay) / 2;
    l1["b"]["y"] = my - (bx - ax) / 2;
    write_bytes(dir / "crossed.json", d.dump());
    CliRun c = run_cli("check " + (dir / "crossed.json").string() + " --json", dir);
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_GE(nlohmann::json::parse(c.out)["error3_crossings"].get<int>(), 1);
    c = run_cli("check " + (dir / "crossed.json").string() + " --strict", dir);
    EXPECT_EQ(c.code, 4) << c.err;

    for (const std::string& bad : {std::string("not json"), std::string("{}"), std::string("[1, 2]"),
                                   slurp(dir / "B.design.json").substr(0, 5000)}) {
        write_bytes(dir / "bad.json", bad);
        c = run_cli("check " + (dir / "bad.json").string(), dir);
        EXPECT_EQ(c.code, 2) << bad.substr(0, 40);
        EXPECT_EQ(c.err.find('\n'), c.err.size() - 1) << c.err;
        EXPECT_EQ(c.err.rfind("satinflow: ", 0), 0u) << c.err;
    }
    c = run_cli("check " + (dir / "missing.json").string(), dir);
    EXPECT_EQ(c.code, 2);
    fs::remove_all(dir);
}

TEST(Cli, DigitizeSinglePixel) {
    fs::path dir = temp_dir("digitize-tiny");
    std::string px(25, '\0');
    px[12] = '\xff';
    write_bytes(dir / "one.pgm", "P5\n5 5\n255\n" + px);
    // Under the speck limit (0.1 mm2 = 10 pixels at 10 px/mm) it is dropped,
    // and nothing is left.
    CliRun r = run_cli("digitize " + (dir / "one.pgm").string() + " -o " + dir.string() + " --json", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "satinflow: no shape left: all 1 shapes are specks under 0.1 mm2 (--min-area)\n");
    EXPECT_FALSE(fs::exists(dir / "one.design.json"));
    r = run_cli("digitize " + (dir / "one.pgm").string() + " -o " + dir.string() + " --json --min-area 0", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto q = nlohmann::json::parse(r.out);
    EXPECT_EQ(q["regions"], 1);
    EXPECT_EQ(q["direction_lines"], 1);
    EXPECT_EQ(q["error4_regions_without_lines"], 0);
    const auto d = nlohmann::json::parse(slurp(dir / "one.design.json"));
    EXPECT_EQ(d["shapes"][0]["direction_lines"][0]["kind"], "no_skeleton");
    fs::remove_all(dir);
}

TEST(Cli, TextInAFont) {
    fs::path dir = temp_dir("text");
    for (double h : {10.0, 30.0}) {
        const fs::path out = dir / std::to_string(int(h));
        CliRun r = run_cli("text Satin --font 'Liberation Serif' --height-mm " + std::to_string(h) + " -o " + out.string() +
                               " --json",
                           dir);
        ASSERT_EQ(r.code, 0) << r.err;
        const auto q = nlohmann::json::parse(r.out);
        EXPECT_EQ(q["category"], "lettering");
        EXPECT_EQ(q["shapes"], 6);  // S, a, t, i and its dot, n
        EXPECT_EQ(q["error3_crossings"], 0);
        EXPECT_EQ(q["error4_regions_without_lines"], 0);
        EXPECT_GT(q["coverage"].get<double>(), 0.98);
        // The shapes' bounding box is the height asked for, to a pixel.
        const auto d = nlohmann::json::parse(slurp(out / "text.design.json"));
        const double ppm = d["px_per_mm"];
        int y0 = 1 << 30, y1 = -(1 << 30);
        for (const auto& s : d["shapes"]) {
            const int oy = s["labels"]["origin"][1], w = s["labels"]["width"];
            long i = 0;
            for (const auto& run : s["labels"]["runs"]) {
                const int v = run[0], n = run[1];
                if (v >= 0) {
                    y0 = std::min(y0, int(i / w) + oy);
                    y1 = std::max(y1, int((i + n - 1) / w) + oy);
                }
                i += n;
            }
        }
        EXPECT_NEAR((y1 - y0 + 1) / ppm, h, 1.0 / ppm);
        EXPECT_TRUE(fs::exists(out / "text.dst"));
    }
    // A character the font lacks: a warning, the rest sewn.
    CliRun r = run_cli("text 'ab\xe4\xb8\xad' --font 'Liberation Sans' -o " + (dir / "m").string(), dir);  // U+4E2D
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("U+4E2D"), std::string::npos) << r.err;
    // Nothing to sew, and no such font: one-line errors, exit code 2.
    for (const std::string& bad : {std::string("text '' -o x"), std::string("text '   ' -o x"),
                                   std::string("text x --font 'No Such Family' -o x")}) {
        r = run_cli(bad, dir);
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    }
    fs::remove_all(dir);
}

TEST(Cli, ColourLogoLayers) {
    fs::path dir = temp_dir("logo");
    // Red, green and blue bars on white, as P6.
    const int w = 90, h = 60;
    std::string px(size_t(w) * h * 3, '\xff');
    auto bar = [&](int x0, int x1, unsigned char r, unsigned char g, unsigned char b) {
        for (int y = 10; y < 50; ++y)
            for (int x = x0; x < x1; ++x) {
                const size_t i = (size_t(y) * w + x) * 3;
                px[i] = char(r), px[i + 1] = char(g), px[i + 2] = char(b);
            }
    };
    bar(5, 25, 200, 20, 30);
    bar(35, 55, 20, 150, 40);
    bar(65, 85, 30, 40, 190);
    write_bytes(dir / "logo.ppm", "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n" + px);
    CliRun r = run_cli("digitize " + (dir / "logo.ppm").string() + " -o " + (dir / "a").string() + " --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["color_changes"], 2);
    const auto d = nlohmann::json::parse(slurp(dir / "a" / "logo.design.json"));
    ASSERT_EQ(d["layers"].size(), 3u);
    std::set<std::string> names;
    for (const auto& l : d["layers"]) names.insert(l["thread"]["name"].get<std::string>());
    EXPECT_EQ(names, (std::set<std::string>{"#c8141e", "#149628", "#1e28be"}));
    // The summary names the layers.
    r = run_cli("digitize " + (dir / "logo.ppm").string() + " -o " + (dir / "b").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("layer 2: thread #"), std::string::npos) << r.out;
    // One colour forced: one layer, no colour change.
    r = run_cli("digitize " + (dir / "logo.ppm").string() + " -o " + (dir / "c").string() + " --json --colors 1", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["color_changes"], 0);
    // A grey image takes --thread-color; a bad colour is refused.
    const fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    r = run_cli("digitize " + sample.string() + " -o " + (dir / "d").string() + " --thread-color '#FF8000'", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto g = nlohmann::json::parse(slurp(dir / "d" / "B.design.json"));
    EXPECT_EQ(g["layers"][0]["thread"], nlohmann::json::parse(R"({"r": 255, "g": 128, "b": 0, "name": "#ff8000"})"));
    r = run_cli("digitize " + sample.string() + " -o " + (dir / "e").string() + " --thread-color red", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "satinflow: --thread-color: \"red\" is not #RRGGBB\n");
    fs::remove_all(dir);
}
