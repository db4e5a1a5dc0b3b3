// satinflow_bench_design: how the intersection work of segmentation and
// direction lines grows with the number of boundary curves n (thesis 4.4.1
// names its O(n^2) closest-curve loop as a weakness).
//
// The input is a flower, a disk of radius 6k whose boundary waves k times
// around with petals of the same size at every k, so its boundary needs
// about n ~ k curves while a half-line meets the same kind of boundary. Each timed
// round does what the design does per line end, once per boundary curve: a
// half-line from the centre to the boundary (RayCaster::cast: feature
// transform steps, then the curves near the exit point) and a closest-curve
// query (CurveIndex). `linear_scan` does the same with the thesis's loops
// over all curves. Google Benchmark fits the growth (BigO, RMS lines).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "direction/ray_cast.hpp"
#include "geometry/curve_index.hpp"
#include "geometry/intersections.hpp"
#include "satinflow/skeleton.hpp"
#include "segment/skeleton_view.hpp"

using namespace satinflow;

namespace {

struct Flower {
    ShapeSkeleton shape;
    std::vector<Bezier> curves;
    Vec2 centre;
};

const Flower& flower(int k) {
    static std::vector<std::unique_ptr<Flower>> cache(1024);
    auto& slot = cache[k];
    if (slot) return *slot;
    const double r0 = 6.0 * k, amp = 12.0;  // petals of the same size at every k
    const int size = int(2 * (r0 + amp)) + 10;
    Mask m(size, size);
    const double c = size / 2.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double dx = x - c, dy = y - c;
            const double r = r0 + amp * std::sin(k * std::atan2(dy, dx));
            m.at(x, y) = dx * dx + dy * dy <= r * r;
        }
    slot = std::make_unique<Flower>();
    slot->shape = skeletonize_shape(std::move(m), {0, 0}, SkeletonOptions{}, 0);
    for (const auto& bc : slot->shape.boundary_curves) slot->curves.push_back(bc.bezier);
    slot->centre = {c, c};
    return *slot;
}

void bm_indexed(benchmark::State& state) {
    const Flower& f = flower(int(state.range(0)));
    const SkeletonView view(f.shape);
    const CurveIndex index(f.curves);
    const std::vector<SegmentBoundary> none;
    const RayCaster caster(view, index, none, 6.0);
    for (auto _ : state) {
        for (const Bezier& b : f.curves) {
            const Vec2 target = b.eval(0.5);
            benchmark::DoNotOptimize(caster.cast(f.centre, target - f.centre));
            benchmark::DoNotOptimize(index.nearest(target + (f.centre - target) * 0.01));
        }
    }
    state.SetComplexityN(int64_t(f.curves.size()));
    state.counters["curves"] = double(f.curves.size());
}

void bm_linear_scan(benchmark::State& state) {
    const Flower& f = flower(int(state.range(0)));
    for (auto _ : state) {
        for (const Bezier& b : f.curves) {
            const Vec2 target = b.eval(0.5);
            // The nearest crossing of the half-line with any curve.
            double best = 1e300;
            for (const Bezier& c : f.curves)
                for (const auto& h : line_curve_intersections(c, f.centre, target - f.centre))
                    if (h.s > 0 && h.s < best) best = h.s;
            benchmark::DoNotOptimize(best);
            benchmark::DoNotOptimize(nearest_curve_brute_force(f.curves, target + (f.centre - target) * 0.01));
        }
    }
    state.SetComplexityN(int64_t(f.curves.size()));
    state.counters["curves"] = double(f.curves.size());
}

}  // namespace

BENCHMARK(bm_indexed)->Name("intersections/indexed")->RangeMultiplier(2)->Range(8, 256)->Complexity(benchmark::oNLogN)->Unit(benchmark::kMicrosecond);
BENCHMARK(bm_linear_scan)->Name("intersections/linear_scan")->RangeMultiplier(2)->Range(8, 256)->Complexity(benchmark::oNSquared)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
