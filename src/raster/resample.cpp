// Resampling of weight rasters, separably: each axis gets a list of taps
// (source index, weight) per output position, applied first along rows, then
// along columns. Upsampling uses the Keys cubic (a = -0.5, i.e. Catmull-Rom)
// with pixel-centre alignment and clamped edges; downsampling averages the
// source area each output pixel covers.

#include "raster/resample.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "satinflow/error.hpp"

namespace satinflow {
namespace {

// Taps for every output position along one axis, stored flat.
struct AxisTaps {
    std::vector<size_t> start;  // per output position: offset into index/weight (+ end)
    std::vector<int> index;     // source positions
    std::vector<float> weight;  // matching weights (sum to 1 per output)
};

// Keys cubic convolution kernel with a = -0.5.
double cubic_kernel(double x) {
    x = std::fabs(x);
    if (x <= 1.0) return (1.5 * x - 2.5) * x * x + 1.0;
    if (x < 2.0) return ((-0.5 * x + 2.5) * x - 4.0) * x + 2.0;
    return 0.0;
}

AxisTaps cubic_taps(int src_size, int dst_size, double scale) {
    AxisTaps taps;
    taps.start.reserve(size_t(dst_size) + 1);
    for (int i = 0; i < dst_size; ++i) {
        taps.start.push_back(taps.index.size());
        // Centre of output pixel i in source pixel coordinates.
        double s = (i + 0.5) / scale - 0.5;
        double base = std::floor(s);
        double t = s - base;
        for (int k = -1; k <= 2; ++k) {
            int j = std::clamp(int(base) + k, 0, src_size - 1);
            taps.index.push_back(j);
            taps.weight.push_back(float(cubic_kernel(t - k)));
        }
    }
    taps.start.push_back(taps.index.size());
    return taps;
}

AxisTaps box_taps(int src_size, int dst_size, double scale) {
    AxisTaps taps;
    taps.start.reserve(size_t(dst_size) + 1);
    for (int i = 0; i < dst_size; ++i) {
        taps.start.push_back(taps.index.size());
        // Footprint of output pixel i in the source, cut to the raster. It is
        // never empty: i <= dst_size - 1 <= src_size * scale - 0.5.
        double lo = i / scale;
        double hi = std::min((i + 1) / scale, double(src_size));
        int first = std::clamp(int(std::floor(lo)), 0, src_size - 1);
        int last = std::clamp(int(std::ceil(hi)) - 1, first, src_size - 1);
        double total = hi - lo;
        for (int j = first; j <= last; ++j) {
            double overlap = std::min(hi, j + 1.0) - std::max(lo, double(j));
            if (overlap <= 0.0) continue;
            taps.index.push_back(j);
            taps.weight.push_back(float(overlap / total));
        }
    }
    taps.start.push_back(taps.index.size());
    return taps;
}

AxisTaps make_taps(int src_size, int dst_size, double scale) {
    return scale > 1.0 ? cubic_taps(src_size, dst_size, scale) : box_taps(src_size, dst_size, scale);
}

}  // namespace

void check_working_size(int width, int height, double scale, uint64_t max_pixels) {
    if (!(scale > 0) || scale > 64) throw InputError("--scale must be in (0, 64]");
    const double working_pixels = double(width) * scale * double(height) * scale;
    if (working_pixels > double(max_pixels))
        throw InputError("working image of " + std::to_string(uint64_t(working_pixels)) + " pixels is over the limit of " +
                         std::to_string(max_pixels) + " (--max-pixels)");
}

FloatRaster resample(const FloatRaster& src, double scale) {
    if (!std::isfinite(scale) || scale <= 0.0)
        throw InputError("scale must be a positive finite number, got " + std::to_string(scale));
    if (src.width < 0 || src.height < 0 || src.values.size() != size_t(src.width) * src.height)
        throw std::invalid_argument("resample: inconsistent raster");
    if (scale == 1.0 || src.width == 0 || src.height == 0) return src;

    const double new_w = std::max(1.0, std::round(src.width * scale));
    const double new_h = std::max(1.0, std::round(src.height * scale));
    if (new_w > INT32_MAX || new_h > INT32_MAX || new_w * new_h > double(INT32_MAX))
        throw InputError("scaling " + std::to_string(src.width) + " x " +
                         std::to_string(src.height) + " by " + std::to_string(scale) +
                         " gives too large an image");
    const int dst_w = int(new_w), dst_h = int(new_h);
    const AxisTaps tx = make_taps(src.width, dst_w, scale);
    const AxisTaps ty = make_taps(src.height, dst_h, scale);

    // Rows first: src.width x src.height -> dst_w x src.height.
    std::vector<float> rows(size_t(dst_w) * src.height);
    for (int y = 0; y < src.height; ++y) {
        const float* in = src.values.data() + size_t(y) * src.width;
        float* out = rows.data() + size_t(y) * dst_w;
        for (int x = 0; x < dst_w; ++x) {
            double sum = 0.0;
            for (size_t k = tx.start[x]; k < tx.start[x + 1]; ++k) sum += tx.weight[k] * in[tx.index[k]];
            out[x] = float(sum);
        }
    }

    // Then columns: dst_w x src.height -> dst_w x dst_h, clamped to [0, 1].
    FloatRaster dst;
    dst.width = dst_w;
    dst.height = dst_h;
    dst.values.assign(size_t(dst_w) * dst_h, 0.0f);
    std::vector<double> acc(dst_w);
    for (int y = 0; y < dst_h; ++y) {
        std::fill(acc.begin(), acc.end(), 0.0);
        for (size_t k = ty.start[y]; k < ty.start[y + 1]; ++k) {
            const float* in = rows.data() + size_t(ty.index[k]) * dst_w;
            const double w = ty.weight[k];
            for (int x = 0; x < dst_w; ++x) acc[x] += w * in[x];
        }
        float* out = dst.values.data() + size_t(y) * dst_w;
        for (int x = 0; x < dst_w; ++x) out[x] = float(std::clamp(acc[x], 0.0, 1.0));
    }
    return dst;
}

}  // namespace satinflow
