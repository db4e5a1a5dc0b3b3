// The limits of the command-line program, end to end: time per input
// (--max-seconds, for digitize and for each file of a batch), SVG size,
// nesting and references, and text length. Each is a one-line error with
// its exit code and writes no output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "satinflow/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using satinflow::ExitCode;
using satinflow::test::CliRun;
using satinflow::test::fresh_temp_dir;
using satinflow::test::one_line;
using satinflow::test::run_cli;

namespace {

std::string q(const fs::path& p) {
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
}

fs::path sample() { return satinflow::test::sample_image(); }

bool empty_or_missing(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(Limits, DigitizeOverItsTimeIsExit5AndWritesNothing) {
    const fs::path dir = fresh_temp_dir("limits-time");
    const CliRun r = run_cli("digitize " + q(sample()) + " --scale 3 --max-seconds 0.001 -o " + q(dir / "out"), dir);
    EXPECT_EQ(r.code, int(ExitCode::time_limit)) << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("over the time limit of 0.001 s"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--max-seconds"), std::string::npos) << r.err;
    EXPECT_TRUE(empty_or_missing(dir / "out"));
    // A limit it keeps to changes nothing.
    const CliRun ok = run_cli("digitize " + q(sample()) + " --max-seconds 600 -o " + q(dir / "ok"), dir);
    EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(Limits, BatchFileOverItsTimeIsReportedAndTheRestGoOn) {
    const fs::path dir = fresh_temp_dir("limits-batch-time");
    fs::create_directories(dir / "in");
    fs::copy_file(sample(), dir / "in" / "a.png");
    fs::copy_file(sample(), dir / "in" / "b.png");
    const CliRun r = run_cli("batch " + q(dir / "in") + " -o " + q(dir / "out") + " --scale 3 --max-seconds 0.001 --json", dir);
    EXPECT_EQ(r.code, int(ExitCode::time_limit)) << r.err;
    const json report = json::parse(r.out);
    ASSERT_EQ(report["files"].size(), 2u);
    for (const json& f : report["files"]) {
        EXPECT_EQ(f["status"], "failed");
        EXPECT_EQ(f["exit_code"], int(ExitCode::time_limit));
        EXPECT_NE(f["error"].get<std::string>().find("over the time limit"), std::string::npos);
    }
}

TEST(Limits, SvgNestingAndReferencesAreRefused) {
    const fs::path dir = fresh_temp_dir("limits-svg");
    const std::string head = R"(<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="20mm" viewBox="0 0 20 20">)";
    std::string deep = head;
    for (int i = 0; i < 300; ++i) deep += "<g>";
    deep += R"(<rect x="2" y="2" width="10" height="10"/>)";
    for (int i = 0; i < 300; ++i) deep += "</g>";
    write(dir / "deep.svg", deep + "</svg>");
    // Each level uses the one below twice: 2^24 rectangles if expanded.
    std::string refs = head + R"(<defs><rect id="r0" width="1" height="1"/>)";
    for (int i = 1; i < 25; ++i)
        refs += "<g id=\"r" + std::to_string(i) + "\"><use href=\"#r" + std::to_string(i - 1) + "\"/><use href=\"#r" +
                std::to_string(i - 1) + "\" x=\"0.01\"/></g>";
    write(dir / "refs.svg", refs + R"(</defs><use href="#r24"/></svg>)");
    for (const char* name : {"deep.svg", "refs.svg"}) {
        SCOPED_TRACE(name);
        const CliRun r = run_cli("digitize " + q(dir / name) + " -o " + q(dir / "out"), dir);
        EXPECT_EQ(r.code, int(ExitCode::bad_input)) << r.err;
        EXPECT_TRUE(one_line(r.err)) << r.err;
        EXPECT_EQ(r.err.rfind("satinflow: SVG: ", 0), 0u) << r.err;
        EXPECT_TRUE(empty_or_missing(dir / "out"));
    }
}

// An image file whose header is over the pixel limit is refused from its
// first chunk: a (sparse) 600 MB PGM that declares 10001 x 10000 pixels is
// not read whole. The peak memory of the program, from Python's
// getrusage, stays far under the file's size (the whole file read was
// over 600 MB).
TEST(Limits, ImageOverThePixelLimitIsRefusedBeforeReading) {
    const fs::path dir = fresh_temp_dir("limits-image-size");
    const fs::path big = dir / "big.pgm";
    write(big, "P5 10001 10000 255\n");
    fs::resize_file(big, 600u << 20);
    const CliRun r = satinflow::test::run_shell(
        "python3 -c \"import resource, subprocess, sys; "
        "p = subprocess.run(sys.argv[1:], stderr=subprocess.PIPE, text=True); "
        "print(p.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); "
        "sys.stderr.write(p.stderr)\" " +
            std::string(SATINFLOW_CLI) + " digitize " + q(big) + " -o " + q(dir / "out"),
        dir);
    int code = -1;
    long rss_kb = -1;
    std::istringstream(r.out) >> code >> rss_kb;
    EXPECT_EQ(code, int(ExitCode::bad_input)) << r.out << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("over the limit of 100000000 (--max-pixels)"), std::string::npos) << r.err;
    EXPECT_GT(rss_kb, 0);
    EXPECT_LT(rss_kb, 300 * 1024) << "peak " << rss_kb << " KiB";
    EXPECT_TRUE(empty_or_missing(dir / "out"));
}

TEST(Limits, SvgOverItsByteLimitIsRefusedBeforeReading) {
    const fs::path dir = fresh_temp_dir("limits-svg-size");
    {
        std::ofstream f(dir / "big.svg", std::ios::binary);
        f << R"(<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="20mm">)";
        const std::string comment = "<!--" + std::string(1 << 20, 'x') + "-->";
        for (int i = 0; i < 33; ++i) f << comment;
        f << "</svg>";
    }
    const CliRun r = run_cli("digitize " + q(dir / "big.svg") + " -o " + q(dir / "out"), dir);
    EXPECT_EQ(r.code, int(ExitCode::bad_input)) << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("over the limit"), std::string::npos) << r.err;
}

TEST(Limits, TextOverItsLengthIsRefused) {
    const fs::path dir = fresh_temp_dir("limits-text");
    const CliRun r = run_cli("text " + std::string(10001, 'a') + " -o " + q(dir / "out"), dir);
    EXPECT_EQ(r.code, int(ExitCode::bad_input)) << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find("over 10000 characters"), std::string::npos) << r.err;
    EXPECT_TRUE(empty_or_missing(dir / "out"));
}

}  // namespace
