#include "skeleton/skeleton_graph.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <span>
#include <utility>

#include "raster/runs.hpp"

namespace satinflow {

namespace {

// The first k >= i below n with p[k] != value, or n: thirty-two bytes at a
// time where the processor has AVX2 (the slots' degrees are 2 nearly
// everywhere, and only the others start nodes).
int next_not(const uint8_t* p, int i, int n, uint8_t value) {
#if defined(__AVX2__)
    const __m256i v = _mm256_set1_epi8(char(value));
    for (; i + 32 <= n; i += 32) {
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + i));
        if (const uint32_t other = ~uint32_t(_mm256_movemask_epi8(_mm256_cmpeq_epi8(b, v))))
            return i + std::countr_zero(other);
    }
#endif
    while (i < n && p[i] == value) ++i;
    return i;
}

// The skeleton's pixels in raster order, known by their slot (their rank in
// that order), and per slot the slots of its skeleton neighbours in
// direction order (-1 where there is none), so that walks never go back to
// the raster. The directions, counterclockwise from east (y down): E, NE, N,
// NW, W, SW, S, SE. They are found by merging each row's pixels with those
// of the rows above and below (all sorted by column), without a raster-sized
// index.
void scan_pixels(const Mask& s, GraphWorkspace& ws) {
    const int w = s.width, h = s.height;
    ws.pixels.clear();
    ws.where.clear();
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = s.data.data() + size_t(y) * w;
        for_each_set_pixel(row, w, [&](int x) {
            ws.pixels.push_back(y * w + x);
            ws.where.push_back({x, y});
        });
    }
    const int n_pixels = int(ws.pixels.size());
    const std::vector<Pixel>& where = ws.where;
    ws.neighbours.resize(size_t(n_pixels));
    ws.two.resize(size_t(n_pixels));
    ws.degree.resize(size_t(n_pixels));
    ws.alive.assign(size_t(n_pixels), 1);
    // Row by row: the row's slots [row_first, row_end), the row above's (the
    // last row, when it is y - 1) and the row below's; in each of those a
    // cursor at the first pixel not left of x - 1.
    int prev_first = 0, prev_end = 0, prev_y = -2;
    for (int row_first = 0; row_first < n_pixels;) {
        const int y = where[row_first].y;
        int row_end = row_first;
        while (row_end < n_pixels && where[row_end].y == y) ++row_end;
        int below_end = row_end;
        while (below_end < n_pixels && where[below_end].y == y + 1) ++below_end;
        const int above_end = prev_y == y - 1 ? prev_end : prev_first;
        int up = prev_first, down = row_end;
        for (int k = row_first; k < row_end; ++k) {
            const int x = where[k].x;
            auto& nb = ws.neighbours[k];
            auto& first_two = ws.two[k];
            nb.fill(-1);
            first_two = {-1, -1};
            // (Counted as they are found: reading nb back right after
            // these narrow stores would wait for them.)
            int count = 0;
            // The same row: the slots just before and after (E 0, W 4).
            auto found = [&](size_t d, int q) {
                nb[d] = q;
                if (count < 2) first_two[size_t(count)] = q;
                ++count;
            };
            if (k + 1 < row_end && where[k + 1].x == x + 1) found(0, k + 1);
            if (k > row_first && where[k - 1].x == x - 1) found(4, k - 1);
            // The row above (NE 1, N 2, NW 3) and below (SW 5, S 6, SE 7).
            while (up < above_end && where[up].x < x - 1) ++up;
            for (int q = up; q < above_end && where[q].x <= x + 1; ++q) found(size_t(2 - (where[q].x - x)), q);
            while (down < below_end && where[down].x < x - 1) ++down;
            for (int q = down; q < below_end && where[q].x <= x + 1; ++q) found(size_t(6 + (where[q].x - x)), q);
            ws.degree[k] = uint8_t(count);
        }
        prev_first = row_first;
        prev_end = row_end;
        prev_y = y;
        row_first = row_end;
    }
}

