// The skeleton stage against independent truths: brute-force distances,
// topology (components and holes kept), the authors' reference result on B,
// stability under rotation and noise.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "contour/trace.hpp"
#include "raster/components.hpp"
#include "raster/foreground.hpp"
#include "raster/image_io.hpp"
#include "satinflow/pipeline.hpp"
#include "skeleton/axis_topology.hpp"
#include "skeleton/feature_transform.hpp"
#include "skeleton/medial_axis.hpp"
#include "skeleton/skeleton_graph.hpp"
#include "skeleton/thinning.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

Mask load_mask(const std::filesystem::path& p) {
    Image img = load_image(p.string(), {});
    return threshold_weight(foreground_weight(img, {}));
}

// Exact squared distance to the nearest background pixel, by a per-row scan:
// for every row, the nearest background pixel of that row to the left and
// right of x is known, so the minimum over rows is exact.
std::vector<int64_t> distance2_by_rows(const Mask& m) {
    const int w = m.width, h = m.height;
    std::vector<int> left(size_t(w) * h), right(size_t(w) * h);
    for (int y = 0; y < h; ++y) {
        int last = -1;
        for (int x = 0; x < w; ++x) {
            if (!m.at(x, y)) last = x;
            left[size_t(y) * w + x] = last;
        }
        last = -1;
        for (int x = w - 1; x >= 0; --x) {
            if (!m.at(x, y)) last = x;
            right[size_t(y) * w + x] = last;
        }
    }
    std::vector<int64_t> out(size_t(w) * h, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int64_t best = -1;
            for (int yy = 0; yy < h; ++yy) {
                int64_t dy2 = int64_t(yy - y) * (yy - y);
                if (best >= 0 && dy2 >= best) {
                    if (yy > y) break;
                    continue;
                }
                for (int c : {left[size_t(yy) * w + x], right[size_t(yy) * w + x]}) {
                    if (c < 0) continue;
                    int64_t d = dy2 + int64_t(c - x) * (c - x);
                    if (best < 0 || d < best) best = d;
                }
            }
            out[size_t(y) * w + x] = best;
        }
    return out;
}

void expect_feature_transform_exact(const Mask& m, const std::string& what) {
    std::vector<int32_t> d2;
    auto ft = feature_transform(m, &d2);
    auto truth = distance2_by_rows(m);
    size_t bad = 0, bad_d2 = 0;
    for (size_t i = 0; i < ft.size(); ++i) {
        ASSERT_GE(ft[i], 0);
        ASSERT_EQ(m.data[ft[i]], 0) << what << ": feature point is not background";
        if (feature_distance2(m.width, int32_t(i), ft[i]) != truth[i]) ++bad;
        if (d2[i] != truth[i]) ++bad_d2;
    }
    EXPECT_EQ(bad, 0u) << what;
    EXPECT_EQ(bad_d2, 0u) << what;
    // The squared distances the pipeline finds from the feature points.
    const SquaredDistances from_features(ft, m.width);
    size_t bad_found = 0;
    for (size_t i = 0; i < ft.size(); ++i) {
        const int x = int(i % size_t(m.width)), y = int(i / size_t(m.width));
        bad_found += from_features[i] != truth[i];
        bad_found += from_features.at(i, x, y) != truth[i];
    }
    EXPECT_EQ(bad_found, 0u) << what;
}

PipelineOptions default_options() {
    PipelineOptions o;
    o.threads = 1;
    return o;
}

SkeletonResult skeleton_of(const Mask& m, const PipelineOptions& o = default_options()) {
    return skeletonize_image(padded_image(m), o);
}

// Every shape keeps its topology: one skeleton component, cycles = holes.
void expect_topology(const SkeletonResult& r, const std::string& what) {
    ASSERT_FALSE(r.shapes.empty()) << what;
    for (auto& s : r.shapes) {
        EXPECT_EQ(s.components, 1) << what << " shape " << s.index;
        EXPECT_EQ(s.cycles, s.holes) << what << " shape " << s.index;
        EXPECT_EQ(s.holes, count_holes4(s.mask)) << what << " shape " << s.index;
        // The graph's counts against a pixel labelling of the skeleton.
        Mask skel(s.mask.width, s.mask.height);
        for (auto& p : s.skeleton_pixels) skel.data[s.local_index(p)] = 1;
        EXPECT_EQ(s.components, count_components8(skel)) << what << " shape " << s.index;
        EXPECT_EQ(s.cycles, count_holes4(skel)) << what << " shape " << s.index;
    }
}

}  // namespace

