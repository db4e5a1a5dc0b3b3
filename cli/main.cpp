// The satinflow command-line program.
//
// Exit codes: 0 success; 1 internal failure; 2 bad input or options;
// 3 an output could not be written; 4 `check --strict` found errors.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "check/quality_json.hpp"
#include "io/atomic_file.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/skeleton_json.hpp"
#include "io/skeleton_svg.hpp"
#include "satinflow/check.hpp"
#include "satinflow/digitize.hpp"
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

void add_input_options(CLI::App* c, std::string& input, PipelineOptions& opt) {
    c->add_option("INPUT", input, "PNG or PNM image")->required();
    c->add_option("--T", opt.skeleton.T, "contour fit threshold in pixels")
        ->check(CLI::Range(0.1, 1000.0))->capture_default_str();
    c->add_option("--s", opt.skeleton.s, "pruning scale of Eq. 3.5")
        ->check(CLI::Range(0.0, 100.0))->capture_default_str();
    c->add_flag("--linear", opt.skeleton.linear, "straight boundary pieces instead of cubic");
    c->add_option("--scale", opt.scale, "working resolution relative to the input")
        ->check(CLI::Range(0.01, 64.0))->capture_default_str();
    c->add_option("--threads", opt.threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));
    c->add_flag("--invert", opt.foreground.invert, "swap shape and background");
    c->add_option("--threshold", opt.foreground.threshold,
                  "shape = luminance below this value in [0, 1] (default: automatic)")
        ->check(CLI::Range(0.0, 1.0));
    c->add_option("--max-pixels", opt.load.max_pixels, "largest accepted image (width x height)")
        ->capture_default_str();
}

void print_design_summary(const DigitizeResult& r, const QualityReport& q) {
    const Design& d = r.design;
    std::printf("%s: %d x %d px, working %d x %d px (scale %g, %g px/mm: %.1f x %.1f mm), %zu shape%s\n",
                d.source.c_str(), d.image_width, d.image_height, d.working_width, d.working_height, d.scale,
                d.px_per_mm, d.working_width / d.px_per_mm, d.working_height / d.px_per_mm, d.shapes.size(),
                d.shapes.size() == 1 ? "" : "s");
    for (const auto& s : d.shapes) {
        int branch = 0;
        for (const auto& n : s.nodes) branch += n.kind == NodeKind::branch && !n.curves.empty();
        std::printf("  shape %d: area %lld px, %d branch points, %zu segment boundaries, %zu regions, %zu direction lines%s\n",
                    s.index, (long long)s.area, branch, s.segment_boundaries.size(), s.regions.size(),
                    s.direction_lines.size(), s.skeleton_vanished ? " (no usable skeleton)" : "");
    }
    std::printf("%s", quality_to_text(q).c_str());
    std::printf("  time: skeleton %.2f ms, segmentation and direction lines %.2f ms (sums over shapes); wall %.2f ms\n",
                r.skeleton_ms, r.design_ms, r.skeleton.wall_ms + r.design_wall_ms);
}

int run_skeleton(const std::string& input, const PipelineOptions& opt, const std::string& out_dir, bool json) {
    SkeletonResult r = skeletonize_file(input, opt);
    const std::string stem = fs::path(input).stem().string();
    ensure_directory(out_dir);
    write_file_atomic(fs::path(out_dir) / (stem + ".skeleton.json"), skeleton_to_json(r).dump(1) + "\n");
    write_file_atomic(fs::path(out_dir) / (stem + ".skeleton.svg"), skeleton_to_svg(r));
    if (json) std::cout << skeleton_summary_json(r).dump(2) << "\n";
    else print_summary(r);
    return 0;
}

int run_digitize(const std::string& input, const DigitizeOptions& opt, const std::string& out_dir, bool json) {
    DigitizeResult r = digitize_file(input, opt);
    const QualityReport q = check_design(r.design);
    const std::string stem = fs::path(input).stem().string();
    ensure_directory(out_dir);
    write_design_file((fs::path(out_dir) / (stem + ".design.json")).string(), r.design);
    write_file_atomic(fs::path(out_dir) / (stem + ".design.svg"), design_to_svg(r.design));
    if (json) std::cout << quality_to_json(q).dump(2) << "\n";
    else print_design_summary(r, q);
    return 0;
}

