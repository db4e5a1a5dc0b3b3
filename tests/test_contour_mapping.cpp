// Contours, boundary curves, pruning, vectorization, the boundary-skeleton
// mapping and point queries, each against a property or a brute force.
#include <gtest/gtest.h>

#include <optional>

#include "contour/fit.hpp"
#include "contour/trace.hpp"
#include "geometry/bezier_nearest.hpp"
#include "raster/components.hpp"
#include "raster/foreground.hpp"
#include "raster/image_io.hpp"
#include "satinflow/pipeline.hpp"
#include "satinflow/query.hpp"
#include "skeleton/feature_transform.hpp"
#include "skeleton/mapping.hpp"
#include "skeleton/pruning.hpp"
#include "skeleton/reconstruction.hpp"
#include "skeleton/skeleton_graph.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

const ShapeSkeleton& largest(const SkeletonResult& r) {
    size_t best = 0;
    for (size_t i = 1; i < r.shapes.size(); ++i)
        if (r.shapes[i].area > r.shapes[best].area) best = i;
    return r.shapes[best];
}

SkeletonResult skeleton_file(const std::string& rel, double T = 2.0, bool linear = false) {
    PipelineOptions o;
    o.threads = 1;
    o.skeleton.T = T;
    o.skeleton.linear = linear;
    return skeletonize_file((shared_data() / rel).string(), o);
}

std::vector<ShapeCrop> crops_of(const std::string& rel) {
    Image img = load_image((shared_data() / rel).string(), {});
    return split_shapes(threshold_weight(foreground_weight(img, {})), 2);
}

}  // namespace

TEST(Contour, TracedPixelsAreTheBackgroundNextToTheShape) {
    for (const char* rel : {"asolis/B.png", "mpeg7/horse-1.png", "mpeg7/key-1.png"}) {
        for (auto& crop : crops_of(rel)) {
            const Mask& m = crop.mask;
            auto contours = trace_contours(m);
            ASSERT_EQ(int(contours.size()) - 1, count_holes4(m)) << rel;
            Mask seen(m.width, m.height);
            for (auto& c : contours) {
                ASSERT_FALSE(c.pixels.empty());
                for (size_t i = 0; i < c.pixels.size(); ++i) {
                    Pixel p = c.pixels[i], q = c.pixels[(i + 1) % c.pixels.size()];
                    EXPECT_EQ(m.get(p.x, p.y), 0) << rel;
                    EXPECT_EQ(std::abs(p.x - q.x) + std::abs(p.y - q.y), 1) << rel << ": not 4-connected";
                    seen.at(p.x, p.y) = 1;
                }
            }
            // Every background pixel that touches the shape, even at a corner, is traced.
            for (int y = 0; y < m.height; ++y)
                for (int x = 0; x < m.width; ++x) {
                    if (m.at(x, y)) continue;
                    bool touches = false;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) touches = touches || m.get(x + dx, y + dy);
                    EXPECT_EQ(bool(seen.at(x, y)), touches) << rel << " at " << x << "," << y;
                }
        }
    }
}

TEST(Contour, EveryPixelWithinTOfItsCurve) {
    for (double T : {1.0, 2.0, 5.0}) {
        for (bool linear : {false, true}) {
            auto r = skeleton_file("mpeg7/butterfly-1.png", T, linear);
            for (auto& s : r.shapes) {
                for (size_t k = 0; k < s.boundary_curves.size(); ++k) EXPECT_EQ(s.boundary_curves[k].id, int(k));
                for (auto& c : s.contours) {
                    for (auto& bp : c.pixels) {
                        ASSERT_GE(bp.curve, 0);
                        const Bezier& b = s.boundary_curves[bp.curve].bezier;
                        auto np = nearest_point(b, bp.pos.vec());
                        // Pieces of up to 4 pixels are never split, so allow
                        // one pixel for them.
                        EXPECT_LE(std::sqrt(np.distance2), std::max(T, 1.5) + 1e-9) << "T " << T;
                        EXPECT_GE(bp.t, 0.0);
                        EXPECT_LE(bp.t, 1.0);
                        EXPECT_NEAR(distance(b.eval(bp.t), bp.pos.vec()), std::sqrt(np.distance2), 1e-6);
                    }
                }
                if (linear)
                    for (auto& bc : s.boundary_curves) {
                        Vec2 d = bc.bezier.p[3] - bc.bezier.p[0];
                        EXPECT_NEAR(cross(d, bc.bezier.p[1] - bc.bezier.p[0]), 0.0, 1e-6);
                        EXPECT_NEAR(cross(d, bc.bezier.p[2] - bc.bezier.p[0]), 0.0, 1e-6);
                    }
            }
        }
    }
}

