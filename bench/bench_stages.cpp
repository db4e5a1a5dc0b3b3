// satinflow_bench: Google Benchmark timings of the per-shape skeleton stages,
// single-threaded, on the authors' letter B, every MPEG-7 silhouette of the
// shared data and the synthetic shape of synthetic.hpp at 512^2 .. 4096^2.
//
// Benchmarks are named STAGE/INPUT, STAGE one of
//   contour             trace_contours + fit_closed_contour of every contour
//   feature_transform   feature_transform of the crop, with squared distances
//   medial_axis         integer_medial_axis
//   thinning            thin_skeleton
//   pruning             prune_branches (on a fresh copy of the thin skeleton)
// and, for the rest of what StageTimes counts as pruning,
//   skeleton_graph      build_skeleton_graph of the pruned skeleton
//   topology_counts     count_components8 + count_holes4 of the pruned skeleton
//   reconstruction_error  reconstruction_error of the pruned skeleton
// then
//   vectorize           vectorize_chains of the skeleton graph's chains
//   skeletonize_shape   the whole per-shape pipeline
// and the skeleton command's two files, written from every shape's skeleton
// (made outside the timed region) into memory:
//   skeleton_svg        skeleton_to_svg
//   data_file           skeleton_data_file
// Each one runs its stage over every shape crop of the input; the inputs of a
// stage are made by the stages before it, outside the timed region. Items per
// second are working-image pixels per second; the counter time_per_px is the
// time per working-image pixel (the console shows it with an SI prefix, e.g.
// 9.7ns; JSON output holds it in seconds). Times are wall-clock.
//
// Inputs are found under SATINFLOW_SOURCE_DIR/../shared/data, or under the
// folder named by the environment variable SATINFLOW_BENCH_DATA.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contour/fit.hpp"
#include "contour/trace.hpp"
#include "io/skeleton_json.hpp"
#include "io/skeleton_svg.hpp"
#include "raster/components.hpp"
#include "raster/foreground.hpp"
#include "raster/image_io.hpp"
#include "satinflow/skeleton.hpp"
#include "skeleton/feature_transform.hpp"
#include "skeleton/medial_axis.hpp"
#include "skeleton/pruning.hpp"
#include "skeleton/reconstruction.hpp"
#include "skeleton/skeleton_graph.hpp"
#include "skeleton/thinning.hpp"
#include "skeleton/vectorize.hpp"
#include "synthetic.hpp"

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

const SkeletonOptions kOptions{};

// The squared-distance raster the stages share (the pipeline finds them from
// the feature points instead; the stages take either).
using Distance2 = std::vector<int32_t>;

struct Input {
    std::string name;
    std::function<Mask()> load;  // the working mask, as the pipeline makes it
};

// How far the stage inputs of one shape have been computed.
enum Level { kCrops = 0, kContours, kFeature, kMedialAxis, kThin, kPruned };

// One shape crop with the products of the stages, as skeletonize_shape makes them.
struct Shape {
    Mask crop;
    Pixel origin;
    std::vector<int32_t> curve_of;
    std::vector<int32_t> feature;
    int holes = 0;
    Distance2 d2;
    Mask medial_axis;
    Mask thin;
    Mask pruned;
    std::vector<SkeletonChain> chains;  // of the pruned skeleton, working-image pixels
};

struct Prepared {
    size_t input = size_t(-1);
    int level = -1;
    int64_t pixels = 0;  // working-image pixels
    int width = 0, height = 0;
    std::vector<Shape> shapes;
    std::optional<SkeletonResult> result;  // every shape's skeleton, made when first asked for
};

Pixel shift(Pixel p, Pixel o) { return {p.x + o.x, p.y + o.y}; }

std::vector<Vec2> contour_loop(const TracedContour& traced, Pixel origin) {
    std::vector<Vec2> loop(traced.pixels.size());
    for (size_t i = 0; i < loop.size(); ++i) loop[i] = shift(traced.pixels[i], origin).vec();
    return loop;
}

// Stage 1 as in shape_skeleton.cpp: the boundary-curve ID of every traced
// boundary pixel.
void compute_contours(Shape& s) {
    const size_t npix = s.crop.data.size();
    s.curve_of.assign(npix, -1);
    const ContourFitOptions fit_options{kOptions.T, kOptions.linear};
    int base = 0;
    auto contours = trace_contours(s.crop);
    s.holes = int(contours.size()) - 1;
    for (auto& traced : contours) {
        ContourFit fit = fit_closed_contour(contour_loop(traced, s.origin), fit_options);
        for (size_t i = 0; i < traced.pixels.size(); ++i) {
            const size_t k = size_t(traced.pixels[i].y) * s.crop.width + traced.pixels[i].x;
            s.curve_of[k] = base + fit.piece_of[i];
        }
        base += int(fit.pieces.size());
    }
}

