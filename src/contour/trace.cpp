// Crack following: walk along the pixel edges between the shape and one
// background component, shape on the right. Turning rules keep the shape
// 8-connected (and so the background 4-connected). The background pixel on the
// left of every edge is recorded, plus the diagonal pixel at each outer corner,
// which makes the recorded loop 4-connected and includes every background pixel
// that touches the shape, even at a corner only.
#include "contour/trace.hpp"

#include <cassert>
#include <cstdint>

namespace satinflow {
namespace {

// Directions in image coordinates (y down): E, S, W, N. d + 1 turns clockwise.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// The pixel to the left / right of the edge that leaves corner (cx, cy) in
// direction d. Corner (cx, cy) is the top-left corner of pixel (cx, cy).
inline Pixel left_pixel(int cx, int cy, int d) {
    switch (d) {
        case 0: return {cx, cy - 1};
        case 1: return {cx, cy};
        case 2: return {cx - 1, cy};
        default: return {cx - 1, cy - 1};
    }
}
inline Pixel right_pixel(int cx, int cy, int d) {
    switch (d) {
        case 0: return {cx, cy};
        case 1: return {cx - 1, cy};
        case 2: return {cx - 1, cy - 1};
        default: return {cx, cy - 1};
    }
}

// 4-connected labelling of the background; returns the number of labels.
int label_background(const Mask& m, std::vector<int32_t>& label) {
    label.assign(m.data.size(), -1);
    std::vector<int32_t> stack;
    int n = 0;
    for (int i = 0; i < int(m.data.size()); ++i) {
        if (m.data[i] || label[i] >= 0) continue;
        label[i] = n;
        stack.push_back(i);
        while (!stack.empty()) {
            int j = stack.back();
            stack.pop_back();
            int x = j % m.width, y = j / m.width;
            const int nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
            for (auto& q : nb) {
                if (q[0] < 0 || q[1] < 0 || q[0] >= m.width || q[1] >= m.height) continue;
                int k = q[1] * m.width + q[0];
                if (!m.data[k] && label[k] < 0) {
                    label[k] = n;
                    stack.push_back(k);
                }
            }
        }
        ++n;
    }
    return n;
}

std::vector<Pixel> follow(const Mask& m, int sx, int sy, int sd) {
    std::vector<Pixel> out;
    auto push = [&](Pixel p) {
        if (out.empty() || !(out.back() == p)) out.push_back(p);
    };
    int cx = sx, cy = sy, d = sd;
    do {
        push(left_pixel(cx, cy, d));
        int nx = cx + kDx[d], ny = cy + kDy[d];
        Pixel al = left_pixel(nx, ny, d), ar = right_pixel(nx, ny, d);
        if (m.get(al.x, al.y)) {
            d = (d + 3) & 3;  // turn left: the shape continues (8-connected)
        } else if (m.get(ar.x, ar.y)) {
            // straight on
        } else {
            push(al);  // outer corner: the diagonal background pixel
            d = (d + 1) & 3;
        }
        cx = nx;
        cy = ny;
    } while (!(cx == sx && cy == sy && d == sd));
    if (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
}

}  // namespace

std::vector<TracedContour> trace_contours(const Mask& m) {
    std::vector<int32_t> label;
    int labels = label_background(m, label);
    std::vector<uint8_t> done(labels, 0);
    std::vector<TracedContour> out;
    // The first top edge in raster order belongs to the outer background,
    // since the crop has background all around.
    for (int y = 0; y < m.height; ++y) {
        for (int x = 0; x < m.width; ++x) {
            if (!m.at(x, y) || y == 0 || m.at(x, y - 1)) continue;
            int l = label[(y - 1) * m.width + x];
            if (done[l]) continue;
            done[l] = 1;
            TracedContour c;
            c.hole = !out.empty();
            c.pixels = follow(m, x, y, 0);
            out.push_back(std::move(c));
        }
    }
    return out;
}

}  // namespace satinflow
