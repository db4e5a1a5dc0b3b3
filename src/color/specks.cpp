// Speck removal on a label image: components found once per round (on
// runs, so the cost is one pass over the pixels plus work per run), each
// speck relabelled in raster order of its first pixel (in place, so two
// neighbouring specks join rather than swap), until a round finds none.
#include "color/specks.hpp"

#include <algorithm>
#include <map>
#include <vector>

namespace satinflow {
namespace {

struct Run {
    int y, x0, x1;  // inclusive
    int16_t label;
};

struct Component {
    int16_t label = -1;
    int64_t area = 0;
    bool border = false;
    std::vector<size_t> runs;  // kept for small components only
};

uint32_t find(std::vector<uint32_t>& parent, uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
}

// Components of equal labels, found on horizontal runs: shapes join runs
// that touch diagonally too (8-connectivity), background only runs that
// overlap (4-connectivity).
std::vector<Component> components(const LabelImage& li, std::vector<Run>& runs, int64_t small) {
    const int w = li.width, h = li.height;
    runs.clear();
    std::vector<size_t> row(size_t(h) + 1, 0);
    for (int y = 0; y < h; ++y) {
        row[y] = runs.size();
        const int16_t* p = li.labels.data() + size_t(y) * w;
        for (int x = 0; x < w;) {
            int e = x;
            while (e + 1 < w && p[e + 1] == p[x]) ++e;
            runs.push_back({y, x, e, p[x]});
            x = e + 1;
        }
    }
    row[h] = runs.size();
    std::vector<uint32_t> parent(runs.size());
    for (size_t k = 0; k < runs.size(); ++k) parent[k] = uint32_t(k);
    for (int y = 1; y < h; ++y) {
        size_t a = row[y - 1];
        for (size_t b = row[y]; b < row[y + 1]; ++b) {
            const Run& rb = runs[b];
            const int reach = rb.label >= 0 ? 1 : 0;
            while (a < row[y] && runs[a].x1 < rb.x0 - reach) ++a;
            for (size_t k = a; k < row[y] && runs[k].x0 <= rb.x1 + reach; ++k)
                if (runs[k].label == rb.label) {
                    const uint32_t ra = find(parent, uint32_t(k)), rr = find(parent, uint32_t(b));
                    if (ra != rr) parent[std::max(ra, rr)] = std::min(ra, rr);
                }
        }
    }
    std::vector<int32_t> index(runs.size(), -1);
    std::vector<Component> out;
    for (size_t k = 0; k < runs.size(); ++k) {
        const uint32_t r = find(parent, uint32_t(k));
        if (index[r] < 0) index[r] = int32_t(out.size()), out.push_back({runs[k].label, 0, false, {}});
        Component& c = out[index[r]];
        const Run& run = runs[k];
        c.area += run.x1 - run.x0 + 1;
        c.border = c.border || run.y == 0 || run.y == h - 1 || run.x0 == 0 || run.x1 == w - 1;
        if (c.area <= small) c.runs.push_back(k);
    }
    for (Component& c : out)
        if (c.area > small) c.runs.clear();
    return out;
}

}  // namespace

SpeckReport drop_specks(LabelImage& li, int64_t min_pixels) {
    SpeckReport r;
    if (min_pixels <= 1 || li.labels.empty()) return r;
    const int w = li.width, h = li.height;
    std::vector<Run> runs;
    for (int round = 0; round < 8; ++round) {
        bool changed = false;
        for (const Component& c : components(li, runs, min_pixels - 1)) {
            if (c.area >= min_pixels || (c.label < 0 && c.border)) continue;
            // Most of its edge: 4-neighbours of another label (smallest on ties).
            std::map<int16_t, int64_t> around;
            for (size_t k : c.runs)
                for (int x = runs[k].x0, y = runs[k].y; x <= runs[k].x1; ++x) {
                    const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
                    for (int q = 0; q < 4; ++q) {
                        if (nx[q] < 0 || ny[q] < 0 || nx[q] >= w || ny[q] >= h) continue;
                        const int16_t l = li.labels[size_t(ny[q]) * w + nx[q]];
                        if (l != c.label) ++around[l];
                    }
                }
            if (around.empty()) continue;  // alone in the image: nothing to give it to
            int16_t to = around.begin()->first;
            for (const auto& [l, n] : around)
                if (n > around[to]) to = l;
            for (size_t k : c.runs)
                std::fill(li.labels.begin() + size_t(runs[k].y) * w + runs[k].x0, li.labels.begin() + size_t(runs[k].y) * w + runs[k].x1 + 1, to);
            changed = true;
            if (c.label >= 0) ++r.specks, r.speck_pixels += c.area;
            else ++r.pinholes, r.pinhole_pixels += c.area;
        }
        if (!changed) break;
    }
    return r;
}

}  // namespace satinflow
