// Horizontal runs of equal pixels and their connected components by
// union-find: labelling at the cost of one pass over the pixels plus work per
// run, used to split a mask into shapes and to check a medial axis's topology.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "satinflow/image.hpp"

namespace satinflow {

namespace detail {

// Flags, in the high bit of each byte of the eight pixels v, the bytes that
// end a search: nonzero ones when looking for a set pixel, zero ones
// otherwise (then the lowest flagged byte is always a true zero, higher ones
// may be false alarms).
inline uint64_t stops(uint64_t v, bool set) {
    constexpr uint64_t kOnes = 0x0101010101010101ull, kHighs = 0x8080808080808080ull;
    return set ? ((v | ((v & ~kHighs) + ~kHighs)) & kHighs) : ((v - kOnes) & ~v & kHighs);
}

}  // namespace detail

// The first x' >= x with (row[x'] != 0) == set, or w when there is none.
// Thirty-two (where the processor has AVX2) or eight pixels are tested at a
// time, so long runs cost little.
inline int next_pixel(const uint8_t* row, int x, int w, bool set) {
#if defined(__AVX2__)
    const __m256i zero = _mm256_setzero_si256();
    while (x + 32 <= w) {
        const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + x));
        const uint32_t zeros = uint32_t(_mm256_movemask_epi8(_mm256_cmpeq_epi8(v, zero)));
        if (const uint32_t hit = set ? ~zeros : zeros) return x + std::countr_zero(hit);
        x += 32;
    }
#endif
    if constexpr (std::endian::native == std::endian::little) {
        while (x + 8 <= w) {
            uint64_t v;
            std::memcpy(&v, row + x, 8);
            if (const uint64_t hit = detail::stops(v, set)) return x + std::countr_zero(hit) / 8;
            x += 8;
        }
    }
    while (x < w && (row[x] != 0) != set) ++x;
    return x;
}

#if defined(__AVX2__)
namespace detail {
// Bit i set where p[i] != 0, for the 32 bytes from p.
inline uint32_t set_bits32(const uint8_t* p) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    return ~uint32_t(_mm256_movemask_epi8(_mm256_cmpeq_epi8(v, _mm256_setzero_si256())));
}
}  // namespace detail
#endif

// Calls f(x) for every x < w with row[x] != 0 and, when `unset` is given,
// unset[x] == 0, in increasing order; f must not change either row. Where
// the processor has AVX2, thirty-two pixels are tested at a time and each
// step's pixels taken from its bit mask (a sparse row costs a step per 32
// pixels and little per pixel found).
template <class F>
inline void for_each_set_pixel(const uint8_t* row, int w, F&& f, const uint8_t* unset = nullptr) {
    int x = 0;
#if defined(__AVX2__)
    for (; x + 32 <= w; x += 32) {
        uint32_t bits = detail::set_bits32(row + x);
        if (unset) bits &= ~detail::set_bits32(unset + x);
        for (; bits != 0; bits &= bits - 1) f(x + std::countr_zero(bits));
    }
#endif
    for (x = next_pixel(row, x, w, true); x < w; x = next_pixel(row, x + 1, w, true))
        if (!unset || !unset[x]) f(x);
}

// Whether no pixel on the raster's edge is set (false for rasters under
// 3 x 3): then every set pixel's eight neighbours lie inside it, and a crop's
// margin makes sure of that.
inline bool edge_is_clear(const Mask& m) {
    const int w = m.width, h = m.height;
    if (w < 3 || h < 3) return false;
    const uint8_t* first = m.data.data();
    const uint8_t* last = first + size_t(h - 1) * w;
    if (next_pixel(first, 0, w, true) < w || next_pixel(last, 0, w, true) < w) return false;
    for (int y = 1; y + 1 < h; ++y)
        if (first[size_t(y) * w] || first[size_t(y) * w + w - 1]) return false;
    return true;
}

struct Run {
    int y = 0, x0 = 0, x1 = 0;  // row and inclusive columns
};

struct Runs {
    std::vector<Run> runs;          // in raster order
    std::vector<size_t> row_begin;  // runs of row y: [row_begin[y], row_begin[y + 1])
};

// The maximal runs of pixels that are nonzero (set = true) or zero (set = false).
Runs runs_of(const Mask& m, bool set);

// The runs between the given ones in rows of `width` pixels: from the set
// runs of a mask, its zero runs (what runs_of(m, false) gives), without
// looking at the pixels again.
Runs complement_runs(const Runs& r, int width);

// For every run, the index of the first run (in raster order) of its
// component. Runs of neighbouring rows join when they overlap (4-connectivity)
// or also when they touch diagonally (8-connectivity).
std::vector<uint32_t> label_runs(const Runs& r, bool eight_connected);

}  // namespace satinflow
