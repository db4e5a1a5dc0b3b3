// Speck removal on a label image: components found once per round, each
// speck relabelled in raster order of its first pixel (in place, so two
// neighbouring specks join rather than swap), until a round finds none.
#include "color/specks.hpp"

#include <map>
#include <vector>

namespace satinflow {
namespace {

struct Component {
    int16_t label = -1;
    int64_t area = 0;
    bool border = false;
    std::vector<uint32_t> pixels;
};

std::vector<Component> components(const LabelImage& li, int64_t small) {
    const int w = li.width, h = li.height;
    std::vector<int32_t> id(li.labels.size(), -1);
    std::vector<Component> out;
    std::vector<uint32_t> stack;
    for (size_t s = 0; s < li.labels.size(); ++s) {
        if (id[s] >= 0) continue;
        Component c;
        c.label = li.labels[s];
        const bool eight = c.label >= 0;
        const int32_t me = int32_t(out.size());
        id[s] = me;
        stack.assign(1, uint32_t(s));
        while (!stack.empty()) {
            const uint32_t p = stack.back();
            stack.pop_back();
            ++c.area;
            if (c.area <= small) c.pixels.push_back(p);
            const int x = int(p % w), y = int(p / w);
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) c.border = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
                    const int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    const size_t q = size_t(yy) * w + xx;
                    if (id[q] < 0 && li.labels[q] == c.label) id[q] = me, stack.push_back(uint32_t(q));
                }
        }
        if (c.area > small) c.pixels.clear();
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace

SpeckReport drop_specks(LabelImage& li, int64_t min_pixels) {
    SpeckReport r;
    if (min_pixels <= 1 || li.labels.empty()) return r;
    const int w = li.width, h = li.height;
    for (int round = 0; round < 8; ++round) {
        bool changed = false;
        for (const Component& c : components(li, min_pixels - 1)) {
            if (c.area >= min_pixels || (c.label < 0 && c.border)) continue;
            // Most of its edge: 4-neighbours of another label (smallest on ties).
            std::map<int16_t, int64_t> around;
            for (uint32_t p : c.pixels) {
                const int x = int(p % w), y = int(p / w);
                const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
                for (int k = 0; k < 4; ++k) {
                    if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
                    const int16_t l = li.labels[size_t(ny[k]) * w + nx[k]];
                    if (l != c.label) ++around[l];
                }
            }
            if (around.empty()) continue;  // alone in the image: nothing to give it to
            int16_t to = around.begin()->first;
            for (const auto& [l, n] : around)
                if (n > around[to]) to = l;
            for (uint32_t p : c.pixels) li.labels[p] = to;
            changed = true;
            if (c.label >= 0) ++r.specks, r.speck_pixels += c.area;
            else ++r.pinholes, r.pinhole_pixels += c.area;
        }
        if (!changed) break;
    }
    return r;
}

}  // namespace satinflow
