// satinflow_design_times: how long segmentation and direction lines take
// next to the skeleton, and how long the whole of `digitize` takes on inputs
// of the thesis's four categories, against the thesis's Table 6.1.
//
//   satinflow_design_times [--repeat R] [--out DIR]
//
// Part 1, on the authors' letter B and every MPEG-7 silhouette of the shared
// data: per image the median over R runs (one thread) of the skeleton's
// stages and of the design step (segmentation and direction lines), and the
// design's share of the skeleton's time.
//
// Part 2, one input per category (bench/design_inputs.hpp; lettering is the
// letter B), written as PNG into DIR (default: a fresh temporary folder):
// the median over R runs of everything `satinflow digitize` does, from
// reading the PNG to writing the design file and its SVG, one thread, and
// the ratio to the lower end of the thesis's time for the category.
//
// Part 3: the synthetic shape of synthetic.hpp at 100 x 100 mm: sewing it and writing every
// machine file (DST, PES, JEF, EXP, CSV, in memory), median time and
// stitches per second.
//
// Part 4: a 20-letter word at 20 mm in Liberation Serif, from the text to
// the DST bytes, one thread.
//
// Prints one JSON object per line, then tables.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/quality_json.hpp"
#include "design_inputs.hpp"
#include "io/atomic_file.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/machine/machine_files.hpp"
#include "mask_png.hpp"
#include "timing.hpp"
#include "synthetic.hpp"
#include "satinflow/check.hpp"
#include "satinflow/design.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "satinflow/sew.hpp"
#include "satinflow/text.hpp"
#include "util/process_setup.hpp"

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

using bench::median;
using bench::ms_since;

fs::path shared_data() {
    if (const char* env = std::getenv("SATINFLOW_BENCH_DATA")) return env;
    return fs::path(SATINFLOW_SOURCE_DIR) / ".." / "shared" / "data";
}

DigitizeOptions one_thread() {
    DigitizeOptions o;
    o.pipeline.threads = 1;
    return o;
}

// Part 1: the design step's share of the skeleton's time.
nlohmann::json design_share(const fs::path& path, int repeat) {
    const DigitizeOptions o = one_thread();
    std::vector<double> skel, design;
    for (int r = 0; r < repeat; ++r) {
        const DigitizeResult res = digitize_file(path.string(), o);
        skel.push_back(res.skeleton_ms);
        design.push_back(res.design_ms);
    }
    nlohmann::json j;
    j["part"] = "design_share";
    j["input"] = path.stem().string();
    j["skeleton_ms"] = median(skel);
    j["design_ms"] = median(design);
    j["share"] = median(design) / median(skel);
    return j;
}

struct Category {
    std::string input;
    std::string thesis_category;
    double thesis_low_s, thesis_high_s;
    fs::path png;
};

// Part 2: the whole of `digitize`, file to files.
nlohmann::json whole_digitize(const Category& c, const fs::path& out_dir, int repeat) {
    const DigitizeOptions o = one_thread();
    std::vector<double> ms;
    QualityReport q;
    for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const DigitizeResult res = digitize_file(c.png.string(), o);
        q = check_design(res.design);
        const std::string stem = c.png.stem().string();
        write_design_file((out_dir / (stem + ".design.json")).string(), res.design);
        write_file_atomic(out_dir / (stem + ".design.svg"), design_to_svg(res.design));
        ms.push_back(ms_since(t0));
    }
    nlohmann::json j;
    j["part"] = "digitize";
    j["input"] = c.input;
    j["thesis_category"] = c.thesis_category;
    j["category"] = q.category;
    j["shapes"] = q.shapes;
    j["branch_points"] = q.branch_points;
    j["regions"] = q.regions;
    j["direction_lines"] = q.direction_lines;
    j["ms"] = median(ms);
    j["thesis_s"] = {c.thesis_low_s, c.thesis_high_s};
    j["speedup_vs_thesis_low"] = c.thesis_low_s * 1000 / median(ms);
    return j;
}

