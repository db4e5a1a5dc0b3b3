#include "segment/segment_boundaries.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/crossings.hpp"
#include "geometry/intersections.hpp"
#include "segment/continuity.hpp"

namespace satinflow {
namespace {

// Chain pixels next to the branch point whose feature points join the
// candidates.
constexpr size_t kBranchPixels = 3;
// A junction of this many branches or more (a star's centre) is cut on
// every branch, like a cluster of branch points.
constexpr size_t kCutAllDegree = 5;

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0 ? v / n : Vec2{0, 0};
}

struct Request {
    int node;
    int branch;  // index into view.branches(node)
    int cluster;
};

// getSL (Figs. 4.6-4.7): two feature points around the branch point, one on
// each side of the unmerged curve's tangent line and ahead of the branch
// point along it. Returns false when one side has no candidate.
bool choose_points(const BranchEnd& b, const SkeletonView& view, const std::vector<Vec2>& pts,
                   Vec2& p, Vec2& q) {
    const Bezier& c = view.shape().curves[b.curve].bezier;
    const Vec2 bp = view.node_pixel(b).vec();
    Vec2 ctrl = b.at_start ? c.p[1] : c.p[2];
    if (norm2(ctrl - bp) < 1e-12) ctrl = b.at_start ? c.p[2] : c.p[1];
    if (norm2(ctrl - bp) < 1e-12) ctrl = b.at_start ? c.p[3] : c.p[0];
    const Vec2 tl = unit(ctrl - bp);
    if (norm2(tl) == 0) return false;
    struct Candidate {
        Vec2 pos;
        double value, dist, dot;
    };
    std::vector<Candidate> cand;
    for (const Vec2& ft : pts) {
        const Vec2 v = ft - bp;
        if (norm2(v) == 0) continue;
        cand.push_back({ft, cross(tl, v), distance(ctrl, ft), dot(tl, unit(v))});
    }
    int best_pos = -1, best_neg = -1;
    auto pick = [&](bool ahead_only, bool by_distance) {
        for (int i = 0; i < int(cand.size()); ++i) {
            const Candidate& k = cand[i];
            if (ahead_only && k.dot <= 0) continue;
            if (k.value == 0) continue;
            int& best = k.value > 0 ? best_pos : best_neg;
            const bool better = best < 0 || (by_distance ? k.dist < cand[best].dist : k.dot > cand[best].dot);
            if (better) best = i;
        }
    };
    if (cand.size() <= 3) {
        pick(false, false);  // the largest dot products, one per side
    } else {
        pick(true, true);  // ahead of the branch point: nearest to CtrlP per side
        if (best_pos < 0 || best_neg < 0) pick(false, false);
    }
    if (best_pos < 0 || best_neg < 0) return false;
    p = cand[best_pos].pos;
    q = cand[best_neg].pos;
    return true;
}

// The candidates of getSL: the distinct feature points of the branch
// point's 8 neighbours and of the branch's first pixels (at a junction of
// many branches the neighbours alone may not see both sides of a branch).
std::vector<Vec2> neighbour_features(const SkeletonView& view, const BranchEnd& b) {
    std::vector<Vec2> pts;
    auto add = [&](Pixel n) {
        if (!view.inside(n)) return;
        const Vec2 f = view.feature_point(n).vec();
        if (std::find(pts.begin(), pts.end(), f) == pts.end()) pts.push_back(f);
    };
    const Pixel bp = view.node_pixel(b);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0) add({bp.x + dx, bp.y + dy});
    const std::vector<Pixel> px = view.pixels_from_node(b);
    for (size_t i = 1; i < px.size() && i <= kBranchPixels; ++i) add(px[i]);
    return pts;
}