TEST(Foreground, DirectMaskEqualsThresholdedWeights) {
    auto check = [](const Image& img, const ForegroundOptions& fo, const std::string& what) {
        EXPECT_EQ(foreground_mask(img, fo).data, threshold_weight(foreground_weight(img, fo)).data) << what;
    };
    for (auto& f : shared_images()) {
        Image img = load_image(f.string(), {});
        check(img, {}, f.filename().string());
        check(img, {true, -1.0}, f.filename().string() + " inverted");
        check(img, {false, 0.4}, f.filename().string() + " threshold");
    }
    // Random colour images with a flat border and soft values.
    std::mt19937 rng(5);
    for (int k = 0; k < 50; ++k) {
        Image img;
        img.width = 17;
        img.height = 13;
        img.channels = 1 + k % 4;
        img.samples.resize(size_t(17) * 13 * img.channels);
        for (auto& v : img.samples) v = uint16_t(rng() % 65536);
        check(img, {}, "random " + std::to_string(k));
        check(img, {true, -1.0}, "random inverted " + std::to_string(k));
    }
}

TEST(FeatureTransform, EqualsBruteForceOnRandomMasks) {
    for (unsigned seed = 0; seed < 3000; ++seed) {
        int w = 1 + seed % 23, h = 1 + (seed / 23) % 19;
        Mask m = random_mask(w, h, 0.4 + 0.5 * ((seed * 7919) % 100) / 100.0, seed);
        m.at(int(seed % w), int(seed % h)) = 0;  // at least one background pixel
        auto ft = feature_transform(m);
        for (int i = 0; i < w * h; ++i) {
            int64_t best = -1;
            for (int j = 0; j < w * h; ++j) {
                if (m.data[j]) continue;
                int64_t d = feature_distance2(w, i, j);
                if (best < 0 || d < best) best = d;
            }
            ASSERT_EQ(feature_distance2(w, i, ft[i]), best) << "seed " << seed << " pixel " << i;
            ASSERT_EQ(m.data[ft[i]], 0);
        }
    }
}

// The squared distances found from the feature points are the raster's,
// also where the mask has no background at all (feature -1, distance 0), in
// a one-column raster and in row 0.
TEST(FeatureTransform, SquaredDistancesFromFeaturesEqualTheRaster) {
    for (unsigned seed = 0; seed < 600; ++seed) {
        const int w = 1 + seed % 29, h = 1 + (seed / 29) % 17;
        Mask m = random_mask(w, h, seed % 7 == 0 ? 1.0 : 0.5 + 0.4 * ((seed * 31) % 100) / 100.0, seed);
        std::vector<int32_t> d2;
        const std::vector<int32_t> ft = feature_transform(m, &d2);
        const SquaredDistances raster(d2), found(ft, w);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                ASSERT_EQ(found[i], d2[i]) << "seed " << seed << " pixel " << x << "," << y;
                ASSERT_EQ(found.at(i, x, y), d2[i]) << "seed " << seed << " pixel " << x << "," << y;
                ASSERT_EQ(raster.at(i, x, y), d2[i]);
            }
    }
}