// Stage 2 as in shape_skeleton.cpp: feature pixels and squared distances.
void compute_feature(Shape& s) { s.feature = feature_transform(s.crop, &s.d2); }

void compute_pruned_chains(Shape& s) {
    s.pruned = s.thin;
    prune_branches(s.pruned, s.d2, kOptions.s);
    SkeletonGraph g = build_skeleton_graph(s.pruned);
    for (auto& c : g.chains)
        for (auto& p : c.pixels) p = shift(p, s.origin);
    s.chains = std::move(g.chains);
}

class Cache {
public:
    explicit Cache(std::vector<Input> inputs) : inputs_(std::move(inputs)) {}
    const std::vector<Input>& inputs() const { return inputs_; }

    // The stage inputs of input `i` up to `level`; holds one input at a time.
    Prepared& get(size_t i, int level) {
        if (prepared_.input != i) {
            prepared_ = Prepared{};
            Mask mask = inputs_[i].load();
            prepared_.input = i;
            prepared_.pixels = int64_t(mask.width) * mask.height;
            prepared_.width = mask.width;
            prepared_.height = mask.height;
            for (auto& c : split_shapes(mask, 2)) {
                Shape s;
                s.crop = std::move(c.mask);
                s.origin = c.origin;
                prepared_.shapes.push_back(std::move(s));
            }
            prepared_.level = kCrops;
        }
        for (auto& s : prepared_.shapes) {
            if (prepared_.level < kContours && level >= kContours) compute_contours(s);
            if (prepared_.level < kFeature && level >= kFeature) compute_feature(s);
            if (prepared_.level < kMedialAxis && level >= kMedialAxis)
                s.medial_axis = integer_medial_axis(s.crop, s.feature, s.curve_of);
            if (prepared_.level < kThin && level >= kThin)
                s.thin = thin_skeleton(s.crop, s.medial_axis, s.d2, s.holes);
            if (prepared_.level < kPruned && level >= kPruned) compute_pruned_chains(s);
        }
        prepared_.level = std::max(prepared_.level, level);
        return prepared_;
    }

private:
    std::vector<Input> inputs_;
    Prepared prepared_;
};

Cache* g_cache = nullptr;

void set_rates(benchmark::State& state, const Prepared& p) {
    state.SetItemsProcessed(state.iterations() * p.pixels);
    state.counters["time_per_px"] = benchmark::Counter(
        double(p.pixels), benchmark::Counter::kIsIterationInvariantRate |
                                     benchmark::Counter::kInvert);
    state.counters["px"] = double(p.pixels);
    state.counters["shapes"] = double(p.shapes.size());
}

void bm_contour(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kCrops);
    const ContourFitOptions fit_options{kOptions.T, kOptions.linear};
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            for (auto& traced : trace_contours(s.crop)) {
                ContourFit fit = fit_closed_contour(contour_loop(traced, s.origin), fit_options);
                benchmark::DoNotOptimize(fit.pieces.data());
            }
        }
    }
    set_rates(state, p);
}

void bm_feature_transform(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kCrops);
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            Distance2 d2;
            auto f = feature_transform(s.crop, &d2);
            benchmark::DoNotOptimize(f.data());
            benchmark::DoNotOptimize(d2.data());
        }
    }
    set_rates(state, p);
}

void bm_medial_axis(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kFeature);
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            Mask ima = integer_medial_axis(s.crop, s.feature, s.curve_of);
            benchmark::DoNotOptimize(ima.data.data());
        }
    }
    set_rates(state, p);
}

void bm_thinning(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kMedialAxis);
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            Mask thin = thin_skeleton(s.crop, s.medial_axis, s.d2, s.holes);
            benchmark::DoNotOptimize(thin.data.data());
        }
    }
    set_rates(state, p);
}

void bm_pruning(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kThin);
    std::vector<Mask> work(p.shapes.size());
    for (auto _ : state) {
        state.PauseTiming();
        for (size_t k = 0; k < p.shapes.size(); ++k) work[k] = p.shapes[k].thin;
        state.ResumeTiming();
        for (size_t k = 0; k < p.shapes.size(); ++k) {
            PruneStats st = prune_branches(work[k], p.shapes[k].d2, kOptions.s);
            benchmark::DoNotOptimize(st);
        }
    }
    set_rates(state, p);
}

void bm_skeleton_graph(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kPruned);
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            SkeletonGraph g = build_skeleton_graph(s.pruned);
            benchmark::DoNotOptimize(g.chains.data());
        }
    }
    set_rates(state, p);
}

void bm_topology_counts(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kPruned);
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            int c = count_components8(s.pruned) + count_holes4(s.pruned);
            benchmark::DoNotOptimize(c);
        }
    }
    set_rates(state, p);
}

