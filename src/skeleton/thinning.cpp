#include "skeleton/thinning.hpp"

#include "raster/runs.hpp"
#include "skeleton/axis_topology.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <memory>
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

constexpr std::array<uint8_t, 256> make_count_table() {
    std::array<uint8_t, 256> t{};
    for (int c = 0; c < 256; ++c)
        for (int k = 0; k < 8; ++k) t[c] = uint8_t(t[c] + ((c >> k) & 1));
    return t;
}
constexpr std::array<uint8_t, 256> kCount = make_count_table();

// The directional passes' rule in one lookup: bit p of kThinnable[code] says
// that a pixel with that neighbourhood goes in pass p (N, S, E, W borders in
// turn: its neighbour on that side is background), being simple and no end
// (two neighbours or more).
constexpr int kPassSide[4] = {2, 6, 0, 4};  // N, S, E, W neighbour bits
const std::array<uint8_t, 256> kThinnable = [] {
    std::array<uint8_t, 256> t{};
    for (int c = 0; c < 256; ++c)
        for (int pass = 0; pass < 4; ++pass)
            if (!(c & (1 << kPassSide[pass])) && kCount[size_t(c)] >= 2 && kSimple[size_t(c)])
                t[size_t(c)] |= uint8_t(1 << pass);
    return t;
}();

// The neighbourhood code of the pixel at p in a raster of width w, p not on
// the raster's edge.
inline uint8_t interior_code(const uint8_t* p, int w) {
    return uint8_t((p[1] != 0) | (p[1 - w] != 0) << 1 | (p[-w] != 0) << 2 | (p[-1 - w] != 0) << 3 |
                   (p[-1] != 0) << 4 | (p[w - 1] != 0) << 5 | (p[w] != 0) << 6 | (p[w + 1] != 0) << 7);
}

// Whether every pixel of m is 0 or 1 (eight at a time).
bool zeros_and_ones(const Mask& m) {
    const uint8_t* p = m.data.data();
    const size_t n = m.data.size();
    size_t i = 0;
    uint64_t high = 0;
    for (; i + 8 <= n; i += 8) {
        uint64_t v;
        std::memcpy(&v, p + i, 8);
        high |= v & 0xfefefefefefefefeull;
    }
    for (; i < n; ++i) high |= p[i] & 0xfe;
    return high == 0;
}

}  // namespace

uint8_t neighbourhood(const Mask& m, int x, int y) {
    if (x > 0 && y > 0 && x + 1 < m.width && y + 1 < m.height)
        return interior_code(m.data.data() + size_t(y) * m.width + x, m.width);
    uint8_t c = 0;
    for (int k = 0; k < 8; ++k)
        if (m.get(x + kDx[k], y + kDy[k])) c |= uint8_t(1u << k);
    return c;
}

bool is_simple(uint8_t code) { return kSimple[code] != 0; }
int neighbour_count(uint8_t code) { return kCount[code]; }

