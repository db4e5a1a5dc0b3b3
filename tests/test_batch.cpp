// `satinflow batch` end to end: good files finished next to broken ones,
// the report, skipping what is up to date, distinct names for equal stems,
// the same bytes whatever the number of jobs, exit codes, and the progress
// bar only on a terminal.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using satinflow::test::CliRun;
using satinflow::test::fresh_temp_dir;
using satinflow::test::read_text;
using satinflow::test::run_cli;

namespace {

// A path quoted for the shell.
std::string q(const fs::path& p) {
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
}

fs::path sample() { return satinflow::test::sample_image(); }

// A second, different image: an MPEG-7 silhouette when the shared data is
// there, else the sample again.
fs::path other_image() {
    const fs::path p = satinflow::test::shared_data() / "mpeg7" / "apple-1.png";
    return fs::exists(p) ? p : sample();
}

void write_bytes(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream f(p, std::ios::binary);
    f << bytes;
}

// in/a.png, in/b.png, in/broken.png (truncated) and in/notes.txt (not an image).
void make_folder_with_broken_file(const fs::path& in) {
    fs::create_directories(in);
    fs::copy_file(sample(), in / "a.png");
    fs::copy_file(other_image(), in / "b.png");
    const std::string png = read_text(sample());
    write_bytes(in / "broken.png", png.substr(0, png.size() / 2));
    write_bytes(in / "notes.txt", "not an input\n");
}

// Every file in `dir` by name, with its bytes.
std::map<std::string, std::string> files_of(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = read_text(e.path());
    return out;
}

// The report without its times.
json without_times(json report) {
    for (auto& f : report["files"]) f.erase("ms");
    report["totals"].erase("ms");
    report["totals"].erase("wall_ms");
    return report;
}

json report_of(const fs::path& out) { return json::parse(read_text(out / "batch-report.json")); }

std::vector<std::string> statuses(const json& report) {
    std::vector<std::string> s;
    for (const auto& f : report["files"]) s.push_back(f["status"]);
    return s;
}

const char* const sewn_outputs[] = {".design.json", ".design.svg", ".dst", ".pes", ".jef", ".exp", ".csv",
                                    ".inkstitch.svg", ".preview.png"};

}  // namespace

