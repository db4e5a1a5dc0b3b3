// satinflow_stage_times: the full single-threaded skeleton of each input (what
// `satinflow skeleton --threads 1` computes, without writing files), timed
// over several repeats, with the peak memory of one run. One JSON line per
// input on standard output.
//
//   satinflow_stage_times [--repeat R] [--synthetic N]... [FILE]...
//   satinflow_stage_times --write-synthetic DIR [--synthetic N]...
//
// Every input is run in a fresh child process (this binary with --one), so
// that the peak memory of one input is not polluted by another: the child
// reads its peak resident set (VmHWM of /proc/self/status, falling back to
// getrusage's ru_maxrss) before loading and after one untimed run of
// skeletonize_file, and reports the difference. Then it runs R timed repeats
// and reports medians. The time of each stage is the sum over the shapes of
// one run (StageTimes); skeleton_ms is the whole skeletonize_image call
// (foreground, threshold, components and every per-shape step), that is the
// run minus the file's loading and decoding.
//
// --synthetic N runs the synthetic shape of synthetic.hpp at N x N, written
// as a PNG into a temporary folder and loaded like any other file.
// --write-synthetic DIR writes DIR/synthetic-N.png for the --synthetic sizes
// (default 512 1024 2048 4096) and exits: 8-bit grey, shape white on black.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "satinflow/error.hpp"
#include "satinflow/pipeline.hpp"
#include "mask_png.hpp"
#include "timing.hpp"
#include "synthetic.hpp"
#include "util/process_setup.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

using bench::median;

void usage(std::FILE* f) {
    std::fprintf(f,
                 "usage: satinflow_stage_times [--repeat R] [--synthetic N]... [FILE]...\n"
                 "       satinflow_stage_times --write-synthetic DIR [--synthetic N]...\n"
                 "Prints one JSON line per input: medians over R runs (default 5) of the\n"
                 "single-threaded skeleton and its stages, and the peak memory of one run.\n");
}

// A field of /proc/self/status in bytes (e.g. "VmHWM"), or -1.
int64_t proc_status_bytes(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const size_t n = std::strlen(key);
    while (std::getline(in, line)) {
        if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':') {
            long long kb = std::atoll(line.c_str() + n + 1);
            return int64_t(kb) * 1024;
        }
    }
    return -1;
}

// Peak resident set size of this process so far, in bytes.
int64_t peak_rss_bytes() {
    int64_t hwm = proc_status_bytes("VmHWM");
    if (hwm >= 0) return hwm;
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return int64_t(ru.ru_maxrss) * 1024;
}

void write_synthetic_png(const fs::path& path, int n) {
    bench::write_mask_png(path.string(), bench::synthetic_mask(n));
}

// --one: everything for one input, in this (fresh) process.
int run_one(const std::string& path, const std::string& label, int repeat) {
    PipelineOptions options;
    options.threads = 1;

    const int64_t baseline = peak_rss_bytes();
    const int64_t baseline_rss = proc_status_bytes("VmRSS");
    int64_t peak = 0;
    size_t shapes = 0, shape_pixels = 0, crop_pixels = 0;
    int width = 0, height = 0;
    {
        SkeletonResult r = skeletonize_file(path, options);  // untimed: memory and warm-up
        peak = peak_rss_bytes() - baseline;
        width = r.working_width;
        height = r.working_height;
        shapes = r.shapes.size();
        for (auto& s : r.shapes) {
            shape_pixels += s.area;
            crop_pixels += s.mask.data.size();
        }
    }

    std::map<std::string, std::vector<double>> t;
    for (int k = 0; k < repeat; ++k) {
        SkeletonResult r = skeletonize_file(path, options);
        StageTimes st;
        for (auto& s : r.shapes) st += s.times;
        t["load_ms"].push_back(r.load_ms);
        t["mask_ms"].push_back(r.mask_ms);
        t["components_ms"].push_back(r.components_ms);
        t["contour_ms"].push_back(st.contour_ms);
        t["feature_transform_ms"].push_back(st.feature_transform_ms);
        t["medial_axis_ms"].push_back(st.medial_axis_ms);
        t["thinning_ms"].push_back(st.thinning_ms);
        t["pruning_ms"].push_back(st.pruning_ms);
        t["vectorization_ms"].push_back(st.vectorization_ms);
        t["mapping_ms"].push_back(st.mapping_ms);
        t["stages_total_ms"].push_back(st.total_ms());
        t["skeleton_ms"].push_back(r.wall_ms - r.load_ms);
        t["wall_ms"].push_back(r.wall_ms);
    }

    const double pixels = double(width) * height;
    nlohmann::ordered_json j;
    j["input"] = label;
    j["path"] = path;
    j["width"] = width;
    j["height"] = height;
    j["pixels"] = int64_t(width) * height;
    j["shapes"] = shapes;
    j["shape_pixels"] = shape_pixels;
    j["crop_pixels"] = crop_pixels;
    j["repeats"] = repeat;
    j["feature_transform_ms"] = median(t["feature_transform_ms"]);
    j["skeleton_ms"] = median(t["skeleton_ms"]);
    for (const char* key : {"load_ms", "mask_ms", "components_ms", "contour_ms", "medial_axis_ms",
                            "thinning_ms", "pruning_ms", "vectorization_ms", "mapping_ms",
                            "stages_total_ms", "wall_ms"})
        j[key] = median(t[key]);
    j["skeleton_ns_per_pixel"] = pixels > 0 ? 1e6 * double(j["skeleton_ms"]) / pixels : 0.0;
    j["feature_transform_ns_per_pixel"] =
        pixels > 0 ? 1e6 * double(j["feature_transform_ms"]) / pixels : 0.0;
    j["peak_rss_bytes"] = peak;
    j["baseline_rss_bytes"] = baseline_rss;
    j["bytes_per_pixel"] = pixels > 0 ? double(peak) / pixels : 0.0;
    std::cout << j.dump() << std::endl;
    return 0;
}

