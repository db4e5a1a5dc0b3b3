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

std::optional<EndBranch> end_branch(const FlatGraph& g, int chain, const SquaredDistances& distance2, int w,
                                    double s) {
    const FlatGraph::Chain& c = g.chains[size_t(chain)];
    if (c.loop()) return std::nullopt;
    const auto& a = g.nodes[size_t(c.from)];
    const auto& b = g.nodes[size_t(c.to)];
    if ((a.kind == NodeKind::end) == (b.kind == NodeKind::end)) return std::nullopt;
    const bool end_first = a.kind == NodeKind::end;
    auto d2 = [&](Pixel p) { return distance2.at(size_t(p.y) * w + p.x, p.x, p.y); };
    const std::span<const Pixel> pixels = g.pixels(c);
    const Pixel ep = end_first ? pixels.front() : pixels.back();
    const Pixel bp = end_first ? pixels.back() : pixels.front();
    const Pixel bb = pixels.size() > 2 ? (end_first ? pixels[pixels.size() - 2] : pixels[1]) : bp;
    const double r = std::sqrt(double(std::max(d2(bp), d2(bb))));
    return EndBranch{chain, end_first ? c.to : c.from, distance(ep.vec(), bp.vec()) <= s * r};
}

// Removes a branch's pixels outside its junction, noting them.
void remove_branch(Mask& skel, const FlatGraph& g, int chain, int junction, std::vector<Pixel>& gone,
                   RemovedPixels& removed) {
    const std::span<const Pixel> junction_pixels = g.pixels(g.nodes[size_t(junction)]);
    const FlatGraph::Chain& c = g.chains[size_t(chain)];
    for (int k = 0; k < c.pixel_count; ++k) {
        const Pixel p = g.chain_pixels[size_t(c.first_pixel + k)];
        bool in_junction = false;
        for (auto& q : junction_pixels) in_junction = in_junction || q == p;
        if (in_junction) continue;
        skel.at(p.x, p.y) = 0;
        gone.push_back(p);
        removed.slots.push_back(g.chain_slots[size_t(c.first_pixel + k)]);
    }
}

// The pixels whose neighbourhood changed when `gone` went: their neighbours
// that are still set. Only they can stop being thin (every other pixel was
// looked at by the last thinning with the neighbourhood it still has).
std::vector<int32_t> changed_neighbourhoods(const Mask& skel, const std::vector<Pixel>& gone) {
    std::vector<int32_t> out;
    for (const Pixel q : gone)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = q.x + dx, y = q.y + dy;
                if (x >= 0 && y >= 0 && x < skel.width && y < skel.height && skel.at(x, y))
                    out.push_back(y * skel.width + x);
            }
    return out;
}

// The end branches of g that `take` accepts, by junction (ascending), each
// junction's in chain order.
template <class Take>
void end_branches_by_junction(const FlatGraph& g, const SquaredDistances& distance2, int w, double s,
                              Take&& take, std::vector<EndBranch>& out) {
    out.clear();
    for (int c = 0; c < int(g.chains.size()); ++c)
        if (const auto eb = end_branch(g, c, distance2, w, s); eb && take(*eb)) out.push_back(*eb);
    std::stable_sort(out.begin(), out.end(),
                     [](const EndBranch& x, const EndBranch& y) { return x.junction < y.junction; });
}

}  // namespace

PruneStats prune_branches(Mask& skel, const SquaredDistances& distance2, double s,
                          GraphWorkspace* workspace) {
    PruneStats st;
    const int w = skel.width;
    GraphWorkspace local;
    GraphWorkspace& ws = workspace ? *workspace : local;
    std::vector<EndBranch> candidates;
    std::vector<int> cand;
    std::vector<Pixel> gone;
    RemovedPixels removed;
    for (bool first = true;; first = false) {
        // Sweeps only remove pixels: after the first, only those of the
        // last graph are looked at, and only the slots of removed pixels.
        build_flat_graph(skel, ws, !first, &removed);
        const FlatGraph& g = ws.graph;
        // Candidate end branches, junction by junction.
        end_branches_by_junction(g, distance2, w, s, [](const EndBranch& eb) { return eb.short_enough; },
                                 candidates);
        int removed_branches = 0;
        gone.clear();
        removed.clear();
        for (size_t k = 0; k < candidates.size();) {
            const int j = candidates[k].junction;
            cand.clear();
            for (; k < candidates.size() && candidates[k].junction == j; ++k) cand.push_back(candidates[k].chain);
            // Chain ends at this junction that are not candidates (a loop
            // through the junction counts twice).
            int others = 0;
            for (int cid : g.chains_of(g.nodes[size_t(j)]))
                if (std::find(cand.begin(), cand.end(), cid) == cand.end()) ++others;
            if (others == 0) {
                // Keep the two longest (ties: lower chain id).
                std::stable_sort(cand.begin(), cand.end(), [&](int x, int y) {
                    return g.chains[size_t(x)].pixel_count > g.chains[size_t(y)].pixel_count;
                });
                cand.erase(cand.begin(), cand.begin() + std::min<size_t>(2, cand.size()));
            }
            for (int cid : cand) {
                remove_branch(skel, g, cid, j, gone, removed);
                ++removed_branches;
            }
        }
        ++st.sweeps;
        if (removed_branches == 0) break;
        st.branches_removed += removed_branches;
        thin_to_one_pixel(skel, changed_neighbourhoods(skel, gone), &removed.indices);
    }
    return st;
}

PruneStats prune_square_ends(Mask& skel, const SquaredDistances& distance2, double s,
                             GraphWorkspace* workspace) {
    PruneStats st;
    st.sweeps = 1;
    GraphWorkspace local;
    GraphWorkspace& ws = workspace ? *workspace : local;
    if (!ws.has_pixels) build_flat_graph(skel, ws);
    const FlatGraph& g = ws.graph;
    std::vector<EndBranch> branches;
    end_branches_by_junction(g, distance2, skel.width, s, [](const EndBranch&) { return true; }, branches);
    std::vector<Pixel> gone;
    RemovedPixels removed;
    std::vector<EndBranch> eb;
    for (size_t k = 0; k < branches.size();) {
        const int j = branches[k].junction;
        eb.clear();
        for (; k < branches.size() && branches[k].junction == j; ++k) eb.push_back(branches[k]);
        // The two shortest end branches go when both are short and the
        // junction keeps at least one other branch.
        if (eb.size() < 2 || g.nodes[size_t(j)].chain_count < 3) continue;
        std::stable_sort(eb.begin(), eb.end(), [&](const EndBranch& x, const EndBranch& y) {
            return g.chains[size_t(x.chain)].pixel_count < g.chains[size_t(y.chain)].pixel_count;
        });
        if (!eb[0].short_enough || !eb[1].short_enough) continue;
        for (int b = 0; b < 2; ++b) {
            remove_branch(skel, g, eb[size_t(b)].chain, j, gone, removed);
            ++st.branches_removed;
        }
    }
    if (st.branches_removed > 0) {
        thin_to_one_pixel(skel, changed_neighbourhoods(skel, gone), &removed.indices);
        build_flat_graph(skel, ws, true, &removed);
    }
    return st;
}

}  // namespace satinflow
