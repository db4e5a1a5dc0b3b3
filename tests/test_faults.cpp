// Faults around the outputs, end to end through the command-line program: a
// full disk (a file size limit, which makes writes fail even for root), an
// output folder that cannot be written, outputs replaced by a link or a
// folder before the run, and a batch killed halfway. No partial or
// temporary file is left, earlier outputs stay whole, and the killed batch
// resumes where it stopped with the same bytes as a run that was never
// interrupted.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "satinflow/error.hpp"
#include "test_support.hpp"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;
using satinflow::ExitCode;
using satinflow::test::CliRun;
using satinflow::test::fresh_temp_dir;
using satinflow::test::read_text;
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

// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> files_of(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) out[e.path().filename().string()] = read_text(e.path());
    return out;
}

int hidden_files(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string()[0] == '.';
    return n;
}

// A DST file as the machine reads it: the 512-byte header, 3-byte records,
// the end record last.
bool valid_dst(const std::string& b) {
    return b.size() >= 515 && b.compare(0, 3, "LA:") == 0 && (b.size() - 512) % 3 == 0 &&
           b.compare(b.size() - 3, 3, std::string("\x00\x00\xf3", 3)) == 0;
}

TEST(Faults, FullDiskLeavesEveryOutputWhole) {
    const fs::path dir = fresh_temp_dir("faults-full-disk");
    const fs::path old_dir = dir / "old", new_dir = dir / "new", out = dir / "out";
    // The outputs of two option sets, written without a limit.
    ASSERT_EQ(run_cli("digitize " + q(sample()) + " -o " + q(old_dir), dir).code, 0);
    ASSERT_EQ(run_cli("digitize " + q(sample()) + " --zigzag-spacing 0.6 -o " + q(new_dir), dir).code, 0);
    const auto old_files = files_of(old_dir), new_files = files_of(new_dir);
    fs::copy(old_dir, out);
    // Files over 16 KiB cannot be written (ulimit -f counts 512-byte
    // blocks): the run stops at the first that fails, with exit code 3.
    std::string cmd = "sh -c \"ulimit -f 32; exec ";
    cmd += SATINFLOW_CLI;
    cmd += " digitize " + q(sample()) + " --zigzag-spacing 0.6 -o " + q(out) + " 2>" + q(dir / "err.txt") + "\"";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), int(ExitCode::io_failure));
    const std::string err = read_text(dir / "err.txt");
    EXPECT_TRUE(one_line(err)) << err;
    EXPECT_NE(err.find("File too large"), std::string::npos) << err;
    const auto now = files_of(out);
    EXPECT_EQ(now.size(), old_files.size());
    for (const auto& [name, bytes] : now) {
        ASSERT_TRUE(old_files.count(name)) << name;
        EXPECT_TRUE(bytes == old_files.at(name) || bytes == new_files.at(name)) << name << " is neither run's";
    }
    EXPECT_EQ(hidden_files(out), 0);
}

TEST(Faults, UnwritableOutputFolderIsExit3) {
    const fs::path dir = fresh_temp_dir("faults-unwritable");
    // /proc takes no new files, not even from root.
    const CliRun r = run_cli("digitize " + q(sample()) + " -o /proc/satinflow-out", dir);
    EXPECT_EQ(r.code, int(ExitCode::io_failure)) << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_FALSE(fs::exists("/proc/satinflow-out"));
    if (::geteuid() != 0) {
        const fs::path ro = dir / "ro";
        fs::create_directories(ro);
        fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
        const CliRun w = run_cli("digitize " + q(sample()) + " -o " + q(ro), dir);
        fs::permissions(ro, fs::perms::owner_all);
        EXPECT_EQ(w.code, int(ExitCode::io_failure)) << w.err;
        EXPECT_TRUE(fs::is_empty(ro));
    }
}