void bm_reconstruction_error(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kPruned);
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            double e = reconstruction_error(s.crop, s.pruned, s.d2);
            benchmark::DoNotOptimize(e);
        }
    }
    set_rates(state, p);
}

void bm_vectorize(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kPruned);
    const double T = kOptions.vector_T > 0 ? kOptions.vector_T : kOptions.T;
    for (auto _ : state) {
        for (auto& s : p.shapes) {
            RadiusField radius{s.d2, s.origin, s.crop.width};
            auto curves = vectorize_chains(s.chains, radius, T);
            benchmark::DoNotOptimize(curves.data());
        }
    }
    set_rates(state, p);
}

void bm_skeletonize_shape(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kCrops);
    for (auto _ : state) {
        for (size_t k = 0; k < p.shapes.size(); ++k) {
            ShapeSkeleton sk = skeletonize_shape(p.shapes[k].crop, p.shapes[k].origin, kOptions, int(k));
            benchmark::DoNotOptimize(sk.curves.data());
        }
    }
    set_rates(state, p);
}

// The input's skeleton result, as skeletonize_image gives it (less the
// source and times), made once.
const SkeletonResult& whole_result(Prepared& p) {
    if (!p.result) {
        SkeletonResult r;
        r.source = "bench";
        r.image_width = r.working_width = p.width;
        r.image_height = r.working_height = p.height;
        for (size_t k = 0; k < p.shapes.size(); ++k)
            r.shapes.push_back(skeletonize_shape(p.shapes[k].crop, p.shapes[k].origin, kOptions, int(k)));
        p.result = std::move(r);
    }
    return *p.result;
}

// One of the skeleton command's files (skeleton_to_svg, skeleton_data_file)
// written into memory.
template <std::string (*Write)(const SkeletonResult&)>
void bm_output_file(benchmark::State& state, size_t input) {
    Prepared& p = g_cache->get(input, kCrops);
    const SkeletonResult& r = whole_result(p);
    for (auto _ : state) {
        std::string text = Write(r);
        benchmark::DoNotOptimize(text.data());
    }
    set_rates(state, p);
}

Mask load_mask(const std::string& path) {
    Image image = load_image(path, LoadOptions{});
    return threshold_weight(foreground_weight(image, ForegroundOptions{}));
}

std::vector<Input> find_inputs() {
    fs::path data = fs::path(SATINFLOW_SOURCE_DIR) / ".." / "shared" / "data";
    if (const char* env = std::getenv("SATINFLOW_BENCH_DATA")) data = env;
    std::vector<Input> inputs;
    const fs::path b = data / "asolis" / "B.png";
    if (fs::exists(b))
        inputs.push_back({"B", [b] { return load_mask(b.string()); }});
    else
        std::fprintf(stderr, "satinflow_bench: %s not found, skipped\n", b.string().c_str());
    std::vector<fs::path> mpeg7;
    if (fs::is_directory(data / "mpeg7"))
        for (auto& e : fs::directory_iterator(data / "mpeg7"))
            if (e.path().extension() == ".png") mpeg7.push_back(e.path());
    std::sort(mpeg7.begin(), mpeg7.end());
    if (mpeg7.empty())
        std::fprintf(stderr, "satinflow_bench: no %s/*.png, skipped\n", (data / "mpeg7").string().c_str());
    for (auto& f : mpeg7)
        inputs.push_back({"mpeg7/" + f.stem().string(), [f] { return load_mask(f.string()); }});
    for (int n : {512, 1024, 2048, 4096})
        inputs.push_back({"synthetic-" + std::to_string(n), [n] { return bench::synthetic_mask(n); }});
    return inputs;
}

}  // namespace

int main(int argc, char** argv) {
    Cache cache(find_inputs());
    g_cache = &cache;
    using Fn = void (*)(benchmark::State&, size_t);
    const std::pair<const char*, Fn> stages[] = {
        {"contour", bm_contour},
        {"feature_transform", bm_feature_transform},
        {"medial_axis", bm_medial_axis},
        {"thinning", bm_thinning},
        {"pruning", bm_pruning},
        {"skeleton_graph", bm_skeleton_graph},
        {"topology_counts", bm_topology_counts},
        {"reconstruction_error", bm_reconstruction_error},
        {"vectorize", bm_vectorize},
        {"skeletonize_shape", bm_skeletonize_shape},
        {"skeleton_svg", bm_output_file<skeleton_to_svg>},
        {"data_file", bm_output_file<skeleton_data_file>},
    };
    // Grouped by input so that the cache prepares each input once.
    for (size_t i = 0; i < cache.inputs().size(); ++i)
        for (auto& [stage, fn] : stages)
            benchmark::RegisterBenchmark((std::string(stage) + "/" + cache.inputs()[i].name).c_str(),
                                         fn, i)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