// After pixels were only removed: the slots of the last scan stay, those
// whose pixel is gone are no longer alive, and their neighbours forget them.
// (Slots keep the raster order, gaps and all, so the graph built from them
// is the one a new scan would give.) With `removed`, only the slots of those
// raster indices are looked at (found by bisection: slots are in raster
// order).
void drop_removed(const Mask& s, GraphWorkspace& ws, const RemovedPixels* removed) {
    const int n_pixels = int(ws.pixels.size());
    std::vector<int>& gone = ws.gone;
    gone.clear();
    auto look_at = [&](int k) {
        if (ws.alive[size_t(k)] && !s.data[size_t(ws.pixels[size_t(k)])]) {
            ws.alive[size_t(k)] = 0;
            gone.push_back(k);
        }
    };
    if (removed) {
        for (const int k : removed->slots) look_at(k);
        for (const int32_t i : removed->indices) {
            const auto at = std::lower_bound(ws.pixels.begin(), ws.pixels.end(), i);
            if (at != ws.pixels.end() && *at == i) look_at(int(at - ws.pixels.begin()));
        }
    } else {
        for (int k = 0; k < n_pixels; ++k) look_at(k);
    }
    std::vector<int>& changed = ws.changed;
    changed.clear();
    for (const int k : gone) {
        for (int d = 0; d < 8; ++d) {
            const int32_t q = ws.neighbours[size_t(k)][size_t(d)];
            if (q < 0) continue;
            ws.neighbours[size_t(q)][size_t((d + 4) % 8)] = -1;
            --ws.degree[size_t(q)];
            changed.push_back(q);
        }
    }
    for (const int k : gone) ws.degree[size_t(k)] = 0;
    // The first two neighbours again where they changed (in direction
    // order: their order does not matter, as only a pixel with exactly two
    // is walked through).
    for (const int q : changed) {
        std::array<int32_t, 2> first_two = {-1, -1};
        int count = 0;
        for (const int32_t r : ws.neighbours[size_t(q)])
            if (r >= 0 && count < 2) first_two[size_t(count++)] = r;
        ws.two[size_t(q)] = first_two;
    }
}

}  // namespace

