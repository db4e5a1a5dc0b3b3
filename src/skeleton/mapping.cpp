#include "skeleton/mapping.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/lanes.hpp"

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

// Columns and rows, as doubles, of four consecutive raster indices of a
// raster w wide: the index divided by the width and floored (exact: the
// index and the width are integers far below 2^53, and a quotient just
// below an integer is at least 1 / width from it), the column what is left.
void split4(const int32_t* index, double w, Quad& column, Quad& row) {
#if defined(__AVX__)
    const Quad i = Quad(_mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(index))));
    row = Quad(_mm256_floor_pd(__m256d(i / w)));
#else
    const Quad i = {double(index[0]), double(index[1]), double(index[2]), double(index[3])};
    const Quad q = i / w;
    row = Quad{std::floor(q[0]), std::floor(q[1]), std::floor(q[2]), std::floor(q[3])};
#endif
    column = i - row * w;
}

// `Checked`: the neighbourhood may leave the crop, or `traced` is given;
// otherwise neither (the common case, without those tests). A lane without
// a feature point gets some position; it is never chosen.
template <bool Checked>
void weigh_candidates(const ShapeSkeleton& shape, int lx, int ly, Vec2 c, Vec2 tan, double tan_len,
                      const BoundaryParameters* traced, Candidates& k) {
    const int w = shape.mask.width, h = shape.mask.height;
    for (int j = 0; j < 12; ++j) {
        const int x = lx + j % 3 - 1, y = ly + j / 3 - 1;
        int32_t f = -1;
        if (j < 9 && (!Checked || (x >= 0 && y >= 0 && x < w && y < h))) f = shape.feature[size_t(y) * w + x];
        if (Checked && f >= 0 && traced && traced->at(f).curve < 0) f = -1;
        k.f[j] = f;
    }
    for (int g = 0; g < 12; g += 4) {
        Quad column, row;
        split4(k.f + g, double(w), column, row);
        const Quad px = column + double(shape.origin.x), py = row + double(shape.origin.y);
        const Quad vx = px - c.x, vy = py - c.y;
        const Quad len = sqrt4(vx * vx + vy * vy);
        const Quad side = (tan.x * vy - tan.y * vx) / (len * tan_len);
        __builtin_memcpy(k.x + g, &px, sizeof px);
        __builtin_memcpy(k.y + g, &py, sizeof py);
        __builtin_memcpy(k.len + g, &len, sizeof len);
        __builtin_memcpy(k.side + g, &side, sizeof side);
    }
}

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
                    weigh_candidates<false>(shape, lx, ly, c, tan, tan_len, nullptr, k);
                else
                    weigh_candidates<true>(shape, lx, ly, c, tan, tan_len, check_curves ? &traced : nullptr, k);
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
