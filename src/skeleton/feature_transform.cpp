#include "skeleton/feature_transform.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "raster/runs.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace satinflow {
namespace {

constexpr int64_t kNone = int64_t(1) << 40;  // above any squared distance, and safe to subtract

// The bound of a run's columns, (sa u + ca) (sb u + cb), or none.
struct ColumnBound {
    int64_t sa, ca, sb, cb;
    bool bounded = true;
    int64_t at(int64_t u) const { return bounded ? (sa * u + ca) * (sb * u + cb) : INT64_MAX; }
};

// Appends to cols (from n on) the columns u of [x0, x1) that may be a
// feature of the row: g(u)^2 = g2[u] is finite and within the bound, and
// the neighbours u - 1 and u + 1 do not beat u everywhere (see the caller);
// returns the new count. Four columns at a time with AVX2 (the factors of
// the bound are below 2^31, so 32-bit multiplies give the 64-bit product;
// the halvings are shifts of values made positive by 2^42 on both sides of
// the comparison), each four packed to the front by a permutation. cols
// has room for three more than it keeps.
size_t keep_columns(const int64_t* g2, int x0, int x1, const ColumnBound& bound, int* cols, size_t n) {
    int u = x0;
#if defined(__AVX2__)
    // kPack[m]: the lanes set in m, first, in order.
    alignas(16) static const std::array<std::array<int32_t, 4>, 16> kPack = [] {
        std::array<std::array<int32_t, 4>, 16> t{};
        for (int m = 0; m < 16; ++m)
            for (int lane = 0, k = 0; lane < 4; ++lane)
                if (m >> lane & 1) t[size_t(m)][size_t(k++)] = lane;
        return t;
    }();
    const __m256i none = _mm256_set1_epi64x(kNone), bias = _mm256_set1_epi64x(int64_t(1) << 42);
    const __m256i one = _mm256_set1_epi64x(1), four = _mm256_set1_epi64x(4);
    const __m256i sa = _mm256_set1_epi64x(bound.sa), ca = _mm256_set1_epi64x(bound.ca);
    const __m256i sb = _mm256_set1_epi64x(bound.sb), cb = _mm256_set1_epi64x(bound.cb);
    __m256i uu = _mm256_setr_epi64x(u, u + 1, u + 2, u + 3);
    __m128i index = _mm_setr_epi32(u, u + 1, u + 2, u + 3);
    for (; u + 4 <= x1; u += 4) {
        const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(g2 + u));
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(g2 + u - 1));
        const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(g2 + u + 1));
        const __m256i lhs = _mm256_add_epi64(_mm256_srli_epi64(_mm256_add_epi64(_mm256_sub_epi64(_mm256_sub_epi64(a, b), one), bias), 1), one);
        const __m256i rhs = _mm256_srli_epi64(_mm256_add_epi64(_mm256_sub_epi64(_mm256_add_epi64(c, one), a), bias), 1);
        __m256i drop = _mm256_or_si256(_mm256_cmpgt_epi64(lhs, rhs), _mm256_cmpgt_epi64(_mm256_add_epi64(a, one), none));
        if (bound.bounded) {
            // (sa u + ca and sb u + cb: the multipliers are -1, 0 or 1.)
            const __m256i fa = _mm256_add_epi64(_mm256_mul_epi32(uu, sa), ca);
            const __m256i fb = _mm256_add_epi64(_mm256_mul_epi32(uu, sb), cb);
            drop = _mm256_or_si256(drop, _mm256_cmpgt_epi64(a, _mm256_mul_epi32(fa, fb)));
        }
        const int keep = ~_mm256_movemask_pd(_mm256_castsi256_pd(drop)) & 15;
        _mm_storeu_si128(reinterpret_cast<__m128i*>(cols + n),
                         _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(index), _mm_load_si128(reinterpret_cast<const __m128i*>(kPack[size_t(keep)].data())))));
        n += size_t(__builtin_popcount(unsigned(keep)));
        uu = _mm256_add_epi64(uu, four);
        index = _mm_add_epi32(index, _mm_set1_epi32(4));
    }
#endif
    for (; u < x1; ++u) {
        const int64_t a = g2[u], b = g2[u - 1], c = g2[u + 1];
        const bool seen = ((a - b - 1) >> 1) + 1 <= ((1 + c - a) >> 1);  // (>> 1 floors)
        cols[n] = u;
        n += size_t((a < kNone) & (a <= bound.at(int64_t(u))) & seen);
    }
    return n;
}

}  // namespace