void build_flat_graph(const Mask& s, GraphWorkspace& ws, bool only_removed, const RemovedPixels* removed) {
    if (only_removed && ws.has_pixels) drop_removed(s, ws, removed);
    else scan_pixels(s, ws);
    ws.has_pixels = true;
    FlatGraph& g = ws.graph;
    g.nodes.clear();
    g.chains.clear();
    g.node_pixels.clear();
    g.chain_pixels.clear();
    g.chain_slots.clear();
    g.node_chains.clear();
    const int n_pixels = int(ws.pixels.size());
    const std::vector<Pixel>& where = ws.where;
    const std::vector<std::array<int32_t, 8>>& neighbours = ws.neighbours;
    const std::vector<std::array<int32_t, 2>>& two = ws.two;
    const std::vector<uint8_t>& degree_slot = ws.degree;
    // Per slot: its node (-1 for none; -2 for a slot whose pixel is gone)
    // and whether a walk has passed it (a gone one counts as passed).
    std::vector<int>& node_slot = ws.node_slot;
    std::vector<uint8_t>& visited_slot = ws.visited_slot;
    node_slot.resize(size_t(n_pixels));
    visited_slot.resize(size_t(n_pixels));
    for (int k = 0; k < n_pixels; ++k) {
        const bool alive = ws.alive[size_t(k)] != 0;
        node_slot[size_t(k)] = alive ? -1 : -2;
        visited_slot[size_t(k)] = !alive;
    }
    // Calls f(q) for the neighbours q of slot k, in direction order.
    auto for_neighbours = [&](int k, auto&& f) {
        for (int32_t q : neighbours[k])
            if (q >= 0) f(q);
    };

    // Junctions: 8-connected clusters of branch pixels, plus the non-end
    // pixels all of whose neighbours lie in one cluster, and end nodes (no
    // pixel with fewer than two neighbours is in a junction, so the order
    // in which they are found does not matter). Nodes are numbered as they
    // are found (their kinds in g.nodes for now),
    // their slots ascending, node after node, in node_slots (node_first[id]
    // is where a node's begin).
    std::vector<int>& stack = ws.stack;
    std::vector<int>& members = ws.members;
    std::vector<int>& node_slots = ws.node_slots;
    std::vector<int>& node_first = ws.node_first;
    node_slots.clear();
    node_first.clear();
    auto add_node = [&](NodeKind kind) {
        FlatGraph::Node n;
        n.kind = kind;
        n.pixel_count = int(members.size());
        node_first.push_back(int(node_slots.size()));
        node_slots.insert(node_slots.end(), members.begin(), members.end());
        g.nodes.push_back(n);
    };
    for (int i = next_not(degree_slot.data(), 0, n_pixels, 2); i < n_pixels;
         i = next_not(degree_slot.data(), i + 1, n_pixels, 2)) {
        if (node_slot[i] != -1) continue;
        const int id = int(g.nodes.size());
        node_slot[i] = id;
        if (degree_slot[i] < 2) {
            members.assign(1, i);
            add_node(NodeKind::end);
            continue;
        }
        stack.assign(1, i);
        members.clear();
        while (!stack.empty()) {
            int j = stack.back();
            stack.pop_back();
            members.push_back(j);
            for_neighbours(j, [&](int q) {
                if (degree_slot[q] >= 3 && node_slot[q] < 0) {
                    node_slot[q] = id;
                    stack.push_back(q);
                }
            });
        }
        for (size_t m = 0; m < members.size(); ++m) {
            for_neighbours(members[m], [&](int q) {
                if (node_slot[q] >= 0 || degree_slot[q] < 2) return;  // an end pixel stays an end
                bool inside = true;
                for_neighbours(q, [&](int r) { inside = inside && node_slot[r] == id; });
                if (inside) {
                    node_slot[q] = id;
                    members.push_back(q);
                }
            });
        }
        std::sort(members.begin(), members.end());  // slots sort as raster order
        add_node(NodeKind::branch);
    }
    // The nodes in raster order of their first pixel, whatever their kind
    // (the order of their first slots); their pixels in that order.
    std::vector<std::pair<int, int>>& keyed = ws.keyed;
    keyed.resize(g.nodes.size());
    for (size_t k = 0; k < keyed.size(); ++k) keyed[k] = {node_slots[size_t(node_first[k])], int(k)};
    std::sort(keyed.begin(), keyed.end());
    std::vector<int>& order = ws.order;  // sorted id -> id as found
    order.resize(keyed.size());
    for (size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
    {
        std::vector<FlatGraph::Node>& found = ws.found;
        found.swap(g.nodes);
        g.nodes.resize(found.size());
        for (size_t k = 0; k < order.size(); ++k) {
            FlatGraph::Node n = found[size_t(order[k])];
            const int* slots = node_slots.data() + node_first[size_t(order[k])];
            n.first_pixel = int(g.node_pixels.size());
            for (int m = 0; m < n.pixel_count; ++m) {
                g.node_pixels.push_back(where[size_t(slots[m])]);
                node_slot[size_t(slots[m])] = int(k);
            }
            g.nodes[k] = n;
        }
    }
    // A node's slots, in the order of its pixels (by its sorted id).
    auto slots_of = [&](int id) {
        return std::span<const int>(node_slots.data() + node_first[size_t(order[size_t(id)])],
                                    size_t(g.nodes[size_t(id)].pixel_count));
    };

    // Chains from every node, each walked once, their pixels appended to
    // chain_pixels from `first` on.
    auto add_chain = [&](int first, int from, int to) {
        FlatGraph::Chain c;
        c.from = from;
        c.to = to;
        c.first_pixel = first;
        c.pixel_count = int(g.chain_pixels.size()) - first;
        g.chains.push_back(c);
    };
    auto push = [&](int slot) {
        g.chain_pixels.push_back(where[size_t(slot)]);
        g.chain_slots.push_back(slot);
    };
    std::vector<int>& starts = ws.starts;
    for (int from = 0; from < int(g.nodes.size()); ++from) {
        const std::span<const int> slots = slots_of(from);
        for (size_t np = 0; np < slots.size(); ++np) {
            const int a = slots[np];
            starts.clear();
            for_neighbours(a, [&](int q) { if (node_slot[q] != from) starts.push_back(q); });
            for (int q : starts) {
                const int first = int(g.chain_pixels.size());
                if (node_slot[q] >= 0) {
                    // Two nodes side by side: one chain, made from the lower id.
                    if (from < node_slot[q]) {
                        push(a);
                        push(q);
                        add_chain(first, from, node_slot[q]);
                    }
                    continue;
                }
                if (visited_slot[q]) continue;
                push(a);
                push(q);
                visited_slot[q] = 1;
                int prev = a, cur = q;
                while (node_slot[cur] < 0) {
                    // A pixel that is no node has two neighbours, prev and
                    // the next one: a node's pixel (another node, or back to
                    // the start) ends the chain; an already walked pixel
                    // ends the walk without a chain.
                    const int next = two[size_t(cur)][0] == prev ? two[size_t(cur)][1] : two[size_t(cur)][0];
                    if (node_slot[next] < 0) {
                        if (visited_slot[next]) break;
                        visited_slot[next] = 1;
                    }
                    push(next);
                    prev = cur;
                    cur = next;
                }
                if (node_slot[cur] >= 0) add_chain(first, from, node_slot[cur]);
                else {
                    g.chain_pixels.resize(size_t(first));
                    g.chain_slots.resize(size_t(first));
                }
            }
        }
    }
    // Every node's chains, in the order of the chains (a loop through a node
    // counts twice).
    for (const auto& c : g.chains) {
        ++g.nodes[size_t(c.from)].chain_count;
        ++g.nodes[size_t(c.to)].chain_count;
    }
    int next_chain = 0;
    for (auto& n : g.nodes) {
        n.first_chain = next_chain;
        next_chain += n.chain_count;
        n.chain_count = 0;
    }
    g.node_chains.resize(size_t(next_chain));
    for (int id = 0; id < int(g.chains.size()); ++id) {
        for (const int end : {g.chains[size_t(id)].from, g.chains[size_t(id)].to}) {
            auto& n = g.nodes[size_t(end)];
            g.node_chains[size_t(n.first_chain + n.chain_count++)] = id;
        }
    }
    // Pure loops: what is left (the slots not visited, found many at a time).
    for (int i = next_pixel(visited_slot.data(), 0, n_pixels, false); i < n_pixels;
         i = next_pixel(visited_slot.data(), i + 1, n_pixels, false)) {
        if (node_slot[i] >= 0) continue;
        const int first = int(g.chain_pixels.size());
        push(i);
        visited_slot[i] = 1;
        int prev = -1, cur = i;
        while (true) {
            int next = -1;
            for_neighbours(cur, [&](int r) {
                if (next < 0 && r != prev && !visited_slot[r]) next = r;
            });
            if (next < 0) break;
            visited_slot[next] = 1;
            push(next);
            prev = cur;
            cur = next;
        }
        add_chain(first, -1, -1);
    }
}

SkeletonGraph expand(const FlatGraph& f) {
    SkeletonGraph g;
    g.nodes.resize(f.nodes.size());
    for (size_t k = 0; k < f.nodes.size(); ++k) {
        const auto& from = f.nodes[k];
        SkeletonNode& n = g.nodes[k];
        n.id = int(k);
        n.kind = from.kind;
        const auto pixels = f.pixels(from);
        n.pixels.assign(pixels.begin(), pixels.end());
        Vec2 c;
        for (auto& p : n.pixels) c += p.vec();
        n.position = c / double(n.pixels.size());
        const auto chains = f.chains_of(from);
        n.chains.assign(chains.begin(), chains.end());
    }
    g.chains.resize(f.chains.size());
    for (size_t k = 0; k < f.chains.size(); ++k) {
        const auto& from = f.chains[k];
        SkeletonChain& c = g.chains[k];
        c.id = int(k);
        c.from = from.from;
        c.to = from.to;
        const auto pixels = f.pixels(from);
        c.pixels.assign(pixels.begin(), pixels.end());
    }
    return g;
}

SkeletonGraph build_skeleton_graph(const Mask& s, GraphWorkspace* workspace, bool only_removed) {
    GraphWorkspace local;
    GraphWorkspace& ws = workspace ? *workspace : local;
    build_flat_graph(s, ws, only_removed);
    return expand(ws.graph);
}

}  // namespace satinflow