// The integer medial axis straight from its definition (medial_axis.hpp):
// every pair of 4-neighbours, nothing skipped.
Mask medial_axis_by_pairs(const Mask& m, const std::vector<int32_t>& ft, const std::vector<int32_t>& curve_of) {
    const int w = m.width, h = m.height;
    Mask out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (const auto& [ox, oy] : {std::pair{1, 0}, std::pair{0, 1}}) {
                const int qx = x + ox, qy = y + oy;
                if (qx >= w || qy >= h) continue;
                const int a = y * w + x, b = qy * w + qx;
                if (!m.data[a] && !m.data[b]) continue;
                const int32_t fa = ft[a], fb = ft[b];
                if (fa < 0 || fb < 0 || fa == fb || curve_of[fa] == curve_of[fb]) continue;
                const int64_t ax = fa % w, ay = fa / w, bx = fb % w, by = fb / w;
                const int64_t dx = ax - bx, dy = ay - by;
                if (dx * dx + dy * dy <= 1) continue;
                const int64_t c = dx * (ax + bx - x - qx) + dy * (ay + by - y - qy);
                if (c >= 0 && m.data[a]) out.data[a] = 1;
                if (c <= 0 && m.data[b]) out.data[b] = 1;
            }
    return out;
}

TEST(MedialAxis, EqualsThePairwiseDefinitionOnRandomMasks) {
    std::mt19937 rng(23);
    for (unsigned seed = 0; seed < 400; ++seed) {
        const int w = 1 + int(rng() % 40), h = 1 + int(rng() % 30);
        Mask m = random_mask(w, h, 0.5 + 0.45 * double(rng() % 100) / 100.0, seed);
        if (seed % 7 == 0)
            for (auto& v : m.data) v = 1;  // no background: no feature points
        if (seed % 3 == 1) {
            // Rows whose shape lies between margins of their own (some rows
            // empty): the rows' extents differ from one row to the next.
            for (int y = 0; y < h; ++y) {
                const int a = int(rng() % unsigned(w)), b = int(rng() % unsigned(w));
                const bool empty = rng() % 5 == 0;
                for (int x = 0; x < w; ++x)
                    if (empty || x < std::min(a, b) || x > std::max(a, b)) m.at(x, y) = 0;
            }
        }
        const auto ft = feature_transform(m);
        // A few curves over the background pixels, some without one.
        std::vector<int32_t> curve_of(m.data.size(), -1);
        const int curves = 1 + int(rng() % 5);
        for (size_t i = 0; i < curve_of.size(); ++i)
            if (!m.data[i] && rng() % 8) curve_of[i] = int32_t(rng() % unsigned(curves));
        const Mask fast = integer_medial_axis(m, ft, curve_of);
        ASSERT_EQ(fast.data, medial_axis_by_pairs(m, ft, curve_of).data) << "seed " << seed;
    }
}

TEST(FeatureTransform, NoBackgroundGivesMinusOne) {
    Mask m(4, 3);
    for (auto& v : m.data) v = 1;
    for (auto f : feature_transform(m)) EXPECT_EQ(f, -1);
}

TEST(FeatureTransform, EqualsBruteForceOnSharedImages) {
    auto files = shared_images();
    ASSERT_FALSE(files.empty()) << "no images under " << shared_data();
    for (auto& f : files) expect_feature_transform_exact(load_mask(f), f.filename().string());
}

TEST(Thinning, SimpleTableKnownCases) {
    EXPECT_FALSE(is_simple(0x00));  // isolated
    EXPECT_FALSE(is_simple(0xff));  // interior
    EXPECT_TRUE(is_simple(0x01));   // end of a line
    EXPECT_FALSE(is_simple(0x11));  // E and W: middle of a line
    EXPECT_TRUE(is_simple(0x03));   // E and NE, adjacent
    EXPECT_TRUE(is_simple(0x05));   // E and N, adjacent through the corner
    EXPECT_FALSE(is_simple(0x0a));  // NE and NW: two components
    EXPECT_TRUE(is_simple(0xfb));   // all but N: removal makes a notch
}

TEST(Thinning, SimpleTableMatchesDefinitionByRelabelling) {
    // Independent check: removing a simple pixel keeps the number of
    // components and holes of its 3x3 neighbourhood (padded) unchanged, and a
    // non-simple one changes them, for all 256 neighbourhoods.
    for (int code = 0; code < 256; ++code) {
        const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dy[8] = {0, -1, -1, -1, 0, 1, 1, 1};
        Mask m(7, 7);
        m.at(3, 3) = 1;
        for (int k = 0; k < 8; ++k)
            if (code & (1 << k)) m.at(3 + dx[k], 3 + dy[k]) = 1;
        int c0 = count_components8(m), h0 = count_holes4(m);
        m.at(3, 3) = 0;
        int c1 = count_components8(m), h1 = count_holes4(m);
        bool keeps = c0 == c1 && h0 == h1 && code != 0;
        EXPECT_EQ(is_simple(uint8_t(code)), keeps) << "code " << code;
    }
}