namespace {

// The rounds of thin_to_one_pixel over the pixels `live`. `complete`: live
// holds every set pixel of k (sorted), so the pixels of a next round can be
// picked from it by a flag instead of being sorted. `removed` (optional)
// receives the index of every pixel removed.
void thin_rounds(Mask& k, std::vector<int32_t> live, bool complete, std::vector<int32_t>* removed = nullptr) {
    const int w = k.width, h = k.height;
    // Directional passes (north, south, east, west borders in turn) that
    // remove simple pixels with two or more neighbours, until stable. One side
    // at a time, so a two-pixel-wide line loses one side and not its end.
    // Only the given pixels are looked at, and the neighbours of removed
    // ones in the next round.
    if (!std::is_sorted(live.begin(), live.end())) std::sort(live.begin(), live.end());
    live.erase(std::unique(live.begin(), live.end()), live.end());
    // With no set pixel on the raster's edge (a crop's margin makes sure of
    // it), neighbours are plain index offsets.
    const bool interior = edge_is_clear(k);
    const int off[8] = {1, 1 - w, -w, -1 - w, -1, w - 1, w, w + 1};
    auto code_of = [&](int32_t i) {
        return interior ? interior_code(k.data.data() + i, w) : neighbourhood(k, i % w, i / w);
    };
    // A pixel turned down in pass p is turned down there again as long as
    // its neighbourhood stays the same, so it is not looked at again until a
    // neighbour goes: bit 1 << (p + 1) of its byte records that (the mask's
    // set pixels are 1, and only nonzero counts for neighbourhoods), and bit
    // kWoken that a neighbour went in this round. Masks with other values,
    // and a few pixels to look at (not worth the check of the whole mask),
    // go without the marks.
    constexpr uint8_t kWoken = 0x20;
    const bool marks = live.size() >= k.data.size() / 256 && zeros_and_ones(k);
    complete = complete && marks;
    const std::vector<int32_t> all = complete ? live : std::vector<int32_t>{};
    std::vector<int32_t> woken;
    // Every pixel that may carry a mark: the first list and every woken one.
    std::vector<int32_t> looked_at;
    auto wake = [&](int32_t j) {
        if (!marks) {
            woken.push_back(j);
            return;
        }
        if (!(k.data[j] & kWoken) && !complete) woken.push_back(j);
        k.data[j] = 1 | kWoken;
    };
    // With every set pixel in `live` and none on the raster's edge, each
    // one's neighbourhood code is computed once and then kept up to date (a
    // pixel that goes clears its bit in its neighbours' codes) instead of
    // being read from the raster at every look.
    const bool cached = complete && interior;
    if (cached) {
        std::unique_ptr<uint8_t[]> codes = std::make_unique_for_overwrite<uint8_t[]>(k.data.size());
        for (auto i : live) codes[size_t(i)] = code_of(i);
        // The same rounds, in a loop of their own: the codes say which
        // neighbours are set (only they are woken, and lose the pixel from
        // their codes), and the next round's pixels are the woken ones of
        // `all`, in its order.
        uint8_t* data = k.data.data();
        for (bool changed = true; changed;) {
            changed = false;
            for (int pass = 0; pass < 4; ++pass) {
                const uint8_t turned_down = uint8_t(2u << pass), rule = uint8_t(1u << pass);
                for (const int32_t i : live) {
                    const uint8_t v = data[i];
                    if (!v || (v & turned_down)) continue;
                    const uint8_t c = codes[size_t(i)];
                    if (!(kThinnable[c] & rule)) {
                        data[i] = v | turned_down;
                        continue;
                    }
                    data[i] = 0;
                    changed = true;
                    if (removed) removed->push_back(i);
                    for (unsigned m = c; m != 0; m &= m - 1) {
                        const int d = std::countr_zero(m);
                        const int32_t j = i + off[d];
                        data[j] = 1 | kWoken;
                        codes[size_t(j)] &= uint8_t(~(1u << ((d + 4) & 7)));  // i is j's neighbour d + 4
                    }
                }
            }
            if (!changed) break;
            live.clear();
            for (const int32_t i : all)
                if (data[i] & kWoken) {
                    data[i] &= uint8_t(~kWoken);
                    live.push_back(i);
                }
        }
        for (const int32_t i : all) data[i] = data[i] ? 1 : 0;
        return;
    }
    bool changed = true;
    while (changed) {
        changed = false;
        woken.clear();
        if (marks && !complete) looked_at.insert(looked_at.end(), live.begin(), live.end());
        for (int pass = 0; pass < 4; ++pass) {
            const uint8_t turned_down = uint8_t(2u << pass);
            for (auto i : live) {
                if (!k.data[i] || (k.data[i] & turned_down)) continue;
                const uint8_t c = code_of(i);
                if (!(kThinnable[c] & (1u << pass))) {
                    if (marks) k.data[i] |= turned_down;
                    continue;
                }
                k.data[i] = 0;
                changed = true;
                if (removed) removed->push_back(i);
                if (interior) {
                    for (int d = 0; d < 8; ++d)
                        if (k.data[i + off[d]]) wake(i + off[d]);
                    continue;
                }
                const int x = i % w, y = i / w;
                for (int d = 0; d < 8; ++d) {
                    int nx = x + kDx[d], ny = y + kDy[d];
                    if (nx >= 0 && ny >= 0 && nx < w && ny < h && k.data[size_t(ny) * w + nx]) wake(ny * w + nx);
                }
            }
        }
        if (!changed) break;
        // A pixel looked at in this round and not woken since was turned
        // down in every pass for the neighbourhood it still has, and would
        // be again: only the woken ones that are still set are looked at in
        // the next round, in raster order.
        live.clear();
        if (complete) {
            for (auto i : all)
                if (k.data[i] & kWoken) {
                    k.data[i] &= uint8_t(~kWoken);
                    live.push_back(i);
                }
            continue;
        }
        std::sort(woken.begin(), woken.end());
        woken.erase(std::unique(woken.begin(), woken.end()), woken.end());
        for (auto i : woken)
            if (k.data[i]) {
                if (marks) k.data[i] &= uint8_t(~kWoken);
                live.push_back(i);
            }
    }
    if (!marks) return;
    for (auto i : complete ? all : looked_at) k.data[i] = k.data[i] ? 1 : 0;
}

}  // namespace

