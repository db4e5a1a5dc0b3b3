#include "skeleton/axis_topology.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster/runs.hpp"

namespace satinflow {
namespace {

constexpr size_t kMaxFragment = 16;   // pixels
constexpr size_t kFragmentRatio = 10;  // the main axis is at least this much larger

}  // namespace

bool fill_axis_holes(const Mask& shape, int shape_holes, Mask& axis) {
    // Tiny fragments apart from the main axis (a pixel or a few at a concave
    // corner, where two boundary curves meet) are dropped: thinning the whole
    // shape would only hang them on the skeleton as short branches.
    // Components of the axis that are kept (the largest and every one that
    // is not a fragment).
    size_t kept = 0;
    Runs solid = runs_of(axis, true);
    {
        std::vector<uint32_t> parts = label_runs(solid, true);
        std::vector<size_t> size(parts.size(), 0);
        size_t largest = 0;
        for (size_t i = 0; i < parts.size(); ++i) {
            size[parts[i]] += size_t(solid.runs[i].x1 - solid.runs[i].x0 + 1);
        }
        for (size_t v : size) largest = std::max(largest, v);
        // (The runs that stay are kept in `solid`, in order.)
        size_t left = 0;
        for (size_t i = 0; i < parts.size(); ++i) {
            const size_t n = size[parts[i]];
            const Run run = solid.runs[i];
            if (n > kMaxFragment || n * kFragmentRatio > largest) {
                kept += parts[i] == i;  // a component counted at its first run
                solid.runs[left++] = run;
                continue;
            }
            uint8_t* row = axis.data.data() + size_t(run.y) * axis.width;
            for (int x = run.x0; x <= run.x1; ++x) row[x] = 0;
        }
        if (left < solid.runs.size()) {
            solid.runs.resize(left);
            for (size_t y = 0, k = 0; y + 1 < solid.row_begin.size(); ++y) {
                solid.row_begin[y] = k;
                while (k < solid.runs.size() && solid.runs[k].y == int(y)) ++k;
            }
            solid.row_begin.back() = solid.runs.size();
        }
    }
    // The complement of the axis, 4-connected: its component holding the
    // crop's border is the outside; the others are the axis's holes.
    Runs gaps = complement_runs(solid, axis.width);
    std::vector<uint32_t> root = label_runs(gaps, false);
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
    // A filled hole is 4-adjacent to the axis around it, so one component
    // stays one; several may have become one (a part inside a filled hole).
    if (kept == 1) return true;
    solid = runs_of(axis, true);
    if (solid.runs.empty()) return false;
    std::vector<uint32_t> parts = label_runs(solid, true);
    for (uint32_t p : parts)
        if (p != 0) return false;
    return true;
}

}  // namespace satinflow
