#include "skeleton/vectorize.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/bezier_fit.hpp"
#include "geometry/bezier_nearest.hpp"

namespace satinflow {
namespace {

Bezier fit_points(const std::vector<Vec2>& pts) {
    if (pts.size() < 3) return Bezier::line(pts.front(), pts.back());
    auto t = chord_parameters(pts);
    Bezier c = fit_cubic(pts, t);
    // One reparameterisation by nearest points improves curved fits.
    for (size_t i = 1; i + 1 < pts.size(); ++i) t[i] = std::max(t[i - 1], nearest_point(c, pts[i]).t);
    Bezier d = fit_cubic(pts, t);
    double ec = 0, ed = 0;
    for (auto& p : pts) {
        ec = std::max(ec, nearest_point(c, p).distance2);
        ed = std::max(ed, nearest_point(d, p).distance2);
    }
    return ed < ec ? d : c;
}

}  // namespace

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
            Bezier c = fit_points(pts);
            double dmax = -1;
            int at = -1;
            for (int i = 1; i + 1 < int(pts.size()); ++i) {
                double d = std::sqrt(nearest_point(c, pts[i]).distance2);
                if (d > dmax) { dmax = d; at = i; }
            }
            if (at > 0 && b - a >= 4) {
                const double r = radius.at(chain.pixels[(a + at) % n]);
                if (dmax > std::min(T, std::max(1.0, r))) {
                    stack.push_back({a + at, b});
                    stack.push_back({a, a + at});
                    continue;
                }
            }
            SkeletonCurve sc;
            sc.id = int(out.size());
            sc.chain = chain.id;
            sc.bezier = c;
            sc.first = a;
            for (int i = 0; i < int(pts.size()); ++i) {
                double t = i == 0 ? 0.0 : i + 1 == int(pts.size()) ? 1.0 : nearest_point(c, pts[i]).t;
                sc.t.push_back(t);
                sc.radius.push_back(radius.at(chain.pixels[(a + i) % n]));
            }
            out.push_back(std::move(sc));
        }
    }
    return out;
}

}  // namespace satinflow
