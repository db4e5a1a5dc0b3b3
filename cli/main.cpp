// The satinflow command-line program.
//
// Exit codes: 0 success; 1 internal failure; 2 bad input or options;
// 3 an output could not be written; 4 `check --strict` found errors.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "batch.hpp"
#include "outputs.hpp"
#include "serve.hpp"
#include "check/quality_json.hpp"
#include "check/stitch_report.hpp"
#include "io/inkstitch_svg.hpp"
#include "io/machine/machine_files.hpp"
#include "preview/preview.hpp"
#include "satinflow/sew.hpp"
#include "satinflow/text.hpp"
#include "io/atomic_file.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/skeleton_json.hpp"
#include "io/skeleton_svg.hpp"
#include "satinflow/check.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "satinflow/pipeline.hpp"
#include "raster/image_size.hpp"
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

void add_input(CLI::App* c, std::string& input) {
    c->add_option("INPUT", input, "PNG or PNM image (digitize: also SVG)")->required();
}

void add_input_options(CLI::App* c, PipelineOptions& opt) {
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
    for (const auto& l : d.layers) {
        int shapes = 0;
        for (const auto& s : d.shapes) shapes += s.layer == l.id;
        std::printf("  layer %d: thread %s (%u, %u, %u)%s, %d shape%s\n", l.id, l.thread.name.c_str(), l.thread.r, l.thread.g,
                    l.thread.b, l.from_image ? "" : " (grey image: default thread)", shapes, shapes == 1 ? "" : "s");
    }
    if (d.specks.shapes || d.specks.holes)
        std::printf("  specks under %g mm2: %d dropped (%lld px), %d pinholes filled (%lld px)\n", d.min_area_mm2,
                    d.specks.shapes, (long long)d.specks.shape_pixels, d.specks.holes, (long long)d.specks.hole_pixels);
    std::printf("%s", quality_to_text(q).c_str());
    std::printf("  time: skeleton %.2f ms, segmentation and direction lines %.2f ms (sums over shapes); wall %.2f ms\n",
                r.skeleton_ms, r.design_ms, r.skeleton.wall_ms + r.design_wall_ms);
}

// "#RRGGBB" (or without the #) as a thread.
Thread parse_thread(const std::string& text) {
    const std::string hex = !text.empty() && text[0] == '#' ? text.substr(1) : text;
    if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
        throw InputError("--thread-color: \"" + text + "\" is not #RRGGBB");
    const unsigned long v = std::stoul(hex, nullptr, 16);
    Thread t{uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v), "#" + hex};
    for (auto& c : t.name) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (t.r == 20 && t.g == 60 && t.b == 160) t.name = "satinflow blue";
    return t;
}

int run_skeleton(const std::string& input, const PipelineOptions& opt, const std::string& out_dir, bool json) {
    SkeletonResult r = skeletonize_file(input, opt);
    const std::string stem = fs::path(input).stem().string();
    ensure_directory(out_dir);
    write_skeleton_data_file(fs::path(out_dir) / (stem + ".skeleton.json"), r);
    write_file_atomic(fs::path(out_dir) / (stem + ".skeleton.svg"), skeleton_to_svg(r));
    if (json) std::cout << skeleton_summary_json(r).dump(2) << "\n";
    else print_summary(r);
    return 0;
}

// Sews a digitized design, writes every output named `stem` and prints the
// summary, or the check as JSON.
int write_design(DigitizeResult r, const std::string& stem, const StitchOptions& so, const Outputs& outs,
                 const std::string& out_dir, bool json, const CheckOptions& check) {
    const WrittenDesign w = write_design_outputs(r, stem, so, outs, out_dir, check);
    if (json) std::cout << check_json(w).dump(2) << "\n";
    else {
        print_design_summary(r, w.quality);
        if (w.stitch_report) std::printf("%s", stitch_report_text(*w.stitch_report).c_str());
    }
    return 0;
}