std::vector<int32_t> feature_transform(const Mask& mask, std::vector<int32_t>* distance2) {
    const int w = mask.width, h = mask.height;
    if (distance2) distance2->assign(size_t(w) * h, 0);
    if (w == 0 || h == 0) return {};

    // Stage 1, per column: the row of the nearest background pixel in the same
    // column (the one above on a tie), or -1 when the column has none. A sweep
    // down the rows stores the nearest one above; the sweep up keeps the
    // nearest one below in one running value per column and finishes each row
    // in `r`, so memory is walked in row order. Stage 2 then runs on that row
    // at once, while it is in cache, and overwrites the row with the answer.
    // (Rows are appended, so that the array is written once.)
    std::vector<int32_t> out;
    out.reserve(size_t(w) * h);
    std::vector<int32_t> last(w, -1);
    for (int y = 0; y < h; ++y) {
        const uint8_t* m = mask.data.data() + size_t(y) * w;
        for (int x = 0; x < w; ++x) last[x] = m[x] ? last[x] : y;
        out.insert(out.end(), last.begin(), last.end());
    }
    std::fill(last.begin(), last.end(), -1);

    // Stage 2, per row: lower envelope of the parabolas
    // f_u(x) = (x - u)^2 + g(u)^2, g(u) = vertical distance in column u.
    // Only shape pixels need an answer (a background pixel is its own
    // feature), and a background column of the row is dominated by the end of
    // its background run that faces the shape, so the envelope is built over
    // the row's shape columns and those run ends only, found run by run.
    // g(u)^2 per column, from index -1 to w (the two outside the row: none).
    std::vector<int64_t> g2_buffer(size_t(w) + 2, kNone);
    int64_t* const g2 = g2_buffer.data() + 1;
    std::vector<int> s(w), t(w);
    // The envelope's candidate columns, at most one a column plus a run
    // end on each side: a buffer written past its count, so that a column
    // is kept or not without a branch.
    std::vector<int> cols_buffer(size_t(w) + 8);
    int* const cols = cols_buffer.data();
    size_t n_cols = 0;
    std::vector<int64_t> ft(w);  // f_{s[q]}(t[q]): the envelope's value where segment q starts
    std::vector<int32_t> r(w);
    std::vector<std::pair<int, int>> runs;  // the row's shape runs, inclusive
    for (int y = h - 1; y >= 0; --y) {
        const uint8_t* m = mask.data.data() + size_t(y) * w;
        int32_t* row = out.data() + size_t(y) * w;
        int32_t* d2 = distance2 ? distance2->data() + size_t(y) * w : nullptr;
        const int32_t base = y * w;
        runs.clear();
        n_cols = 0;
        for (int x = 0; x < w;) {
            // A run of background: its pixels are their own features (their
            // squared distances are already 0) and the nearest background
            // below for the rows above.
            const int x0 = next_pixel(m, x, w, true);
            for (; x < x0; ++x) {
                last[x] = y;
                row[x] = base + x;
                r[x] = y;
            }
            if (x0 == w) break;
            // A run of shape pixels: the nearer of the background pixels
            // above and below in each column.
            x = next_pixel(m, x0, w, false);
            for (int u = x0; u < x; ++u) {
                const int32_t below = last[u], above = row[u];
                // Branch-free, so that the loop runs on vectors.
                const bool take_below = (below >= 0) & ((above < 0) | (below - y < y - above));
                r[u] = take_below ? below : above;
                const int64_t d = y - r[u];
                g2[u] = r[u] >= 0 ? d * d : kNone;
            }
            // The run's ends (background, or none outside the row).
            g2[x0 - 1] = x0 > 0 ? 0 : kNone;
            g2[x] = x < w ? 0 : kNone;
            runs.push_back({x0, x - 1});
            // The background pixel before the run (unless it already closed
            // the previous run), the run's columns with a background pixel,
            // the background pixel after it.
            if (x0 > 0 && (n_cols == 0 || cols[n_cols - 1] != x0 - 1)) cols[n_cols++] = x0 - 1;
            // A column is a feature somewhere only where its parabola is
            // lowest (the lower envelope's winner at any x is the leftmost of
            // the lowest parabolas there). The background ends L = x0 - 1
            // and R = x of the run bound the envelope by D(x)^2, D(x) the
            // distance to the nearer end, so column u can be lowest only if
            // g(u)^2 <= max_x D(x)^2 - (x - u)^2, which is (u - L)(R - u)
            // (reached at the run's middle). With one end only, the maximum
            // is at the far end of the run (the image border); with none,
            // every column stays. Beyond the run the end in between wins.
            // Nor is column u ever the winner where its neighbours u - 1
            // and u + 1 beat it everywhere: u - 1 where f_{u-1} <= f_u
            // (the left one wins a tie), that is x <= u + (a - b - 1) / 2
            // with a = g(u)^2, b = g(u-1)^2; u + 1 where f_{u+1} < f_u,
            // x > u + (1 + c - a) / 2, c = g(u+1)^2. (Whatever beats a
            // neighbour at x beats u there too, so a column dropped for a
            // neighbour that is dropped in turn is still beaten.)
            // (The bound is a product of two factors linear in u, whose
            // form is the run's; the loop has no branch: every column is
            // written, and the count moves on past the kept ones, those
            // with a background pixel within the bound that their
            // neighbours do not hide.)
            const int64_t L = x0 - 1, R = x;
            if (x0 > 0 && x < w) n_cols = keep_columns(g2, x0, x, {1, -L, -1, R}, cols, n_cols);
            else if (x0 > 0) n_cols = keep_columns(g2, x0, x, {1, -L, -1, 2 * int64_t(w) - 2 - L}, cols, n_cols);
            else if (x < w) n_cols = keep_columns(g2, x0, x, {-1, R, 1, R}, cols, n_cols);
            else n_cols = keep_columns(g2, x0, x, {0, 0, 0, 0, false}, cols, n_cols);
            if (x < w) cols[n_cols++] = x;
        }
        if (runs.empty()) continue;  // no shape pixel in the row
        if (n_cols == 0) {
            // No background anywhere: nothing to find.
            for (int x = 0; x < w; ++x)
                if (m[x]) row[x] = r[x];
            continue;
        }
        auto f = [&](int x, int u) { return int64_t(x - u) * (x - u) + g2[u]; };
        // Separator: the first x at which u's parabola is below i's (i < u),
        // floor(num / den). In double: |num| < 2^53, and a quotient just below
        // an integer k differs from it by at least 1 / den, relatively far more
        // than the rounding error, so the floor is exact (and far cheaper
        // than a 64-bit integer division).
        auto sep = [&](int i, int u) {
            const int64_t num = int64_t(u) * u - int64_t(i) * i + g2[u] - g2[i];
            // Neighbouring columns (the common case) divide by 2: a shift,
            // which floors.
            if (u - i == 1) return num >> 1;
            const double qd = double(num) / double(2 * int64_t(u - i));
            int64_t q = int64_t(qd);
            if (double(q) > qd) --q;
            return q;
        };
        // The stack of segments: 0..q-1 in s, t, ft; the top one (q) in
        // registers, which is what the next column is tested against.
        int q = 0;
        int top_s = cols[0];
        int64_t top_t = 0, top_ft = f(0, cols[0]);
        for (size_t k = 1; k < n_cols; ++k) {
            const int u = cols[k];
            const int64_t gu = g2[u];
            bool emptied = false;
            while (top_ft > (top_t - u) * (top_t - u) + gu) {
                if (q == 0) {
                    emptied = true;
                    break;
                }
                --q;
                top_s = s[q];
                top_t = t[q];
                top_ft = ft[q];
            }
            if (emptied) {
                top_s = u;
                top_t = 0;
                top_ft = int64_t(u) * u + gu;
                continue;
            }
            const int64_t wpos = 1 + sep(top_s, u);
            if (wpos < w) {
                s[q] = top_s;
                t[q] = int(top_t);
                ft[q] = top_ft;
                ++q;
                top_s = u;
                top_t = wpos;
                top_ft = (wpos - u) * (wpos - u) + gu;
            }
        }
        s[q] = top_s;
        t[q] = int(top_t);
        ft[q] = top_ft;
        // The shape pixels from right to left, the envelope's segment found
        // by walking down from its last one; each segment's stretch of a run
        // at once.
        for (size_t k = runs.size(); k-- > 0;) {
            for (int x = runs[k].second; x >= runs[k].first;) {
                while (q > 0 && t[q] > x) --q;
                const int u = s[q];
                const int32_t feature = r[u] * w + u;
                const int stop = std::max(runs[k].first, t[q]);
                if (d2) {
                    for (; x >= stop; --x) {
                        row[x] = feature;
                        d2[x] = int32_t(f(x, u));
                    }
                } else {
                    for (; x >= stop; --x) row[x] = feature;
                }
            }
        }
    }
    return out;
}

}  // namespace satinflow
