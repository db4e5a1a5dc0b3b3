// `satinflow batch`: the inputs expanded and named, a bounded pool of workers
// taking the next file from a shared counter, results kept by input index
// (so the report never depends on timing), a progress bar on a terminal, and
// the report: a table or JSON on standard output and DIR/batch-report.json.
// While it runs, every finished file is appended to a journal in DIR, so a
// batch that was killed resumes where it stopped.
#include "batch.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <new>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "satinflow/error.hpp"
#include "util/parallel.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace satinflow {

bool is_batch_image_name(const std::string& file_name) {
    std::string ext = fs::path(file_name).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".png" || ext == ".pnm" || ext == ".pbm" || ext == ".pgm" || ext == ".ppm" || ext == ".svg";
}

std::vector<BatchInput> batch_inputs(const std::vector<std::string>& inputs, const std::string& out_dir) {
    std::vector<BatchInput> out;
    for (const std::string& in : inputs) {
        std::error_code ec;
        if (!fs::is_directory(in, ec)) {
            out.push_back({in, {}, {}});
            continue;
        }
        // A folder that is also the output folder holds the pictures of an
        // earlier run; they are not inputs.
        std::error_code eq;
        const bool is_out_dir = fs::equivalent(in, out_dir.empty() ? "." : out_dir, eq) && !eq;
        std::vector<std::string> names;
        fs::directory_iterator it(in, ec);
        for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
            std::error_code fe;
            if (!it->is_regular_file(fe)) continue;
            const std::string name = it->path().filename().string();
            if (!is_batch_image_name(name)) continue;
            if (is_out_dir && (name.ends_with(".preview.png") || name.ends_with(".design.svg") ||
                               name.ends_with(".inkstitch.svg")))
                continue;
            names.push_back(name);
        }
        if (ec) {
            out.push_back({in, {}, "cannot read folder " + in + ": " + ec.message()});
            continue;
        }
        std::sort(names.begin(), names.end());
        for (const auto& n : names) out.push_back({(fs::path(in) / n).string(), {}, {}});
    }
    std::set<std::string> used;
    for (auto& b : out) {
        if (!b.error.empty()) continue;
        std::string stem = fs::path(b.path).stem().string();
        if (stem.empty()) stem = "input";
        std::string s = stem;
        for (int k = 2; used.count(s); ++k) s = stem + "-" + std::to_string(k);
        used.insert(s);
        b.stem = s;
    }
    return out;
}

std::string options_fingerprint(const CLI::App& app, const std::vector<std::string>& ignore) {
    std::string fp = std::string("satinflow ") + SATINFLOW_VERSION;
    for (const CLI::Option* opt : app.get_options()) {
        if (opt->get_positional() || opt == app.get_help_ptr() || opt == app.get_help_all_ptr()) continue;
        const std::string& name = opt->get_single_name();
        if (std::find(ignore.begin(), ignore.end(), name) != ignore.end()) continue;
        std::string value;
        if (opt->count() > 0) {
            for (const auto& v : opt->reduced_results()) value += (value.empty() ? "" : ",") + v;
        } else {
            value = opt->get_default_str();
        }
        fp += "; " + name + "=" + value;
    }
    return fp;
}

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return std::round(ms * 1000) / 1000;
}

struct FileResult {
    std::string status;  // "ok", "skipped", "failed"
    std::string error;
    int code = 0;  // exit code of a failure
    long long shapes = 0, regions = 0, stitches = 0;
    long long color_changes = -1;  // -1: not known (not sewn)
    json quality = json::object();
    double ms = 0;
};

// The entries of the previous report that may be skipped: status ok or
// skipped, under the same options fingerprint, with their figures.
class PreviousReport {
public:
    PreviousReport() = default;
    // The report at `path`, then the journal at `journal` (a batch that
    // did not finish): its first line the options fingerprint, then one
    // file's entry a line; a line cut short by a kill is left out.
    PreviousReport(const fs::path& path, const fs::path& journal, const std::string& fingerprint) {
        std::ifstream in(path, std::ios::binary);
        if (in) {
            std::stringstream ss;
            ss << in.rdbuf();
            const json doc = json::parse(ss.str(), nullptr, false);
            if (doc.is_object() && doc.contains("options") && doc["options"] == fingerprint && doc.contains("files") &&
                doc["files"].is_array())
                for (const json& e : doc["files"]) add(e);
        }
        std::ifstream lines(journal, std::ios::binary);
        std::string line;
        if (!std::getline(lines, line) || json::parse(line, nullptr, false) != json(fingerprint)) return;
        while (std::getline(lines, line)) add(json::parse(line, nullptr, false));
    }

