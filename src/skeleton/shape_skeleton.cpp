// One shape from its mask to its vectorized skeleton and mapping: the steps of
// thesis chapter 3 in the order the data flows.
#include <array>
#include <chrono>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "contour/fit.hpp"
#include "contour/trace.hpp"
#include "raster/runs.hpp"
#include "satinflow/skeleton.hpp"
#include "skeleton/feature_transform.hpp"
#include "skeleton/mapping.hpp"
#include "skeleton/medial_axis.hpp"
#include "skeleton/pruning.hpp"
#include "skeleton/reconstruction.hpp"
#include "skeleton/skeleton_graph.hpp"
#include "skeleton/thinning.hpp"
#include "skeleton/vectorize.hpp"

namespace satinflow {

StageTimes& StageTimes::operator+=(const StageTimes& o) {
    contour_ms += o.contour_ms;
    feature_transform_ms += o.feature_transform_ms;
    medial_axis_ms += o.medial_axis_ms;
    thinning_ms += o.thinning_ms;
    pruning_ms += o.pruning_ms;
    vectorization_ms += o.vectorization_ms;
    mapping_ms += o.mapping_ms;
    return *this;
}

namespace {

class Stopwatch {
public:
    double lap() {
        auto now = std::chrono::steady_clock::now();
        double ms = std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
        return ms;
    }

private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

Pixel shift(Pixel p, Pixel o) { return {p.x + o.x, p.y + o.y}; }

// The set pixels of m in raster order, shifted by `origin`.
void append_pixels(const Mask& m, Pixel origin, std::vector<Pixel>& out) {
    for (int y = 0; y < m.height; ++y) {
        const uint8_t* row = m.data.data() + size_t(y) * m.width;
        for_each_set_pixel(row, m.width, [&](int x) { out.push_back({x + origin.x, y + origin.y}); });
    }
}

// Components of the skeleton from its graph (nodes joined by chains, each
// pure loop a component of its own), and cycles from the Euler number of the
// pixel set, cycles = components - Euler: for 8-connected pixels with
// 4-connected holes, Euler = pixels - adjacent pairs (8-adjacency) +
// triangles - full 2 x 2 blocks, counted over the 2 x 2 windows that hold a
// skeleton pixel. (Cycles inside a junction's pixel cluster are counted too,
// which the graph alone would miss.) Costs nothing per crop pixel: the
// neighbourhoods come from the workspace of the last graph build.
void count_topology(ShapeSkeleton& s, const GraphWorkspace& graph) {
    std::vector<int> parent(s.nodes.size());
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
    auto find = [&](int a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    int loops = 0;
    for (auto& c : s.chains) {
        if (c.loop()) ++loops;
        else parent[find(c.from)] = find(c.to);
    }
    int roots = 0;
    for (size_t i = 0; i < parent.size(); ++i) roots += find(int(i)) == int(i);
    s.components = roots + loops;

    // A pixel's share of the Euler number depends only on its eight
    // neighbours: a table by neighbourhood code.
    static const std::array<int8_t, 256> kEulerShare = [] {
        std::array<int8_t, 256> t{};
        // Directions of the code's bits (those of neighbourhood()): E, NE,
        // N, NW, W, SW, S, SE (y down).
        constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};
        for (int code = 0; code < 256; ++code) {
            auto set = [&](int dx, int dy) {
                if (dx == 0 && dy == 0) return 1;
                for (int d = 0; d < 8; ++d)
                    if (kDx[d] == dx && kDy[d] == dy) return (code >> d) & 1;
                return 0;
            };
            int e = 1;
            // Pairs counted from their upper or left pixel: E, SW, S, SE.
            e -= set(1, 0) + set(-1, 1) + set(0, 1) + set(1, 1);
            // 2 x 2 windows counted from their first set pixel in raster order.
            for (int wy = -1; wy <= 0; ++wy)
                for (int wx = -1; wx <= 0; ++wx) {
                    const int a = set(wx, wy), b = set(wx + 1, wy), c = set(wx, wy + 1), d = set(wx + 1, wy + 1);
                    const bool first = a ? wx == 0 && wy == 0 : b ? wx + 1 == 0 && wy == 0 : c ? wx == 0 && wy + 1 == 0 : true;
                    if (!first) continue;
                    const int n = a + b + c + d;
                    if (n == 3) e += 1;      // one triangle
                    if (n == 4) e += 4 - 1;  // four triangles, less the full block
                }
            t[size_t(code)] = int8_t(e);
        }
        return t;
    }();
    // The neighbourhood codes from the last graph build's neighbours (the
    // skeleton's pixels and theirs, without the raster).
    int64_t euler = 0;
    for (size_t k = 0; k < graph.pixels.size(); ++k) {
        if (!graph.alive[k]) continue;
        const std::array<int32_t, 8>& nb = graph.neighbours[k];
#if defined(__AVX2__)
        // (Bit d of the code from lane d: the sign bits of the neighbours' slots, -1 for none.)
        const __m256i slots = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(nb.data()));
        const unsigned code = ~unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(slots))) & 0xffu;
#else
        unsigned code = 0;
        for (int d = 0; d < 8; ++d) code |= unsigned(nb[size_t(d)] >= 0) << d;
#endif
        euler += kEulerShare[code];
    }
    s.cycles = s.components - int(euler);
}

