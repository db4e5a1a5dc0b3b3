#include "segment/regions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "raster/runs.hpp"

namespace satinflow {
namespace {

constexpr int32_t kOutside = -1;
constexpr int32_t kCut = -3;

// The pixels of an 8-connected digital line from a to b (crop coordinates).
template <class Visit>
void digital_line(Vec2 a, Vec2 b, Visit visit) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const int steps = std::max(1, int(std::ceil(std::max(std::abs(dx), std::abs(dy)))));
    Pixel last{int(std::lround(a.x)) - 1000000, 0};
    for (int i = 0; i <= steps; ++i) {
        const double u = double(i) / steps;
        const Pixel p{int(std::lround(a.x + dx * u)), int(std::lround(a.y + dy * u))};
        if (p == last) continue;
        visit(p);
        last = p;
    }
}

// Whether the n labels from a and from b are equal, one by one (no early
// exit: the loop runs on vectors).
bool same_labels(const int32_t* a, const int32_t* b, int n) {
    int32_t diff = 0;
    for (int k = 0; k < n; ++k) diff |= a[k] ^ b[k];
    return diff == 0;
}

}  // namespace

// A directed pixel edge between corners as one number: its start corner's
// key (y * (w + 1) + x for corner (x, y)) times 4 plus its direction, the
// directions numbered so that the numbers sort as (start corner, end x,
// end y) do.
enum EdgeDirection : int { kLeft = 0, kUp = 1, kDown = 2, kRight = 3 };
constexpr int kEdgeDx[4] = {-1, 0, 0, 1}, kEdgeDy[4] = {0, -1, 1, 0};