// Part 3: stitches and every machine-file writer for a 100 x 100 mm logo.
nlohmann::json stitches_and_writers(const fs::path& png, int repeat) {
    DigitizeOptions o = one_thread();
    o.width_mm = 100;
    const DigitizeResult res = digitize_file(png.string(), o);
    std::vector<double> ms;
    size_t stitches = 0, bytes = 0;
    for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const StitchPlan plan = sew_design(res.design);
        const std::string files[] = {dst_bytes(plan, "logo"), pes_bytes(plan, "logo"), jef_bytes(plan), exp_bytes(plan),
                                     stitch_csv(plan)};
        ms.push_back(ms_since(t0));
        stitches = 0;
        for (const auto& st : plan.stitches) stitches += st.command == StitchCommand::stitch;
        bytes = 0;
        for (const auto& f : files) bytes += f.size();
    }
    nlohmann::json j;
    j["part"] = "stitches";
    j["input"] = png.stem().string() + " at 100 mm wide";
    j["stitches"] = stitches;
    j["bytes"] = bytes;
    j["ms"] = median(ms);
    j["stitches_per_s"] = stitches / (median(ms) / 1000);
    return j;
}

// Part 4: a 20-letter word at 20 mm, from the text to the DST bytes.
// `threads`: 1, or 0 for all cores (the text command's default).
nlohmann::json word_to_dst(int repeat, int threads) {
    const std::string word = "Embroiderysatinflows";  // 20 letters
    std::vector<double> ms;
    size_t stitches = 0;
    for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        // As `satinflow text WORD --height-mm 20` does it.
        TextOptions to;
        to.font = "Liberation Serif";
        DigitizeOptions o = one_thread();
        o.pipeline.threads = threads;
        o.height_mm = 20;
        o.one_layer = true;
        size_lettering(to, o.height_mm, o.width_mm, text_px_per_mm);
        const RenderedText text = render_text(word, to);
        const DigitizeResult res = digitize_image(text.image, o);
        StitchOptions so;
        so.order = ShapeOrder::reading;
        const StitchPlan plan = sew_design(res.design, so);
        const std::string dst = dst_bytes(plan, "word");
        ms.push_back(ms_since(t0));
        stitches = 0;
        for (const auto& st : plan.stitches) stitches += st.command == StitchCommand::stitch;
    }
    nlohmann::json j;
    j["part"] = "word";
    j["threads"] = threads;
    j["input"] = word + " at 20 mm, Liberation Serif";
    j["stitches"] = stitches;
    j["ms"] = median(ms);
    return j;
}

}  // namespace