// Step 1: every contour traced and fitted; boundary curves get their IDs, and
// every traced pixel its curve (in `curve_of`, crop-indexed) and parameter.
void fit_boundaries(ShapeSkeleton& s, const SkeletonOptions& o, std::vector<int32_t>& curve_of,
                    std::vector<BoundaryEntry>& q_entries) {
    const int w = s.mask.width;
    const ContourFitOptions fit_options{o.T, o.linear};
    std::vector<TracedContour> traced_contours = trace_contours(s.mask);
    size_t traced_pixels = 0;
    for (const auto& traced : traced_contours) traced_pixels += traced.pixels.size();
    q_entries.reserve(traced_pixels);
    s.contours.reserve(traced_contours.size());
    for (auto& traced : traced_contours) {
        std::vector<Vec2> loop(traced.pixels.size());
        for (size_t i = 0; i < loop.size(); ++i) loop[i] = shift(traced.pixels[i], s.origin).vec();
        ContourFit fit = fit_closed_contour(loop, fit_options);
        Contour c;
        c.hole = traced.hole;
        const int base = int(s.boundary_curves.size());
        c.curves.reserve(fit.pieces.size());
        c.pixels.reserve(traced.pixels.size());
        for (auto& piece : fit.pieces) {
            BoundaryCurve bc;
            bc.id = int(s.boundary_curves.size());
            bc.contour = int(s.contours.size());
            bc.bezier = piece.bezier;
            bc.first = piece.first;
            bc.count = piece.count;
            c.curves.push_back(bc.id);
            s.boundary_curves.push_back(bc);
        }
        for (size_t i = 0; i < traced.pixels.size(); ++i) {
            const Pixel p = traced.pixels[i];
            const int id = base + fit.piece_of[i];
            c.pixels.push_back({shift(p, s.origin), id, fit.t[i]});
            curve_of[size_t(p.y) * w + p.x] = id;
            q_entries.push_back({p.y * w + p.x, id, fit.t[i]});
        }
        s.contours.push_back(std::move(c));
    }
    s.holes = int(s.contours.size()) - 1;
}