TEST(Thinning, AxisHolesWithoutBackgroundAreFilledAndFragmentsDropped) {
    // A square shape with a square hole; its axis: a ring around the hole,
    // a small closed loop hanging on the ring's corner (nothing but shape
    // inside it) and a loose fragment: a ring of eight pixels around one
    // (dropped, its inside must not be filled).
    Mask shape(40, 40), axis(40, 40);
    for (int y = 2; y <= 37; ++y)
        for (int x = 2; x <= 37; ++x) shape.at(x, y) = !(x >= 17 && x <= 22 && y >= 17 && y <= 22);
    auto outline = [&](int x0, int y0, int x1, int y1) {
        for (int x = x0; x <= x1; ++x) axis.at(x, y0) = axis.at(x, y1) = 1;
        for (int y = y0; y <= y1; ++y) axis.at(x0, y) = axis.at(x1, y) = 1;
    };
    outline(10, 10, 29, 29);
    outline(29, 29, 33, 33);
    outline(4, 4, 6, 6);
    Mask before = axis;
    ASSERT_TRUE(fill_axis_holes(shape, 1, axis));
    for (int y = 4; y <= 6; ++y)
        for (int x = 4; x <= 6; ++x) EXPECT_EQ(axis.at(x, y), 0) << x << "," << y;
    for (int y = 30; y <= 32; ++y)
        for (int x = 30; x <= 32; ++x) EXPECT_EQ(axis.at(x, y), 1) << x << "," << y;
    // Nothing else changed: the ring's inside (which holds the hole) stays open.
    int changed = 0;
    for (size_t i = 0; i < axis.data.size(); ++i) changed += axis.data[i] != before.data[i];
    EXPECT_EQ(changed, 8 + 9);
    // With a hole count that does not match, the shortcut is refused.
    Mask again = before;
    EXPECT_FALSE(fill_axis_holes(shape, 2, again));
}

TEST(Thinning, WholeMaskAndListOfItsPixelsGiveTheSame) {
    // thin_to_one_pixel(m) looks at every set pixel (with cached codes when
    // no pixel is on the edge); given the same pixels as a list (shuffled,
    // some twice) it takes the path of a few changed places. Both remove
    // the same pixels; the result is one pixel wide.
    std::mt19937 rng(41);
    for (unsigned seed = 0; seed < 300; ++seed) {
        const int w = 3 + int(rng() % 60), h = 3 + int(rng() % 40);
        Mask m = random_mask(w, h, 0.35 + 0.6 * double(rng() % 100) / 100.0, seed);
        if (seed % 2 == 0) {
            // A frame of background (the cached case).
            for (int x = 0; x < w; ++x) m.at(x, 0) = m.at(x, h - 1) = 0;
            for (int y = 0; y < h; ++y) m.at(0, y) = m.at(w - 1, y) = 0;
        }
        std::vector<int32_t> pixels;
        for (int32_t i = 0; i < int32_t(m.data.size()); ++i)
            if (m.data[size_t(i)]) pixels.push_back(i);
        for (size_t k = 0; k < pixels.size() / 5; ++k) pixels.push_back(pixels[k]);
        std::shuffle(pixels.begin(), pixels.end(), rng);
        Mask whole = m, listed = m;
        thin_to_one_pixel(whole);
        thin_to_one_pixel(listed, pixels);
        ASSERT_EQ(whole.data, listed.data) << "seed " << seed;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (!whole.at(x, y)) continue;
                const uint8_t c = neighbourhood(whole, x, y);
                const bool border = !(c & 1) || !(c & 4) || !(c & 16) || !(c & 64);  // E, N, W or S background
                EXPECT_FALSE(border && is_simple(c) && neighbour_count(c) >= 2) << "seed " << seed;
            }
    }
}