std::vector<std::vector<std::vector<Vec2>>> region_outlines(const std::vector<int32_t>& labels, int w, int h,
                                                            int regions, Pixel origin) {
    // Directed pixel edges between corners (corner (i, j) is the point
    // (i - 0.5, j - 0.5)), the region on their right in image coordinates,
    // gathered per region.
    std::vector<std::vector<uint64_t>> edges(regions);
    const int64_t stride = w + 1;
    auto add = [&](int v, int x0, int y0, EdgeDirection d) {
        if (v >= 0 && v < regions) edges[v].push_back(uint64_t(y0 * stride + x0) << 2 | uint64_t(d));
    };
    // Per row y: the horizontal edges between rows y - 1 and y (rows -1 and
    // h are outside), then the vertical edges between the columns of row y
    // (one sweep, so each row is read while it is in cache): each place
    // where the label changes is the edge of the pixels on both sides. (The
    // order does not matter: each region's edges are sorted below.)
    const std::vector<int32_t> outside(size_t(w), -1);
    constexpr int kChunk = 32;  // pixels compared at once before looking closer
    for (int y = 0; y <= h; ++y) {
        const int32_t* up = y > 0 ? &labels[size_t(y - 1) * w] : outside.data();
        const int32_t* cur = y < h ? &labels[size_t(y) * w] : outside.data();
        for (int x0 = 0; x0 < w; x0 += kChunk) {
            const int x1 = std::min(w, x0 + kChunk);
            if (same_labels(up + x0, cur + x0, x1 - x0)) continue;  // most of a row is
            for (int x = x0; x < x1; ++x) {
                if (up[x] == cur[x]) continue;
                add(cur[x], x, y, kRight);    // top edge of (x, y)
                add(up[x], x + 1, y, kLeft);  // bottom edge of (x, y - 1)
            }
        }
        if (y == h) break;
        const int32_t* row = cur;
        auto vertical = [&](int x) {
            const int32_t left = x > 0 ? row[x - 1] : -1, right = x < w ? row[x] : -1;
            if (left == right) return;
            add(right, x, y + 1, kUp);  // left edge of (x, y)
            add(left, x, y, kDown);     // right edge of (x - 1, y)
        };
        vertical(0);
        vertical(w);
        for (int x0 = 1; x0 < w; x0 += kChunk) {
            const int x1 = std::min(w, x0 + kChunk);
            if (same_labels(row + x0 - 1, row + x0, x1 - x0)) continue;
            for (int x = x0; x < x1; ++x) vertical(x);
        }
    }
    std::vector<std::vector<std::vector<Vec2>>> out(regions);
    std::vector<std::pair<int, int>> loop;
    // Per region, where each corner row's edges begin in its sorted list
    // (row_first[y - y_lo] for the rows y_lo .. y_hi + 1 that it spans): the
    // edges leaving a corner are found by a binary search within its row,
    // with no corner-sized table to fill.
    std::vector<int32_t> row_first;
    for (int v = 0; v < regions; ++v) {
        auto& ev = edges[v];
        std::sort(ev.begin(), ev.end());
        const int n_edges = int(ev.size());
        if (n_edges == 0) continue;
        const int y_lo = int(int64_t(ev.front() >> 2) / stride), y_hi = int(int64_t(ev.back() >> 2) / stride);
        row_first.assign(size_t(y_hi - y_lo) + 2, n_edges);
        row_first[0] = 0;
        for (int i = 0, y = y_lo; i < n_edges; ++i)
            while (int64_t(ev[i] >> 2) >= (y + 1) * stride) row_first[size_t(++y - y_lo)] = i;
        std::vector<char> used(ev.size(), 0);
        std::vector<std::vector<Vec2>> outer, holes;
        for (int start = 0; start < n_edges; ++start) {
            if (used[start]) continue;
            loop.clear();
            int e = start;
            // The corner the edge starts from; each next edge starts where
            // the last ended.
            int x0 = int(int64_t(ev[e] >> 2) % stride), y0 = int(int64_t(ev[e] >> 2) / stride);
            while (!used[e]) {
                used[e] = 1;
                loop.push_back({x0, y0});
                const int d = int(ev[e] & 3), dx = kEdgeDx[d], dy = kEdgeDy[d];
                const int64_t key = (y0 + dy) * stride + x0 + dx;
                // Where two edges leave a corner (pixels touching diagonally),
                // turn right, so 4-connected parts get loops of their own.
                int pick = -1;
                const int cy = y0 + dy;
                int cand = n_edges;
                if (cy >= y_lo && cy <= y_hi) {
                    const auto row = ev.begin() + row_first[size_t(cy - y_lo)],
                               row_end = ev.begin() + row_first[size_t(cy - y_lo) + 1];
                    cand = int(std::lower_bound(row, row_end, uint64_t(key) << 2) - ev.begin());
                }
                for (; cand < n_edges && int64_t(ev[cand] >> 2) == key; ++cand) {
                    if (used[cand] && cand != start) continue;
                    const int cd = int(ev[cand] & 3);
                    if (pick < 0 || dx * kEdgeDy[cd] - dy * kEdgeDx[cd] > 0) pick = cand;
                }
                if (pick < 0) break;
                e = pick;
                x0 += dx;
                y0 += dy;
            }
            // Keep the corners only.
            std::vector<Vec2> pts;
            double area2 = 0;
            const size_t n = loop.size();
            for (size_t i = 0; i < n; ++i) {
                const auto& p = loop[i > 0 ? i - 1 : n - 1];
                const auto& c = loop[i];
                const auto& q = loop[i + 1 < n ? i + 1 : 0];
                area2 += double(c.first) * q.second - double(q.first) * c.second;
                const bool straight =
                    (c.first - p.first) * (q.second - c.second) == (c.second - p.second) * (q.first - c.first);
                if (!straight) pts.push_back({c.first - 0.5 + origin.x, c.second - 0.5 + origin.y});
            }
            // With y down, outer loops run clockwise on screen: positive area.
            (area2 > 0 ? outer : holes).push_back(std::move(pts));
        }
        for (auto& hl : holes) outer.push_back(std::move(hl));
        out[v] = std::move(outer);
    }
    return out;
}

