#include "skeleton/feature_transform.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {

std::vector<int32_t> feature_transform(const Mask& mask, std::vector<int32_t>* distance2) {
    const int w = mask.width, h = mask.height;
    if (distance2) distance2->assign(size_t(w) * h, 0);
    if (w == 0 || h == 0) return {};

    // Stage 1, per column: the row of the nearest background pixel in the same
    // column, or -1 when the column has none. Two sweeps over the rows (down,
    // then up) with one running value per column keep memory access in row
    // order. Stage 2 overwrites the array row by row with the answer.
    std::vector<int32_t> row(size_t(w) * h);
    std::vector<int32_t> last(w, -1);
    for (int y = 0; y < h; ++y) {
        const uint8_t* m = mask.data.data() + size_t(y) * w;
        int32_t* out = row.data() + size_t(y) * w;
        for (int x = 0; x < w; ++x) {
            if (!m[x]) last[x] = y;
            out[x] = last[x];
        }
    }
    std::fill(last.begin(), last.end(), -1);
    for (int y = h - 1; y >= 0; --y) {
        const uint8_t* m = mask.data.data() + size_t(y) * w;
        int32_t* out = row.data() + size_t(y) * w;
        for (int x = 0; x < w; ++x) {
            if (!m[x]) last[x] = y;
            const int32_t below = last[x], above = out[x];
            if (below >= 0 && (above < 0 || below - y < y - above)) out[x] = below;
        }
    }

    // Stage 2, per row: lower envelope of the parabolas
    // f_u(x) = (x - u)^2 + g(u)^2, g(u) = vertical distance in column u.
    // Only shape pixels need an answer (a background pixel is its own
    // feature), and a background column of the row is dominated by the end of
    // its background run that faces the shape, so the envelope is built over
    // the row's shape columns and those run ends only.
    std::vector<int64_t> g2(w);
    std::vector<int> s(w), t(w), cols;
    std::vector<int32_t> r(w);
    cols.reserve(w);
    for (int y = 0; y < h; ++y) {
        int32_t* out = row.data() + size_t(y) * w;
        int32_t* d2 = distance2 ? distance2->data() + size_t(y) * w : nullptr;
        const uint8_t* m = mask.data.data() + size_t(y) * w;
        std::copy(out, out + w, r.begin());
        cols.clear();
        bool any_shape = false;
        for (int u = 0; u < w; ++u) {
            any_shape = any_shape || m[u];
            if (r[u] < 0) continue;
            const bool bg = !m[u];
            // The inside of a background run matters only for its own answer.
            if (bg && !((u > 0 && m[u - 1]) || (u + 1 < w && m[u + 1]))) continue;
            int64_t d = y - r[u];
            g2[u] = d * d;
            cols.push_back(u);
        }
        if (!any_shape || cols.empty()) {
            // No shape pixel in the row (background pixels are their own
            // features), or no background anywhere (nothing to find).
            for (int x = 0; x < w; ++x) {
                if (m[x]) continue;
                out[x] = y * w + x;
                if (d2) d2[x] = 0;
            }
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
            const double qd = double(num) / double(2 * int64_t(u - i));
            int64_t q = int64_t(qd);
            if (double(q) > qd) --q;
            return q;
        };
        int q = 0;
        s[0] = cols[0];
        t[0] = 0;
        for (size_t k = 1; k < cols.size(); ++k) {
            int u = cols[k];
            while (q >= 0 && f(t[q], s[q]) > f(t[q], u)) --q;
            if (q < 0) {
                q = 0;
                s[0] = u;
                t[0] = 0;
            } else {
                int64_t wpos = 1 + sep(s[q], u);
                if (wpos < w) {
                    ++q;
                    s[q] = u;
                    t[q] = int(wpos);
                }
            }
        }
        for (int x = w - 1; x >= 0; --x) {
            while (q > 0 && t[q] > x) --q;
            if (!m[x] && r[x] == y) {
                out[x] = y * w + x;  // background: its own feature
                if (d2) d2[x] = 0;
                continue;
            }
            out[x] = r[s[q]] * w + s[q];
            if (d2) d2[x] = int32_t(f(x, s[q]));
        }
    }
    return row;
}

}  // namespace satinflow