TEST(Thinning, ShortcutKeepsTopologyLikeFullThinning) {
    // On every shared image: the medial-axis shortcut, when it applies, gives
    // the same components and cycles as thinning the whole shape.
    int taken = 0, total = 0;
    for (auto& f : shared_images()) {
        Mask m = load_mask(f);
        for (auto& crop : split_shapes(m, 2)) {
            auto r = skeletonize_shape(crop.mask, crop.origin, {}, 0);
            Mask axis(r.mask.width, r.mask.height);
            for (auto& p : r.medial_axis) axis.data[r.local_index(p)] = 1;
            std::vector<int32_t> d2;
            feature_transform(r.mask, &d2);
            Mask filled = axis;
            const bool shortcut = fill_axis_holes(r.mask, r.holes, filled);
            ++total;
            taken += shortcut;
            Mask full = thin_skeleton(r.mask, axis, d2, -1);
            Mask fast = thin_skeleton(r.mask, axis, d2, r.holes);
            EXPECT_EQ(count_components8(full), 1) << f.filename();
            EXPECT_EQ(count_components8(fast), 1) << f.filename();
            EXPECT_EQ(count_holes4(full), r.holes) << f.filename();
            EXPECT_EQ(count_holes4(fast), r.holes) << f.filename();
            // Both are thin: no pixel is simple and has two or more neighbours.
            for (const Mask* k : {&full, &fast})
                for (int y = 0; y < k->height; ++y)
                    for (int x = 0; x < k->width; ++x) {
                        if (!k->at(x, y)) continue;
                        uint8_t c = neighbourhood(*k, x, y);
                        EXPECT_FALSE(is_simple(c) && __builtin_popcount(c) >= 2) << f.filename();
                    }
        }
    }
    std::printf("medial-axis shortcut taken for %d of %d shapes\n", taken, total);
    EXPECT_GT(taken, 0);
}

TEST(SkeletonGraph, CountsOnHandDrawnShapes) {
    // A plus sign: one junction, four ends.
    Mask plus(11, 11);
    for (int i = 1; i < 10; ++i) plus.at(5, i) = plus.at(i, 5) = 1;
    auto g = build_skeleton_graph(plus);
    int ends = 0, branches = 0;
    for (auto& n : g.nodes) (n.kind == NodeKind::end ? ends : branches)++;
    EXPECT_EQ(ends, 4);
    EXPECT_EQ(branches, 1);
    EXPECT_EQ(g.chains.size(), 4u);
    // A square ring: one pure loop.
    Mask ring(8, 8);
    for (int i = 1; i < 7; ++i) ring.at(i, 1) = ring.at(i, 6) = ring.at(1, i) = ring.at(6, i) = 1;
    thin_to_one_pixel(ring);
    g = build_skeleton_graph(ring);
    EXPECT_TRUE(g.nodes.empty());
    ASSERT_EQ(g.chains.size(), 1u);
    EXPECT_TRUE(g.chains[0].loop());
    // Every skeleton pixel lies on some chain or node.
    size_t covered = 0;
    for (auto& c : g.chains) covered += c.pixels.size();
    EXPECT_EQ(covered, ring.count());
}

// Node for node and chain for chain, the same graph.
void expect_same_graph(const SkeletonGraph& got, const SkeletonGraph& want, int round) {
    ASSERT_EQ(got.nodes.size(), want.nodes.size()) << "round " << round;
    ASSERT_EQ(got.chains.size(), want.chains.size()) << "round " << round;
    for (size_t k = 0; k < want.nodes.size(); ++k) {
        EXPECT_EQ(got.nodes[k].kind, want.nodes[k].kind);
        EXPECT_EQ(got.nodes[k].pixels, want.nodes[k].pixels);
        EXPECT_EQ(got.nodes[k].chains, want.nodes[k].chains);
    }
    for (size_t k = 0; k < want.chains.size(); ++k) {
        EXPECT_EQ(got.chains[k].pixels, want.chains[k].pixels);
        EXPECT_EQ(got.chains[k].from, want.chains[k].from);
        EXPECT_EQ(got.chains[k].to, want.chains[k].to);
    }
    EXPECT_GT(want.nodes.size() + want.chains.size(), 0u) << "round " << round;
}