// A cut stays inside the shape: no sample farther than 1.5 px from its ends
// falls on a background pixel.
bool inside_shape(const SkeletonView& view, Vec2 a, Vec2 b) {
    const double len = distance(a, b);
    const int steps = std::max(1, int(std::ceil(len * 2)));
    for (int i = 0; i <= steps; ++i) {
        const double u = double(i) / steps;
        if (u * len < 1.5 || (1 - u) * len < 1.5) continue;
        const Vec2 p = a + (b - a) * u;
        if (!view.inside({int(std::lround(p.x)), int(std::lround(p.y))})) return false;
    }
    return true;
}

}  // namespace

LineEnd nearest_boundary_end(const CurveIndex& boundary, Vec2 p) {
    const CurveHit hit = boundary.nearest(p);
    LineEnd e;
    e.on = EndOn::boundary_curve;
    e.id = hit.curve;
    e.t = hit.nearest.t;
    e.pos = hit.curve >= 0 ? hit.nearest.point : p;
    return e;
}

Segmentation place_segment_boundaries(const SkeletonView& view, const CurveIndex& boundary,
                                      const DesignOptions& options) {
    const ShapeSkeleton& s = view.shape();
    Segmentation out;
    std::vector<int> branch_nodes;
    for (const auto& n : s.nodes)
        if (n.kind == NodeKind::branch && view.branches(n.id).size() >= 3) branch_nodes.push_back(n.id);
    std::vector<double> radius(s.nodes.size(), 0.0);
    for (int id : branch_nodes)
        for (const Pixel& p : s.nodes[id].pixels) radius[id] = std::max(radius[id], view.radius(p));

    // 4.3.2: the table of which branch points lie in which maximal disks,
    // and its connected groups.
    std::vector<int> parent(s.nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    // Branch points joined by one chain whose maximal disks overlap are one
    // junction too: the short chain between them is the middle of a crossing.
    auto joined = [&](int a, int b) {
        for (const auto& br : view.branches(a))
            if (br.far_node == b) return true;
        return false;
    };
    for (size_t i = 0; i < branch_nodes.size(); ++i)
        for (size_t j = i + 1; j < branch_nodes.size(); ++j) {
            const int a = branch_nodes[i], b = branch_nodes[j];
            const double d = distance(s.nodes[a].position, s.nodes[b].position);
            const bool inside = d < radius[a] || d < radius[b];
            const bool overlapping = d < radius[a] + radius[b] && joined(a, b);
            if (inside || overlapping) parent[find(a)] = find(b);
        }
    std::vector<int> cluster_of(s.nodes.size(), -1);
    for (int id : branch_nodes) {
        const int root = find(id);
        bool shared = false;
        for (int other : branch_nodes) shared = shared || (other != id && find(other) == root);
        if (!shared) continue;
        int c = -1;
        for (const auto& bc : out.clusters)
            if (find(bc.nodes.front()) == root) c = bc.id;
        if (c < 0) {
            c = int(out.clusters.size());
            out.clusters.push_back({c, {}});
        }
        out.clusters[c].nodes.push_back(id);
        cluster_of[id] = c;
    }

    // Which branches get a cut: at a single branch point every branch but
    // the merged pair; at a cluster every branch that leaves it.
    std::vector<Request> requests;
    for (int id : branch_nodes) {
        const auto& br = view.branches(id);
        if (cluster_of[id] < 0 && br.size() >= kCutAllDegree) {
            for (int k = 0; k < int(br.size()); ++k) requests.push_back({id, k, -1});
        } else if (cluster_of[id] < 0) {
            const auto [i, j] = most_continuous_pair(view, id, options.continuity);
            if (i >= 0) out.merges.push_back({id, br[i].curve, br[j].curve});
            for (int k = 0; k < int(br.size()); ++k)
                if (k != i && k != j) requests.push_back({id, k, -1});
        } else {
            for (int k = 0; k < int(br.size()); ++k)
                if (br[k].far_node < 0 || cluster_of[br[k].far_node] != cluster_of[id])
                    requests.push_back({id, k, cluster_of[id]});
        }
    }

    std::vector<SegmentBoundary> sbs;
    std::vector<std::vector<Vec2>> cands;
    for (const Request& r : requests) {
        const BranchEnd& b = view.branches(r.node)[r.branch];
        std::vector<Vec2> pts = neighbour_features(view, b);
        Vec2 p, q;
        if (!choose_points(b, view, pts, p, q)) continue;
        SegmentBoundary sb;
        sb.node = r.node;
        sb.cluster = r.cluster;
        sb.skeleton_curve = b.curve;
        sb.a = nearest_boundary_end(boundary, p);
        sb.b = nearest_boundary_end(boundary, q);
        if (sb.a.id < 0 || sb.b.id < 0 || distance(sb.a.pos, sb.b.pos) < 1.0) continue;
        if (!inside_shape(view, sb.a.pos, sb.b.pos)) continue;
        // 4.2.2: the cut's intersection with the unmerged curve, the root
        // nearest the cut's midpoint.
        const Vec2 mid = (sb.a.pos + sb.b.pos) * 0.5;
        sb.skeleton_point = mid;
        double best = 1e300;
        for (const auto& h : line_curve_intersections(s.curves[b.curve].bezier, sb.a.pos, sb.b.pos - sb.a.pos)) {
            const double d = distance(h.point, mid);
            if (d < best) {
                best = d;
                sb.skeleton_t = h.t;
                sb.skeleton_point = h.point;
            }
        }
        sbs.push_back(sb);
        cands.push_back(std::move(pts));
    }

    // 4.3.2, two branch points: per branch point the cut farthest from it;
    // the first of those, and the cut most parallel to it, are kept.
    std::vector<char> drop(sbs.size(), 0);
    for (const auto& bc : out.clusters) {
        if (bc.nodes.size() != 2) continue;
        std::vector<int> mine;
        for (int i = 0; i < int(sbs.size()); ++i)
            if (sbs[i].cluster == bc.id) mine.push_back(i);
        if (mine.size() <= 2) continue;
        int first = -1;
        double far = -1;
        for (int i : mine)
            if (sbs[i].node == bc.nodes.front()) {
                const double d = distance(sbs[i].skeleton_point, s.nodes[sbs[i].node].position);
                if (d > far) {
                    far = d;
                    first = i;
                }
            }
        if (first < 0) continue;
        const Vec2 dir = unit(sbs[first].b.pos - sbs[first].a.pos);
        int second = -1;
        double par = -1;
        for (int i : mine) {
            if (i == first || sbs[i].node == sbs[first].node) continue;
            const double p = std::abs(dot(dir, unit(sbs[i].b.pos - sbs[i].a.pos)));
            if (p > par) {
                par = p;
                second = i;
            }
        }
        for (int i : mine) drop[i] = i != first && i != second;
    }
    // Duplicates: both ends within a pixel of an earlier cut's ends.
    for (size_t i = 0; i < sbs.size(); ++i)
        for (size_t j = 0; j < i && !drop[i]; ++j) {
            if (drop[j]) continue;
            const bool same = (distance(sbs[i].a.pos, sbs[j].a.pos) < 1 && distance(sbs[i].b.pos, sbs[j].b.pos) < 1) ||
                              (distance(sbs[i].a.pos, sbs[j].b.pos) < 1 && distance(sbs[i].b.pos, sbs[j].a.pos) < 1);
            if (same) drop[i] = 1;
        }
    std::vector<int> alive;
    for (int i = 0; i < int(sbs.size()); ++i)
        if (!drop[i]) alive.push_back(i);
    const std::vector<int> kept = remove_crossings(int(alive.size()), [&](int i, int j) {
        const auto &x = sbs[alive[i]], &y = sbs[alive[j]];
        return segments_cross(x.a.pos, x.b.pos, y.a.pos, y.b.pos);
    });
    for (int k : kept) {
        SegmentBoundary sb = sbs[alive[k]];
        sb.id = int(out.boundaries.size());
        out.boundaries.push_back(sb);
        out.candidates.push_back(cands[alive[k]]);
    }
    return out;
}

}  // namespace satinflow
