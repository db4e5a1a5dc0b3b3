#include "skeleton/pruning.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "skeleton/skeleton_graph.hpp"
#include "skeleton/thinning.hpp"

namespace satinflow {

namespace {

// An end branch: a chain from an end point to a junction, and whether it
// passes Eq. 3.5 with scale s: |ep - bp| <= s r, r^2 = max(D(bp), D(bb)).
struct EndBranch {
    int chain = -1;
    int junction = -1;
    bool short_enough = false;
};

std::optional<EndBranch> end_branch(const SkeletonGraph& g, const SkeletonChain& c,
                                    const std::vector<int32_t>& distance2, int w, double s) {
    if (c.loop()) return std::nullopt;
    const auto& a = g.nodes[c.from];
    const auto& b = g.nodes[c.to];
    if ((a.kind == NodeKind::end) == (b.kind == NodeKind::end)) return std::nullopt;
    const bool end_first = a.kind == NodeKind::end;
    auto d2 = [&](Pixel p) { return distance2[size_t(p.y) * w + p.x]; };
    const Pixel ep = end_first ? c.pixels.front() : c.pixels.back();
    const Pixel bp = end_first ? c.pixels.back() : c.pixels.front();
    const Pixel bb = c.pixels.size() > 2 ? (end_first ? c.pixels[c.pixels.size() - 2] : c.pixels[1]) : bp;
    const double r = std::sqrt(double(std::max(d2(bp), d2(bb))));
    return EndBranch{c.id, end_first ? c.to : c.from, distance(ep.vec(), bp.vec()) <= s * r};
}

// Removes a branch's pixels outside its junction, noting the pixels whose
// neighbourhood changed (only they can stop being thin).
void remove_branch(Mask& skel, const SkeletonChain& c, const SkeletonNode& junction, std::vector<int32_t>& touched) {
    const int w = skel.width;
    auto touch = [&](Pixel q) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = q.x + dx, y = q.y + dy;
                if (x >= 0 && y >= 0 && x < skel.width && y < skel.height && skel.at(x, y))
                    touched.push_back(y * w + x);
            }
    };
    for (auto& q : junction.pixels) touch(q);
    for (auto& p : c.pixels) {
        bool in_junction = false;
        for (auto& q : junction.pixels) in_junction = in_junction || q == p;
        if (in_junction) continue;
        skel.at(p.x, p.y) = 0;
        touch(p);
    }
}

}  // namespace

PruneStats prune_branches(Mask& skel, const std::vector<int32_t>& distance2, double s,
                          GraphWorkspace* workspace, SkeletonGraph* graph) {
    PruneStats st;
    const int w = skel.width;
    GraphWorkspace local;
    GraphWorkspace* ws = workspace ? workspace : &local;
    for (bool first = true;; first = false) {
        // Sweeps only remove pixels: after the first, only those of the
        // last graph are looked at.
        SkeletonGraph g = build_skeleton_graph(skel, ws, !first);
        // Candidate end branches per junction.
        std::vector<std::vector<int>> candidates(g.nodes.size());
        for (auto& c : g.chains) {
            const auto eb = end_branch(g, c, distance2, w, s);
            if (eb && eb->short_enough) candidates[eb->junction].push_back(c.id);
        }
        int removed = 0;
        std::vector<int32_t> touched;
        for (size_t j = 0; j < g.nodes.size(); ++j) {
            auto& cand = candidates[j];
            if (cand.empty()) continue;
            // Chain ends at this junction that are not candidates (a loop
            // through the junction counts twice).
            int others = 0;
            for (int cid : g.nodes[j].chains)
                if (std::find(cand.begin(), cand.end(), cid) == cand.end()) ++others;
            if (others == 0) {
                // Keep the two longest (ties: lower chain id).
                std::stable_sort(cand.begin(), cand.end(), [&](int x, int y) {
                    return g.chains[x].pixels.size() > g.chains[y].pixels.size();
                });
                cand.erase(cand.begin(), cand.begin() + std::min<size_t>(2, cand.size()));
            }
            for (int cid : cand) {
                remove_branch(skel, g.chains[cid], g.nodes[j], touched);
                ++removed;
            }
        }
        ++st.sweeps;
        if (removed == 0) {
            if (graph) *graph = std::move(g);
            break;
        }
        st.branches_removed += removed;
        thin_to_one_pixel(skel, std::move(touched));
    }
    return st;
}

PruneStats prune_square_ends(Mask& skel, const std::vector<int32_t>& distance2, double s,
                             GraphWorkspace* workspace, SkeletonGraph* graph) {
    PruneStats st;
    st.sweeps = 1;
    GraphWorkspace local;
    GraphWorkspace* ws = workspace ? workspace : &local;
    SkeletonGraph g = graph ? std::move(*graph) : build_skeleton_graph(skel, ws);
    std::vector<std::vector<EndBranch>> branches(g.nodes.size());
    for (auto& c : g.chains)
        if (const auto eb = end_branch(g, c, distance2, skel.width, s)) branches[eb->junction].push_back(*eb);
    std::vector<int32_t> touched;
    for (size_t j = 0; j < g.nodes.size(); ++j) {
        auto& eb = branches[j];
        // The two shortest end branches go when both are short and the
        // junction keeps at least one other branch.
        if (eb.size() < 2 || g.nodes[j].chains.size() < 3) continue;
        std::stable_sort(eb.begin(), eb.end(), [&](const EndBranch& x, const EndBranch& y) {
            return g.chains[x.chain].pixels.size() < g.chains[y.chain].pixels.size();
        });
        if (!eb[0].short_enough || !eb[1].short_enough) continue;
        for (int k = 0; k < 2; ++k) {
            remove_branch(skel, g.chains[eb[k].chain], g.nodes[j], touched);
            ++st.branches_removed;
        }
    }
    if (st.branches_removed > 0) {
        thin_to_one_pixel(skel, std::move(touched));
        if (graph) *graph = build_skeleton_graph(skel, ws, true);
    } else if (graph) {
        *graph = std::move(g);
    }
    return st;
}

}  // namespace satinflow
