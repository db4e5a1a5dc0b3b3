#include "segment/regions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace satinflow {
namespace {

constexpr int32_t kOutside = -1;
constexpr int32_t kUnlabelled = -2;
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

}  // namespace

std::vector<std::vector<Vec2>> region_outline(const std::vector<int32_t>& labels, int w, int h, int label,
                                              Pixel origin, int x0, int y0, int x1, int y1) {
    if (x1 < 0) x1 = w;
    if (y1 < 0) y1 = h;
    auto in = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && labels[size_t(y) * w + x] == label; };
    // Directed pixel edges between corners (corner (i, j) is the point
    // (i - 0.5, j - 0.5)), the region on their right in image coordinates.
    struct Edge {
        int x0, y0, x1, y1;
    };
    std::vector<Edge> edges;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            if (!in(x, y)) continue;
            if (!in(x, y - 1)) edges.push_back({x, y, x + 1, y});
            if (!in(x + 1, y)) edges.push_back({x + 1, y, x + 1, y + 1});
            if (!in(x, y + 1)) edges.push_back({x + 1, y + 1, x, y + 1});
            if (!in(x - 1, y)) edges.push_back({x, y + 1, x, y});
        }
    std::map<std::pair<int, int>, std::vector<int>> from;
    for (int i = 0; i < int(edges.size()); ++i) from[{edges[i].x0, edges[i].y0}].push_back(i);
    std::vector<char> used(edges.size(), 0);
    std::vector<std::vector<Vec2>> outer, holes;
    for (int start = 0; start < int(edges.size()); ++start) {
        if (used[start]) continue;
        std::vector<std::pair<int, int>> loop;
        int e = start;
        while (!used[e]) {
            used[e] = 1;
            loop.push_back({edges[e].x0, edges[e].y0});
            const auto& next = from[{edges[e].x1, edges[e].y1}];
            // Where two edges leave a corner (pixels touching diagonally),
            // turn right, so 4-connected parts get loops of their own.
            const int dx = edges[e].x1 - edges[e].x0, dy = edges[e].y1 - edges[e].y0;
            int pick = -1;
            for (int cand : next) {
                if (used[cand] && cand != start) continue;
                const int ex = edges[cand].x1 - edges[cand].x0, ey = edges[cand].y1 - edges[cand].y0;
                const bool right_turn = dx * ey - dy * ex > 0;
                if (pick < 0 || right_turn) pick = cand;
            }
            if (pick < 0) break;
            e = pick;
        }
        // Keep the corners only.
        std::vector<Vec2> pts;
        double area2 = 0;
        const size_t n = loop.size();
        for (size_t i = 0; i < n; ++i) {
            const auto& p = loop[(i + n - 1) % n];
            const auto& c = loop[i];
            const auto& q = loop[(i + 1) % n];
            area2 += double(c.first) * q.second - double(q.first) * c.second;
            const bool straight = (c.first - p.first) * (q.second - c.second) == (c.second - p.second) * (q.first - c.first);
            if (!straight) pts.push_back({c.first - 0.5 + origin.x, c.second - 0.5 + origin.y});
        }
        // With y down, outer loops run clockwise on screen: positive area.
        (area2 > 0 ? outer : holes).push_back(std::move(pts));
    }
    for (auto& hl : holes) outer.push_back(std::move(hl));
    return outer;
}