TEST(Faults, OutputsReplacedByALinkOrAFolder) {
    const fs::path dir = fresh_temp_dir("faults-replaced");
    const fs::path out = dir / "out", elsewhere = dir / "elsewhere.txt";
    fs::create_directories(out);
    {
        std::ofstream(elsewhere) << "not to be touched\n";
    }
    // A link where the DST goes: replaced by the file, never written through.
    fs::create_symlink(elsewhere, out / "B.dst");
    CliRun r = run_cli("digitize " + q(sample()) + " -o " + q(out), dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(read_text(elsewhere), "not to be touched\n");
    EXPECT_FALSE(fs::is_symlink(out / "B.dst"));
    EXPECT_TRUE(valid_dst(read_text(out / "B.dst")));
    // A folder where the PES goes: exit 3, the folder and its content kept.
    const auto before = files_of(out);
    fs::remove(out / "B.pes");
    fs::create_directories(out / "B.pes");
    {
        std::ofstream(out / "B.pes" / "keep.txt") << "kept\n";
    }
    r = run_cli("digitize " + q(sample()) + " -o " + q(out), dir);
    EXPECT_EQ(r.code, int(ExitCode::io_failure)) << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_EQ(read_text(out / "B.pes" / "keep.txt"), "kept\n");
    for (const auto& [name, bytes] : files_of(out)) {
        if (!before.count(name)) continue;
        EXPECT_EQ(bytes, before.at(name)) << name;
    }
    EXPECT_EQ(hidden_files(out), 0);
}

// Starts the program with `args` in the background; returns its pid.
pid_t spawn_cli(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> all{SATINFLOW_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, SATINFLOW_CLI, &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : -1;
}

// Lines in the batch journal (its first line is the options).
int journal_lines(const fs::path& journal) {
    std::ifstream in(journal);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) ++n;
    return n;
}

TEST(Faults, KilledBatchResumesWhereItStopped) {
    const fs::path dir = fresh_temp_dir("faults-killed-batch");
    const fs::path in = dir / "in", out = dir / "out", clean = dir / "clean";
    fs::create_directories(in);
    // Six inputs, each slow enough (B at three times its size) for the
    // batch to be caught halfway.
    for (const char* name : {"b0.png", "b1.png", "b2.png", "b3.png", "b4.png", "b5.png"})
        fs::copy_file(sample(), in / name);
    const std::vector<std::string> args{"batch", in.string(), "-o", out.string(), "-j", "1", "--scale", "3"};
    const pid_t pid = spawn_cli(args, dir / "killed.log");
    ASSERT_GT(pid, 0);
    // Killed once two files are done.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    bool exited = false;
    int status = 0;
    while (journal_lines(out / ".batch-journal.jsonl") < 3 && std::chrono::steady_clock::now() < give_up) {
        if (::waitpid(pid, &status, WNOHANG) == pid) {
            exited = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!exited) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
    }
    ASSERT_FALSE(exited) << "the batch ended before it could be killed: " << read_text(dir / "killed.log");
    ASSERT_FALSE(fs::exists(out / "batch-report.json"));
    // What is there is whole: every DST that exists is valid.
    for (const auto& [name, bytes] : files_of(out)) {
        if (!name.ends_with(".dst")) continue;
        EXPECT_TRUE(valid_dst(bytes)) << name;
    }

    // Resumed: the files done before are skipped, the rest made; no journal
    // or temporary file stays; the same bytes as a run never interrupted.
    CliRun r = run_cli("batch " + q(in) + " -o " + q(out) + " -j 1 --scale 3 --json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const json report = json::parse(r.out);
    int skipped = 0;
    for (const json& f : report["files"]) skipped += f["status"] == "skipped";
    EXPECT_GE(skipped, 2);
    EXPECT_LT(skipped, 6);
    EXPECT_EQ(hidden_files(out), 0);
    r = run_cli("batch " + q(in) + " -o " + q(clean) + " -j 1 --scale 3", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    auto resumed = files_of(out), fresh = files_of(clean);
    resumed.erase("batch-report.json");
    fresh.erase("batch-report.json");
    EXPECT_EQ(resumed.size(), fresh.size());
    for (const auto& [name, bytes] : fresh) EXPECT_EQ(resumed[name], bytes) << name;
}

}  // namespace