int main(int argc, char** argv) {
    prepare_process(argv);
    try {
        int repeat = 5;
        fs::path out_dir;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if ((a == "--repeat" || a == "--out") && i + 1 < argc) {
                if (a == "--repeat") repeat = std::max(1, std::atoi(argv[++i]));
                else out_dir = argv[++i];
            } else {
                std::fprintf(stderr, "usage: satinflow_design_times [--repeat R] [--out DIR]\n");
                return a == "-h" || a == "--help" ? 0 : 2;
            }
        }
        if (out_dir.empty()) {
            out_dir = fs::temp_directory_path() / ("satinflow_design_times." + std::to_string(::getpid()));
        }
        ensure_directory(out_dir);

        std::vector<nlohmann::json> rows;
        std::vector<fs::path> images;
        const fs::path data = shared_data();
        if (fs::exists(data / "asolis" / "B.png")) images.push_back(data / "asolis" / "B.png");
        if (fs::exists(data / "mpeg7")) {
            std::vector<fs::path> mpeg;
            for (const auto& e : fs::directory_iterator(data / "mpeg7"))
                if (e.path().extension() == ".png") mpeg.push_back(e.path());
            std::sort(mpeg.begin(), mpeg.end());
            images.insert(images.end(), mpeg.begin(), mpeg.end());
        }
        for (const auto& p : images) {
            rows.push_back(design_share(p, repeat));
            std::printf("%s\n", rows.back().dump().c_str());
        }

        fs::path letter = data / "asolis" / "B.png";
        if (!fs::exists(letter)) letter = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
        std::vector<Category> cats = {
            {"letter B", "lettering", 0.8, 1.0, letter},
            {"star", "special shapes", 2.0, 3.0, out_dir / "star.png"},
            {"4 motifs", "basic logos", 4.0, 6.0, out_dir / "few-shapes.png"},
            {"30 motifs", "complex logos", 6.5, 10.0, out_dir / "many-shapes.png"},
        };
        bench::write_mask_png(cats[1].png.string(), bench::star_input());
        bench::write_mask_png(cats[2].png.string(), bench::few_shapes_input());
        bench::write_mask_png(cats[3].png.string(), bench::many_shapes_input());
        for (const auto& c : cats) {
            rows.push_back(whole_digitize(c, out_dir, repeat));
            std::printf("%s\n", rows.back().dump().c_str());
        }

        // The benchmarks' synthetic shape (rings, bars, disks, a cross, a sine
        // wave) at 1000 x 1000 pixels, sewn 100 x 100 mm.
        const fs::path dense = out_dir / "synthetic-1000.png";
        bench::write_mask_png(dense.string(), bench::synthetic_mask(1000));
        rows.push_back(stitches_and_writers(dense, repeat));
        std::printf("%s\n", rows.back().dump().c_str());

        rows.push_back(word_to_dst(repeat, 1));
        rows.push_back(word_to_dst(repeat, 0));
        std::printf("%s\n", rows.back().dump().c_str());

        std::printf("\nSegmentation and direction lines next to the skeleton (one thread, median of %d):\n", repeat);
        std::printf("  %-16s %12s %10s %7s\n", "input", "skeleton ms", "design ms", "share");
        double worst = 0;
        for (const auto& r : rows) {
            if (r["part"] != "design_share") continue;
            worst = std::max(worst, r["share"].get<double>());
            std::printf("  %-16s %12.3f %10.3f %6.1f%%\n", r["input"].get<std::string>().c_str(),
                        r["skeleton_ms"].get<double>(), r["design_ms"].get<double>(), 100 * r["share"].get<double>());
        }
        std::printf("  largest share: %.1f%%\n", 100 * worst);
        std::printf("\nThe whole of digitize, PNG to design file and SVG (one thread, median of %d):\n", repeat);
        std::printf("  %-10s %-15s %-13s %6s %8s %9s %10s %9s\n", "input", "thesis class", "check class", "shapes",
                    "branch", "ms", "thesis s", "speedup");
        for (const auto& r : rows) {
            if (r["part"] != "digitize") continue;
            std::printf("  %-10s %-15s %-13s %6d %8d %9.2f %4.1f-%-5.1f %8.0fx\n", r["input"].get<std::string>().c_str(),
                        r["thesis_category"].get<std::string>().c_str(), r["category"].get<std::string>().c_str(),
                        r["shapes"].get<int>(), r["branch_points"].get<int>(), r["ms"].get<double>(),
                        r["thesis_s"][0].get<double>(), r["thesis_s"][1].get<double>(),
                        r["speedup_vs_thesis_low"].get<double>());
        }
        for (const auto& r : rows) {
            if (r["part"] != "stitches") continue;
            std::printf("\nStitches and all machine files (DST, PES, JEF, EXP, CSV) for %s (one thread, median of %d):\n"
                        "  %zu stitches, %zu bytes, %.2f ms, %.0f stitches/s\n",
                        r["input"].get<std::string>().c_str(), repeat, r["stitches"].get<size_t>(), r["bytes"].get<size_t>(),
                        r["ms"].get<double>(), r["stitches_per_s"].get<double>());
        }
        for (const auto& r : rows)
            if (r["part"] == "word")
                std::printf("\nA 20-letter word, text to DST bytes (%s, median of %d): %s, %zu stitches, %.2f ms\n",
                            r["threads"] == 1 ? "one thread" : "all cores", repeat,
                            r["input"].get<std::string>().c_str(), r["stitches"].get<size_t>(), r["ms"].get<double>());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "satinflow_design_times: %s\n", e.what());
        return 1;
    }
}