TEST(Contour, LargerThresholdGivesFewerCurves) {
    auto fine = skeleton_file("mpeg7/deer-1.png", 1.0), coarse = skeleton_file("mpeg7/deer-1.png", 6.0);
    EXPECT_GT(largest(fine).boundary_curves.size(), largest(coarse).boundary_curves.size());
}

TEST(Pruning, IsIdempotentAndOnlyRemovesPixels) {
    auto r = skeleton_file("mpeg7/horse-1.png");
    const auto& s = largest(r);
    Mask skel(s.mask.width, s.mask.height);
    for (auto& p : s.skeleton_pixels) skel.data[s.local_index(p)] = 1;
    std::vector<int32_t> d2;
    feature_transform(s.mask, &d2);
    Mask again = skel;
    auto st = prune_branches(again, d2, 1.2);
    EXPECT_EQ(st.branches_removed, 0);
    EXPECT_EQ(again.data, skel.data);
    // Every pruned-skeleton pixel is in the shape.
    for (auto& p : s.skeleton_pixels) EXPECT_EQ(s.mask.data[s.local_index(p)], 1);
    // A stronger scale removes more (or equal) branches, never disconnects.
    PipelineOptions o;
    o.threads = 1;
    o.skeleton.s = 3.0;
    auto strong = skeletonize_file((shared_data() / "mpeg7/horse-1.png").string(), o);
    EXPECT_LE(largest(strong).end_points, s.end_points);
    EXPECT_EQ(largest(strong).components, 1);
}

TEST(Vectorization, CurvesFollowTheirChains) {
    for (const char* rel : {"asolis/B.png", "mpeg7/camel-1.png", "mpeg7/octopus-1.png"}) {
        auto r = skeleton_file(rel);
        for (auto& s : r.shapes) {
            std::vector<int> covered(s.chains.size(), 0);
            for (auto& c : s.curves) {
                const auto& chain = s.chains[c.chain];
                ASSERT_EQ(c.t.size(), c.radius.size());
                covered[c.chain] += int(c.t.size()) - 1;
                for (size_t i = 0; i < c.t.size(); ++i) {
                    Pixel p = chain.pixels[(c.first + i) % chain.pixels.size()];
                    double d = distance(c.bezier.eval(c.t[i]), p.vec());
                    // Eq. 3.6 as implemented: within min(T, radius) <= T = 2;
                    // pieces too short to split stay within the same bound.
                    EXPECT_LE(d, 2.0 + 1e-9) << rel;
                    EXPECT_GE(c.radius[i], 1.0);
                }
            }
            // Curves cover every chain from end to end.
            for (auto& ch : s.chains) {
                int expect = int(ch.pixels.size()) - (ch.loop() ? 0 : 1);
                if (ch.pixels.size() >= 2) {
                    EXPECT_EQ(covered[ch.id], expect) << rel << " chain " << ch.id;
                }
            }
        }
    }
}

