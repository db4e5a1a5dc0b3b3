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
    GraphWorkspace local;
    GraphWorkspace& ws = workspace ? *workspace : local;
    const size_t n = size_t(w) * h;
    if (ws.node_of.size() != n) {
        ws.node_of.assign(n, -1);
        ws.degree.assign(n, 0);
        ws.visited.assign(n, 0);
    }
    std::vector<int>& node_of = ws.node_of;
    std::vector<uint8_t>& degree = ws.degree;
    std::vector<uint8_t>& visited = ws.visited;
    std::vector<int> pixels;
    for (int i = 0; i < w * h; ++i) {
        if (!s.data[i]) continue;
        pixels.push_back(i);
        degree[i] = uint8_t(neighbour_count(neighbourhood(s, i % w, i / w)));
    }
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
        if (degree[i] < 3 || node_of[i] >= 0) continue;
        SkeletonNode n;
        n.id = int(g.nodes.size());
        n.kind = NodeKind::branch;
        std::vector<int> stack{i};
        node_of[i] = n.id;
        std::vector<int> members;
        while (!stack.empty()) {
            int j = stack.back();
            stack.pop_back();
            members.push_back(j);
            for_neighbours(j, [&](int q) {
                if (degree[q] >= 3 && node_of[q] < 0) {
                    node_of[q] = n.id;
                    stack.push_back(q);
                }
            });
        }
        for (size_t m = 0; m < members.size(); ++m) {
            for_neighbours(members[m], [&](int q) {
                if (node_of[q] >= 0 || degree[q] < 2) return;  // an end pixel stays an end
                bool inside = true;
                for_neighbours(q, [&](int r) { inside = inside && node_of[r] == n.id; });
                if (inside) {
                    node_of[q] = n.id;
                    members.push_back(q);
                }
            });
        }
        std::sort(members.begin(), members.end());
        for (int j : members) n.pixels.push_back({j % w, j / w});
        g.nodes.push_back(std::move(n));
    }
    for (int i : pixels) {
        if (degree[i] > 1 || node_of[i] >= 0) continue;
        SkeletonNode n;
        n.id = int(g.nodes.size());
        n.kind = NodeKind::end;
        n.pixels.push_back({i % w, i / w});
        node_of[i] = n.id;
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
            if (node_of[i] >= 0) node_of[i] = new_id[node_of[i]];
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
            for_neighbours(a, [&](int q) { if (node_of[q] != from) starts.push_back(q); });
            for (int q : starts) {
                if (node_of[q] >= 0) {
                    // Two nodes side by side: one chain, made from the lower id.
                    if (from < node_of[q]) add_chain({a, q}, from, node_of[q]);
                    continue;
                }
                if (visited[q]) continue;
                std::vector<int> chain{a, q};
                visited[q] = 1;
                int prev = a, cur = q;
                while (node_of[cur] < 0) {
                    int next = -1;
                    for_neighbours(cur, [&](int r) {
                        if (next < 0 && r != prev && !visited[r] && node_of[r] != from) next = r;
                    });
                    if (next < 0) {
                        // Back to the start node, or into an already walked pixel.
                        for_neighbours(cur, [&](int r) {
                            if (next < 0 && r != prev && node_of[r] >= 0) next = r;
                        });
                    }
                    if (next < 0) break;
                    if (node_of[next] < 0) visited[next] = 1;
                    chain.push_back(next);
                    prev = cur;
                    cur = next;
                }
                if (node_of[cur] >= 0) add_chain(std::move(chain), from, node_of[cur]);
            }
        }
    }
    // Pure loops: what is left.
    for (int i : pixels) {
        if (visited[i] || node_of[i] >= 0) continue;
        std::vector<int> loop{i};
        visited[i] = 1;
        int prev = -1, cur = i;
        while (true) {
            int next = -1;
            for_neighbours(cur, [&](int r) {
                if (next < 0 && r != prev && !visited[r]) next = r;
            });
            if (next < 0) break;
            visited[next] = 1;
            loop.push_back(next);
            prev = cur;
            cur = next;
        }
        add_chain(std::move(loop), -1, -1);
    }
    // Leave the workspace clean: only skeleton pixels were written.
    for (int i : pixels) {
        node_of[i] = -1;
        degree[i] = 0;
        visited[i] = 0;
    }
    return g;
}

}  // namespace satinflow
