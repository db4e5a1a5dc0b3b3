// Bounding-volume tree over Bezier control-polygon boxes, built top down by
// median splits, and a depth-first nearest-curve search that visits the nearer
// child first and prunes boxes farther than the best curve so far.
#include "geometry/curve_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace satinflow {
namespace {

constexpr int kLeafSize = 4;

// The control-polygon box grown by a little more than the rounding error of
// Bezier::eval, so that its distance never exceeds the distance computed for
// any evaluated curve point and pruning cannot change the answer.
Box padded_hull_box(const Bezier& c) {
    Box b = c.hull_box();
    const double extent = std::fmax(std::fmax(std::fabs(b.lo.x), std::fabs(b.hi.x)),
                                    std::fmax(std::fabs(b.lo.y), std::fabs(b.hi.y)));
    const double pad = 1e-12 * (1.0 + extent);
    b.lo -= Vec2{pad, pad};
    b.hi += Vec2{pad, pad};
    return b;
}

Vec2 centre(const Box& b) { return (b.lo + b.hi) * 0.5; }

// (distance2, index) lexicographic order, the tie rule of both searches.
bool better(double d2, int index, double best_d2, int best_index) {
    return d2 < best_d2 || (d2 == best_d2 && index < best_index);
}

}  // namespace

CurveIndex::CurveIndex(std::vector<Bezier> curves) : curves_(std::move(curves)) {
    const int n = int(curves_.size());
    boxes_.reserve(curves_.size());
    for (const Bezier& c : curves_) boxes_.push_back(padded_hull_box(c));
    order_.resize(curves_.size());
    std::iota(order_.begin(), order_.end(), 0);
    if (n > 0) {
        nodes_.reserve(std::size_t(n));  // splits leave >= 2 curves a leaf: < n nodes
        build(0, n);
    }
}

int CurveIndex::build(int begin, int end) {
    const int id = int(nodes_.size());
    nodes_.push_back(Node{});
    Box box, centres;
    for (int i = begin; i < end; ++i) {
        box.add(boxes_[order_[i]]);
        centres.add(centre(boxes_[order_[i]]));
    }
    nodes_[id].box = box;
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    if (end - begin <= kLeafSize) return id;

    // Median split along the axis where the box centres spread the most.
    const bool along_x = centres.hi.x - centres.lo.x >= centres.hi.y - centres.lo.y;
    auto key = [&](int i) {
        const Vec2 m = centre(boxes_[i]);
        return along_x ? m.x : m.y;
    };
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int a, int b) {
                         const double ka = key(a), kb = key(b);
                         return ka < kb || (ka == kb && a < b);
                     });
    const int left = build(begin, mid);
    const int right = build(mid, end);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
}

CurveHit CurveIndex::nearest(Vec2 q) const {
    CurveHit best;
    if (nodes_.empty()) return best;
    double best_d2 = std::numeric_limits<double>::infinity();

    // Pending nodes with their box distances. The tree is balanced, so its
    // depth is below 32 and each level leaves at most one sibling pending.
    struct Pending {
        double d2;
        int node;
    };
    std::array<Pending, 64> stack;
    int size = 0;
    stack[size++] = {nodes_[0].box.distance2(q), 0};
    while (size > 0) {
        const Pending top = stack[--size];
        if (top.d2 > best_d2) continue;
        const Node& node = nodes_[top.node];
        if (node.left < 0) {
            for (int i = node.begin; i < node.end; ++i) {
                const int index = order_[i];
                if (boxes_[index].distance2(q) > best_d2) continue;
                const NearestPoint np = nearest_point(curves_[index], q);
                if (better(np.distance2, index, best_d2, best.curve)) {
                    best_d2 = np.distance2;
                    best.curve = index;
                    best.nearest = np;
                }
            }
            continue;
        }
        Pending near{nodes_[node.left].box.distance2(q), node.left};
        Pending far{nodes_[node.right].box.distance2(q), node.right};
        if (far.d2 < near.d2) std::swap(near, far);
        if (far.d2 <= best_d2) stack[size++] = far;
        if (near.d2 <= best_d2) stack[size++] = near;
    }
    return best;
}

std::vector<int> CurveIndex::near(Vec2 q, double radius) const {
    std::vector<int> out;
    if (nodes_.empty()) return out;
    const double r2 = radius * radius;
    std::array<int, 64> stack;
    int size = 0;
    stack[size++] = 0;
    while (size > 0) {
        const Node& node = nodes_[stack[--size]];
        if (node.box.distance2(q) > r2) continue;
        if (node.left < 0) {
            for (int i = node.begin; i < node.end; ++i)
                if (boxes_[order_[i]].distance2(q) <= r2) out.push_back(order_[i]);
            continue;
        }
        stack[size++] = node.right;
        stack[size++] = node.left;
    }
    std::sort(out.begin(), out.end());
    return out;
}

CurveHit nearest_curve_brute_force(const std::vector<Bezier>& curves, Vec2 q) {
    CurveHit best;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < int(curves.size()); ++i) {
        const NearestPoint np = nearest_point(curves[i], q);
        if (better(np.distance2, i, best_d2, best.curve)) {
            best_d2 = np.distance2;
            best.curve = i;
            best.nearest = np;
        }
    }
    return best;
}

}  // namespace satinflow