// The pruned skeleton's graph and pixels, in working-image coordinates, and
// the end and branch point counts, from the workspace of the last graph
// build (its live slots are the skeleton's pixels in raster order).
void store_skeleton(ShapeSkeleton& s, const GraphWorkspace& ws) {
    SkeletonGraph g = expand(ws.graph);
    for (auto& n : g.nodes) {
        for (auto& p : n.pixels) p = shift(p, s.origin);
        n.position = n.position + s.origin.vec();
    }
    for (auto& c : g.chains)
        for (auto& p : c.pixels) p = shift(p, s.origin);
    s.nodes = std::move(g.nodes);
    s.chains = std::move(g.chains);
    s.skeleton_pixels.reserve(ws.pixels.size());
    for (size_t k = 0; k < ws.pixels.size(); ++k)
        if (ws.alive[k]) s.skeleton_pixels.push_back(shift(ws.where[k], s.origin));
    for (auto& n : s.nodes) {
        if (n.chains.empty()) continue;
        if (n.kind == NodeKind::end) ++s.end_points;
        else ++s.branch_points;
    }
}

// The skeleton's pixels as crop indices, chain by chain along each chain,
// then the nodes' pixels: every pixel at least once, and consecutive ones
// mostly neighbours (the order the reconstruction error is fast in).
std::vector<int32_t> chain_order(const ShapeSkeleton& s) {
    const int w = s.mask.width;
    std::vector<int32_t> out;
    auto add = [&](Pixel p) { out.push_back((p.y - s.origin.y) * w + (p.x - s.origin.x)); };
    for (const auto& c : s.chains)
        for (const Pixel& p : c.pixels) add(p);
    for (const auto& n : s.nodes)
        for (const Pixel& p : n.pixels) add(p);
    return out;
}
}  // namespace

ShapeSkeleton skeletonize_shape(Mask shape_mask, Pixel origin, const SkeletonOptions& o, int index) {
    ShapeSkeleton s;
    s.index = index;
    s.origin = origin;
    s.mask = std::move(shape_mask);
    const Mask& crop = s.mask;
    s.area = crop.count();
    const int w = crop.width, h = crop.height;
    const size_t npix = size_t(w) * h;
    Stopwatch clock;

    // 1. Contours and boundary curves with IDs.
    std::vector<int32_t> curve_of(npix, -1);
    std::vector<BoundaryEntry> q_entries;
    fit_boundaries(s, o, curve_of, q_entries);
    s.times.contour_ms = clock.lap();

    // 2. Feature transform. (The squared distances to the background, which
    // the later stages ask for at the skeleton's pixels and few others, are
    // found from the feature points.)
    s.feature = feature_transform(crop);
    const SquaredDistances d2(s.feature, w);
    s.times.feature_transform_ms = clock.lap();

    // 3. Integer medial axis with the boundary-ID rule.
    Mask ima = integer_medial_axis(crop, s.feature, curve_of);
    if (!o.mapping) std::vector<int32_t>().swap(curve_of);  // else the mapping's index into q_entries
    append_pixels(ima, origin, s.medial_axis);
    s.times.medial_axis_ms = clock.lap();

    // Thin skeleton with the shape's topology. (Crop-sized rasters are let
    // go as soon as they are done with, which keeps the peak memory down.)
    Mask skel = thin_skeleton(crop, ima, d2, s.holes);
    ima = Mask();
    s.times.thinning_ms = clock.lap();

    // 4-5. Graph and pruning.
    {
        GraphWorkspace graph_workspace;
        prune_branches(skel, d2, o.s, &graph_workspace);
        if (o.square_end_s > 0) prune_square_ends(skel, d2, o.square_end_s, &graph_workspace);
        store_skeleton(s, graph_workspace);
        count_topology(s, graph_workspace);
    }
    s.skeleton_vanished = s.chains.empty();
    s.reconstruction_error = reconstruction_error(crop, chain_order(s), d2);
    skel = Mask();
    s.times.pruning_ms = clock.lap();

    // 6. Vectorization.
    RadiusField radius{d2, origin, w};
    s.curves = vectorize_chains(s.chains, radius, o.vector_T > 0 ? o.vector_T : o.T);
    s.times.vectorization_ms = clock.lap();

    // 8. Boundary-skeleton mapping.
    if (o.mapping) build_mapping(s, BoundaryParameters(std::move(q_entries), std::move(curve_of)));
    s.times.mapping_ms = clock.lap();
    return s;
}

}  // namespace satinflow
