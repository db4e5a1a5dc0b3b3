// Connected components of a mask: 8-connected shapes, each cropped alone
// with a margin, and 4-connected holes.
//
// Labelling is the classic two-pass scheme: a raster scan gives every pixel a
// provisional label from its already-visited neighbours and records which
// labels meet in a union-find forest; resolving the forest then gives final
// component numbers. No recursion and no per-pixel queue, and memory access
// stays sequential, which matters for masks of many millions of pixels.

#include "raster/components.hpp"

#include "raster/runs.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace satinflow {
namespace {

void check_mask(const Mask& mask) {
    if (mask.width < 0 || mask.height < 0 || mask.data.size() != size_t(mask.width) * mask.height)
        throw std::invalid_argument("inconsistent mask");
    if (mask.data.size() >= std::numeric_limits<uint32_t>::max())
        throw std::length_error("mask too large to label");
}

// Components of the pixels whose value is `value` (0 or non-zero).
class Labelling {
public:
    Labelling(const Mask& mask, bool value, bool eight_connected) {
        const int w = mask.width, h = mask.height;
        provisional_.assign(mask.data.size(), 0);
        std::vector<uint32_t> parent = {0};  // label 0: not part of any component

        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                if ((mask.data[i] != 0) != value) continue;
                // Neighbours already visited: west, then north-west, north and
                // north-east (the diagonals only for 8-connectivity).
                uint32_t neighbours[4];
                int count = 0;
                if (x > 0) neighbours[count++] = provisional_[i - 1];
                if (y > 0) {
                    neighbours[count++] = provisional_[i - w];
                    if (eight_connected && x > 0) neighbours[count++] = provisional_[i - w - 1];
                    if (eight_connected && x + 1 < w) neighbours[count++] = provisional_[i - w + 1];
                }
                uint32_t label = 0;
                for (int k = 0; k < count; ++k) {
                    if (neighbours[k] == 0) continue;
                    uint32_t root = find(parent, neighbours[k]);
                    if (label == 0) {
                        label = root;
                    } else if (root != label) {
                        // Link the later root to the earlier one: every label's
                        // parent is then never larger than the label itself.
                        uint32_t lo = std::min(root, label), hi = std::max(root, label);
                        parent[hi] = lo;
                        label = lo;
                    }
                }
                if (label == 0) {
                    label = uint32_t(parent.size());
                    parent.push_back(label);
                }
                provisional_[i] = label;
            }
        }

        // A component's root is its smallest label, the one created at its
        // first pixel in raster order, so numbering roots in label order
        // numbers components in raster order of their first pixels. Parents
        // precede their children, so one forward pass resolves everything.
        component_of_.assign(parent.size(), 0);
        for (uint32_t l = 1; l < parent.size(); ++l)
            component_of_[l] = parent[l] == l ? ++count_ : component_of_[parent[l]];
    }

    uint32_t count() const { return count_; }
    // Component of pixel i: 0 if it is not labelled, else 1..count().
    uint32_t component(size_t i) const { return component_of_[provisional_[i]]; }

private:
    static uint32_t find(std::vector<uint32_t>& parent, uint32_t label) {
        while (parent[label] != label) {
            parent[label] = parent[parent[label]];  // path halving
            label = parent[label];
        }
        return label;
    }

    std::vector<uint32_t> provisional_;
    std::vector<uint32_t> component_of_;  // provisional label -> component number
    uint32_t count_ = 0;
};

}  // namespace

// split_shapes labels runs, not pixels (raster/runs.hpp), and fills the
// crops run by run.
std::vector<ShapeCrop> split_shapes(const Mask& mask, int margin) {
    check_mask(mask);
    if (margin < 1) throw std::invalid_argument("split_shapes: margin must be at least 1");
    const Runs r = runs_of(mask, true);
    const std::vector<Run>& runs = r.runs;
    const std::vector<uint32_t> root = label_runs(r, true);

    // Components numbered in raster order of their first pixel (= first run).
    std::vector<int> component_of_root(runs.size(), -1);
    std::vector<int> component(runs.size());
    struct Extent {
        int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
        int x1 = -1, y1 = -1;
        size_t area = 0;
    };
    std::vector<Extent> extents;
    for (size_t k = 0; k < runs.size(); ++k) {
        if (component_of_root[root[k]] < 0) {
            component_of_root[root[k]] = int(extents.size());
            extents.emplace_back();
        }
        const int c = component_of_root[root[k]];
        component[k] = c;
        Extent& e = extents[c];
        e.x0 = std::min(e.x0, runs[k].x0);
        e.x1 = std::max(e.x1, runs[k].x1);
        e.y0 = std::min(e.y0, runs[k].y);
        e.y1 = std::max(e.y1, runs[k].y);
        e.area += size_t(runs[k].x1 - runs[k].x0 + 1);
    }

    std::vector<ShapeCrop> crops(extents.size());
    for (size_t k = 0; k < extents.size(); ++k) {
        const Extent& e = extents[k];
        crops[k].origin = Pixel{e.x0 - margin, e.y0 - margin};
        crops[k].mask = Mask(e.x1 - e.x0 + 1 + 2 * margin, e.y1 - e.y0 + 1 + 2 * margin);
        crops[k].area = e.area;
    }
    // Each crop receives only its own component's runs.
    for (size_t k = 0; k < runs.size(); ++k) {
        ShapeCrop& crop = crops[component[k]];
        uint8_t* row = &crop.mask.at(runs[k].x0 - crop.origin.x, runs[k].y - crop.origin.y);
        std::fill(row, row + (runs[k].x1 - runs[k].x0 + 1), uint8_t(1));
    }
    return crops;
}

int count_components8(const Mask& mask) {
    check_mask(mask);
    return int(Labelling(mask, true, true).count());
}

int count_holes4(const Mask& mask) {
    check_mask(mask);
    if (mask.data.empty()) return 0;
    const Labelling background(mask, false, false);
    const int w = mask.width, h = mask.height;

    // Background components touching the border connect to the (background)
    // outside of the mask; the others are holes.
    std::vector<uint8_t> outside(size_t(background.count()) + 1, 0);
    auto mark = [&](int x, int y) { outside[background.component(size_t(y) * w + x)] = 1; };
    for (int x = 0; x < w; ++x) {
        mark(x, 0);
        mark(x, h - 1);
    }
    for (int y = 0; y < h; ++y) {
        mark(0, y);
        mark(w - 1, y);
    }
    int holes = 0;
    for (uint32_t c = 1; c <= background.count(); ++c) holes += !outside[c];
    return holes;
}

}  // namespace satinflow