    const json* find(const BatchInput& in) const {
        auto it = entries_.find({in.path, in.stem});
        return it == entries_.end() ? nullptr : &it->second;
    }

private:
    void add(const json& e) {
        {
            if (!e.is_object()) return;
            auto str = [&](const char* k) { return e.contains(k) && e[k].is_string(); };
            auto count = [&](const char* k) { return e.contains(k) && e[k].is_number_integer(); };
            if (!str("input") || !str("outputs") || !str("status") || !count("shapes") || !count("regions") ||
                !count("stitches") || !e.contains("quality") || !e["quality"].is_object())
                return;
            const std::string status = e["status"];
            if (status != "ok" && status != "skipped") return;
            entries_[{e["input"].get<std::string>(), e["outputs"].get<std::string>()}] = e;
        }
    }

    std::map<std::pair<std::string, std::string>, json> entries_;
};

// Every output exists and is newer than the input.
bool outputs_newer(const BatchInput& in, const Outputs& outs, const std::string& out_dir) {
    std::error_code ec;
    const auto input_time = fs::last_write_time(in.path, ec);
    if (ec) return false;
    for (const auto& name : output_names(in.stem, outs)) {
        const auto t = fs::last_write_time(fs::path(out_dir) / name, ec);
        if (ec || !(t > input_time)) return false;
    }
    return true;
}

// The progress bar on a terminal's standard error: "[####....] 42/100
// name", redrawn in place; error lines are written above it.
class Progress {
public:
    Progress(bool on, size_t total) : on_(on), total_(total) {
        std::lock_guard lock(mutex_);
        draw();
    }

    void finished(const std::string& name) {
        std::lock_guard lock(mutex_);
        ++done_;
        name_ = name;
        draw();
    }

    void error_line(const std::string& line) {
        std::lock_guard lock(mutex_);
        erase();
        std::fprintf(stderr, "%s\n", line.c_str());
        draw();
    }

    void clear() {
        std::lock_guard lock(mutex_);
        erase();
        on_ = false;
    }

private:
    void draw() {
        if (!on_) return;
        constexpr size_t bar = 20, max_name = 40;
        const size_t filled = total_ ? done_ * bar / total_ : bar;
        std::string name = name_;
        if (name.size() > max_name) {
            size_t cut = max_name - 3;
            while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
            name = name.substr(0, cut) + "...";
        }
        std::string line = "[" + std::string(filled, '#') + std::string(bar - filled, '.') + "] " +
                           std::to_string(done_) + "/" + std::to_string(total_) + (name.empty() ? "" : " " + name);
        const size_t width = line.size();
        if (width < width_) line += std::string(width_ - width, ' ');
        std::fprintf(stderr, "\r%s", line.c_str());
        std::fflush(stderr);
        width_ = std::max(width_, width);
    }

    void erase() {
        if (!on_ || width_ == 0) return;
        std::fprintf(stderr, "\r%s\r", std::string(width_, ' ').c_str());
        std::fflush(stderr);
        width_ = 0;
    }

    std::mutex mutex_;
    bool on_;
    size_t total_, done_ = 0, width_ = 0;
    std::string name_;
};

// The journal of a running batch: the options fingerprint, then each
// finished file's entry, one line each, appended with one write so a kill
// cuts at most the last line. Removed once the report is written.
class Journal {
public:
    // Starts afresh: what an earlier run finished has been read by
    // PreviousReport, and is written again as those files are skipped.
    Journal(const fs::path& path, const std::string& fingerprint) : path_(path) {
        out_.open(path, std::ios::binary | std::ios::trunc);
        if (out_) append(json(fingerprint).dump());
    }

    void finished(const json& entry) { append(entry.dump(-1, ' ', false, json::error_handler_t::replace)); }

