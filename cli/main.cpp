// The satinflow command-line program.
//
// Exit codes: 0 success; 1 internal failure; 2 bad input or options;
// 3 an output could not be written.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/skeleton_json.hpp"
#include "io/skeleton_svg.hpp"
#include "satinflow/error.hpp"
#include "satinflow/pipeline.hpp"
#include "util/process_setup.hpp"

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

void print_summary(const SkeletonResult& r) {
    StageTimes sum;
    for (auto& s : r.shapes) sum += s.times;
    std::printf("%s: %d x %d px, working %d x %d px (scale %g), %zu shape%s\n", r.source.c_str(),
                r.image_width, r.image_height, r.working_width, r.working_height, r.scale,
                r.shapes.size(), r.shapes.size() == 1 ? "" : "s");
    for (auto& s : r.shapes) {
        std::printf(
            "  shape %d: area %zu px, %d hole%s, %zu boundary curves, %zu skeleton curves, "
            "%d end / %d branch points, %d component%s, %d cycle%s, reconstruction error %.2f%%%s\n",
            s.index, s.area, s.holes, s.holes == 1 ? "" : "s", s.boundary_curves.size(),
            s.curves.size(), s.end_points, s.branch_points, s.components,
            s.components == 1 ? "" : "s", s.cycles, s.cycles == 1 ? "" : "s",
            100.0 * s.reconstruction_error, s.skeleton_vanished ? " (skeleton vanished)" : "");
    }
    std::printf(
        "  time: load %.2f ms, mask %.2f ms, shapes %.2f ms; per stage (sum over shapes): contour "
        "%.2f, feature transform %.2f, medial axis %.2f, thinning %.2f, pruning %.2f, "
        "vectorization %.2f, mapping %.2f ms; wall %.2f ms\n",
        r.load_ms, r.mask_ms, r.components_ms, sum.contour_ms, sum.feature_transform_ms,
        sum.medial_axis_ms, sum.thinning_ms, sum.pruning_ms, sum.vectorization_ms, sum.mapping_ms,
        r.wall_ms);
}

}  // namespace

int main(int argc, char** argv) {
    prepare_process(argv);
    CLI::App app{"satinflow: automatic satin-stitch embroidery digitizing"};
    app.set_version_flag("--version", std::string(SATINFLOW_VERSION));
    app.require_subcommand(1);
    app.footer("Exit codes: 0 success, 1 internal failure, 2 bad input or options, 3 an output could not be written.");

    PipelineOptions opt;
    std::string input, out_dir = ".";
    bool json = false;
    auto* sk = app.add_subcommand("skeleton", "pruned, vectorized skeleton of every shape of an image");
    sk->add_option("INPUT", input, "PNG or PNM image")->required();
    sk->add_option("-o,--output", out_dir, "output folder (made if missing)");
    sk->add_option("--T", opt.skeleton.T, "contour fit threshold in pixels")
        ->check(CLI::Range(0.1, 1000.0))->capture_default_str();
    sk->add_option("--s", opt.skeleton.s, "pruning scale of Eq. 3.5")
        ->check(CLI::Range(0.0, 100.0))->capture_default_str();
    sk->add_flag("--linear", opt.skeleton.linear, "straight boundary pieces instead of cubic");
    sk->add_option("--scale", opt.scale, "working resolution relative to the input")
        ->check(CLI::Range(0.01, 64.0))->capture_default_str();
    sk->add_option("--threads", opt.threads, "worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    sk->add_flag("--invert", opt.foreground.invert, "swap shape and background");
    sk->add_option("--threshold", opt.foreground.threshold,
                   "shape = luminance below this value in [0, 1] (default: automatic)")
        ->check(CLI::Range(0.0, 1.0));
    sk->add_option("--max-pixels", opt.load.max_pixels, "largest accepted image (width x height)")
        ->capture_default_str();
    sk->add_flag("--json", json, "print the summary as JSON on standard output");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "satinflow: %s (see --help)\n", e.what());
        return int(ExitCode::bad_input);
    }

    try {
        SkeletonResult r = skeletonize_file(input, opt);
        const std::string stem = fs::path(input).stem().string();
        ensure_directory(out_dir);
        write_file_atomic(fs::path(out_dir) / (stem + ".skeleton.json"), skeleton_to_json(r).dump(1) + "\n");
        write_file_atomic(fs::path(out_dir) / (stem + ".skeleton.svg"), skeleton_to_svg(r));
        if (json) std::cout << skeleton_summary_json(r).dump(2) << "\n";
        else print_summary(r);
        return 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        return int(ExitCode::bad_input);
    } catch (const OutputError& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        return int(ExitCode::io_failure);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "satinflow: out of memory\n");
        return int(ExitCode::internal);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "satinflow: internal error: %s\n", e.what());
        return int(ExitCode::internal);
    }
}