RegionMap build_regions(const SkeletonView& view, const std::vector<SegmentBoundary>& boundaries,
                        int min_region_px) {
    const ShapeSkeleton& s = view.shape();
    const int w = s.mask.width, h = s.mask.height;
    RegionMap out;
    std::vector<int32_t>& lab = out.labels;
    lab.assign(size_t(w) * h, kOutside);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (s.mask.at(x, y)) lab[size_t(y) * w + x] = kUnlabelled;
    auto at = [&](int x, int y) -> int32_t& { return lab[size_t(y) * w + x]; };
    auto valid = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };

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
                if (!valid(q.x, q.y) || at(q.x, q.y) == kOutside) break;
                p = p + dir * 0.5;
            }
            return p;
        };
        a = extend(a, -d);
        b = extend(b, d);
        digital_line(a, b, [&](Pixel p) {
            if (!valid(p.x, p.y) || at(p.x, p.y) == kOutside) return;
            at(p.x, p.y) = kCut;
            cut_pixels[k].push_back(p.y * w + p.x);
        });
    }

    // 4-connected components of the uncut pixels, in raster order.
    int next = 0;
    std::vector<int32_t> queue;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (at(x, y) != kUnlabelled) continue;
            const int id = next++;
            at(x, y) = id;
            queue.assign(1, y * w + x);
            for (size_t qi = 0; qi < queue.size(); ++qi) {
                const int cx = queue[qi] % w, cy = queue[qi] / w;
                const int nx[4] = {cx + 1, cx - 1, cx, cx}, ny[4] = {cy, cy, cy + 1, cy - 1};
                for (int k = 0; k < 4; ++k)
                    if (valid(nx[k], ny[k]) && at(nx[k], ny[k]) == kUnlabelled) {
                        at(nx[k], ny[k]) = id;
                        queue.push_back(ny[k] * w + nx[k]);
                    }
            }
        }
    // Cut pixels join a region next to them (breadth first from the
    // labelled pixels, in raster order).
    queue.clear();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (at(x, y) >= 0) queue.push_back(y * w + x);
    if (queue.empty()) {
        for (auto& v : lab)
            if (v == kCut) v = 0;
        next = 1;
    }
    for (size_t qi = 0; qi < queue.size(); ++qi) {
        const int cx = queue[qi] % w, cy = queue[qi] / w;
        const int nx[4] = {cx + 1, cx - 1, cx, cx}, ny[4] = {cy, cy, cy + 1, cy - 1};
        for (int k = 0; k < 4; ++k)
            if (valid(nx[k], ny[k]) && at(nx[k], ny[k]) == kCut) {
                at(nx[k], ny[k]) = at(cx, cy);
                queue.push_back(ny[k] * w + nx[k]);
            }
    }
    for (auto& v : lab)
        if (v == kCut) v = 0;  // cut pixels with no region around (cannot stay unlabelled)

    // Slivers join the neighbour with the longest shared border, smallest
    // first, until none is left.
    while (next > 1) {
        std::vector<int64_t> area(next, 0);
        for (auto v : lab)
            if (v >= 0) ++area[v];
        int small = -1;
        for (int r = 0; r < next; ++r)
            if (area[r] < min_region_px && (small < 0 || area[r] < area[small])) small = r;
        if (small < 0) break;
        std::map<int, int> border;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (at(x, y) != small) continue;
                const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
                for (int k = 0; k < 4; ++k)
                    if (valid(nx[k], ny[k]) && at(nx[k], ny[k]) >= 0 && at(nx[k], ny[k]) != small)
                        ++border[at(nx[k], ny[k])];
            }
        int into = -1;
        for (auto [r, n] : border)
            if (into < 0 || n > border[into]) into = r;
        if (into < 0) break;  // an island: keep it
        for (auto& v : lab)
            if (v == small) v = into;
            else if (v > small) --v;
        --next;
    }
    // Compact labels in raster order of first pixel.
    {
        std::vector<int> remap(next, -1);
        int k = 0;
        for (auto& v : lab)
            if (v >= 0) {
                if (remap[v] < 0) remap[v] = k++;
                v = remap[v];
            }
        next = k;
    }

    out.regions.resize(next);
    std::vector<std::set<int>> nb(next), sb_of(next), curves_of(next);
    std::vector<std::array<int, 4>> bbox(next, {w, h, 0, 0});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int v = at(x, y);
            if (v < 0) continue;
            ++out.regions[v].area;
            bbox[v] = {std::min(bbox[v][0], x), std::min(bbox[v][1], y), std::max(bbox[v][2], x + 1),
                       std::max(bbox[v][3], y + 1)};
            if (x + 1 < w && at(x + 1, y) >= 0 && at(x + 1, y) != v) {
                nb[v].insert(at(x + 1, y));
                nb[at(x + 1, y)].insert(v);
            }
            if (y + 1 < h && at(x, y + 1) >= 0 && at(x, y + 1) != v) {
                nb[v].insert(at(x, y + 1));
                nb[at(x, y + 1)].insert(v);
            }
        }
    for (size_t k = 0; k < boundaries.size(); ++k)
        for (int32_t i : cut_pixels[k]) {
            const int cx = i % w, cy = i / w;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (valid(cx + dx, cy + dy) && at(cx + dx, cy + dy) >= 0)
                        sb_of[at(cx + dx, cy + dy)].insert(boundaries[k].id);
        }
    for (const auto& c : s.curves) {
        const auto& chain = s.chains[c.chain];
        for (size_t k = 0; k < c.t.size(); ++k) {
            const Pixel p = chain.pixels[(c.first + k) % chain.pixels.size()];
            if (!view.in_crop(p)) continue;
            const int v = lab[s.local_index(p)];
            if (v >= 0) curves_of[v].insert(c.id);
        }
    }
    for (int r = 0; r < next; ++r) {
        Region& reg = out.regions[r];
        reg.id = r;
        reg.neighbours.assign(nb[r].begin(), nb[r].end());
        reg.segment_boundaries.assign(sb_of[r].begin(), sb_of[r].end());
        reg.skeleton_curves.assign(curves_of[r].begin(), curves_of[r].end());
        reg.outline = region_outline(lab, w, h, r, s.origin, bbox[r][0], bbox[r][1], bbox[r][2], bbox[r][3]);
    }
    return out;
}

}  // namespace satinflow