    void remove() {
        out_.close();
        std::error_code ec;
        fs::remove(path_, ec);
    }

private:
    void append(const std::string& line) {
        std::lock_guard lock(mutex_);
        if (!out_) return;  // a batch without a journal only loses its resumption
        const std::string text = line + "\n";
        out_.write(text.data(), std::streamsize(text.size()));
        out_.flush();
    }

    fs::path path_;
    std::ofstream out_;
    std::mutex mutex_;
};

FileResult failure(int code, std::string message) {
    FileResult r;
    r.status = "failed";
    r.code = code;
    r.error = std::move(message);
    return r;
}

FileResult run_one(const BatchInput& in, const BatchOptions& o, const DigitizeOptions& dopt,
                   const PreviousReport& previous) {
    try {
        if (!in.error.empty()) throw InputError(in.error);
        FileResult r;
        if (const json* e = o.force ? nullptr : previous.find(in); e && outputs_newer(in, o.outputs, o.out_dir)) {
            r.status = "skipped";
            r.shapes = (*e)["shapes"];
            r.regions = (*e)["regions"];
            r.stitches = (*e)["stitches"];
            r.quality = (*e)["quality"];
            if (r.quality.contains("color_changes") && r.quality["color_changes"].is_number_integer())
                r.color_changes = r.quality["color_changes"];
            return r;
        }
        DigitizeOptions timed = dopt;
        start_time_limit(timed.pipeline);
        DigitizeResult d = digitize_file(in.path, timed);
        const WrittenDesign w = write_design_outputs(d, in.stem, o.stitch, o.outputs, o.out_dir, {});
        r.status = "ok";
        r.shapes = w.shapes;
        r.regions = w.regions;
        r.quality = check_json(w);
        if (w.stitch_report) {
            r.stitches = w.stitch_report->stitches;
            r.color_changes = w.stitch_report->color_changes;
        }
        return r;
    } catch (const InputError& e) {
        return failure(int(ExitCode::bad_input), e.what());
    } catch (const OutputError& e) {
        return failure(int(ExitCode::io_failure), e.what());
    } catch (const TimeLimitError& e) {
        return failure(int(ExitCode::time_limit), std::string(e.what()) + " (--max-seconds)");
    } catch (const std::bad_alloc&) {
        return failure(int(ExitCode::internal), "out of memory");
    } catch (const std::exception& e) {
        return failure(int(ExitCode::internal), std::string("internal error: ") + e.what());
    } catch (...) {
        return failure(int(ExitCode::internal), "internal error");
    }
}

json file_json(const BatchInput& in, const FileResult& r) {
    json j{{"input", in.path}, {"outputs", in.stem}, {"status", r.status}};
    if (r.status == "failed") {
        j["error"] = r.error;
        j["exit_code"] = r.code;
    } else {
        j["shapes"] = r.shapes;
        j["regions"] = r.regions;
        j["stitches"] = r.stitches;
        j["quality"] = r.quality;
    }
    j["ms"] = r.ms;
    return j;
}

void print_table(const std::vector<BatchInput>& inputs, const std::vector<FileResult>& results, const json& totals) {
    size_t w = 5;
    for (const auto& in : inputs) w = std::max(w, in.path.size());
    const int name_w = int(w);
    std::printf("%-*s  %-7s  %6s  %7s  %8s  %14s  %10s\n", name_w, "input", "status", "shapes", "regions", "stitches",
                "colour changes", "ms");
    auto num = [](long long v) { return v < 0 ? std::string("-") : std::to_string(v); };
    for (size_t i = 0; i < inputs.size(); ++i) {
        const FileResult& r = results[i];
        const bool failed = r.status == "failed";
        std::printf("%-*s  %-7s  %6s  %7s  %8s  %14s  %10.1f\n", name_w, inputs[i].path.c_str(), r.status.c_str(),
                    failed ? "-" : num(r.shapes).c_str(), failed ? "-" : num(r.regions).c_str(),
                    failed ? "-" : num(r.stitches).c_str(), failed ? "-" : num(r.color_changes).c_str(), r.ms);
    }
    std::printf("%-*s  %-7s  %6lld  %7lld  %8lld  %14lld  %10.1f\n", name_w, "total", "",
                totals["shapes"].get<long long>(), totals["regions"].get<long long>(),
                totals["stitches"].get<long long>(), totals["color_changes"].get<long long>(),
                totals["ms"].get<double>());
    std::printf("%lld file%s: %lld ok, %lld skipped, %lld failed; wall %.1f ms\n", totals["files"].get<long long>(),
                totals["files"] == 1 ? "" : "s", totals["ok"].get<long long>(), totals["skipped"].get<long long>(),
                totals["failed"].get<long long>(), totals["wall_ms"].get<double>());
}

}  // namespace