int run_check(const std::string& path, const CheckOptions& opt, bool json, bool strict) {
    const Design d = read_design_file(path);
    const QualityReport q = check_design(d, opt);
    if (json) std::cout << quality_to_json(q).dump(2) << "\n";
    else std::printf("%s:\n%s", path.c_str(), quality_to_text(q).c_str());
    const bool bad = q.error3_crossings > 0 || q.error4_regions_without_lines > 0 || q.ends_off_boundary > 0;
    return strict && bad ? int(ExitCode::quality) : 0;
}

}  // namespace

int main(int argc, char** argv) {
    prepare_process(argv);
    CLI::App app{"satinflow: automatic satin-stitch embroidery digitizing"};
    app.set_version_flag("--version", std::string(SATINFLOW_VERSION));
    app.require_subcommand(1);
    app.footer(
        "Exit codes: 0 success, 1 internal failure, 2 bad input or options, 3 an output could not be "
        "written, 4 (check --strict) the design has crossings, regions without direction lines or ends "
        "off the boundary.");

    std::string input, out_dir = ".";
    bool json = false, strict = false;
    PipelineOptions sk_opt;
    auto* sk = app.add_subcommand("skeleton", "pruned, vectorized skeleton of every shape of an image");
    add_input_options(sk, input, sk_opt);
    sk->add_option("-o,--output", out_dir, "output folder (made if missing)");
    sk->add_flag("--json", json, "print the summary as JSON on standard output");

    DigitizeOptions dg_opt;
    std::string continuity = "global";
    auto* dg = app.add_subcommand("digitize", "segment boundaries, regions and direction lines of every shape");
    add_input_options(dg, input, dg_opt.pipeline);
    dg->add_option("-o,--output", out_dir, "output folder (made if missing)");
    dg->add_option("--px-per-mm", dg_opt.px_per_mm, "working pixels per millimetre")
        ->check(CLI::Range(0.01, 10000.0))->capture_default_str();
    dg->add_option("--continuity", continuity, "how merged curves are chosen at a branch point: global or tangent")
        ->check(CLI::IsMember({"global", "tangent"}))->capture_default_str();
    dg->add_option("--square-end-s", dg_opt.pipeline.skeleton.square_end_s,
                   "scale of the extra pruning of square ends (0: none)")
        ->check(CLI::Range(0.0, 100.0))->capture_default_str();
    dg->add_option("--long-curve", dg_opt.design.long_curve_px,
                   "length (px at scale 1) above which a skeleton curve gets more direction lines")
        ->check(CLI::Range(0.0, 1e6))->capture_default_str();
    dg->add_option("--long-cut-curve", dg_opt.design.long_cut_curve_px,
                   "the same for a curve cut by a segment boundary")
        ->check(CLI::Range(0.0, 1e6))->capture_default_str();
    dg->add_option("--joint-angle", dg_opt.design.joint_angle_deg,
                   "degrees between two skeleton curves above which their joint gets a direction line")
        ->check(CLI::Range(0.0, 180.0))->capture_default_str();
    dg->add_flag("--json", json, "print the quality check as JSON on standard output");

    CheckOptions ck_opt;
    std::string design_path;
    auto* ck = app.add_subcommand("check", "quality check of a design file (the thesis's error table)");
    ck->add_option("DESIGN", design_path, "design file written by digitize")->required();
    ck->add_flag("--lettering", ck_opt.lettering, "the design is text");
    ck->add_flag("--json", json, "print the result as JSON on standard output");
    ck->add_flag("--strict", strict, "exit with 4 when the design has errors 3 or 4 or ends off the boundary");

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
        if (sk->parsed()) return run_skeleton(input, sk_opt, out_dir, json);
        if (dg->parsed()) {
            dg_opt.design.continuity = continuity == "tangent" ? ContinuityRule::tangent : ContinuityRule::global;
            return run_digitize(input, dg_opt, out_dir, json);
        }
        return run_check(design_path, ck_opt, json, strict);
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