TEST(Mapping, FeaturePointsLieOnTheirSidesAndCurves) {
    auto r = skeleton_file("asolis/B.png");
    const auto& s = largest(r);
    ASSERT_EQ(s.mapping.size(), s.curves.size());
    size_t samples = 0, both = 0, sides = 0;
    for (auto& c : s.curves) {
        for (size_t i = 0; i < s.mapping[c.id].size(); ++i) {
            const MappingSample& ms = s.mapping[c.id][i];
            ++samples;
            Vec2 at = c.bezier.eval(ms.t), tan = c.bezier.derivative(ms.t);
            int present = 0;
            for (auto* fp : {&ms.left, &ms.right}) {
                if (!*fp) continue;
                ++present;
                const FeaturePoint& f = **fp;
                double side = cross(tan, f.pos - at);
                if (fp == &ms.left) EXPECT_LT(side, 0);
                else EXPECT_GT(side, 0);
                ASSERT_GE(f.curve, 0);
                ASSERT_LT(f.curve, int(s.boundary_curves.size()));
                EXPECT_GE(f.q, 0.0);
                EXPECT_LE(f.q, 1.0);
                // The feature point is a boundary pixel near its curve at q.
                EXPECT_LE(distance(s.boundary_curves[f.curve].bezier.eval(f.q), f.pos), 2.0 + 1e-6);
                EXPECT_EQ(s.mask.data[s.local_index({int(f.pos.x), int(f.pos.y)})], 0);
                // It is the feature point of the pixel or of a neighbour n:
                // r(p) <= |f - p| <= r(n) + |n - p| <= r(p) + 2 sqrt(2).
                double d = distance(f.pos, ms.pixel.vec());
                EXPECT_GE(d, c.radius[i] - 1e-9);
                EXPECT_LE(d, c.radius[i] + 2 * std::sqrt(2.0) + 1e-9);
            }
            sides += present;
            both += present == 2;
        }
    }
    EXPECT_GT(double(both) / double(samples), 0.9);
    // The per-boundary-curve view holds the same samples.
    size_t from_boundary = 0;
    for (auto& list : s.boundary_mapping)
        for (auto& bm : list) {
            from_boundary += bm.samples;
            EXPECT_LE(bm.t_min, bm.t_max);
            EXPECT_LE(bm.q_min, bm.q_max);
        }
    EXPECT_EQ(from_boundary, sides);
}

// The boundary parameters' lookup against a scan of the entries: the last
// entry of a crop index wins (a pixel traced twice), an index without one
// reads as curve -1, q 0.
TEST(Mapping, BoundaryParametersAreTheLastEntryOfEachPixel) {
    std::mt19937 rng(5);
    const size_t crop = 400;
    for (int round = 0; round < 50; ++round) {
        std::vector<BoundaryEntry> entries;
        std::vector<int32_t> curve_of(crop, -1);
        const int count = int(rng() % 120);
        for (int k = 0; k < count; ++k) {
            const int32_t index = int32_t(rng() % crop);
            entries.push_back({index, int32_t(rng() % 9), double(rng() % 1000) / 1000.0});
            curve_of[size_t(index)] = entries.back().curve;  // as the contour step leaves it
        }
        const std::vector<BoundaryEntry> copy = entries;
        const BoundaryParameters traced(std::move(entries), std::move(curve_of));
        for (int32_t i = 0; i < int32_t(crop); ++i) {
            BoundaryEntry want;
            for (const auto& e : copy)
                if (e.index == i) want = e;
            const BoundaryEntry& got = traced.at(i);
            EXPECT_EQ(got.curve, want.curve) << "round " << round << " index " << i;
            EXPECT_EQ(got.q, want.q) << "round " << round << " index " << i;
        }
    }
}

