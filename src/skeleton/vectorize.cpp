#include "skeleton/vectorize.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/bezier_nearest.hpp"
#include "geometry/curve_fit.hpp"

namespace satinflow {

std::vector<SkeletonCurve> vectorize_chains(const std::vector<SkeletonChain>& chains,
                                            const RadiusField& radius, double T) {
    std::vector<SkeletonCurve> out;
    for (const auto& chain : chains) {
        const int n = int(chain.pixels.size());
        if (n < 2) continue;
        std::vector<Vec2> all(n);
        for (int i = 0; i < n; ++i) all[i] = chain.pixels[i].vec();
        // Spans [a, b] of chain indices, inclusive; a loop closes on its start.
        std::vector<std::pair<int, int>> stack;
        std::vector<Vec2> loop_pts = all;
        if (chain.loop()) {
            loop_pts.push_back(all[0]);
            int far = 0;
            for (int i = 1; i < n; ++i)
                if (norm2(all[i] - all[0]) > norm2(all[far] - all[0])) far = i;
            if (far == 0) far = n / 2;
            stack.push_back({far, n});
            stack.push_back({0, far});
        } else {
            stack.push_back({0, n - 1});
        }
        std::vector<Vec2> pts;
        while (!stack.empty()) {
            auto [a, b] = stack.back();
            stack.pop_back();
            pts.assign(loop_pts.begin() + a, loop_pts.begin() + b + 1);
            FittedCurve f = fit_points(pts, false, T);
            const Bezier& c = f.bezier;
            if (b - a >= 4) {
                // Eq. 3.6: the tolerance at a pixel is min(T, its radius).
                Violation v = worst_violation(f, pts, [&](size_t i) {
                    return std::min(T, std::max(1.0, radius.at(chain.pixels[(a + i) % n])));
                });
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
            // A pixel's t is its nearest-point parameter, kept nondecreasing
            // along the chain (pixel staircases can step back a little).
            for (int i = 0; i < int(pts.size()); ++i) {
                double t = i == 0 ? 0.0 : i + 1 == int(pts.size()) ? 1.0 : nearest_point_near(c, pts[i], f.t[i]).t;
                if (i > 0) t = std::max(t, sc.t.back());
                sc.t.push_back(t);
                sc.radius.push_back(radius.at(chain.pixels[(a + i) % n]));
            }
            out.push_back(std::move(sc));
        }
    }
    return out;
}

}  // namespace satinflow
