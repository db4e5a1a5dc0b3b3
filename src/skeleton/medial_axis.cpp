#include "skeleton/medial_axis.hpp"

#include <algorithm>
#include <cstring>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "raster/row_divider.hpp"
#include "raster/runs.hpp"

namespace satinflow {

Mask integer_medial_axis(const Mask& shape, const std::vector<int32_t>& feature,
                         const std::vector<int32_t>& curve_of) {
    const int w = shape.width, h = shape.height;
    Mask out(w, h);
    if (w == 0 || h == 0) return out;
    const RowDivider rows{uint32_t(w)};
    // The geometric test of a pair whose feature points fx, fy differ and lie
    // on different curves: x and y are crop indices, (px, py) is x's column
    // and row, y is its east or south neighbour at (qx, qy).
    auto compare = [&](int x, int y, int32_t fx, int32_t fy, int px, int py, int qx, int qy) {
        uint32_t fxx, fxy, fyx, fyy;
        rows.split(uint32_t(fx), fxx, fxy);
        rows.split(uint32_t(fy), fyx, fyy);
        const int64_t dx = int64_t(fxx) - fyx, dy = int64_t(fxy) - fyy;
        if (dx * dx + dy * dy <= 1) return;
        const int64_t c = dx * (int64_t(fxx) + fyx - px - qx) + dy * (int64_t(fxy) + fyy - py - qy);
        if (c >= 0 && shape.data[x]) out.data[x] = 1;
        if (c <= 0 && shape.data[y]) out.data[y] = 1;
    };
    // Row by row: first, for every pixel, the curve of its feature point
    // (-1 without one) and, in one pass the compiler runs on vectors, which
    // of its east and south pairs pass the cheap tests; then the few that do
    // get the geometric test. Most pairs share a curve, and
    // deciding them without a branch each is what makes this fast.
    const int32_t* ft = feature.data();
    const uint8_t* s = shape.data.data();
    std::vector<int32_t> curve_here(w), curve_below(w);
    std::vector<uint8_t> pass(w);
    // (Eight at a time where the processor can: a background pixel is its
    // own feature point, so its curve is read in a row with the others;
    // the shape pixels' are gathered, and a run of eight without one needs
    // no gather.)
    const int32_t* curve = curve_of.data();
    auto curves_of_row = [&](int r, std::vector<int32_t>& cf) {
        const int32_t* f = ft + size_t(r) * w;
        int32_t* out_row = cf.data();
        int x = 0;
#if defined(__AVX2__)
        const __m256i none = _mm256_set1_epi32(-1), zero = _mm256_setzero_si256();
        const uint8_t* sr = s + size_t(r) * w;
        const int32_t* own = curve + size_t(r) * w;
        for (; x + 8 <= w; x += 8) {
            uint64_t bytes;
            std::memcpy(&bytes, sr + x, 8);
            __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(own + x));
            if (bytes != 0) {
                const __m256i fv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(f + x));
                const __m256i in_shape = _mm256_cmpgt_epi32(
                    _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(int64_t(bytes))), zero);
                // Shape pixels: the feature's curve, -1 without a feature.
                c = _mm256_blendv_epi8(c, none, in_shape);
                c = _mm256_mask_i32gather_epi32(c, curve, fv, _mm256_and_si256(in_shape, _mm256_cmpgt_epi32(fv, none)), 4);
            }
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(out_row + x), c);
        }
#endif
        for (; x < w; ++x) out_row[x] = f[x] >= 0 ? curve[f[x]] : -1;
    };
    // Whether a pair passes the cheap tests (1) or not (0): a shape pixel in
    // it, and two feature points, different, on different curves.
    auto passes = [](uint8_t sa, uint8_t sb, int32_t fa, int32_t fb, int32_t ca, int32_t cb) {
        return uint8_t(((sa | sb) != 0) & (fa != fb) & (fa >= 0) & (fb >= 0) & (ca != cb));
    };
    curves_of_row(0, curve_here);
    for (int r = 0; r < h; ++r) {
        const int32_t* f = ft + size_t(r) * w;
        const uint8_t* sr = s + size_t(r) * w;
        const int32_t* c = curve_here.data();
        uint8_t* p = pass.data();
        for (int x = 0; x + 1 < w; ++x) p[x] = passes(sr[x], sr[x + 1], f[x], f[x + 1], c[x], c[x + 1]);
        p[w - 1] = 0;
        if (r + 1 < h) {
            curves_of_row(r + 1, curve_below);
            const int32_t* f2 = f + w;
            const uint8_t* s2 = sr + w;
            const int32_t* c2 = curve_below.data();
            for (int x = 0; x < w; ++x) p[x] |= uint8_t(passes(sr[x], s2[x], f[x], f2[x], c[x], c2[x]) << 1);
        }
        const int i0 = r * w;
        for_each_set_pixel(p, w, [&](int x) {
            const int i = i0 + x;
            if (p[x] & 1) compare(i, i + 1, f[x], f[x + 1], x, r, x + 1, r);
            if (p[x] & 2) compare(i, i + w, f[x], f[x + w], x, r, x, r + 1);
        });
        curve_here.swap(curve_below);
    }
    return out;
}

}  // namespace satinflow