TEST(Mapping, EachSideGetsItsMostPerpendicularCandidate) {
    // The definition, written plainly: the candidates of a sample are the
    // feature points of its pixel and of the pixel's eight neighbours, in
    // row order; on each side of the curve's tangent (the sign of
    // cross(tan, v), v from the curve point to the candidate) the one most
    // perpendicular to it, the largest |cross(tan, v)| / (|v| |tan|), the
    // first of equals.
    for (const char* file : {"asolis/B.png", "mpeg7/deer-1.png", "mpeg7/octopus-1.png"}) {
        auto r = skeleton_file(file);
        const auto& s = largest(r);
        const int w = s.mask.width, h = s.mask.height;
        size_t checked = 0;
        for (auto& c : s.curves)
            for (const MappingSample& ms : s.mapping[c.id]) {
                const Vec2 at = c.bezier.eval(ms.t);
                Vec2 tan = c.bezier.derivative(ms.t);
                if (norm2(tan) < 1e-12) tan = c.bezier.p[3] - c.bezier.p[0];
                if (norm2(tan) < 1e-12) continue;
                std::optional<Vec2> left, right;
                double best_left = -1, best_right = -1;
                const int lx = ms.pixel.x - s.origin.x, ly = ms.pixel.y - s.origin.y;
                for (int y = ly - 1; y <= ly + 1; ++y)
                    for (int x = lx - 1; x <= lx + 1; ++x) {
                        if (x < 0 || y < 0 || x >= w || y >= h) continue;
                        const int32_t f = s.feature[size_t(y) * w + x];
                        if (f < 0) continue;
                        const Vec2 pos{double(f % w + s.origin.x), double(f / w + s.origin.y)};
                        const Vec2 v = pos - at;
                        if (norm(v) < 1e-9) continue;
                        const double side = cross(tan, v) / (norm(v) * norm(tan));
                        if (side < 0 && -side > best_left) {
                            best_left = -side;
                            left = pos;
                        }
                        if (side > 0 && side > best_right) {
                            best_right = side;
                            right = pos;
                        }
                    }
                ASSERT_EQ(bool(ms.left), bool(left)) << file;
                ASSERT_EQ(bool(ms.right), bool(right)) << file;
                if (left) {
                    EXPECT_EQ(ms.left->pos, *left) << file;
                }
                if (right) {
                    EXPECT_EQ(ms.right->pos, *right) << file;
                }
                ++checked;
            }
        EXPECT_GT(checked, 100u) << file;
    }
}

TEST(Query, AgreesWithBruteForce) {
    auto r = skeleton_file("mpeg7/bat-1.png");
    const auto& s = largest(r);
    ShapeQuery q(s);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(s.origin.x - 10, s.origin.x + s.mask.width + 10),
        uy(s.origin.y - 10, s.origin.y + s.mask.height + 10);
    for (int k = 0; k < 500; ++k) {
        Vec2 p{ux(rng), uy(rng)};
        double best = 1e300;
        for (auto& bc : s.boundary_curves) best = std::min(best, nearest_point(bc.bezier, p).distance2);
        auto b = q.nearest_boundary(p);
        EXPECT_NEAR(b.distance, std::sqrt(best), 1e-9);
        best = 1e300;
        for (auto& sc : s.curves) best = std::min(best, nearest_point(sc.bezier, p).distance2);
        EXPECT_NEAR(q.nearest_skeleton(p).distance, std::sqrt(best), 1e-9);
        // Chain pixels: exact at integer points.
        Vec2 pi{std::round(p.x), std::round(p.y)};
        best = 1e300;
        for (auto& sp : s.skeleton_pixels) best = std::min(best, norm2(sp.vec() - pi));
        auto cp = q.nearest_chain_pixel(pi);
        EXPECT_NEAR(cp.distance, std::sqrt(best), 1e-9);
        EXPECT_GE(cp.chain, 0);
    }
    auto at = q.at(s.curves[0].bezier.eval(0.5));
    EXPECT_LT(at.skeleton.distance, 1e-6);
    EXPECT_TRUE(at.left || at.right);
}

