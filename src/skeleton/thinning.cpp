#include "skeleton/thinning.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <utility>

namespace satinflow {
namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

// Simple-pixel table: T8 (8-components of the shape in the neighbourhood) = 1
// and T4 (4-components of background 4-adjacent to the centre) = 1.
std::array<uint8_t, 256> make_simple_table() {
    std::array<uint8_t, 256> table{};
    for (int code = 0; code < 256; ++code) {
        auto on = [&](int k) { return (code >> (k & 7)) & 1; };
        // Shape components: ring neighbours k and k+1 are always 8-adjacent;
        // k and k+2 are 8-adjacent (through a corner) when both are
        // 4-neighbours (even k); two diagonals are never adjacent.
        int parent[8];
        std::iota(parent, parent + 8, 0);
        auto find = [&](int a) { while (parent[a] != a) a = parent[a] = parent[parent[a]]; return a; };
        auto unite = [&](int a, int b) { parent[find(a)] = find(b); };
        for (int k = 0; k < 8; ++k)
            if (on(k) && on(k + 1)) unite(k, (k + 1) & 7);
        for (int k = 0; k < 8; k += 2)
            if (on(k) && on(k + 2)) unite(k, (k + 2) & 7);
        int t8 = 0;
        for (int k = 0; k < 8; ++k)
            if (on(k) && find(k) == k) ++t8;
        // Background: consecutive ring cells share an edge, so 4-adjacency
        // joins consecutive background cells; count the components that hold
        // a 4-neighbour of the centre (even k).
        int bparent[8];
        std::iota(bparent, bparent + 8, 0);
        auto bfind = [&](int a) { while (bparent[a] != a) a = bparent[a] = bparent[bparent[a]]; return a; };
        for (int k = 0; k < 8; ++k)
            if (!on(k) && !on(k + 1)) bparent[bfind(k)] = bfind((k + 1) & 7);
        bool counted[8] = {};
        int t4 = 0;
        for (int k = 0; k < 8; k += 2) {
            if (on(k)) continue;
            int r = bfind(k);
            if (!counted[r]) { counted[r] = true; ++t4; }
        }
        table[code] = (t8 == 1 && t4 == 1) ? 1 : 0;
    }
    return table;
}

const std::array<uint8_t, 256> kSimple = make_simple_table();

inline int popcount8(uint8_t c) { return __builtin_popcount(c); }

}  // namespace

uint8_t neighbourhood(const Mask& m, int x, int y) {
    if (x > 0 && y > 0 && x + 1 < m.width && y + 1 < m.height) {
        const uint8_t* p = m.data.data() + size_t(y) * m.width + x;
        const int w = m.width;
        return uint8_t((p[1] != 0) | (p[1 - w] != 0) << 1 | (p[-w] != 0) << 2 | (p[-1 - w] != 0) << 3 |
                       (p[-1] != 0) << 4 | (p[w - 1] != 0) << 5 | (p[w] != 0) << 6 | (p[w + 1] != 0) << 7);
    }
    uint8_t c = 0;
    for (int k = 0; k < 8; ++k)
        if (m.get(x + kDx[k], y + kDy[k])) c |= uint8_t(1u << k);
    return c;
}

bool is_simple(uint8_t code) { return kSimple[code] != 0; }

void thin_to_one_pixel(Mask& k) {
    const int w = k.width, h = k.height;
    // Directional passes (north, south, east, west borders in turn) that
    // remove simple pixels with two or more neighbours, until stable. One side
    // at a time, so a two-pixel-wide line loses one side and not its end.
    std::vector<int32_t> live;
    for (int i = 0; i < w * h; ++i)
        if (k.data[i]) live.push_back(i);
    const int side[4] = {2, 6, 0, 4};  // N, S, E, W neighbour bits
    bool changed = true;
    while (changed) {
        changed = false;
        for (int pass = 0; pass < 4; ++pass) {
            for (auto i : live) {
                if (!k.data[i]) continue;
                int x = i % w, y = i / w;
                uint8_t c = neighbourhood(k, x, y);
                if (c & (1u << side[pass])) continue;
                if (popcount8(c) < 2 || !kSimple[c]) continue;
                k.data[i] = 0;
                changed = true;
            }
        }
        if (changed) {
            size_t n = 0;
            for (auto i : live)
                if (k.data[i]) live[n++] = i;
            live.resize(n);
        }
    }
}

Mask thin_skeleton(const Mask& shape, const Mask& anchors, const std::vector<int32_t>& distance2) {
    const int w = shape.width, h = shape.height;
    Mask k = shape;
    // Phase 1: removal of simple non-anchor pixels in order of increasing
    // squared distance, with a bucket queue (one linked list per squared
    // distance). A pixel whose neighbour is removed is queued again, at the
    // current level at least, since it may have become simple. Only pixels
    // next to the background start in the queue.
    const size_t n = size_t(w) * h;
    int32_t max_d2 = 0;
    for (size_t i = 0; i < n; ++i)
        if (k.data[i]) max_d2 = std::max(max_d2, distance2[i]);
    std::vector<int32_t> head(size_t(max_d2) + 1, -1), next(n, -1);
    std::vector<uint8_t> queued(n, 0);
    auto push = [&](int32_t i, int32_t level) {
        queued[i] = 1;
        next[i] = head[level];
        head[level] = i;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int i = y * w + x;
            if (k.data[i] && !anchors.data[i] && neighbourhood(k, x, y) != 0xff) push(i, distance2[i]);
        }
    for (int32_t level = 0; level <= max_d2; ++level) {
        while (head[level] >= 0) {
            const int32_t i = head[level];
            head[level] = next[i];
            queued[i] = 0;
            const int x = i % w, y = i / w;
            if (!kSimple[neighbourhood(k, x, y)]) continue;
            k.data[i] = 0;
            for (int d = 0; d < 8; ++d) {
                int nx = x + kDx[d], ny = y + kDy[d];
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                int j = ny * w + nx;
                if (k.data[j] && !anchors.data[j] && !queued[j]) push(j, std::max(level, distance2[j]));
            }
        }
    }

    thin_to_one_pixel(k);
    return k;
}

}  // namespace satinflow