TEST(Batch, FolderWithABrokenFileFinishesTheGoodOnes) {
    const fs::path dir = fresh_temp_dir("batch-broken"), in = dir / "in", out = dir / "out";
    make_folder_with_broken_file(in);
    const CliRun r = run_cli("batch " + q(in) + " -o " + q(out), dir);
    EXPECT_EQ(r.code, 2) << r.err;

    // The broken file: one line on stderr, and nothing else there (stderr is
    // not a terminal, so no progress bar).
    EXPECT_EQ(r.err.rfind("satinflow: " + (in / "broken.png").string() + ": ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('['), std::string::npos) << r.err;

    // The good ones are finished, their outputs valid.
    for (const std::string stem : {"a", "b"}) {
        for (const char* ext : sewn_outputs) {
            ASSERT_TRUE(fs::exists(out / (stem + ext))) << stem << ext;
            EXPECT_GT(fs::file_size(out / (stem + ext)), 100u) << stem << ext;
        }
        EXPECT_EQ(read_text(out / (stem + ".dst")).substr(0, 3), "LA:");
        EXPECT_EQ(read_text(out / (stem + ".preview.png")).substr(1, 3), "PNG");
        const CliRun c = run_cli("check " + q(out / (stem + ".design.json")) + " --json --strict", dir);
        EXPECT_EQ(c.code, 0) << stem << ": " << c.err;
        EXPECT_GT(json::parse(c.out)["coverage"].get<double>(), 0.9) << stem;
    }
    EXPECT_FALSE(fs::exists(out / "broken.design.json"));
    EXPECT_FALSE(fs::exists(out / "notes.design.json"));

    // The report: every file in name order, the broken one with its error.
    const json report = report_of(out);
    EXPECT_TRUE(report["options"].is_string());
    ASSERT_EQ(report["files"].size(), 3u);
    EXPECT_EQ(statuses(report), (std::vector<std::string>{"ok", "ok", "failed"}));
    const json& a = report["files"][0];
    EXPECT_EQ(a["input"], (in / "a.png").string());
    EXPECT_EQ(a["outputs"], "a");
    EXPECT_EQ(a["shapes"], 1);
    EXPECT_GE(a["regions"].get<int>(), 2);
    EXPECT_GT(a["stitches"].get<int>(), 100);
    for (const char* key : {"error3_crossings", "error4_regions_without_lines", "ends_off_boundary", "coverage",
                            "spill_mm", "stitches", "color_changes"})
        EXPECT_TRUE(a["quality"].contains(key)) << key;
    EXPECT_EQ(a["quality"]["error3_crossings"], 0);
    EXPECT_GE(a["ms"].get<double>(), 0.0);
    const json& broken = report["files"][2];
    EXPECT_EQ(broken["input"], (in / "broken.png").string());
    EXPECT_EQ(broken["exit_code"], 2);
    EXPECT_NE(broken["error"].get<std::string>().find("truncated"), std::string::npos) << broken["error"];
    EXPECT_EQ(report["totals"]["files"], 3);
    EXPECT_EQ(report["totals"]["ok"], 2);
    EXPECT_EQ(report["totals"]["failed"], 1);
    EXPECT_EQ(report["totals"]["stitches"].get<int>(),
              a["stitches"].get<int>() + report["files"][1]["stitches"].get<int>());

    // The table names every file and has a total row.
    EXPECT_NE(r.out.find("broken.png"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("failed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("total"), std::string::npos) << r.out;

    // No temporary file is left behind.
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
    fs::remove_all(dir);
}

TEST(Batch, UpToDateFilesAreSkippedUntilForcedOrOptionsChange) {
    const fs::path dir = fresh_temp_dir("batch-skip"), in = dir / "in", out = dir / "out";
    fs::create_directories(in);
    fs::copy_file(sample(), in / "a.png");
    fs::copy_file(other_image(), in / "b.png");
    const std::string args = "batch " + q(in) + " -o " + q(out);
    CliRun r = run_cli(args, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const json first = report_of(out);
    EXPECT_EQ(statuses(first), (std::vector<std::string>{"ok", "ok"}));
    const auto written = fs::last_write_time(out / "a.dst");

    // Up to date: skipped, with the figures of the run before, nothing rewritten.
    r = run_cli(args, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    json second = report_of(out);
    EXPECT_EQ(statuses(second), (std::vector<std::string>{"skipped", "skipped"}));
    for (size_t i = 0; i < 2; ++i)
        for (const char* key : {"shapes", "regions", "stitches", "quality", "outputs"})
            EXPECT_EQ(second["files"][i][key], first["files"][i][key]) << key;
    EXPECT_EQ(second["totals"]["skipped"], 2);
    EXPECT_EQ(fs::last_write_time(out / "a.dst"), written);
    EXPECT_NE(r.out.find("skipped"), std::string::npos) << r.out;

    // Still up to date after a skipping run.
    r = run_cli(args, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(report_of(out)), (std::vector<std::string>{"skipped", "skipped"}));

    // --force redoes them.
    r = run_cli(args + " --force", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(without_times(report_of(out)), without_times(first));

    // The number of jobs changes no output: still up to date.
    r = run_cli(args + " -j 1 --threads 1", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(report_of(out)), (std::vector<std::string>{"skipped", "skipped"}));

    // A changed option redoes them, and is then up to date in turn.
    r = run_cli(args + " --zigzag-spacing 0.5", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const json changed = report_of(out);
    EXPECT_EQ(statuses(changed), (std::vector<std::string>{"ok", "ok"}));
    EXPECT_NE(changed["options"], first["options"]);
    EXPECT_NE(changed["files"][0]["stitches"], first["files"][0]["stitches"]);
    r = run_cli(args + " --zigzag-spacing 0.5", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(report_of(out)), (std::vector<std::string>{"skipped", "skipped"}));

    // An input newer than its outputs is redone; so is one whose output is gone.
    fs::last_write_time(in / "a.png", fs::file_time_type::clock::now() + std::chrono::hours(1));
    r = run_cli(args + " --zigzag-spacing 0.5", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(report_of(out)), (std::vector<std::string>{"ok", "skipped"}));
    fs::remove(out / "b.jef");
    r = run_cli(args + " --zigzag-spacing 0.5", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(statuses(report_of(out)), (std::vector<std::string>{"ok", "ok"}));
    EXPECT_TRUE(fs::exists(out / "b.jef"));
    fs::remove_all(dir);
}

TEST(Batch, SameStemsGetDistinctOutputs) {
    const fs::path dir = fresh_temp_dir("batch-stems"), out = dir / "out";
    fs::create_directories(dir / "one");
    fs::create_directories(dir / "two");
    fs::create_directories(dir / "three");
    fs::copy_file(sample(), dir / "one" / "x.png");
    fs::copy_file(other_image(), dir / "two" / "x.PNG");  // extensions without case
    fs::copy_file(sample(), dir / "three" / "x.image");   // a file given by name is taken whatever its extension
    const CliRun r = run_cli("batch " + q(dir / "one") + " " + q(dir / "two") + " " + q(dir / "three" / "x.image") +
                                 " -o " + q(out) + " --no-stitches",
                             dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const json report = report_of(out);
    ASSERT_EQ(report["files"].size(), 3u);
    const std::string stems[] = {"x", "x-2", "x-3"};
    const fs::path sources[] = {dir / "one" / "x.png", dir / "two" / "x.PNG", dir / "three" / "x.image"};
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(report["files"][i]["outputs"], stems[i]);
        EXPECT_EQ(report["files"][i]["status"], "ok");
        const json d = json::parse(read_text(out / (stems[i] + ".design.json")));
        EXPECT_EQ(d["source"], sources[i].string());
        EXPECT_TRUE(fs::exists(out / (stems[i] + ".design.svg")));
        EXPECT_FALSE(fs::exists(out / (stems[i] + ".dst")));  // --no-stitches
    }
    fs::remove_all(dir);
}

TEST(Batch, OneOrTwoJobsGiveTheBytesOfDigitize) {
    const fs::path dir = fresh_temp_dir("batch-jobs"), in = dir / "in";
    fs::create_directories(in);
    fs::copy_file(sample(), in / "a.png");
    fs::copy_file(other_image(), in / "b.png");
    const fs::path third = satinflow::test::shared_data() / "mpeg7" / "bat-1.png";
    fs::copy_file(fs::exists(third) ? third : sample(), in / "c.png");
    CliRun r = run_cli("batch " + q(in) + " -o " + q(dir / "j1") + " -j 1", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    r = run_cli("batch " + q(in) + " -o " + q(dir / "j2") + " -j 2", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    auto one = files_of(dir / "j1"), two = files_of(dir / "j2");
    ASSERT_EQ(one.size(), 3 * std::size(sewn_outputs) + 1);
    ASSERT_EQ(one.size(), two.size());
    for (const auto& [name, bytes] : one) {
        ASSERT_TRUE(two.count(name)) << name;
        if (name != "batch-report.json") {
            EXPECT_TRUE(bytes == two[name]) << name;
        }
    }
    EXPECT_EQ(without_times(report_of(dir / "j1")), without_times(report_of(dir / "j2")));

    // Each file is written exactly as digitize writes it.
    r = run_cli("digitize " + q(in / "b.png") + " -o " + q(dir / "single"), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* ext : sewn_outputs)
        EXPECT_TRUE(read_text(dir / "single" / (std::string("b") + ext)) == one[std::string("b") + ext]) << ext;
    fs::remove_all(dir);
}

TEST(Batch, JsonReportOnStandardOutput) {
    const fs::path dir = fresh_temp_dir("batch-json"), out = dir / "out";
    const CliRun r = run_cli("batch " + q(sample()) + " -o " + q(out) + " --json --format dst", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const json printed = json::parse(r.out);
    EXPECT_EQ(printed, report_of(out));
    ASSERT_EQ(printed["files"].size(), 1u);
    EXPECT_EQ(printed["files"][0]["outputs"], "B");
    EXPECT_EQ(printed["totals"]["ok"], 1);
    EXPECT_TRUE(fs::exists(out / "B.dst"));
    EXPECT_FALSE(fs::exists(out / "B.pes"));
    EXPECT_TRUE(r.err.empty()) << r.err;
    fs::remove_all(dir);
}

TEST(Batch, ExitCodes) {
    const fs::path dir = fresh_temp_dir("batch-codes");
    // No input files at all: one line, exit code 2, nothing written.
    fs::create_directories(dir / "empty");
    write_bytes(dir / "empty" / "readme.txt", "no image here\n");
    CliRun r = run_cli("batch " + q(dir / "empty") + " -o " + q(dir / "o1"), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind("satinflow: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o1"));

    // A missing input is a failed entry, not a crash.
    r = run_cli("batch " + q(dir / "missing.png") + " " + q(sample()) + " -o " + q(dir / "o2") + " --no-stitches", dir);
    EXPECT_EQ(r.code, 2) << r.err;
    json report = report_of(dir / "o2");
    EXPECT_EQ(statuses(report), (std::vector<std::string>{"failed", "ok"}));
    EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;

    // An output that cannot be written fails its file with 3; the exit code
    // is that of the first failure in input order.
    const fs::path in = dir / "in", out = dir / "o3";
    make_folder_with_broken_file(in);
    fs::create_directories(out / "a.design.json");  // a folder where the design file goes
    r = run_cli("batch " + q(in) + " -o " + q(out), dir);
    EXPECT_EQ(r.code, 3) << r.err;
    report = report_of(out);
    EXPECT_EQ(statuses(report), (std::vector<std::string>{"failed", "ok", "failed"}));
    EXPECT_EQ(report["files"][0]["exit_code"], 3);
    EXPECT_EQ(report["files"][2]["exit_code"], 2);
    EXPECT_EQ(satinflow::test::count_of(r.err, "\n"), 2u) << r.err;
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();

    // An output folder that cannot be made: exit code 3.
    write_bytes(dir / "file", "x");
    r = run_cli("batch " + q(sample()) + " -o " + q(dir / "file" / "sub"), dir);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;

    // Bad options are refused before anything is written.
    r = run_cli("batch " + q(sample()) + " -o " + q(dir / "o4") + " --format dst,xyz", dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o4"));
    r = run_cli("batch " + q(sample()), dir);  // no -o
    EXPECT_EQ(r.code, 2) << r.err;
    fs::remove_all(dir);
}

TEST(Batch, ProgressBarOnlyOnATerminal) {
    if (!fs::exists("/usr/bin/script")) GTEST_SKIP() << "no script(1) to give the program a terminal";
    const fs::path dir = fresh_temp_dir("batch-tty"), in = dir / "in";
    make_folder_with_broken_file(in);
    // script(1) runs the program on a pseudo-terminal: stdout and stderr both go there.
    const std::string cmd = std::string(SATINFLOW_CLI) + " batch " + q(in) + " -o " + q(dir / "out") + " --no-stitches";
    const std::string shell = "script -qec \"" + cmd + "\" /dev/null </dev/null >" + q(dir / "tty.txt") + " 2>&1";
    ASSERT_EQ(std::system(shell.c_str()) == -1, false);
    const std::string tty = read_text(dir / "tty.txt");
    if (tty.find("input") == std::string::npos) GTEST_SKIP() << "script(1) gave no terminal: " << tty;
    EXPECT_NE(tty.find("] 3/3"), std::string::npos) << tty;
    EXPECT_NE(tty.find("[....................] 0/3"), std::string::npos) << tty;
    EXPECT_NE(tty.find("satinflow: " + (in / "broken.png").string() + ": "), std::string::npos) << tty;
    // The bar is cleared before the table.
    const size_t last_bar = tty.rfind("] 3/3"), table = tty.find("input ");
    ASSERT_NE(table, std::string::npos);
    EXPECT_LT(last_bar, table);
    EXPECT_NE(tty.substr(last_bar, table - last_bar).find("\r "), std::string::npos);
    fs::remove_all(dir);
}