TEST(Query, FarPointsGetTheNearestChainPixel) {
    // Any finite point may be asked (the workbench's mouse tool): points
    // whose coordinates an int cannot hold, or can only just, get the
    // brute-force nearest skeleton pixel.
    auto r = skeleton_file("mpeg7/bat-1.png");
    const auto& s = largest(r);
    ShapeQuery q(s);
    const double inside = 4294967296.0 + s.origin.x + s.mask.width / 2;  // inside the crop modulo 2^32
    const double far[] = {2147483648.0, -2147483649.0, 2147483647.0 + s.origin.x, inside, 4e9, -1e15, 1e18};
    for (double a : far)
        for (Vec2 p : {Vec2{a, 0}, Vec2{0, a}, Vec2{a, a}, Vec2{-a, 3}}) {
            Pixel want = s.skeleton_pixels.front();
            for (auto& sp : s.skeleton_pixels)
                if (norm2(sp.vec() - p) < norm2(want.vec() - p)) want = sp;
            const ChainPoint cp = q.nearest_chain_pixel(p);
            EXPECT_EQ(cp.pixel.x, want.x) << p.x << " " << p.y;
            EXPECT_EQ(cp.pixel.y, want.y) << p.x << " " << p.y;
            EXPECT_GE(cp.chain, 0);
        }
}

// A random shape (background on its top and bottom rows; on all four sides
// when `framed`, the unclamped path, else touching the left or right edge),
// a random skeleton inside it and the shape's squared distances.
struct DiskCase {
    Mask shape, skel;
    std::vector<int32_t> d2;
};
DiskCase random_disk_case(int w, int h, double skeleton_density, unsigned seed, bool framed) {
    DiskCase c;
    c.shape = random_mask(w, h, 0.85, seed);
    c.skel = random_mask(w, h, skeleton_density, seed + 1000);
    for (int x = 0; x < w; ++x) c.shape.at(x, 0) = c.shape.at(x, h - 1) = 0;
    if (framed)
        for (int y = 0; y < h; ++y) c.shape.at(0, y) = c.shape.at(w - 1, y) = 0;
    for (size_t i = 0; i < c.skel.data.size(); ++i) c.skel.data[i] &= c.shape.data[i];
    feature_transform(c.shape, &c.d2);
    return c;
}

// The share of the shape's pixels in no disk {p : |p - k|^2 < d2[k]} of the
// centres k, pixel by pixel and disk by disk.
double brute_force_error(const Mask& shape, const std::vector<int32_t>& centres, const std::vector<int32_t>& d2) {
    const int w = shape.width;
    size_t area = 0, missed = 0;
    for (int y = 0; y < shape.height; ++y)
        for (int x = 0; x < w; ++x) {
            if (!shape.at(x, y)) continue;
            ++area;
            bool covered = false;
            for (const int32_t i : centres) {
                const int kx = i % w, ky = i / w;
                covered = covered || int64_t(x - kx) * (x - kx) + int64_t(y - ky) * (y - ky) < d2[size_t(i)];
            }
            missed += !covered;
        }
    return area ? double(missed) / double(area) : 0.0;
}

TEST(Reconstruction, LargeDisksEqualBruteForce) {
    // Disks of squared radius 2^16 and more (whose rows are not kept in a
    // table) among small ones, framed and touching the crop's edge: a disk
    // shape of radius 300 with its centre and random pixels as centres.
    std::mt19937 rng(13);
    for (const bool framed : {true, false}) {
        const int w = framed ? 620 : 600, h = w;
        const double c = (w - 1) / 2.0;
        Mask shape(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) shape.at(x, y) = (x - c) * (x - c) + (y - c) * (y - c) <= 300.0 * 300.0;
        if (!framed)
            for (int y = 0; y < h; ++y) shape.at(0, y) = 1;  // a column on the edge
        std::vector<int32_t> d2;
        feature_transform(shape, &d2);
        std::vector<int32_t> centres;
        for (int k = 0; k < 6; ++k)  // within 44 pixels of the middle: radius 256 and more
            centres.push_back(int32_t((h / 2 + int(rng() % 61) - 30) * w + w / 2 + int(rng() % 61) - 30));
        while (centres.size() < 40) {
            const int32_t i = int32_t(rng() % (size_t(w) * h));
            if (shape.data[size_t(i)]) centres.push_back(i);
        }
        int large = 0;
        for (const int32_t i : centres) large += d2[size_t(i)] >= (1 << 16);
        ASSERT_GE(large, 6);
        EXPECT_DOUBLE_EQ(reconstruction_error(shape, centres, d2), brute_force_error(shape, centres, d2)) << framed;
    }
}