// The pruned skeleton of the authors' B, in its crop.
Mask skeleton_of_b() {
    auto r = skeletonize_file((shared_data() / "asolis" / "B.png").string(), default_options());
    if (r.shapes.size() != 1) return Mask();
    const auto& s = r.shapes[0];
    Mask skel(s.mask.width, s.mask.height);
    for (auto p : s.skeleton_pixels) skel.at(p.x - s.origin.x, p.y - s.origin.y) = 1;
    return skel;
}

TEST(SkeletonGraph, RebuiltFromTheLastPixelsAfterRemovalsIsTheSame) {
    // The skeleton of B, then pixels removed at random (every tenth, then a
    // third of the rest, ...): a graph built from the workspace's last
    // pixels equals one built from the whole raster, node for node and
    // chain for chain.
    Mask skel = skeleton_of_b();
    ASSERT_GT(skel.count(), 0u);
    GraphWorkspace ws;
    build_skeleton_graph(skel, &ws);
    std::mt19937 rng(5);
    for (int round = 0; round < 6; ++round) {
        for (auto& v : skel.data)
            if (v && rng() % 10 < size_t(1 + round)) v = 0;
        const SkeletonGraph fresh = build_skeleton_graph(skel);
        const SkeletonGraph reused = build_skeleton_graph(skel, &ws, true);
        expect_same_graph(reused, fresh, round);
    }
}

TEST(SkeletonGraph, RebuiltFromTheRemovedPixelsAloneIsTheSame) {
    // As above, but the rebuild is told which pixels went (some by their
    // slot in the last build, some by raster index, with pixels that are
    // still set among them) instead of looking at every slot; and the graph
    // is compared in its flat form too, chain by chain with its slots.
    Mask skel = skeleton_of_b();
    ASSERT_GT(skel.count(), 0u);
    GraphWorkspace ws;
    build_flat_graph(skel, ws);
    std::mt19937 rng(7);
    for (int round = 0; round < 6; ++round) {
        RemovedPixels removed;
        for (size_t i = 0; i < skel.data.size(); ++i) {
            if (!skel.data[i]) continue;
            const bool goes = rng() % 10 < size_t(1 + round);
            if (goes) skel.data[i] = 0;
            if (!goes && rng() % 8 != 0) continue;  // a few still set ones are named too
            if (rng() % 2) {
                removed.indices.push_back(int32_t(i));
            } else {
                const auto at = std::lower_bound(ws.pixels.begin(), ws.pixels.end(), int32_t(i));
                ASSERT_TRUE(at != ws.pixels.end() && *at == int32_t(i));
                removed.slots.push_back(int(at - ws.pixels.begin()));
            }
        }
        const SkeletonGraph fresh = build_skeleton_graph(skel);
        build_flat_graph(skel, ws, true, &removed);
        expect_same_graph(expand(ws.graph), fresh, round);
        for (size_t k = 0; k < ws.graph.chains.size(); ++k) {
            // Each chain pixel's slot is that pixel's in the workspace.
            const auto& c = ws.graph.chains[k];
            for (int j = 0; j < c.pixel_count; ++j) {
                const int slot = ws.graph.chain_slots[size_t(c.first_pixel + j)];
                const Pixel p = ws.graph.chain_pixels[size_t(c.first_pixel + j)];
                EXPECT_EQ(ws.pixels[size_t(slot)], p.y * skel.width + p.x);
            }
        }
    }
}

