#include "skeleton/vectorize.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "geometry/bezier_nearest.hpp"
#include "geometry/curve_fit.hpp"

namespace satinflow {

std::vector<SkeletonCurve> vectorize_chains(const std::vector<SkeletonChain>& chains,
                                            const RadiusField& radius, double T) {
    std::vector<SkeletonCurve> out;
    std::vector<double> nearest;  // the nearest-point parameters of a curve's inner pixels
    // Buffers kept from chain to chain and fit to fit.
    std::vector<Vec2> loop_pts;
    std::vector<double> radii, tolerance;
    std::vector<std::pair<int, int>> stack;  // spans [a, b] of chain indices, inclusive; a loop closes on its start
    FittedCurve f;
    for (const auto& chain : chains) {
        const int n = int(chain.pixels.size());
        if (n < 2) continue;
        // A chain index of a span (at most n: a loop closes on its start).
        const auto wrap = [n](size_t k) { return k < size_t(n) ? k : k - size_t(n); };
        // The chain's points (for a loop, its first again at the end).
        loop_pts.resize(size_t(n));
        for (int i = 0; i < n; ++i) loop_pts[size_t(i)] = chain.pixels[size_t(i)].vec();
        // Every pixel's radius and Eq. 3.6 tolerance once, the squared
        // distances fetched some pixels ahead (the distance array is
        // crop-sized and cold by now; the chain wanders over it).
        radii.resize(size_t(n));
        tolerance.resize(size_t(n));
        constexpr int kAhead = 8;
        for (int i = 0; i < n; ++i) {
            if (i + kAhead < n) radius.prefetch(chain.pixels[size_t(i + kAhead)]);
            radii[size_t(i)] = radius.at(chain.pixels[size_t(i)]);
            tolerance[size_t(i)] = std::min(T, std::max(1.0, radii[size_t(i)]));
        }
        stack.clear();
        if (chain.loop()) {
            const int far = farthest_from_first(loop_pts);
            loop_pts.push_back(loop_pts[0]);
            stack.push_back({far, n});
            stack.push_back({0, far});
        } else {
            stack.push_back({0, n - 1});
        }
        while (!stack.empty()) {
            // Named, not a structured binding: the tolerance lambda below
            // captures them, which clang before 16 does not take.
            const int a = stack.back().first, b = stack.back().second;
            stack.pop_back();
            const std::span<const Vec2> pts(loop_pts.data() + a, size_t(b - a + 1));
            fit_points(pts, false, T, f, false);
            const Bezier& c = f.bezier;
            if (b - a >= 4) {
                // Eq. 3.6: the tolerance at a pixel is min(T, its radius)
                // (at least one pixel), never below min(T, 1).
                Violation v = worst_violation(
                    f, pts,
                    [&](size_t i) { return tolerance[wrap(size_t(a) + i)]; },
                    false, std::min(T, 1.0));
                if (v.index > 0) {
                    stack.push_back({a + v.index, b});
                    stack.push_back({a, a + v.index});
                    continue;
                }
            }
            SkeletonCurve sc;
            sc.id = int(out.size());
            sc.chain = chain.id;
            sc.bezier = c;
            sc.first = a;
            sc.t.reserve(pts.size());
            sc.radius.reserve(pts.size());
            // A pixel's t is its nearest-point parameter, kept nondecreasing
            // along the chain (pixel staircases can step back a little).
            const size_t inner = pts.size() >= 2 ? pts.size() - 2 : 0;
            nearest.resize(inner);
            if (inner > 0)
                nearest_parameters_near(c, pts.subspan(1, inner), std::span(f.t).subspan(1, inner), nearest);
            for (int i = 0; i < int(pts.size()); ++i) {
                double t = i == 0 ? 0.0 : i + 1 == int(pts.size()) ? 1.0 : nearest[size_t(i - 1)];
                if (i > 0) t = std::max(t, sc.t.back());
                sc.t.push_back(t);
                sc.radius.push_back(radii[wrap(size_t(a + i))]);
            }
            out.push_back(std::move(sc));
        }
    }
    return out;
}

}  // namespace satinflow
