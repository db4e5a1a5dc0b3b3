// Each disk is written as one interval per row into a per-row difference
// array, so the cost is the shape's size plus the sum of the disks' diameters.
#include "skeleton/reconstruction.hpp"

#include <algorithm>
#include <cmath>

#include "raster/runs.hpp"

namespace satinflow {

double reconstruction_error(const Mask& shape, const Mask& skeleton,
                            const std::vector<int32_t>& distance2) {
    const int w = shape.width, h = shape.height;
    const size_t stride = size_t(w) + 1;
    std::vector<int32_t> diff(stride * h, 0);
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = skeleton.data.data() + size_t(y) * w;
        for (int x = next_pixel(row, 0, w, true); x < w; x = next_pixel(row, x + 1, w, true)) {
            const int64_t d = distance2[size_t(y) * w + x];  // widened for the row arithmetic
            // Row dy of the disk spans |dx| <= half(dy), the largest half with
            // half^2 + dy^2 < d; half only shrinks as |dy| grows, so it is
            // found incrementally instead of by a square root per row.
            int64_t half = int64_t(std::sqrt(double(d)));
            for (int64_t dy = 0; dy * dy < d; ++dy) {
                while (half >= 0 && half * half + dy * dy >= d) --half;
                const size_t x0 = size_t(std::max<int64_t>(0, x - half));
                const size_t x1 = size_t(std::min<int64_t>(w - 1, x + half));
                if (y - dy >= 0) {
                    int32_t* r = diff.data() + size_t(y - dy) * stride;
                    r[x0] += 1;
                    r[x1 + 1] -= 1;
                }
                if (dy > 0 && y + dy < h) {
                    int32_t* r = diff.data() + size_t(y + dy) * stride;
                    r[x0] += 1;
                    r[x1 + 1] -= 1;
                }
            }
        }
    }
    // A disk {p : |p - k|^2 < D(k)} holds no background pixel (D is the
    // squared distance to the nearest one), so each of its row intervals lies
    // in one run of shape pixels: the running count is zero at every run's
    // start, and only the shape's runs need to be walked.
    size_t area = 0, missed = 0;
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = shape.data.data() + size_t(y) * w;
        const int32_t* d = diff.data() + size_t(y) * stride;
        for (int x = next_pixel(row, 0, w, true); x < w; x = next_pixel(row, x, w, true)) {
            const int end = next_pixel(row, x, w, false);
            area += size_t(end - x);
            int32_t run = 0;
            for (; x < end; ++x) {
                run += d[x];
                missed += run <= 0;
            }
        }
    }
    return area ? double(missed) / double(area) : 0.0;
}

}  // namespace satinflow
