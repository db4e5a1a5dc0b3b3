#include "skeleton/skeleton_graph.hpp"

#include <algorithm>

#include "skeleton/thinning.hpp"

namespace satinflow {
namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

}  // namespace

SkeletonGraph build_skeleton_graph(const Mask& s, GraphWorkspace* workspace) {
    const int w = s.width, h = s.height;
    SkeletonGraph g;
    // Skeleton pixels in raster order; per-pixel data is kept in arrays of
    // their size, found through the workspace's index.
    GraphWorkspace local;
    GraphWorkspace& ws = workspace ? *workspace : local;
    if (ws.slot_of.size() != size_t(w) * h) ws.slot_of.assign(size_t(w) * h, -1);
    std::vector<int> pixels;
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = s.data.data() + size_t(y) * w;
        for (int x = 0; x < w; ++x)
            if (row[x]) {
                ws.slot_of[size_t(y) * w + x] = int32_t(pixels.size());
                pixels.push_back(y * w + x);
            }
    }
    auto slot = [&](int i) { return size_t(ws.slot_of[i]); };
    std::vector<int> node_slot(pixels.size(), -1);
    std::vector<uint8_t> degree_slot(pixels.size(), 0), visited_slot(pixels.size(), 0);
    for (size_t k = 0; k < pixels.size(); ++k)
        degree_slot[k] = uint8_t(neighbour_count(neighbourhood(s, pixels[k] % w, pixels[k] / w)));
    auto for_neighbours = [&](int i, auto&& f) {
        int x = i % w, y = i / w;
        for (int k = 0; k < 8; ++k) {
            int nx = x + kDx[k], ny = y + kDy[k];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            int j = ny * w + nx;
            if (s.data[j]) f(j);
        }
    };

    // Junctions: 8-connected clusters of branch pixels, plus the non-end
    // pixels all of whose neighbours lie in one cluster.
    for (int i : pixels) {
        if (degree_slot[slot(i)] < 3 || node_slot[slot(i)] >= 0) continue;
        SkeletonNode n;
        n.id = int(g.nodes.size());
        n.kind = NodeKind::branch;
        std::vector<int> stack{i};
        node_slot[slot(i)] = n.id;
        std::vector<int> members;
        while (!stack.empty()) {
            int j = stack.back();
            stack.pop_back();
            members.push_back(j);
            for_neighbours(j, [&](int q) {
                if (degree_slot[slot(q)] >= 3 && node_slot[slot(q)] < 0) {
                    node_slot[slot(q)] = n.id;
                    stack.push_back(q);
                }
            });
        }
        for (size_t m = 0; m < members.size(); ++m) {
            for_neighbours(members[m], [&](int q) {
                if (node_slot[slot(q)] >= 0 || degree_slot[slot(q)] < 2) return;  // an end pixel stays an end
                bool inside = true;
                for_neighbours(q, [&](int r) { inside = inside && node_slot[slot(r)] == n.id; });
                if (inside) {
                    node_slot[slot(q)] = n.id;
                    members.push_back(q);
                }
            });
        }
        std::sort(members.begin(), members.end());
        for (int j : members) n.pixels.push_back({j % w, j / w});
        g.nodes.push_back(std::move(n));
    }
    for (int i : pixels) {
        if (degree_slot[slot(i)] > 1 || node_slot[slot(i)] >= 0) continue;
        SkeletonNode n;
        n.id = int(g.nodes.size());
        n.kind = NodeKind::end;
        n.pixels.push_back({i % w, i / w});
        node_slot[slot(i)] = n.id;
        g.nodes.push_back(std::move(n));
    }
    for (auto& n : g.nodes) {
        Vec2 c;
        for (auto& p : n.pixels) c += p.vec();
        n.position = c / double(n.pixels.size());
    }
    // Keep the nodes in raster order of their first pixel, whatever their kind.
    {
        std::vector<int> order(g.nodes.size());
        for (size_t k = 0; k < order.size(); ++k) order[k] = int(k);
        auto key = [&](int k) { return g.nodes[k].pixels[0].y * w + g.nodes[k].pixels[0].x; };
        std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
        std::vector<int> new_id(order.size());
        std::vector<SkeletonNode> sorted;
        for (size_t k = 0; k < order.size(); ++k) {
            new_id[order[k]] = int(k);
            sorted.push_back(std::move(g.nodes[order[k]]));
            sorted.back().id = int(k);
        }
        g.nodes = std::move(sorted);
        for (int i : pixels)
            if (node_slot[slot(i)] >= 0) node_slot[slot(i)] = new_id[node_slot[slot(i)]];
    }

    // Chains from every node, each walked once.
    auto add_chain = [&](std::vector<int>&& idx, int from, int to) {
        SkeletonChain c;
        c.id = int(g.chains.size());
        c.from = from;
        c.to = to;
        for (int j : idx) c.pixels.push_back({j % w, j / w});
        if (from >= 0) {
            g.nodes[from].chains.push_back(c.id);
            g.nodes[to].chains.push_back(c.id);
        }
        g.chains.push_back(std::move(c));
    };
    for (auto& node : g.nodes) {
        const int from = node.id;
        for (auto& np : node.pixels) {
            const int a = np.y * w + np.x;
            std::vector<int> starts;
            for_neighbours(a, [&](int q) { if (node_slot[slot(q)] != from) starts.push_back(q); });
            for (int q : starts) {
                if (node_slot[slot(q)] >= 0) {
                    // Two nodes side by side: one chain, made from the lower id.
                    if (from < node_slot[slot(q)]) add_chain({a, q}, from, node_slot[slot(q)]);
                    continue;
                }
                if (visited_slot[slot(q)]) continue;
                std::vector<int> chain{a, q};
                visited_slot[slot(q)] = 1;
                int prev = a, cur = q;
                while (node_slot[slot(cur)] < 0) {
                    int next = -1;
                    for_neighbours(cur, [&](int r) {
                        if (next < 0 && r != prev && !visited_slot[slot(r)] && node_slot[slot(r)] != from) next = r;
                    });
                    if (next < 0) {
                        // Back to the start node, or into an already walked pixel.
                        for_neighbours(cur, [&](int r) {
                            if (next < 0 && r != prev && node_slot[slot(r)] >= 0) next = r;
                        });
                    }
                    if (next < 0) break;
                    if (node_slot[slot(next)] < 0) visited_slot[slot(next)] = 1;
                    chain.push_back(next);
                    prev = cur;
                    cur = next;
                }
                if (node_slot[slot(cur)] >= 0) add_chain(std::move(chain), from, node_slot[slot(cur)]);
            }
        }
    }
    // Pure loops: what is left.
    for (int i : pixels) {
        if (visited_slot[slot(i)] || node_slot[slot(i)] >= 0) continue;
        std::vector<int> loop{i};
        visited_slot[slot(i)] = 1;
        int prev = -1, cur = i;
        while (true) {
            int next = -1;
            for_neighbours(cur, [&](int r) {
                if (next < 0 && r != prev && !visited_slot[slot(r)]) next = r;
            });
            if (next < 0) break;
            visited_slot[slot(next)] = 1;
            loop.push_back(next);
            prev = cur;
            cur = next;
        }
        add_chain(std::move(loop), -1, -1);
    }
    for (int i : pixels) ws.slot_of[i] = -1;
    return g;
}

}  // namespace satinflow