int run_batch(const BatchOptions& o) {
    const auto start = Clock::now();
    const std::vector<BatchInput> inputs = batch_inputs(o.inputs, o.out_dir);
    if (inputs.empty()) {
        std::fprintf(stderr, "satinflow: no input files (a folder gives its .png, .pnm, .pbm, .pgm, .ppm and .svg files)\n");
        return int(ExitCode::bad_input);
    }
    try {
        ensure_directory(o.out_dir);
    } catch (const OutputError& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        return int(ExitCode::io_failure);
    }
    const fs::path report_path = fs::path(o.out_dir) / batch_report_name;
    const fs::path journal_path = fs::path(o.out_dir) / batch_journal_name;
    // Temporary files of a batch that was killed mid-write.
    remove_stale_temp_files(o.out_dir);
    const PreviousReport previous =
        o.force ? PreviousReport() : PreviousReport(report_path, journal_path, o.fingerprint);
    Journal journal(journal_path, o.fingerprint);

    const int cores = std::max(1, int(std::thread::hardware_concurrency()));
    // -j is the number of threads in all: that many files at once, each on
    // one thread; a single file (or fewer files than threads) shares them.
    const int threads = o.jobs > 0 ? o.jobs : cores;
    const int workers = int(std::clamp<size_t>(size_t(threads), 1, inputs.size()));
    DigitizeOptions dopt = o.digitize;
    if (workers > 1 || dopt.pipeline.threads == 0) dopt.pipeline.threads = std::max(1, threads / workers);

    std::vector<FileResult> results(inputs.size());
    Progress progress(::isatty(STDERR_FILENO) == 1, inputs.size());
    parallel_for(inputs.size(), workers, [&](size_t i) {
        const auto t0 = Clock::now();
        FileResult r = run_one(inputs[i], o, dopt, previous);
        r.ms = ms_since(t0);
        if (r.status == "failed") progress.error_line("satinflow: " + inputs[i].path + ": " + r.error);
        else journal.finished(file_json(inputs[i], r));
        results[i] = std::move(r);
        progress.finished(fs::path(inputs[i].path).filename().string());
    });
    progress.clear();

    json files = json::array();
    long long ok = 0, skipped = 0, failed = 0, shapes = 0, regions = 0, stitches = 0, color_changes = 0;
    double ms = 0;
    int code = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
        const FileResult& r = results[i];
        files.push_back(file_json(inputs[i], r));
        ms += r.ms;
        if (r.status == "failed") {
            ++failed;
            if (code == 0) code = r.code;
            continue;
        }
        ++(r.status == "ok" ? ok : skipped);
        shapes += r.shapes;
        regions += r.regions;
        stitches += r.stitches;
        color_changes += std::max(0LL, r.color_changes);
    }
    const json totals{{"files", (long long)inputs.size()}, {"ok", ok}, {"skipped", skipped}, {"failed", failed},
                      {"shapes", shapes}, {"regions", regions}, {"stitches", stitches},
                      {"color_changes", color_changes}, {"ms", std::round(ms * 1000) / 1000},
                      {"wall_ms", ms_since(start)}};
    const json report{{"format", "satinflow-batch-report"}, {"version", 1}, {"options", o.fingerprint},
                      {"files", std::move(files)}, {"totals", totals}};
    const std::string text = report.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
    try {
        write_file_atomic(report_path, text);
        journal.remove();
    } catch (const OutputError& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        if (code == 0) code = int(ExitCode::io_failure);
    }
    if (o.json) {
        std::cout << text << std::flush;
    } else {
        print_table(inputs, results, totals);
        std::fflush(stdout);
    }
    return code;
}

}  // namespace satinflow
