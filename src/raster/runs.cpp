#include "raster/runs.hpp"

#include <algorithm>

namespace satinflow {

Runs runs_of(const Mask& m, bool set) {
    Runs r;
    r.row_begin.assign(size_t(m.height) + 1, 0);
    for (int y = 0; y < m.height; ++y) {
        r.row_begin[y] = r.runs.size();
        const uint8_t* row = m.data.data() + size_t(y) * m.width;
        for (int x = next_pixel(row, 0, m.width, set); x < m.width; x = next_pixel(row, x, m.width, set)) {
            const int x0 = x;
            x = next_pixel(row, x, m.width, !set);
            r.runs.push_back({y, x0, x - 1});
        }
    }
    r.row_begin[m.height] = r.runs.size();
    return r;
}

std::vector<uint32_t> label_runs(const Runs& r, bool eight_connected) {
    const int reach = eight_connected ? 1 : 0;
    std::vector<uint32_t> parent(r.runs.size());
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = uint32_t(i);
    auto find = [&](uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    const size_t rows = r.row_begin.empty() ? 0 : r.row_begin.size() - 1;
    for (size_t y = 1; y < rows; ++y) {
        size_t i = r.row_begin[y - 1], j = r.row_begin[y];
        const size_t i_end = r.row_begin[y], j_end = r.row_begin[y + 1];
        // Two pointers: advance the run that ends first.
        while (i < i_end && j < j_end) {
            const Run &a = r.runs[i], &b = r.runs[j];
            if (a.x0 <= b.x1 + reach && b.x0 <= a.x1 + reach) {
                const uint32_t ra = find(uint32_t(i)), rb = find(uint32_t(j));
                if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
            }
            if (a.x1 < b.x1) ++i;
            else ++j;
        }
    }
    // The smaller index always becomes the root, so roots are first runs.
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = find(uint32_t(i));
    return parent;
}

}  // namespace satinflow
