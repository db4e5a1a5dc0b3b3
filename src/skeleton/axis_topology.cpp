#include "skeleton/axis_topology.hpp"

#include <cstdint>
#include <vector>

namespace satinflow {
namespace {

struct Run {
    int y, x0, x1;  // inclusive
};

struct Runs {
    std::vector<Run> runs;
    std::vector<size_t> row_begin;  // runs of row y: [row_begin[y], row_begin[y + 1])
};

// Maximal runs of pixels where m == value.
Runs runs_of(const Mask& m, uint8_t value) {
    Runs r;
    r.row_begin.assign(size_t(m.height) + 1, 0);
    for (int y = 0; y < m.height; ++y) {
        r.row_begin[y] = r.runs.size();
        const uint8_t* row = m.data.data() + size_t(y) * m.width;
        int x = 0;
        while (x < m.width) {
            while (x < m.width && (row[x] != 0) != (value != 0)) ++x;
            if (x == m.width) break;
            const int x0 = x;
            while (x < m.width && (row[x] != 0) == (value != 0)) ++x;
            r.runs.push_back({y, x0, x - 1});
        }
    }
    r.row_begin[m.height] = r.runs.size();
    return r;
}

// Union-find over runs; `reach` is 1 for 8-connectivity (diagonal touch), 0 for 4.
std::vector<uint32_t> label_runs(const Runs& r, int height, int reach) {
    std::vector<uint32_t> parent(r.runs.size());
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = uint32_t(i);
    auto find = [&](uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    for (int y = 1; y < height; ++y) {
        size_t i = r.row_begin[y - 1], j = r.row_begin[y];
        const size_t i_end = r.row_begin[y], j_end = r.row_begin[y + 1];
        while (i < i_end && j < j_end) {
            const Run &a = r.runs[i], &b = r.runs[j];
            if (a.x0 <= b.x1 + reach && b.x0 <= a.x1 + reach) {
                uint32_t ra = find(uint32_t(i)), rb = find(uint32_t(j));
                if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
            }
            if (a.x1 < b.x1) ++i;
            else ++j;
        }
    }
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = find(uint32_t(i));
    return parent;
}

}  // namespace

bool fill_axis_holes(const Mask& shape, int shape_holes, Mask& axis) {
    // The complement of the axis, 4-connected: its component holding the
    // crop's border is the outside; the others are the axis's holes.
    Runs gaps = runs_of(axis, 0);
    std::vector<uint32_t> root = label_runs(gaps, axis.height, 0);
    std::vector<uint8_t> has_background(gaps.runs.size(), 0);
    for (size_t i = 0; i < gaps.runs.size(); ++i) {
        const Run& g = gaps.runs[i];
        const uint8_t* row = shape.data.data() + size_t(g.y) * shape.width;
        for (int x = g.x0; x <= g.x1 && !has_background[root[i]]; ++x)
            if (!row[x]) has_background[root[i]] = 1;
    }
    const uint32_t outside = gaps.runs.empty() ? 0 : root[0];  // run 0 starts at the corner
    int holes = 0;
    for (size_t i = 0; i < gaps.runs.size(); ++i) {
        if (root[i] != i || i == outside) continue;
        if (has_background[i]) ++holes;
    }
    // Fill the holes without background.
    for (size_t i = 0; i < gaps.runs.size(); ++i) {
        if (root[i] == outside || has_background[root[i]]) continue;
        const Run& g = gaps.runs[i];
        uint8_t* row = axis.data.data() + size_t(g.y) * axis.width;
        for (int x = g.x0; x <= g.x1; ++x) row[x] = 1;
    }
    if (holes != shape_holes) return false;
    Runs solid = runs_of(axis, 1);
    if (solid.runs.empty()) return false;
    std::vector<uint32_t> parts = label_runs(solid, axis.height, 1);
    for (uint32_t p : parts)
        if (p != 0) return false;
    return true;
}

}  // namespace satinflow
