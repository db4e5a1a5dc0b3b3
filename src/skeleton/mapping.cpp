#include "skeleton/mapping.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/lanes.hpp"
#include "raster/row_divider.hpp"

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace satinflow {

namespace {

// Square roots lane by lane (correctly rounded, as std::sqrt).
Quad sqrt4(Quad v) {
#if defined(__AVX__)
    return Quad(_mm256_sqrt_pd(__m256d(v)));
#else
    return Quad{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

// The nine candidates of a sample at crop pixel (lx, ly), in row order (the
// pixel's and its eight neighbours' feature points): feature index (-1 for
// none, for a neighbour outside the crop, and, with `traced`, for a feature
// point without a curve ID), position, distance |v| to the curve point c and
// side cross(tan, v) / (|v| |tan|), v = position - c. Distances and sides are
// computed four lanes at a time with the scalar operations in their order
// (the same bits), all nine at once, so that their square roots and
// divisions overlap instead of waiting on the choice's branches.
struct Candidates {
    int32_t f[12];
    double x[12], y[12], len[12], side[12];
};

// `Checked`: the neighbourhood may leave the crop, or `traced` is given;
// otherwise neither (the common case, without those tests).
template <bool Checked>
void weigh_candidates(const ShapeSkeleton& shape, int lx, int ly, const RowDivider& rows, Vec2 c, Vec2 tan,
                      double tan_len, const BoundaryParameters* traced, Candidates& k) {
    const int w = shape.mask.width, h = shape.mask.height;
    for (int g = 0; g < 12; g += 4) {
        // (The lanes are put together in registers: loading them from the
        // scalars just stored would wait for the stores.)
        double lane_x[4], lane_y[4];
        for (int l = 0; l < 4; ++l) {
            const int j = g + l, x = lx + j % 3 - 1, y = ly + j / 3 - 1;
            int32_t f = -1;
            if (j < 9 && (!Checked || (x >= 0 && y >= 0 && x < w && y < h))) f = shape.feature[size_t(y) * w + x];
            if (Checked && f >= 0 && traced && traced->at(f).curve < 0) f = -1;
            k.f[j] = f;
            uint32_t fx = 0, fy = 0;
            if (f >= 0) rows.split(uint32_t(f), fx, fy);
            k.x[j] = lane_x[l] = double(int(fx) + shape.origin.x);
            k.y[j] = lane_y[l] = double(int(fy) + shape.origin.y);
        }
        const Quad px = {lane_x[0], lane_x[1], lane_x[2], lane_x[3]};
        const Quad py = {lane_y[0], lane_y[1], lane_y[2], lane_y[3]};
        const Quad vx = px - c.x, vy = py - c.y;
        const Quad len = sqrt4(vx * vx + vy * vy);
        const Quad side = (tan.x * vy - tan.y * vx) / (len * tan_len);
        __builtin_memcpy(k.len + g, &len, sizeof len);
        __builtin_memcpy(k.side + g, &side, sizeof side);
    }
}

#if defined(__AVX__)
// weigh_candidates<false> with the feature points' columns and rows found
// four lanes at a time: the feature index converted to a double, divided by
// the width and floored (exact: the index and the width are integers far
// below 2^53, and a quotient just below an integer is at least 1 / width
// from it), the column what is left. A lane without a feature point gets
// some position; it is never chosen.
void weigh_interior(const ShapeSkeleton& shape, int lx, int ly, Vec2 c, Vec2 tan, double tan_len, Candidates& k) {
    const int w = shape.mask.width;
    const int32_t* f0 = shape.feature.data() + size_t(ly - 1) * w + (lx - 1);
    for (int j = 0; j < 9; ++j) k.f[j] = f0[size_t(j / 3) * size_t(w) + size_t(j % 3)];
    k.f[9] = k.f[10] = k.f[11] = -1;
    const __m256d width = _mm256_set1_pd(double(w));
    const __m256d ox = _mm256_set1_pd(double(shape.origin.x)), oy = _mm256_set1_pd(double(shape.origin.y));
    for (int g = 0; g < 12; g += 4) {
        const __m256d fd = _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(k.f + g)));
        const __m256d row = _mm256_floor_pd(_mm256_div_pd(fd, width));
        const Quad px = Quad(_mm256_add_pd(_mm256_sub_pd(fd, _mm256_mul_pd(row, width)), ox));
        const Quad py = Quad(_mm256_add_pd(row, oy));
        const Quad vx = px - c.x, vy = py - c.y;
        const Quad len = sqrt4(vx * vx + vy * vy);
        const Quad side = (tan.x * vy - tan.y * vx) / (len * tan_len);
        __builtin_memcpy(k.x + g, &px, sizeof px);
        __builtin_memcpy(k.y + g, &py, sizeof py);
        __builtin_memcpy(k.len + g, &len, sizeof len);
        __builtin_memcpy(k.side + g, &side, sizeof side);
    }
}
#endif

}  // namespace

BoundaryParameters::BoundaryParameters(std::vector<BoundaryEntry> entries, std::vector<int32_t> minus_one_elsewhere)
    : entries_(std::move(entries)), entry_of_(std::move(minus_one_elsewhere)) {
    for (size_t k = 0; k < entries_.size(); ++k) entry_of_[size_t(entries_[k].index)] = int32_t(k);
}

void build_mapping(ShapeSkeleton& shape, const BoundaryParameters& traced) {
    const int w = shape.mask.width, h = shape.mask.height;
    shape.mapping.assign(shape.curves.size(), {});
    shape.boundary_mapping.assign(shape.boundary_curves.size(), {});
    // Per skeleton curve, the ranges accumulated for each boundary curve it
    // maps to (slot[boundary curve] indexes `open`, -1 when untouched).
    std::vector<int> slot(shape.boundary_curves.size(), -1);
    const RowDivider rows(uint32_t(std::max(w, 1)));
    std::vector<std::pair<int, BoundaryMapping>> open;
    std::vector<std::pair<int, BoundaryMapping>> ranges;  // every curve's, in curve order
    for (const auto& sc : shape.curves) {
        const auto& chain = shape.chains[sc.chain];
        auto& samples = shape.mapping[sc.id];
        samples.reserve(sc.t.size());
        for (size_t k = 0; k < sc.t.size(); ++k) {
            // (A loop's last curve ends on its first pixel: the index wraps.)
            size_t at = size_t(sc.first) + k;
            if (at >= chain.pixels.size()) at -= chain.pixels.size();
            const Pixel p = chain.pixels[at];
            {
                // The feature rows around a pixel some steps ahead are
                // fetched now: the feature array is crop-sized and no longer
                // in cache, and a chain turns too often for the hardware to
                // guess.
                size_t ahead = at + 12;
                if (ahead >= chain.pixels.size()) ahead -= chain.pixels.size();
                if (ahead < chain.pixels.size()) {
                    const Pixel a = chain.pixels[ahead];
                    const int ax = a.x - shape.origin.x, ay = a.y - shape.origin.y;
                    if (ax >= 1 && ay >= 1 && ax + 1 < w && ay + 1 < h) {
                        const int32_t* f = shape.feature.data() + size_t(ay) * w + ax;
                        __builtin_prefetch(f - w);
                        __builtin_prefetch(f);
                        __builtin_prefetch(f + w);
                    }
                }
            }
            MappingSample ms;
            ms.t = sc.t[k];
            ms.pixel = p;
            const Vec2 c = sc.bezier.eval(ms.t);
            Vec2 tan = sc.bezier.derivative(ms.t);
            if (norm2(tan) < 1e-12) tan = sc.bezier.p[3] - sc.bezier.p[0];
            const double tan2 = norm2(tan), tan_len = std::sqrt(tan2);
            // Candidates: feature points of the pixel and its 8 neighbours; on
            // each side the most perpendicular one.
            const int lx = p.x - shape.origin.x, ly = p.y - shape.origin.y;
            // Every candidate is a traced pixel (a background pixel nearest
            // to a shape pixel is 4-adjacent to the shape, and a neighbour
            // of the skeleton is shape or touches it), so its curve ID is
            // looked up only once it is chosen; a chosen one without an ID
            // (which cannot happen for a traced crop) sends the sample
            // through again with every candidate checked.
            auto choose = [&](bool check_curves) {
                ms.left.reset();
                ms.right.reset();
                if (tan2 < 1e-12) return;
                Candidates k;
                if (!check_curves && lx >= 1 && ly >= 1 && lx + 1 < w && ly + 1 < h)
#if defined(__AVX__)
                    weigh_interior(shape, lx, ly, c, tan, tan_len, k);
#else
                    weigh_candidates<false>(shape, lx, ly, rows, c, tan, tan_len, nullptr, k);
#endif
                else
                    weigh_candidates<true>(shape, lx, ly, rows, c, tan, tan_len, check_curves ? &traced : nullptr, k);
                // y points down: a negative cross product is on the left.
                // (A repeated feature point weighs what its first occurrence
                // did: never strictly better.) The parameter q is looked up
                // once a side is chosen.
                // (Selects rather than branches: which candidate wins is
                // too irregular for the processor to guess.)
                double best_left = -1, best_right = -1;
                int left = -1, right = -1;
                for (int j = 0; j < 9; ++j) {
                    const bool valid = k.f[j] >= 0 && !(k.len[j] < 1e-9);
                    const double side = k.side[j];
                    const double l = valid && side < 0 ? -side : -1.0, r = valid && side > 0 ? side : -1.0;
                    const bool better_left = l > best_left, better_right = r > best_right;
                    best_left = better_left ? l : best_left;
                    left = better_left ? j : left;
                    best_right = better_right ? r : best_right;
                    right = better_right ? j : right;
                }
                if (left >= 0) ms.left = FeaturePoint{Vec2{k.x[left], k.y[left]}, k.f[left], 0.0};
                if (right >= 0) ms.right = FeaturePoint{Vec2{k.x[right], k.y[right]}, k.f[right], 0.0};
            };
            choose(false);
            const BoundaryEntry* left = ms.left ? &traced.at(ms.left->curve) : nullptr;
            const BoundaryEntry* right = ms.right ? &traced.at(ms.right->curve) : nullptr;
            if ((left && left->curve < 0) || (right && right->curve < 0)) {
                choose(true);
                left = ms.left ? &traced.at(ms.left->curve) : nullptr;
                right = ms.right ? &traced.at(ms.right->curve) : nullptr;
            }
            // (The crop index in `curve` until here.)
            if (left) {
                ms.left->curve = left->curve;
                ms.left->q = left->q;
            }
            if (right) {
                ms.right->curve = right->curve;
                ms.right->q = right->q;
            }
            for (const auto* fpp : {&ms.left, &ms.right}) {
                if (!*fpp) continue;
                const int bc = (*fpp)->curve;
                if (slot[bc] < 0) {
                    slot[bc] = int(open.size());
                    BoundaryMapping bm;
                    bm.skeleton_curve = sc.id;
                    bm.t_min = bm.t_max = ms.t;
                    bm.q_min = bm.q_max = (*fpp)->q;
                    open.push_back({bc, bm});
                }
                auto& bm = open[slot[bc]].second;
                bm.t_min = std::min(bm.t_min, ms.t);
                bm.t_max = std::max(bm.t_max, ms.t);
                bm.q_min = std::min(bm.q_min, (*fpp)->q);
                bm.q_max = std::max(bm.q_max, (*fpp)->q);
                ++bm.samples;
            }
            samples.push_back(ms);
        }
        for (auto& [bc, bm] : open) slot[bc] = -1;
        ranges.insert(ranges.end(), open.begin(), open.end());
        open.clear();
    }
    // Skeleton curves came in id order, so every list is sorted by it; each
    // list is made at its size.
    std::vector<int> count(shape.boundary_curves.size(), 0);
    for (const auto& r : ranges) ++count[size_t(r.first)];
    for (size_t bc = 0; bc < count.size(); ++bc) shape.boundary_mapping[bc].reserve(size_t(count[bc]));
    for (const auto& [bc, bm] : ranges) shape.boundary_mapping[size_t(bc)].push_back(bm);
}

}  // namespace satinflow