RegionMap build_regions(const SkeletonView& view, const std::vector<SegmentBoundary>& boundaries,
                        int min_region_px) {
    const ShapeSkeleton& s = view.shape();
    const int w = s.mask.width, h = s.mask.height;
    RegionMap out;
    std::vector<int32_t>& lab = out.labels;
    lab.assign(size_t(w) * h, kOutside);
    Mask free = s.mask;  // the shape less the cut pixels
    auto at = [&](int x, int y) -> int32_t& { return lab[size_t(y) * w + x]; };
    auto valid = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };
    // A run's pixels all set to v (the count taken once: a store to a label
    // could otherwise be a store to the run's own ends).
    auto paint = [&](const Run& r, int32_t v) {
        std::fill_n(lab.begin() + (ptrdiff_t(r.y) * w + r.x0), r.x1 - r.x0 + 1, v);
    };

    // Cut lines, each extended past its ends until it meets the background.
    std::vector<std::vector<int32_t>> cut_pixels(boundaries.size());
    const Vec2 o = s.origin.vec();
    for (size_t k = 0; k < boundaries.size(); ++k) {
        Vec2 a = boundaries[k].a.pos - o, b = boundaries[k].b.pos - o;
        const double len = distance(a, b);
        if (len == 0) continue;
        const Vec2 d = (b - a) / len;
        auto extend = [&](Vec2 p, Vec2 dir) {
            for (int i = 0; i < 8; ++i) {
                const Pixel q{int(std::lround(p.x)), int(std::lround(p.y))};
                if (!valid(q.x, q.y) || !s.mask.at(q.x, q.y)) break;
                p = p + dir * 0.5;
            }
            return p;
        };
        a = extend(a, -d);
        b = extend(b, d);
        digital_line(a, b, [&](Pixel p) {
            if (!valid(p.x, p.y) || !s.mask.at(p.x, p.y)) return;
            at(p.x, p.y) = kCut;
            free.at(p.x, p.y) = 0;
            cut_pixels[k].push_back(p.y * w + p.x);
        });
    }

    // 4-connected components of the uncut pixels, numbered in raster order
    // of their first pixel (runs and union-find).
    const Runs runs = runs_of(free, true);
    const std::vector<uint32_t> first_run = label_runs(runs, false);
    std::vector<int> comp_of_run(runs.runs.size(), -1);
    std::vector<int64_t> comp_area;
    int next = 0;
    for (size_t i = 0; i < runs.runs.size(); ++i) {
        const uint32_t f = first_run[i];
        if (comp_of_run[f] < 0) {
            comp_of_run[f] = next++;
            comp_area.push_back(0);
        }
        const int id = comp_of_run[f];
        const Run& r = runs.runs[i];
        paint(r, id);
        comp_area[id] += r.x1 - r.x0 + 1;
    }
    // Parts that touch only at a corner are one region unless a cut passes
    // there: a one-pixel diagonal stroke is one region, while the two sides
    // of a cut (which is 8-connected) stay apart.
    {
        std::vector<int> parent(next);
        for (int r = 0; r < next; ++r) parent[r] = r;
        auto root = [&](int r) {
            while (parent[r] != r) r = parent[r] = parent[parent[r]];
            return r;
        };
        // A pixel and the one diagonally below it are already one part when
        // either pixel between them is uncut; so only the ends of runs, whose
        // side neighbour is not, can touch another part at a corner.
        bool joined = false;
        for (const Run& r : runs.runs) {
            const int y = r.y;
            if (y + 1 >= h) continue;
            for (const auto& [x, dx] : {std::pair{r.x0, -1}, std::pair{r.x1, 1}}) {
                const int nx = x + dx;
                if (!valid(nx, y + 1)) continue;
                const int32_t v = at(x, y), u = at(nx, y + 1);
                if (u < 0 || at(nx, y) == kCut || at(x, y + 1) == kCut) continue;
                const int a = root(v), b = root(u);
                if (a == b) continue;
                parent[std::max(a, b)] = std::min(a, b);  // the root stays the first in raster order
                joined = true;
            }
        }
        if (joined) {
            std::vector<int> id(next, -1);
            std::vector<int64_t> area;
            int k = 0;
            for (int r = 0; r < next; ++r)
                if (root(r) == r) {
                    id[r] = k++;
                    area.push_back(0);
                }
            for (int r = 0; r < next; ++r) area[id[root(r)]] += comp_area[r];
            for (const Run& r : runs.runs) {
                paint(r, id[root(at(r.x0, r.y))]);
            }
            next = k;
            comp_area = std::move(area);
        }
    }
    // Cut pixels join a region next to them, pass by pass (a pixel deep in
    // a thick cut waits for its neighbours).
    if (next == 0) {
        next = 1;
        comp_area.assign(1, 0);
    }
    std::vector<int32_t> cuts;
    for (const auto& list : cut_pixels) cuts.insert(cuts.end(), list.begin(), list.end());
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<int32_t> pending = cuts;
    while (!pending.empty()) {
        std::vector<int32_t> left;
        for (int32_t i : pending) {
            const int cx = i % w, cy = i / w;
            const int nx[4] = {cx + 1, cx - 1, cx, cx}, ny[4] = {cy, cy, cy + 1, cy - 1};
            int v = -1;
            for (int k = 0; k < 4 && v < 0; ++k)
                if (valid(nx[k], ny[k]) && at(nx[k], ny[k]) >= 0) v = at(nx[k], ny[k]);
            if (v < 0) {
                left.push_back(i);
                continue;
            }
            lab[i] = v;
            ++comp_area[v];
        }
        if (left.size() == pending.size()) {
            // Cut pixels with no region around (a shape that is all cut).
            for (int32_t i : left) {
                lab[i] = 0;
                ++comp_area[0];
            }
            break;
        }
        pending.swap(left);
    }

    // Slivers join the neighbour with the longest shared border, smallest
    // first (a union of labels, applied once at the end).
    std::vector<int> parent(next);
    for (int r = 0; r < next; ++r) parent[r] = r;
    auto root = [&](int r) {
        while (parent[r] != r) r = parent[r] = parent[parent[r]];
        return r;
    };
    std::vector<int> small;
    for (int r = 0; r < next; ++r)
        if (comp_area[r] < min_region_px) small.push_back(r);
    if (!small.empty() && next > 1) {
        std::vector<std::vector<int32_t>> pixels_of(next);
        std::vector<char> is_small(next, 0);
        for (int r : small) is_small[r] = 1;
        for (size_t i = 0; i < runs.runs.size(); ++i) {
            const Run& r = runs.runs[i];
            const int v = at(r.x0, r.y);
            if (is_small[v])
                for (int x = r.x0; x <= r.x1; ++x) pixels_of[v].push_back(r.y * w + x);
        }
        for (int32_t i : cuts)
            if (is_small[lab[i]]) pixels_of[lab[i]].push_back(i);
        std::stable_sort(small.begin(), small.end(), [&](int a, int b) { return comp_area[a] < comp_area[b]; });
        for (int r : small) {
            const int me = root(r);
            if (comp_area[me] >= min_region_px) continue;  // grown by an earlier merge
            std::map<int, int> border;
            for (int rr = 0; rr < next; ++rr) {
                if (root(rr) != me) continue;
                for (int32_t i : pixels_of[rr]) {
                    const int x = i % w, y = i / w;
                    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
                    for (int k = 0; k < 4; ++k) {
                        if (!valid(nx[k], ny[k]) || at(nx[k], ny[k]) < 0) continue;
                        const int o = root(at(nx[k], ny[k]));
                        if (o != me) ++border[o];
                    }
                }
            }
            int into = -1;
            for (auto [o, n] : border)
                if (into < 0 || n > border[into]) into = o;
            if (into < 0) continue;  // an island: keep it
            parent[me] = into;
            comp_area[into] += comp_area[me];
            for (int32_t i : pixels_of[me]) pixels_of[into].push_back(i);
            pixels_of[me].clear();
        }
    }
    // Labels from 0 in raster order of the regions' first uncut pixels.
    std::vector<int> remap(next);
    bool merged = false;
    for (int r = 0; r < next; ++r) merged = merged || root(r) != r;
    if (merged) {
        // Merged regions take the place of their first member.
        std::vector<int> id_of_root(next, -1);
        int k = 0;
        for (int r = 0; r < next; ++r) {
            const int top = root(r);
            if (id_of_root[top] < 0) id_of_root[top] = k++;
            remap[r] = id_of_root[top];
        }
        for (const Run& r : runs.runs) {
            paint(r, remap[at(r.x0, r.y)]);
        }
        for (int32_t i : cuts) lab[i] = remap[lab[i]];
        next = k;
    } else {
        for (int r = 0; r < next; ++r) remap[r] = r;
    }

    // Areas from the runs and the cut pixels; neighbours meet only
    // where a cut was (components are 4-separated by the cuts).
    out.regions.resize(next);
    // Per region, ids gathered with repeats (a repeat of the last one is
    // not kept), then sorted and made unique.
    std::vector<std::vector<int>> nb(next), sb_of(next), curves_of(next);
    auto note = [](std::vector<int>& list, int id) {
        if (list.empty() || list.back() != id) list.push_back(id);
    };
    auto grow = [&](int v, int x0, int x1, int) { out.regions[v].area += x1 - x0 + 1; };
    for (size_t i = 0; i < runs.runs.size(); ++i) {
        const Run& r = runs.runs[i];
        grow(at(r.x0, r.y), r.x0, r.x1, r.y);
    }
    for (int32_t i : cuts) {
        const int cx = i % w, cy = i / w, v = lab[i];
        grow(v, cx, cx, cy);
        const int nx[4] = {cx + 1, cx - 1, cx, cx}, ny[4] = {cy, cy, cy + 1, cy - 1};
        for (int k = 0; k < 4; ++k) {
            if (!valid(nx[k], ny[k])) continue;
            const int o = at(nx[k], ny[k]);
            if (o >= 0 && o != v) {
                note(nb[v], o);
                note(nb[o], v);
            }
        }
    }
    for (size_t k = 0; k < boundaries.size(); ++k)
        for (int32_t i : cut_pixels[k]) {
            const int cx = i % w, cy = i / w;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (valid(cx + dx, cy + dy) && at(cx + dx, cy + dy) >= 0)
                        note(sb_of[at(cx + dx, cy + dy)], boundaries[k].id);
        }
    for (const auto& c : s.curves) {
        const auto& chain = s.chains[c.chain];
        for (size_t k = 0; k < c.t.size(); ++k) {
            const Pixel p = chain.pixels[(c.first + k) % chain.pixels.size()];
            if (!view.in_crop(p)) continue;
            const int v = lab[s.local_index(p)];
            if (v >= 0) note(curves_of[v], c.id);
        }
    }
    for (int r = 0; r < next; ++r) {
        Region& reg = out.regions[r];
        reg.id = r;
        for (auto* list : {&nb[r], &sb_of[r], &curves_of[r]}) {
            std::sort(list->begin(), list->end());
            list->erase(std::unique(list->begin(), list->end()), list->end());
        }
        reg.neighbours = std::move(nb[r]);
        reg.segment_boundaries = std::move(sb_of[r]);
        reg.skeleton_curves = std::move(curves_of[r]);
    }
    auto outlines = region_outlines(lab, w, h, next, s.origin);
    for (int r = 0; r < next; ++r) out.regions[r].outline = std::move(outlines[r]);
    return out;
}

}  // namespace satinflow