void thin_to_one_pixel(Mask& k) {
    std::vector<int32_t> all;
    for (int y = 0; y < k.height; ++y) {
        const uint8_t* row = k.data.data() + size_t(y) * k.width;
        for_each_set_pixel(row, k.width, [&](int x) { all.push_back(y * k.width + x); });
    }
    thin_rounds(k, std::move(all), true);
}

void thin_to_one_pixel(Mask& k, std::vector<int32_t> live, std::vector<int32_t>* removed) {
    thin_rounds(k, std::move(live), false, removed);
}

Mask thin_skeleton(const Mask& shape, const Mask& anchors, const SquaredDistances& distance2,
                   int shape_holes) {
    const int w = shape.width, h = shape.height;
    if (shape_holes >= 0) {
        Mask axis = anchors;
        if (fill_axis_holes(shape, shape_holes, axis)) {
            thin_to_one_pixel(axis);
            return axis;
        }
    }
    Mask k = shape;
    // Phase 1: removal of simple non-anchor pixels in order of increasing
    // squared distance, raster order within a distance (a counting sort, so
    // memory is walked mostly forwards). A pixel that is not simple when its
    // turn comes is deferred; when a neighbour of a deferred pixel is removed
    // later, it is checked again at once.
    const size_t n = size_t(w) * h;
    int32_t max_d2 = 0;
    size_t count = 0;
    for (size_t i = 0; i < n; ++i)
        if (k.data[i] && !anchors.data[i]) {
            max_d2 = std::max(max_d2, distance2[i]);
            ++count;
        }
    std::vector<int32_t> start(size_t(max_d2) + 2, 0), order(count);
    for (size_t i = 0; i < n; ++i)
        if (k.data[i] && !anchors.data[i]) ++start[size_t(distance2[i]) + 1];
    for (size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (size_t i = 0; i < n; ++i)
        if (k.data[i] && !anchors.data[i]) order[start[distance2[i]]++] = int32_t(i);
    start = {};
    // state: 1 = in the set, 2 = anchor, 4 = deferred
    std::vector<uint8_t>& state = k.data;
    for (size_t i = 0; i < n; ++i)
        if (anchors.data[i] && state[i]) state[i] = 3;
    const int off[8] = {1, 1 - w, -w, -1 - w, -1, w - 1, w, w + 1};
    auto code_of = [&](int32_t i) {
        const uint8_t* p = state.data() + i;
        return uint8_t((p[off[0]] & 1) | (p[off[1]] & 1) << 1 | (p[off[2]] & 1) << 2 |
                       (p[off[3]] & 1) << 3 | (p[off[4]] & 1) << 4 | (p[off[5]] & 1) << 5 |
                       (p[off[6]] & 1) << 6 | (p[off[7]] & 1) << 7);
    };
    // Pixels on the raster's edge need bounds checks; a crop's margin rules
    // them out, and then neighbours are plain offsets.
    bool all_interior = true;
    for (int x = 0; x < w && all_interior; ++x)
        all_interior = !(state[x] & 1) && !(state[size_t(h - 1) * w + x] & 1);
    for (int y = 0; y < h && all_interior; ++y)
        all_interior = !(state[size_t(y) * w] & 1) && !(state[size_t(y) * w + w - 1] & 1);
    auto code = [&](int32_t i) {
        if (all_interior) return code_of(i);
        uint8_t c = 0;
        const int x = i % w, y = i / w;
        for (int d = 0; d < 8; ++d) {
            int nx = x + kDx[d], ny = y + kDy[d];
            if (nx >= 0 && ny >= 0 && nx < w && ny < h && (state[size_t(ny) * w + nx] & 1)) c |= uint8_t(1u << d);
        }
        return c;
    };
    std::vector<int32_t> recheck;
    auto wake = [&](int32_t j) {
        if (state[j] & 4) {
            state[j] &= uint8_t(~4);
            recheck.push_back(j);
        }
    };
    auto remove = [&](int32_t i) {
        state[i] = 0;
        if (all_interior) {
            for (int d = 0; d < 8; ++d) wake(i + off[d]);
            return;
        }
        const int x = i % w, y = i / w;
        for (int d = 0; d < 8; ++d) {
            int nx = x + kDx[d], ny = y + kDy[d];
            if (nx >= 0 && ny >= 0 && nx < w && ny < h) wake(ny * w + nx);
        }
    };
    for (int32_t i : order) {
        if (kSimple[code(i)]) {
            remove(i);
            while (!recheck.empty()) {
                int32_t j = recheck.back();
                recheck.pop_back();
                if (kSimple[code(j)]) remove(j);
                else state[j] |= 4;
            }
        } else {
            state[i] |= 4;
        }
    }
    for (auto& v : state) v &= 1;

    thin_to_one_pixel(k);
    return k;
}

}  // namespace satinflow
