// Each disk is written as one interval per row into a per-row difference
// array, so the cost is the shape's size plus the sum of the disks' diameters.
// Disks taken along the skeleton's chains (the pipeline's order) write to the
// same rows one after another, which keeps those rows in cache.
#include "skeleton/reconstruction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "raster/row_divider.hpp"
#include "raster/runs.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace satinflow {
namespace {

// The shape pixels of a row, and those among them where the running sum of
// the difference array d is zero. Sixteen pixels at a time with AVX2: the
// prefix sums of a block by shifts within its two halves and the low half's
// total added to the high one, then the block before carried in.
struct RowCount {
    size_t shape = 0, uncovered = 0;
};

template <class Counter>
RowCount uncovered_in_row(const uint8_t* mask, const Counter* d, int w) {
    RowCount c;
    int x = 0;
    Counter run = 0;
#if defined(__AVX2__)
    if constexpr (sizeof(Counter) == 2) {
        // Each 128-bit half's last word in all of that half's words.
        auto half_lasts = [](__m256i v) {
            const __m256i high = _mm256_shufflehi_epi16(v, 0xFF);
            return _mm256_unpackhi_epi64(high, high);
        };
        __m256i carry = _mm256_setzero_si256();
        const __m256i zero = _mm256_setzero_si256();
        for (; x + 16 <= w; x += 16) {
            __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(d + x));
            v = _mm256_add_epi16(v, _mm256_slli_si256(v, 2));
            v = _mm256_add_epi16(v, _mm256_slli_si256(v, 4));
            v = _mm256_add_epi16(v, _mm256_slli_si256(v, 8));
            // The low half's total added to the high half, then the carry.
            const __m256i lasts = half_lasts(v);
            v = _mm256_add_epi16(v, _mm256_permute2x128_si256(lasts, lasts, 0x08));
            v = _mm256_add_epi16(v, carry);
            carry = _mm256_permute4x64_epi64(half_lasts(v), 0xFF);
            const __m128i m8 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mask + x));
            const __m256i inside = _mm256_cmpeq_epi16(_mm256_cvtepu8_epi16(m8), zero);  // all ones: background
            const __m256i open = _mm256_andnot_si256(inside, _mm256_cmpeq_epi16(v, zero));
            c.shape += size_t(16 - __builtin_popcount(uint32_t(_mm256_movemask_epi8(inside))) / 2);
            c.uncovered += size_t(__builtin_popcount(uint32_t(_mm256_movemask_epi8(open))) / 2);
        }
        run = Counter(_mm256_extract_epi16(carry, 0));
    }
#endif
    for (; x < w; ++x) {
        run = Counter(run + d[x]);
        const bool in = mask[x] != 0;
        c.shape += in;
        c.uncovered += in & (run == 0);
    }
    return c;
}

// Row dy of the disk {p : |p - k|^2 < d} spans |dx| <= half, the largest
// half with half^2 + dy^2 < d, that is floor(sqrt(d - 1 - dy^2)): exact in
// doubles (d < 2^52, and the square root of an integer is never rounded up
// onto the next integer), and without the branches of an incremental search,
// which the processor cannot guess.
int64_t disk_half(int64_t d, int64_t dy) { return int64_t(std::sqrt(double(d - 1 - dy * dy))); }

// The halves of every row of a disk (dy = 0, 1, ... while dy^2 < d), for
// squared radii below kLimit, each made the first time it is asked for: the
// skeleton's squared radii are few distinct integers, so most disks cost
// no square root.
class DiskRows {
public:
    static constexpr int32_t kLimit = 1 << 16;
    std::span<const int32_t> of(int32_t d) {
        if (size_t(d) >= rows_.size()) rows_.resize(size_t(d) + 1, {-1, 0});
        Rows& r = rows_[size_t(d)];
        if (r.first < 0) {
            r.first = int32_t(halves_.size());
            for (int64_t dy = 0; dy * dy < d; ++dy) halves_.push_back(int32_t(disk_half(d, dy)));
            r.count = int32_t(halves_.size()) - r.first;
        }
        return {halves_.data() + r.first, size_t(r.count)};
    }

private:
    struct Rows {
        int32_t first, count;  // where a squared radius's halves begin (-1 before it is asked for), how many
    };
    std::vector<Rows> rows_;  // by squared radius
    std::vector<int32_t> halves_;
};