TEST(Skeleton, AuthorsB) {
    auto path = shared_data() / "asolis" / "B.png";
    auto r = skeletonize_file(path.string(), default_options());
    ASSERT_EQ(r.shapes.size(), 1u);
    auto& s = r.shapes[0];
    EXPECT_EQ(s.holes, 2);
    EXPECT_EQ(s.components, 1);
    EXPECT_EQ(s.cycles, 2);
    std::printf("B: %zu skeleton pixels, %d end points, %d branch points, RE %.3f%%\n",
                s.skeleton_pixels.size(), s.end_points, s.branch_points, 100 * s.reconstruction_error);
    // The authors: 2 end points, 4 branch points, RE 0.68 %.
    EXPECT_LE(std::abs(s.end_points - 2), 2);
    EXPECT_LE(std::abs(s.branch_points - 4), 2);
    EXPECT_LT(s.reconstruction_error, 0.01);
    EXPECT_FALSE(s.curves.empty());
    // Their points, measured on their skeleton image as (row, col): each has
    // one of ours of the same kind close by.
    auto near = [&](NodeKind kind, double row, double col, double tolerance) {
        for (auto& n : s.nodes)
            if (n.kind == kind && !n.chains.empty() && distance(n.position, Vec2{col, row}) <= tolerance)
                return true;
        return false;
    };
    for (auto [row, col] : {std::pair{126, 187}, {256, 189}, {257, 316}, {397, 187}})
        EXPECT_TRUE(near(NodeKind::branch, row, col, 4.0)) << "branch point " << row << "," << col;
    for (auto [row, col] : {std::pair{103, 118}, {419, 119}})
        EXPECT_TRUE(near(NodeKind::end, row, col, 8.0)) << "end point " << row << "," << col;
}

TEST(Skeleton, TopologyOnSharedImages) {
    for (auto& f : shared_images()) {
        auto r = skeletonize_file(f.string(), default_options());
        expect_topology(r, f.filename().string());
    }
}

TEST(Skeleton, TopologyOnSyntheticShapes) {
    expect_topology(skeleton_of(disk_mask(64, 31.5, 31.5, 25)), "disk");
    expect_topology(skeleton_of(ring_mask(80, 40, 40, 15, 35)), "ring");
    expect_topology(skeleton_of(rect_mask(90, 50, 5, 5, 84, 44)), "rectangle");
    expect_topology(skeleton_of(rect_mask(30, 30, 0, 0, 29, 29)), "square touching the border");
    // Two rings and a disk inside one of them: three shapes.
    Mask m = ring_mask(120, 40, 40, 20, 35);
    Mask m2 = ring_mask(120, 90, 90, 10, 25);
    Mask d = disk_mask(120, 40, 40, 10);
    for (size_t i = 0; i < m.data.size(); ++i) m.data[i] |= m2.data[i] | d.data[i];
    auto r = skeleton_of(m);
    EXPECT_EQ(r.shapes.size(), 3u);
    expect_topology(r, "nested");
}

TEST(Skeleton, ShapesTouchingTheImageBorder) {
    // A bar along the left and top edges of a black image, unpadded.
    Image img;
    img.width = 40;
    img.height = 30;
    img.channels = 1;
    img.samples.assign(size_t(40) * 30, 0);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x)
            if (x < 8 || (y < 6 && x < 30)) img.samples[size_t(y) * 40 + x] = 65535;
    auto r = skeletonize_image(img, default_options());
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_LT(r.shapes[0].origin.x, 0);
    EXPECT_LT(r.shapes[0].origin.y, 0);
    EXPECT_EQ(r.shapes[0].components, 1);
    EXPECT_EQ(r.shapes[0].cycles, 0);
    // The two bar ends, and maybe the spur into the outer corner (square
    // ends are pruned in segmentation, not here).
    EXPECT_GE(r.shapes[0].end_points, 2);
    EXPECT_LE(r.shapes[0].end_points, 3);
    for (auto& p : r.shapes[0].skeleton_pixels) {
        EXPECT_GE(p.x, 0);
        EXPECT_GE(p.y, 0);
    }
}

