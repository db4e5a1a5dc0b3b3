// Nesting of shapes by their holes, and the layer order from it.
#include "color/layer_order.hpp"

#include <algorithm>
#include <set>

namespace satinflow {
namespace {

// The crop's background pixels not 4-connected to its border: its holes.
std::vector<uint8_t> holes(const Mask& m) {
    const int w = m.width, h = m.height;
    std::vector<uint8_t> outside(m.data.size(), 0);
    std::vector<int> stack;
    auto push = [&](int x, int y) {
        const size_t i = size_t(y) * w + x;
        if (!m.data[i] && !outside[i]) outside[i] = 1, stack.push_back(int(i));
    };
    for (int x = 0; x < w; ++x) push(x, 0), push(x, h - 1);
    for (int y = 0; y < h; ++y) push(0, y), push(w - 1, y);
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int x = i % w, y = i / w;
        if (x > 0) push(x - 1, y);
        if (x + 1 < w) push(x + 1, y);
        if (y > 0) push(x, y - 1);
        if (y + 1 < h) push(x, y + 1);
    }
    std::vector<uint8_t> hole(m.data.size(), 0);
    for (size_t i = 0; i < hole.size(); ++i) hole[i] = !m.data[i] && !outside[i];
    return hole;
}

bool first_pixel(const Mask& m, int& x, int& y) {
    for (y = 0; y < m.height; ++y)
        for (x = 0; x < m.width; ++x)
            if (m.at(x, y)) return true;
    return false;
}

bool box_inside(const ShapeCrop& a, const ShapeCrop& b) {
    return a.origin.x >= b.origin.x && a.origin.y >= b.origin.y && a.origin.x + a.mask.width <= b.origin.x + b.mask.width &&
           a.origin.y + a.mask.height <= b.origin.y + b.mask.height;
}

bool in_hole(const ShapeCrop& a, const ShapeCrop& b, const std::vector<uint8_t>& hole_b) {
    int x, y;
    if (!first_pixel(a.mask, x, y)) return false;
    const int bx = x + a.origin.x - b.origin.x, by = y + a.origin.y - b.origin.y;
    return bx >= 0 && by >= 0 && bx < b.mask.width && by < b.mask.height && hole_b[size_t(by) * b.mask.width + bx];
}

}  // namespace

bool lies_inside(const ShapeCrop& a, const ShapeCrop& b) { return box_inside(a, b) && in_hole(a, b, holes(b.mask)); }

std::vector<int> layer_order(const std::vector<LayeredCrop>& shapes, int layers) {
    std::vector<int64_t> area(layers, 0);
    for (const auto& s : shapes) area[s.layer] += int64_t(s.crop.area);
    std::set<std::pair<int, int>> after;  // (outer layer, inner layer)
    for (const auto& b : shapes) {
        std::vector<uint8_t> hole_b;
        for (const auto& a : shapes) {
            if (a.layer == b.layer || after.count({b.layer, a.layer}) || !box_inside(a.crop, b.crop)) continue;
            if (hole_b.empty()) hole_b = holes(b.crop.mask);
            if (in_hole(a.crop, b.crop, hole_b)) after.insert({b.layer, a.layer});
        }
    }
    std::vector<int> order;
    std::vector<char> placed(layers, 0);
    while (int(order.size()) < layers) {
        auto blocked = [&](int l) {
            for (const auto& [outer, inner] : after)
                if (inner == l && !placed[outer]) return true;
            return false;
        };
        int best = -1;
        for (int pass = 0; pass < 2 && best < 0; ++pass)
            for (int l = 0; l < layers; ++l) {
                if (placed[l] || (pass == 0 && blocked(l))) continue;
                if (best < 0 || area[l] > area[best]) best = l;
            }
        placed[best] = 1;
        order.push_back(best);
    }
    return order;
}

}  // namespace satinflow
