// Crack following: walk along the pixel edges between the shape and one
// background component, shape on the right. Turning rules keep the shape
// 8-connected (and so the background 4-connected). The background pixel on the
// left of every edge is recorded, plus the diagonal pixel at each outer corner,
// which makes the recorded loop 4-connected and includes every background pixel
// that touches the shape, even at a corner only.
#include "contour/trace.hpp"

#include <cstdint>

#include "raster/runs.hpp"

namespace satinflow {
namespace {

// Directions in image coordinates (y down): E, S, W, N. d + 1 turns clockwise.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// The pixel to the left / right of the edge that leaves corner (cx, cy) in
// direction d is (cx + kLeftX[d], cy + kLeftY[d]) / (cx + kRightX[d], ...).
// Corner (cx, cy) is the top-left corner of pixel (cx, cy).
constexpr int kLeftX[4] = {0, 0, -1, -1}, kLeftY[4] = {-1, 0, 0, -1};
constexpr int kRightX[4] = {0, -1, -1, 0}, kRightY[4] = {0, 0, -1, -1};

// Walks one contour from the east-going edge above pixel (sx, sy); marks the
// pixels whose top edge it walked east along. `Framed`: no shape pixel on the
// mask's edge, so every pixel next to a corner of the walk is inside it.
// The pixels go into `out` (a buffer reused from contour to contour).
template <bool Framed>
void follow(const Mask& m, int sx, int sy, int sd, std::vector<uint8_t>& top_done, std::vector<Pixel>& out) {
    out.clear();
    auto push = [&](Pixel p) {
        if (out.empty() || !(out.back() == p)) out.push_back(p);
    };
    auto shape = [&](int x, int y) {
        if constexpr (Framed) return m.data[size_t(y) * m.width + x] != 0;
        else return m.get(x, y) != 0;
    };
    int cx = sx, cy = sy, d = sd;
    do {
        if (d == 0) top_done[size_t(cy) * m.width + cx] = 1;
        push({cx + kLeftX[d], cy + kLeftY[d]});
        const int nx = cx + kDx[d], ny = cy + kDy[d];
        const Pixel al{nx + kLeftX[d], ny + kLeftY[d]};
        if (shape(al.x, al.y)) {
            d = (d + 3) & 3;  // turn left: the shape continues (8-connected)
        } else if (shape(nx + kRightX[d], ny + kRightY[d])) {
            // straight on
        } else {
            push(al);  // outer corner: the diagonal background pixel
            d = (d + 1) & 3;
        }
        cx = nx;
        cy = ny;
    } while (!(cx == sx && cy == sy && d == sd));
    if (out.size() > 1 && out.front() == out.back()) out.pop_back();
}

}  // namespace

std::vector<TracedContour> trace_contours(const Mask& m) {
    // Every contour walks east along the top edge of some shape pixel, and
    // every such edge belongs to exactly one contour: start a walk at each
    // such edge not yet walked, in raster order. The first is the outer
    // contour, since the crop has background all around.
    std::vector<uint8_t> top_done(m.data.size(), 0);
    std::vector<TracedContour> out;
    std::vector<Pixel> walk;  // the contour being walked, copied out at its size
    const bool framed = edge_is_clear(m);
    for (int y = 1; y < m.height; ++y) {
        const uint8_t* row = m.data.data() + size_t(y) * m.width;
        const uint8_t* above = row - m.width;
        // Such an edge lies on a shape pixel under a background pixel.
        for_each_set_pixel(
            row, m.width,
            [&](int x) {
                if (top_done[size_t(y) * m.width + x]) return;
                TracedContour c;
                c.hole = !out.empty();
                if (framed) follow<true>(m, x, y, 0, top_done, walk);
                else follow<false>(m, x, y, 0, top_done, walk);
                c.pixels.assign(walk.begin(), walk.end());
                out.push_back(std::move(c));
            },
            above);
    }
    return out;
}

}  // namespace satinflow
