#include "raster/runs.hpp"

#include <algorithm>

namespace satinflow {

Runs runs_of(const Mask& m, bool set) {
    Runs r;
    r.row_begin.assign(size_t(m.height) + 1, 0);
    for (int y = 0; y < m.height; ++y) {
        r.row_begin[y] = r.runs.size();
        const uint8_t* row = m.data.data() + size_t(y) * m.width;
        int x = 0;
        int start = -1;  // the first column of the run that is open, -1 when none is
#if defined(__AVX2__)
        // Thirty-two pixels a step: the bits where a pixel differs from the
        // one before it (the step's first from the open run) are where runs
        // start and end, in turn.
        for (; x + 32 <= m.width; x += 32) {
            const uint32_t bits = set ? detail::set_bits32(row + x) : ~detail::set_bits32(row + x);
            for (uint32_t edges = bits ^ (bits << 1 | uint32_t(start >= 0)); edges != 0; edges &= edges - 1) {
                const int at = x + std::countr_zero(edges);
                if (start < 0) {
                    start = at;
                } else {
                    r.runs.push_back({y, start, at - 1});
                    start = -1;
                }
            }
        }
#endif
        if (start >= 0) {
            x = next_pixel(row, x, m.width, !set);
            r.runs.push_back({y, start, x - 1});
        }
        for (x = next_pixel(row, x, m.width, set); x < m.width; x = next_pixel(row, x, m.width, set)) {
            const int x0 = x;
            x = next_pixel(row, x, m.width, !set);
            r.runs.push_back({y, x0, x - 1});
        }
    }
    r.row_begin[m.height] = r.runs.size();
    return r;
}

Runs complement_runs(const Runs& r, int width) {
    Runs out;
    const size_t rows = r.row_begin.empty() ? 0 : r.row_begin.size() - 1;
    out.row_begin.assign(rows + 1, 0);
    out.runs.reserve(r.runs.size() + rows);
    for (size_t y = 0; y < rows; ++y) {
        out.row_begin[y] = out.runs.size();
        int next = 0;  // the first column not yet covered
        for (size_t k = r.row_begin[y]; k < r.row_begin[y + 1]; ++k) {
            if (r.runs[k].x0 > next) out.runs.push_back({int(y), next, r.runs[k].x0 - 1});
            next = r.runs[k].x1 + 1;
        }
        if (next < width) out.runs.push_back({int(y), next, width - 1});
    }
    out.row_begin[rows] = out.runs.size();
    return out;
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