// Counter: the difference array's element. `Framed`: the shape has a frame
// of background, so no disk reaches the crop's edge (a disk holds no
// background pixel) and its intervals need no clamping.
template <class Counter, bool Framed>
double error_of(const Mask& shape, std::span<const int32_t> centres, const SquaredDistances& distance2) {
    const int w = shape.width, h = shape.height;
    const size_t stride = size_t(w) + 1;
    std::vector<Counter> diff(stride * h, 0);
    auto add_row = [&](int64_t y, int64_t x, int64_t half) {
        if constexpr (Framed) {
            Counter* r = diff.data() + size_t(y) * stride;
            r[size_t(x - half)] += 1;
            r[size_t(x + half) + 1] -= 1;
        } else {
            if (y < 0 || y >= h) return;
            Counter* r = diff.data() + size_t(y) * stride;
            r[size_t(std::max<int64_t>(0, x - half))] += 1;
            r[size_t(std::min<int64_t>(w - 1, x + half)) + 1] -= 1;
        }
    };
    // The squared distances are fetched some centres ahead: the distance
    // array is crop-sized and cold by now, and the skeleton is spread over it.
    constexpr size_t kAhead = 16;
    const RowDivider rows(uint32_t(std::max(w, 1)));  // a centre's column and row without a division
    DiskRows disk_rows;
    for (size_t k = 0; k < centres.size(); ++k) {
        if (k + kAhead < centres.size()) distance2.prefetch(size_t(centres[k + kAhead]));
        const int32_t i = centres[k];
        uint32_t ux, uy;
        rows.split(uint32_t(i), ux, uy);
        const int y = int(uy), x = int(ux);
        const int64_t d = distance2.at(size_t(i), x, y);  // widened for the row arithmetic
        if (d < DiskRows::kLimit) {
            const std::span<const int32_t> halves = disk_rows.of(int32_t(d));
            for (size_t dy = 0; dy < halves.size(); ++dy) {
                add_row(y - int64_t(dy), x, halves[dy]);
                if (dy > 0) add_row(y + int64_t(dy), x, halves[dy]);
            }
            continue;
        }
        for (int64_t dy = 0; dy * dy < d; ++dy) {
            const int64_t half = disk_half(d, dy);
            add_row(y - dy, x, half);
            if (dy > 0) add_row(y + dy, x, half);
        }
    }
    // A disk {p : |p - k|^2 < D(k)} holds no background pixel (D is the
    // squared distance to the nearest one), so each of its row intervals lies
    // in one run of shape pixels: the running count along a whole row is the
    // count of disks at every shape pixel, and zero at every background one.
    // (With 16-bit counters the sums wrap, exactly, modulo 2^16; no pixel is
    // in as many disks as that, so a zero sum is a zero count.)
    size_t area = 0, missed = 0;
    for (int y = 0; y < h; ++y) {
        const RowCount c = uncovered_in_row(shape.data.data() + size_t(y) * w, diff.data() + size_t(y) * stride, w);
        area += c.shape;
        missed += c.uncovered;
    }
    return area ? double(missed) / double(area) : 0.0;
}

}  // namespace

double reconstruction_error(const Mask& shape, std::span<const int32_t> centres,
                            const SquaredDistances& distance2) {
    // A pixel is in at most as many disks as there are centres: fewer than
    // 2^16 lets the counters be 16 bits, half the memory.
    const bool small = centres.size() < std::numeric_limits<uint16_t>::max();
    if (edge_is_clear(shape))
        return small ? error_of<uint16_t, true>(shape, centres, distance2)
                     : error_of<int32_t, true>(shape, centres, distance2);
    return small ? error_of<uint16_t, false>(shape, centres, distance2)
                 : error_of<int32_t, false>(shape, centres, distance2);
}

double reconstruction_error(const Mask& shape, const Mask& skeleton, const SquaredDistances& distance2) {
    const int w = skeleton.width, h = skeleton.height;
    // The skeleton's pixels in raster order.
    std::vector<int32_t> centres;
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = skeleton.data.data() + size_t(y) * w;
        for_each_set_pixel(row, w, [&](int x) { centres.push_back(int32_t(size_t(y) * w + x)); });
    }
    return reconstruction_error(shape, centres, distance2);
}

}  // namespace satinflow
