// Each disk is written as one interval per row into a per-row difference
// array, so the cost is the image size plus the sum of the disks' diameters.
#include "skeleton/reconstruction.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {

double reconstruction_error(const Mask& shape, const Mask& skeleton,
                            const std::vector<int32_t>& distance2) {
    const int w = shape.width, h = shape.height;
    std::vector<int32_t> diff(size_t(w + 1) * h, 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (!skeleton.at(x, y)) continue;
            const int64_t d = distance2[size_t(y) * w + x];  // widened for the row arithmetic
            // Row dy of the disk spans |dx| <= half(dy), the largest half with
            // half^2 + dy^2 < d; half only shrinks as |dy| grows, so it is
            // found incrementally instead of by a square root per row.
            int64_t half = int64_t(std::sqrt(double(d)));
            for (int64_t dy = 0; dy * dy < d; ++dy) {
                while (half >= 0 && half * half + dy * dy >= d) --half;
                const int64_t x0 = std::max<int64_t>(0, x - half), x1 = std::min<int64_t>(w - 1, x + half);
                for (int64_t yy : {int64_t(y) - dy, int64_t(y) + dy}) {
                    if (yy < 0 || yy >= h || (dy == 0 && yy != y)) continue;
                    diff[size_t(yy) * (w + 1) + x0] += 1;
                    diff[size_t(yy) * (w + 1) + x1 + 1] -= 1;
                    if (dy == 0) break;
                }
            }
        }
    }
    size_t area = 0, missed = 0;
    for (int y = 0; y < h; ++y) {
        int32_t run = 0;
        for (int x = 0; x < w; ++x) {
            run += diff[size_t(y) * (w + 1) + x];
            if (shape.at(x, y)) {
                ++area;
                if (run <= 0) ++missed;
            }
        }
    }
    return area ? double(missed) / double(area) : 0.0;
}

}  // namespace satinflow