int run_check(const std::string& path, const CheckOptions& opt, bool json, bool strict) {
    const Design d = read_design_file(path);
    const QualityReport q = check_design(d, opt);
    if (json) std::cout << check_json(d, q).dump(2) << "\n";
    else std::printf("%s:\n%s", path.c_str(), check_text(d, q).c_str());
    const bool bad = q.error3_crossings > 0 || q.error4_regions_without_lines > 0 || q.ends_off_boundary > 0;
    return strict && bad ? int(ExitCode::quality) : 0;
}

// `serve` is the program satinflow-serve, next to this one, started with the
// same arguments (cli/server_main/main.cpp); returns only when it cannot be.
int run_server_program(char** argv) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    const fs::path server = (ec ? fs::path(argv[0]).parent_path() : self.parent_path()) / "satinflow-serve";
    ::execv(server.c_str(), argv);
    std::fprintf(stderr, "satinflow: cannot start the server %s: %s\n", server.c_str(), std::strerror(errno));
    return int(ExitCode::internal);
}

}  // namespace

int main(int argc, char** argv) {
    prepare_process();
    CLI::App app{"satinflow: automatic satin-stitch embroidery digitizing"};
    app.set_version_flag("--version", std::string(SATINFLOW_VERSION));
    app.require_subcommand(1);
    app.footer(
        "Exit codes: 0 success, 1 internal failure, 2 bad input or options, 3 an output could not be "
        "written, 4 (check --strict) the design has crossings, regions without direction lines or ends "
        "off the boundary, 5 an input took longer than --max-seconds.");

    std::string input, out_dir = ".";
    bool json = false, strict = false;
    PipelineOptions sk_opt;
    auto* sk = app.add_subcommand("skeleton", "pruned, vectorized skeleton of every shape of an image");
    add_input(sk, input);
    add_input_options(sk, sk_opt);
    sk->add_option("-o,--output", out_dir, "output folder (made if missing)");
    sk->add_flag("--json", json, "print the summary as JSON on standard output");

    DigitizeOptions dg_opt;
    std::string continuity = "global";
    StitchOptions st_opt;
    Outputs outs;
    std::string formats = "dst,pes,jef,exp,csv", underlay = "auto", wide = "split", thread_colour = "#143ca0";
    // The options of a design: its size, stitches, outputs and the design
    // stage, shared by digitize and text.
    auto add_design_options = [&](CLI::App* dg) {
    dg->add_option("-o,--output", out_dir, "output folder (made if missing)");
    dg->add_option("--width-mm", dg_opt.width_mm, "width of the shapes' bounding box in mm (sets the size)")
        ->check(CLI::Range(1.0, 10000.0));
    dg->add_option("--height-mm", dg_opt.height_mm, "height of the shapes' bounding box in mm (sets the size)")
        ->check(CLI::Range(1.0, 10000.0));
    dg->add_option("--dpi", dg_opt.dpi, "resolution of the input in dots per inch (sets the size)")
        ->check(CLI::Range(1.0, 100000.0));
    dg->add_option("--px-per-mm", dg_opt.px_per_mm, "working pixels per millimetre, when no size is given")
        ->check(CLI::Range(0.01, 10000.0))->capture_default_str();
    dg->add_option("--colors", dg_opt.colors.colors, "thread colours: 0 finds them, N keeps the N most used")
        ->check(CLI::Range(0, 256))->capture_default_str();
    dg->add_option("--color-tolerance", dg_opt.colors.tolerance, "colours closer than this (Delta E) are one thread")
        ->check(CLI::Range(1.0, 100.0))->capture_default_str();
    dg->add_option("--min-area", dg_opt.colors.min_area_mm2, "specks and pinholes under this many mm2 are dropped")
        ->check(CLI::Range(0.0, 1e6))->capture_default_str();
    dg->add_option("--thread-color", thread_colour, "thread of a grey image or of text, #RRGGBB")
        ->capture_default_str();
    dg->add_option("--format", formats, "machine files to write, comma-separated: dst, pes, jef, exp, csv")
        ->capture_default_str();
    dg->add_flag("!--no-stitches", outs.sew, "only the design: no stitches, machine files or preview");
    dg->add_option("--zigzag-spacing", st_opt.zigzag_spacing_mm, "satin spacing in mm")
        ->check(CLI::Range(0.1, 5.0))->capture_default_str();
    dg->add_option("--pull-compensation", st_opt.pull_compensation_mm, "satin widening in mm")
        ->check(CLI::Range(0.0, 2.0))->capture_default_str();
    dg->add_option("--short-stitch-distance", st_opt.short_stitch_distance_mm, "mm; closer needle points on a side are pulled in")
        ->check(CLI::Range(0.0, 5.0))->capture_default_str();
    dg->add_option("--short-stitch-inset", st_opt.short_stitch_inset, "share of the width they are pulled in by")
        ->check(CLI::Range(0.0, 0.5))->capture_default_str();
    dg->add_option("--underlay", underlay, "auto, none, center, edge or edge-zigzag")
        ->check(CLI::IsMember({"auto", "none", "center", "edge", "edge-zigzag"}))->capture_default_str();
    dg->add_option("--max-satin-width", st_opt.max_satin_width_mm, "mm; wider regions are split or filled")
        ->check(CLI::Range(1.0, 50.0))->capture_default_str();
    dg->add_option("--wide", wide, "what wider regions get: split (split satin) or fill (tatami)")
        ->check(CLI::IsMember({"split", "fill"}))->capture_default_str();
    dg->add_option("--preview-px-per-mm", outs.preview.px_per_mm, "resolution of the preview PNG")
        ->check(CLI::Range(0.5, 100.0))->capture_default_str();
    dg->add_flag("--preview-jumps", outs.preview.show_jumps, "draw jumps in the preview");
    dg->add_flag("--preview-needle-points", outs.preview.show_needle_points, "draw needle points in the preview");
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
    dg->add_option("--max-seconds", dg_opt.pipeline.limit_s,
                   "time limit for one input, seconds (0: none); checked between stages and shapes")
        ->check(CLI::Range(0.0, 1e6))->capture_default_str();
    };
    auto* dg = app.add_subcommand("digitize", "segment boundaries, regions, direction lines, stitches and machine files of every shape");
    add_input(dg, input);
    add_input_options(dg, dg_opt.pipeline);
    add_design_options(dg);

    TextOptions tx_opt;
    std::string text, name = "text";
    auto* tx = app.add_subcommand("text", "lettering: text in a font, digitized and sewn");
    tx->add_option("TEXT", text, "the text (UTF-8; \\n in the shell's $'...' for a new line)")->required();
    tx->add_option("--font", tx_opt.font, "a font file, or an installed family (fontconfig)")->capture_default_str();
    tx->add_option("--name", name, "the outputs' file name")->capture_default_str();
    tx->add_option("--threads", dg_opt.pipeline.threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));
    add_design_options(tx);

    BatchOptions bt_opt;
    auto* bt = app.add_subcommand("batch", "many images digitized into one folder, a few at a time, with a report");
    bt->add_option("IN", bt_opt.inputs, "images, and folders of images (.png .pnm .pbm .pgm .ppm .svg)")->required();
    add_input_options(bt, dg_opt.pipeline);
    add_design_options(bt);
    bt->get_option("--output")->required();
    bt->get_option("--json")->description("print the report as JSON on standard output instead of the table");
    bt->add_option("-j,--jobs", bt_opt.jobs, "threads in all: that many files at once, each on one thread (default: all cores)")->check(CLI::Range(1, 1024));
    bt->add_flag("--force", bt_opt.force, "redo the files that are up to date");

    CheckOptions ck_opt;
    std::string design_path;
    auto* ck = app.add_subcommand("check", "quality check of a design file (the thesis's error table)");
    ck->add_option("DESIGN", design_path, "design file written by digitize")->required();
    ck->add_flag("--lettering", ck_opt.lettering, "the design is text");
    ck->add_flag("--json", json, "print the result as JSON on standard output");
    ck->add_flag("--strict", strict, "exit with 4 when the design has errors 3 or 4 or ends off the boundary");

    server::ServerOptions sv_opt;
    auto* sv = add_serve_command(app, sv_opt);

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

    // A second start with huge pages pays for itself on large images and in
    // the runs that last (process_setup.hpp).
    const auto large = [](const std::string& path, double scale) {
        const auto size = declared_image_size_of_file(path);
        return size && double(size->width) * double(size->height) * scale * scale >= double(huge_page_pixels);
    };
    if (bt->parsed() || (sk->parsed() && large(input, sk_opt.scale)) ||
        (dg->parsed() && large(input, dg_opt.pipeline.scale)))
        restart_with_huge_pages(argv);
    if (sv->parsed()) return run_server_program(argv);

    try {
        if (sk->parsed()) return run_skeleton(input, sk_opt, out_dir, json);
        if (dg->parsed() || tx->parsed() || bt->parsed()) {
            dg_opt.design.continuity = continuity == "tangent" ? ContinuityRule::tangent : ContinuityRule::global;
            st_opt.underlay = underlay == "none"         ? UnderlayChoice::none
                              : underlay == "center"     ? UnderlayChoice::center_walk
                              : underlay == "edge"       ? UnderlayChoice::edge_walk
                              : underlay == "edge-zigzag" ? UnderlayChoice::edge_zigzag
                                                          : UnderlayChoice::automatic;
            st_opt.wide = wide == "fill" ? WideRegion::tatami_fill : WideRegion::split_satin;
            dg_opt.thread = parse_thread(thread_colour);
            outs.preview.threads = dg_opt.pipeline.threads;
            outs.formats.clear();
            std::stringstream ss(formats);
            for (std::string f; std::getline(ss, f, ',');) {
                if (f.empty()) continue;
                if (f != "dst" && f != "pes" && f != "jef" && f != "exp" && f != "csv")
                    throw InputError("--format: unknown format \"" + f + "\" (dst, pes, jef, exp, csv)");
                outs.formats.push_back(f);
            }
            if (bt->parsed()) {
                bt_opt.out_dir = out_dir;
                bt_opt.json = json;
                bt_opt.digitize = dg_opt;
                bt_opt.stitch = st_opt;
                bt_opt.outputs = outs;
                bt_opt.fingerprint =
                    options_fingerprint(*bt, {"output", "jobs", "force", "json", "threads", "max-seconds"});
                return run_batch(bt_opt);
            }
            start_time_limit(dg_opt.pipeline);
            if (dg->parsed()) return write_design(digitize_file(input, dg_opt), fs::path(input).stem().string(), st_opt, outs, out_dir, json, {});
            // Lettering: 10 mm tall unless a size is given (--dpi: as rendered),
            // at text_px_per_mm unless --px-per-mm.
            if (dg_opt.dpi <= 0)
                size_lettering(tx_opt, dg_opt.height_mm, dg_opt.width_mm,
                               tx->get_option("--px-per-mm")->count() ? dg_opt.px_per_mm : text_px_per_mm);
            const RenderedText rendered = render_text(text, tx_opt);
            for (char32_t c : rendered.missing)
                std::fprintf(stderr, "satinflow: warning: %s has no glyph for U+%04X; it is left out\n",
                             fs::path(rendered.font_file).filename().string().c_str(), unsigned(c));
            dg_opt.one_layer = true;
            st_opt.order = ShapeOrder::reading;
            DigitizeResult r = digitize_image(rendered.image, dg_opt);
            r.design.source = "text in " + fs::path(rendered.font_file).filename().string();
            CheckOptions lettering;
            lettering.lettering = true;
            return write_design(std::move(r), name, st_opt, outs, out_dir, json, lettering);
        }
        return run_check(design_path, ck_opt, json, strict);
    } catch (const InputError& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        return int(ExitCode::bad_input);
    } catch (const OutputError& e) {
        std::fprintf(stderr, "satinflow: %s\n", e.what());
        return int(ExitCode::io_failure);
    } catch (const TimeLimitError& e) {
        std::fprintf(stderr, "satinflow: %s (--max-seconds)\n", e.what());
        return int(ExitCode::time_limit);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "satinflow: out of memory\n");
        return int(ExitCode::internal);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "satinflow: internal error: %s\n", e.what());
        return int(ExitCode::internal);
    }
}
