#include "skeleton/medial_axis.hpp"

#include <algorithm>

#include "raster/row_divider.hpp"
#include "raster/runs.hpp"

namespace satinflow {

Mask integer_medial_axis(const Mask& shape, const std::vector<int32_t>& feature,
                         const std::vector<int32_t>& curve_of) {
    const int w = shape.width, h = shape.height;
    Mask out(w, h);
    const RowDivider rows(uint32_t(std::max(w, 1)));
    // Pixels x and y (crop indices; (px, py) is x's column and row, y is its
    // east or south neighbour at (qx, qy)).
    auto compare = [&](int x, int y, int px, int py, int qx, int qy) {
        const uint8_t sx = shape.data[x], sy = shape.data[y];
        if (!sx && !sy) return;
        const int32_t fx = feature[x], fy = feature[y];
        if (fx == fy || fx < 0 || fy < 0) return;
        if (curve_of[fx] == curve_of[fy]) return;  // the common case: decided without coordinates
        uint32_t fxx, fxy, fyx, fyy;
        rows.split(uint32_t(fx), fxx, fxy);
        rows.split(uint32_t(fy), fyx, fyy);
        const int64_t dx = int64_t(fxx) - fyx, dy = int64_t(fxy) - fyy;
        if (dx * dx + dy * dy <= 1) return;
        const int64_t c = dx * (int64_t(fxx) + fyx - px - qx) + dy * (int64_t(fxy) + fyy - py - qy);
        if (c >= 0 && sx) out.data[x] = 1;
        if (c <= 0 && sy) out.data[y] = 1;
    };
    // Only pairs with a shape pixel can mark one, so each row visits the
    // pairs around its shape runs (east neighbours) and the columns where it
    // or the row below holds shape (south neighbours); long stretches of
    // background are skipped eight pixels at a time. A pair whose pixels
    // share their feature point marks nothing and is passed over at once.
    const int32_t* ft = feature.data();
    for (int r = 0; r < h; ++r) {
        const uint8_t* row = shape.data.data() + size_t(r) * w;
        const int i0 = r * w;
        for (int x = next_pixel(row, 0, w, true); x < w; x = next_pixel(row, x, w, true)) {
            const int end = next_pixel(row, x, w, false);  // one past the run
            for (int i = i0 + (x > 0 ? x - 1 : x), i_end = i0 + std::min(end, w - 1); i < i_end; ++i)
                if (ft[i] != ft[i + 1]) compare(i, i + 1, i - i0, r, i - i0 + 1, r);
            x = end;
        }
        if (r + 1 >= h) continue;
        const uint8_t* below = row + w;
        for (int x = next_pixel_either(row, below, 0, w, true); x < w;
             x = next_pixel_either(row, below, x, w, true)) {
            const int end = next_pixel_either(row, below, x, w, false);
            for (int i = i0 + x, i_end = i0 + end; i < i_end; ++i)
                if (ft[i] != ft[i + w]) compare(i, i + w, i - i0, r, i - i0, r + 1);
            x = end;
        }
    }
    return out;
}

}  // namespace satinflow