TEST(Reconstruction, AnyOrderOfTheCentresGivesTheSameError) {
    // The centres' order (and repeats) only changes the speed: shuffled,
    // with some pixels twice, the error is the raster-order one, which the
    // brute force above checks.
    std::mt19937 rng(12);
    for (int k = 0; k < 200; ++k) {
        const int w = 5 + int(rng() % 40), h = 5 + int(rng() % 40);
        const auto [shape, skel, d2] = random_disk_case(w, h, 0.08, unsigned(k + 5000), k % 2);
        std::vector<int32_t> centres;
        for (size_t i = 0; i < skel.data.size(); ++i)
            if (skel.data[i]) {
                centres.push_back(int32_t(i));
                if (rng() % 4 == 0) centres.push_back(int32_t(i));
            }
        std::shuffle(centres.begin(), centres.end(), rng);
        EXPECT_EQ(reconstruction_error(shape, centres, d2), reconstruction_error(shape, skel, d2)) << "mask " << k;
    }
}

TEST(Reconstruction, ThePipelinesChainOrderHoldsEverySkeletonPixel) {
    // skeletonize_shape hands the centres over chain by chain, then the
    // nodes: that is every skeleton pixel only if every pixel is on a chain
    // (pure loops included) or in a node, and the error is then the raster
    // order's.
    PipelineOptions o;
    o.threads = 1;
    std::vector<std::string> inputs{sample_image().string()};
    for (const char* name : {"mpeg7/octopus-1.png", "mpeg7/horse-1.png", "mpeg7/device0-1.png"})
        if (std::filesystem::exists(shared_data() / name)) inputs.push_back((shared_data() / name).string());
    for (const std::string& input : inputs) {
        const SkeletonResult r = skeletonize_file(input, o);
        ASSERT_FALSE(r.shapes.empty()) << input;
        for (const auto& s : r.shapes) {
            Mask skel(s.mask.width, s.mask.height), graph(s.mask.width, s.mask.height);
            for (const Pixel& p : s.skeleton_pixels) skel.at(p.x - s.origin.x, p.y - s.origin.y) = 1;
            for (const auto& c : s.chains)
                for (const Pixel& p : c.pixels) graph.at(p.x - s.origin.x, p.y - s.origin.y) = 1;
            for (const auto& n : s.nodes)
                for (const Pixel& p : n.pixels) graph.at(p.x - s.origin.x, p.y - s.origin.y) = 1;
            EXPECT_EQ(graph.data, skel.data) << input << " shape " << s.index;
            std::vector<int32_t> d2;
            feature_transform(s.mask, &d2);
            EXPECT_EQ(s.reconstruction_error, reconstruction_error(s.mask, skel, d2)) << input << " shape " << s.index;
        }
    }
}

TEST(Reconstruction, EqualsBruteForce) {
    std::mt19937 rng(11);
    for (int k = 0; k < 200; ++k) {
        const int w = 5 + int(rng() % 30), h = 5 + int(rng() % 30);
        // Every other mask framed by background on all four sides.
        const auto [shape, skel, d2] = random_disk_case(w, h, 0.05, unsigned(k), k % 2);
        std::vector<int32_t> centres;
        for (size_t i = 0; i < skel.data.size(); ++i)
            if (skel.data[i]) centres.push_back(int32_t(i));
        EXPECT_DOUBLE_EQ(reconstruction_error(shape, skel, d2), brute_force_error(shape, centres, d2)) << "mask " << k;
    }
}
