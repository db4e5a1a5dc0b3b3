#include "segment/continuity.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {
namespace {

// How much a full width mismatch weighs against a bend, in radians.
constexpr double kWidthWeight = 0.5;

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0 ? v / n : Vec2{0, 0};
}

double node_radius(const SkeletonView& view, int node) {
    double r = 0;
    for (const Pixel& p : view.shape().nodes[node].pixels) r = std::max(r, view.radius(p));
    return r;
}

}  // namespace

BranchDirection branch_direction(const SkeletonView& view, const BranchEnd& b, ContinuityRule rule) {
    const auto& s = view.shape();
    BranchDirection out;
    if (rule == ContinuityRule::tangent) {
        const Bezier& c = s.curves[b.curve].bezier;
        // The tangent line segment from the branch point to the nearest
        // control point that differs from it (Fig. 4.4).
        const Vec2 base = b.at_start ? c.p[0] : c.p[3];
        for (int k = 1; k <= 3; ++k) {
            const Vec2 d = (b.at_start ? c.p[k] : c.p[3 - k]) - base;
            if (norm2(d) > 1e-18) {
                out.direction = unit(d);
                break;
            }
        }
        out.width = view.radius(view.node_pixel(b));
        return out;
    }
    const std::vector<Pixel> px = view.pixels_from_node(b);
    const Vec2 centre = s.nodes[b.node].position;
    const double r = node_radius(view, b.node);
    // The stretch: from where the chain leaves the junction's maximal disk
    // to max(r, 4) pixels further.
    size_t i1 = px.size() - 1;
    for (size_t i = 0; i < px.size(); ++i)
        if (distance(px[i].vec(), centre) > r) {
            i1 = i;
            break;
        }
    const double stretch = std::max(r, 4.0);
    size_t i2 = px.size() - 1;
    for (size_t i = i1; i < px.size(); ++i)
        if (distance(px[i].vec(), px[i1].vec()) >= stretch) {
            i2 = i;
            break;
        }
    Vec2 d = px[i2].vec() - px[i1].vec();
    if (norm2(d) == 0) d = px[i2].vec() - centre;
    if (norm2(d) == 0) d = px.back().vec() - px.front().vec();
    out.direction = unit(d);
    double sum = 0;
    for (size_t i = i1; i <= i2; ++i) sum += view.radius(px[i]);
    out.width = sum / double(i2 - i1 + 1);
    return out;
}

std::pair<int, int> most_continuous_pair(const SkeletonView& view, int node, ContinuityRule rule) {
    const auto& br = view.branches(node);
    if (br.size() < 2) return {-1, -1};
    std::vector<BranchDirection> dir;
    for (const auto& b : br) dir.push_back(branch_direction(view, b, rule));
    std::pair<int, int> best{-1, -1};
    double best_score = 1e300;
    for (size_t i = 0; i < br.size(); ++i)
        for (size_t j = i + 1; j < br.size(); ++j) {
            // Continuing curves leave the node in opposite directions.
            const double bend = std::acos(std::clamp(-dot(dir[i].direction, dir[j].direction), -1.0, 1.0));
            double score = bend;
            if (rule == ContinuityRule::global) {
                const double wmax = std::max(dir[i].width, dir[j].width);
                if (wmax > 0) score += kWidthWeight * std::abs(dir[i].width - dir[j].width) / wmax;
            }
            if (score < best_score - 1e-12) {
                best_score = score;
                best = {int(i), int(j)};
            }
        }
    return best;
}

}  // namespace satinflow
