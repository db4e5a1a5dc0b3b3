#include "segment/skeleton_view.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {

SkeletonView::SkeletonView(const ShapeSkeleton& s)
    : s_(s), chain_curves_(s.chains.size()), branches_(s.nodes.size()),
      curve_from_(s.curves.size(), -1), curve_to_(s.curves.size(), -1) {
    for (const auto& c : s.curves) chain_curves_[c.chain].push_back(c.id);
    for (auto& list : chain_curves_)
        std::stable_sort(list.begin(), list.end(),
                         [&](int a, int b) { return s.curves[a].first < s.curves[b].first; });
    for (const auto& ch : s.chains) {
        const auto& list = chain_curves_[ch.id];
        if (ch.loop() || list.empty()) continue;
        curve_from_[list.front()] = ch.from;
        curve_to_[list.back()] = ch.to;
        branches_[ch.from].push_back({ch.from, ch.id, list.front(), true, ch.to});
        branches_[ch.to].push_back({ch.to, ch.id, list.back(), false, ch.from});
    }
}

bool SkeletonView::in_crop(Pixel p) const {
    const int x = p.x - s_.origin.x, y = p.y - s_.origin.y;
    return x >= 0 && y >= 0 && x < s_.mask.width && y < s_.mask.height;
}

bool SkeletonView::inside(Pixel p) const {
    return in_crop(p) && s_.mask.at(p.x - s_.origin.x, p.y - s_.origin.y);
}

Pixel SkeletonView::feature_point(Pixel p) const {
    if (!in_crop(p)) return p;
    const int f = s_.feature[s_.local_index(p)];
    return f < 0 ? p : s_.global_pixel(f);
}

double SkeletonView::radius(Pixel p) const { return distance(p.vec(), feature_point(p).vec()); }

Pixel SkeletonView::node_pixel(const BranchEnd& b) const {
    const auto& px = s_.chains[b.chain].pixels;
    return b.at_start ? px.front() : px.back();
}

std::vector<Pixel> SkeletonView::pixels_from_node(const BranchEnd& b) const {
    std::vector<Pixel> px = s_.chains[b.chain].pixels;
    if (!b.at_start) std::reverse(px.begin(), px.end());
    return px;
}

double arc_length(const Bezier& c) {
    // 4-point Gauss-Legendre on each of 8 equal pieces.
    static constexpr double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                    0.8611363115940526};
    static constexpr double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                    0.3478548451374538};
    double len = 0;
    constexpr int kPieces = 8;
    for (int k = 0; k < kPieces; ++k) {
        const double a = double(k) / kPieces, h = 0.5 / kPieces;
        for (int i = 0; i < 4; ++i) len += w[i] * h * norm(c.derivative(a + h * (1 + x[i])));
    }
    return len;
}

}  // namespace satinflow