TEST(Skeleton, TopologyOnLetters) {
    for (const char* file : {"LiberationSans-Regular.ttf", "LiberationSerif-Regular.ttf", "LiberationSerif-Bold.ttf"}) {
        std::string font = liberation_font(file);
        ASSERT_FALSE(font.empty()) << file << " missing: install fonts-liberation";
        for (int size : {40, 120}) {
            for (double angle : {0.0, 30.0}) {
                for (char32_t ch : U"ABeg8%&Q") {
                    if (!ch) continue;
                    Mask m = render_glyph(font, ch, size, angle);
                    auto r = skeleton_of(m);
                    expect_topology(r, std::string(file) + " " + char(ch) + " " + std::to_string(size));
                }
            }
        }
    }
}

TEST(Skeleton, RotationBy90KeepsCounts) {
    Mask b = load_mask(shared_data() / "asolis" / "B.png");
    auto r0 = skeleton_of(b);
    Mask rot = b;
    for (int k = 0; k < 4; ++k) {
        rot = rotate90(rot);
        auto r = skeleton_of(rot);
        ASSERT_EQ(r.shapes.size(), 1u);
        EXPECT_EQ(r.shapes[0].end_points, r0.shapes[0].end_points) << "rotation " << 90 * (k + 1);
        EXPECT_EQ(r.shapes[0].branch_points, r0.shapes[0].branch_points) << "rotation " << 90 * (k + 1);
        EXPECT_EQ(r.shapes[0].cycles, 2);
    }
}

TEST(Skeleton, StableUnderRotationAndNoise) {
    for (const char* name : {"asolis/B.png", "mpeg7/horse-1.png", "mpeg7/bird-1.png"}) {
        Mask m = load_mask(shared_data() / name);
        auto r0 = skeleton_of(m);
        int e0 = 0;
        for (auto& s : r0.shapes) e0 = std::max(e0, s.end_points);
        for (double a : {15.0, 30.0, 45.0}) {
            auto r = skeleton_of(rotate_mask(m, a));
            int e = 0;
            for (auto& s : r.shapes) e = std::max(e, s.end_points);
            std::printf("%s rotated %g: end points %d (unrotated %d)\n", name, a, e, e0);
            EXPECT_LE(e, 2 * e0 + 2) << name << " " << a;
            EXPECT_GE(2 * e + 2, e0) << name << " " << a;
        }
        auto rn = skeleton_of(boundary_noise(m, 0.5, 7));
        int en = 0;
        for (auto& s : rn.shapes) en = std::max(en, s.end_points);
        std::printf("%s with boundary noise: end points %d (clean %d)\n", name, en, e0);
        EXPECT_LE(en, 3 * e0 + 4) << name << " noise";
    }
}

TEST(Skeleton, Deterministic) {
    auto path = (shared_data() / "mpeg7" / "deer-1.png").string();
    PipelineOptions o1 = default_options(), o2 = default_options();
    o2.threads = 4;
    auto a = skeletonize_file(path, o1), b = skeletonize_file(path, o2);
    ASSERT_EQ(a.shapes.size(), b.shapes.size());
    for (size_t i = 0; i < a.shapes.size(); ++i) {
        EXPECT_EQ(a.shapes[i].skeleton_pixels, b.shapes[i].skeleton_pixels);
        ASSERT_EQ(a.shapes[i].curves.size(), b.shapes[i].curves.size());
        for (size_t k = 0; k < a.shapes[i].curves.size(); ++k)
            EXPECT_EQ(a.shapes[i].curves[k].bezier.p, b.shapes[i].curves[k].bezier.p);
    }
}

TEST(Skeleton, TinyShapesAreKept) {
    // One pixel, a 2x2 block and a small disk: each is a shape whose skeleton
    // is reported, never dropped.
    Mask one(5, 5);
    one.at(2, 2) = 1;
    auto r = skeleton_of(one);
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_TRUE(r.shapes[0].skeleton_vanished);
    EXPECT_EQ(r.shapes[0].skeleton_pixels.size(), 1u);
    EXPECT_EQ(r.shapes[0].components, 1);
    auto r2 = skeleton_of(disk_mask(9, 4, 4, 2.5));
    ASSERT_EQ(r2.shapes.size(), 1u);
    EXPECT_GE(r2.shapes[0].skeleton_pixels.size(), 1u);
    EXPECT_EQ(r2.shapes[0].components, 1);
}