std::string self_exe(const char* argv0) {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(argv0) : p.string();
}

// Runs this binary with --one for one input; returns its stdout, or throws.
std::string run_child(const std::string& exe, const std::string& path, const std::string& label,
                      int repeat) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::string rep = std::to_string(repeat);
    std::vector<std::string> args = {exe, "--one", path, "--label", label, "--repeat", rep};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (rc != 0) {
        close(fds[0]);
        throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
    }
    std::string out;
    char buf[4096];
    for (;;) {
        ssize_t n = read(fds[0], buf, sizeof buf);
        if (n > 0) out.append(buf, size_t(n));
        else if (n == 0 || errno != EINTR) break;
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("child failed (status " + std::to_string(status) + ")");
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

int parse_int(const std::string& flag, const char* value, int lo) {
    char* end = nullptr;
    long v = std::strtol(value, &end, 10);
    if (!*value || *end || v < lo || v > 1'000'000) throw InputError("bad value for " + flag + ": " + value);
    return int(v);
}

}  // namespace

int main(int argc, char** argv) {
    satinflow::prepare_process(argv);  // the same allocator settings as the satinflow program
    try {
        int repeat = 5;
        std::vector<int> synthetic;
        std::vector<std::string> files;
        std::string write_dir, one, label;
        for (int i = 1; i < argc; ++i) {
            std::string a = argv[i];
            auto value = [&]() -> const char* {
                if (i + 1 >= argc) throw InputError(a + " needs a value");
                return argv[++i];
            };
            if (a == "-h" || a == "--help") {
                usage(stdout);
                return 0;
            } else if (a == "--repeat") {
                repeat = parse_int(a, value(), 1);
            } else if (a == "--synthetic") {
                synthetic.push_back(parse_int(a, value(), 16));
            } else if (a == "--write-synthetic") {
                write_dir = value();
            } else if (a == "--one") {
                one = value();
            } else if (a == "--label") {
                label = value();
            } else if (!a.empty() && a[0] == '-') {
                std::fprintf(stderr, "satinflow_stage_times: unknown option %s\n", a.c_str());
                usage(stderr);
                return 2;
            } else {
                files.push_back(a);
            }
        }

        if (!one.empty()) return run_one(one, label.empty() ? one : label, repeat);

        if (!write_dir.empty()) {
            if (synthetic.empty()) synthetic = {512, 1024, 2048, 4096};
            fs::create_directories(write_dir);
            for (int n : synthetic) {
                fs::path p = fs::path(write_dir) / ("synthetic-" + std::to_string(n) + ".png");
                write_synthetic_png(p, n);
                std::cout << p.string() << "\n";
            }
            return 0;
        }

        if (files.empty() && synthetic.empty()) {
            usage(stderr);
            return 2;
        }

        // Inputs: (path, label).
        std::vector<std::pair<std::string, std::string>> inputs;
        for (auto& f : files) inputs.emplace_back(f, fs::path(f).stem().string());
        fs::path tmp;
        if (!synthetic.empty()) {
            std::string templ = (fs::temp_directory_path() / "satinflow_stage_times.XXXXXX").string();
            if (!mkdtemp(templ.data())) throw OutputError("cannot make a temporary folder");
            tmp = templ;
            for (int n : synthetic) {
                std::string name = "synthetic-" + std::to_string(n);
                fs::path p = tmp / (name + ".png");
                write_synthetic_png(p, n);
                inputs.emplace_back(p.string(), name);
            }
        }

        const std::string exe = self_exe(argv[0]);
        int failures = 0;
        for (auto& [path, name] : inputs) {
            try {
                std::cout << run_child(exe, path, name, repeat) << std::endl;
            } catch (const std::exception& e) {
                ++failures;
                nlohmann::ordered_json j;
                j["input"] = name;
                j["path"] = path;
                j["error"] = e.what();
                std::cout << j.dump() << std::endl;
            }
        }
        if (!tmp.empty()) {
            std::error_code ec;
            fs::remove_all(tmp, ec);
        }
        return failures ? 1 : 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "satinflow_stage_times: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "satinflow_stage_times: %s\n", e.what());
        return 1;
    }
}
