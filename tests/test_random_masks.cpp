// Property tests of the whole skeleton pipeline on thousands of generated
// masks: random blobs, salt-and-pepper noise, thin lines, checkerboards,
// spirals, diagonals, rings, rectangles, tiny letters, masks touching the
// image border, 1xN and Nx1 strips and every mask of up to 10 pixels.
//
// For every mask and every shape of the result the invariants below must
// hold; a failure names the generator and the seed (and prints the mask as
// rows of 0/1) so that it can be reproduced. Each generator draws from its own
// std::mt19937 seeded with a fixed number per mask, and maps the raw 32-bit
// outputs to ranges itself, so the masks do not depend on the standard
// library's distributions.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "raster/components.hpp"
#include "satinflow/error.hpp"
#include "satinflow/pipeline.hpp"
#include "mask_generators.hpp"
#include "test_support.hpp"

using namespace satinflow;
using namespace satinflow::test;

namespace {

// ---------------------------------------------------------------------------
// Running the pipeline.

// Grey + alpha with alpha = the mask, not padded: shapes really touch the
// image border. (Only for masks with both values: a constant alpha is
// ignored.)
Image alpha_image(const Mask& m) {
    Image img;
    img.width = m.width;
    img.height = m.height;
    img.channels = 2;
    img.samples.resize(m.data.size() * 2);
    for (size_t i = 0; i < m.data.size(); ++i) img.samples[2 * i] = img.samples[2 * i + 1] = m.data[i] ? 65535 : 0;
    return img;
}

PipelineOptions options(double T, bool linear, int threads) {
    PipelineOptions o;
    o.threads = threads;
    o.skeleton.T = T;
    o.skeleton.linear = linear;
    return o;
}

std::string option_text(const PipelineOptions& o) {
    std::ostringstream s;
    s << "T=" << o.skeleton.T << (o.skeleton.linear ? " linear" : " cubic") << " threads=" << o.threads;
    return s.str();
}

bool adjacent8(Pixel a, Pixel b) {
    const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
    return std::max(dx, dy) == 1;
}

// Counts what the test saw, and the failing masks per property.
struct Stats {
    size_t masks = 0, empty_masks = 0, runs = 0, shapes = 0, shapes_with_holes = 0;
    size_t vanished = 0, isolated_end_nodes = 0, end_nodes = 0, branch_nodes = 0;
    size_t branch_nodes_with_2 = 0, branch_nodes_under_2 = 0;
    size_t curves = 0, mapping_samples = 0;
    size_t thread_comparisons = 0, border_comparisons = 0;
    size_t border_skeleton_differences = 0;
    std::map<std::string, size_t> failures;  // property -> failing runs
    size_t printed_masks = 0;
};

// One run of one mask: the invariants, each failure reported (with the mask)
// for the first few runs per property, all of them counted.
class Checker {
public:
    Checker(Stats& st, std::string what, const Mask& m) : st_(st), what_(std::move(what)), mask_(m) {}

    template <class Detail>
    void expect(bool ok, const std::string& property, Detail&& detail) {
        if (ok) return;
        if (failed_.count(property)) return;  // once per run and property
        failed_[property] = true;
        const size_t n = ++st_.failures[property];
        if (n <= 3) {
            std::string rows;
            if (!mask_printed_ && st_.printed_masks < 30) {
                mask_printed_ = true;
                ++st_.printed_masks;
                rows = "\nmask (" + std::to_string(mask_.width) + "x" + std::to_string(mask_.height) + "):\n" +
                       rows_of(mask_);
            }
            EXPECT_TRUE(ok) << what_ << ": " << property << ": " << detail() << rows;
        }
    }
    void expect(bool ok, const std::string& property) {
        expect(ok, property, [] { return std::string(); });
    }

private:
    Stats& st_;
    std::string what_;
    const Mask& mask_;
    std::map<std::string, bool> failed_;
    bool mask_printed_ = false;
};

std::string px(Pixel p) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "(%d,%d)", p.x, p.y);
    return buf;
}

// All invariants of one result for mask `m`, whose pixel (0, 0) is working
// pixel `offset`.
void check_result(const Mask& m, const SkeletonResult& r, Pixel offset, const PipelineOptions& o, Checker& c,
                  Stats& st) {
    ++st.runs;
    c.expect(int(r.shapes.size()) == count_components8(m), "shapes == count_components8(mask)", [&] {
        return std::to_string(r.shapes.size()) + " shapes, " + std::to_string(count_components8(m)) + " components";
    });
    size_t area_sum = 0;
    std::vector<int> owner(m.data.size(), -1);  // which shape holds each mask pixel
    for (size_t si = 0; si < r.shapes.size(); ++si) {
        const ShapeSkeleton& s = r.shapes[si];
        const std::string sn = "shape " + std::to_string(si);
        const Mask& crop = s.mask;
        ++st.shapes;
        area_sum += s.area;
        c.expect(s.index == int(si), "shape index");
        c.expect(s.area == crop.count(), "area == crop count", [&] { return sn; });
        c.expect(crop.data.size() == size_t(crop.width) * crop.height && crop.width > 0 && crop.height > 0,
                 "crop is a consistent mask", [&] { return sn; });
        if (crop.data.size() != size_t(crop.width) * crop.height) continue;
        auto in_crop = [&](Pixel p) {
            return p.x >= s.origin.x && p.y >= s.origin.y && p.x < s.origin.x + crop.width &&
                   p.y < s.origin.y + crop.height;
        };
        auto crop_at = [&](Pixel p) { return in_crop(p) ? crop.data[s.local_index(p)] : uint8_t(0); };

        // The crop is this shape of the mask, alone.
        for (int y = 0; y < crop.height; ++y)
            for (int x = 0; x < crop.width; ++x) {
                if (!crop.at(x, y)) continue;
                const int mx = x + s.origin.x - offset.x, my = y + s.origin.y - offset.y;
                const bool inside = mx >= 0 && my >= 0 && mx < m.width && my < m.height;
                c.expect(inside && m.at(mx, my), "crop pixels are mask pixels", [&] { return sn; });
                if (inside) {
                    int& ow = owner[size_t(my) * m.width + mx];
                    c.expect(ow < 0, "every mask pixel in one shape only", [&] { return sn; });
                    ow = int(si);
                }
            }

        // Topology.
        const int holes4 = count_holes4(crop);
        if (holes4 > 0) ++st.shapes_with_holes;
        c.expect(s.components == 1, "components == 1",
                 [&] { return sn + ": " + std::to_string(s.components) + " components"; });
        c.expect(s.cycles == s.holes, "cycles == holes", [&] {
            return sn + ": " + std::to_string(s.cycles) + " cycles, " + std::to_string(s.holes) + " holes";
        });
        c.expect(s.holes == holes4, "holes == count_holes4(crop)", [&] {
            return sn + ": holes " + std::to_string(s.holes) + ", count_holes4 " + std::to_string(holes4);
        });

        // Skeleton pixels: shape pixels of the crop, no repeats; their own
        // labelling agrees with the graph's counts.
        Mask skel(crop.width, crop.height);
        for (const Pixel& p : s.skeleton_pixels) {
            const bool shape_px = crop_at(p) != 0;
            c.expect(shape_px, "skeleton pixels are shape pixels", [&] { return sn + " pixel " + px(p); });
            if (!shape_px) continue;
            uint8_t& v = skel.data[s.local_index(p)];
            c.expect(!v, "skeleton pixels distinct", [&] { return sn + " pixel " + px(p); });
            v = 1;
        }
        c.expect(!s.skeleton_pixels.empty(), "skeleton not empty", [&] { return sn; });
        c.expect(count_components8(skel) == 1, "skeleton pixels form one 8-component",
                 [&] { return sn + ": " + std::to_string(count_components8(skel)); });
        c.expect(count_holes4(skel) == s.holes, "skeleton pixels enclose the shape's holes", [&] {
            return sn + ": " + std::to_string(count_holes4(skel)) + " vs " + std::to_string(s.holes);
        });
        for (const Pixel& p : s.medial_axis)
            c.expect(crop_at(p) != 0, "medial axis pixels are shape pixels", [&] { return sn + " pixel " + px(p); });

        // Graph: nodes and chains.
        const int nn = int(s.nodes.size()), nc = int(s.chains.size());
        Mask covered(crop.width, crop.height);
        auto on_skeleton = [&](Pixel p) { return in_crop(p) && skel.data[s.local_index(p)]; };
        std::vector<int> ends(nn, 0);
        for (int ci = 0; ci < nc; ++ci) {
            const SkeletonChain& ch = s.chains[ci];
            const std::string cn = sn + " chain " + std::to_string(ci);
            c.expect(ch.id == ci, "chain id");
            for (size_t k = 0; k < ch.pixels.size(); ++k) {
                const Pixel p = ch.pixels[k];
                c.expect(on_skeleton(p), "chain pixels are skeleton pixels", [&] { return cn + " pixel " + px(p); });
                if (in_crop(p)) covered.data[s.local_index(p)] = 1;
                if (k + 1 < ch.pixels.size())
                    c.expect(adjacent8(p, ch.pixels[k + 1]), "chain pixels 8-adjacent consecutively",
                             [&] { return cn + ": " + px(p) + " then " + px(ch.pixels[k + 1]); });
            }
            if (ch.loop()) {
                c.expect(ch.from < 0 && ch.to < 0, "loop has no nodes", [&] { return cn; });
                c.expect(ch.pixels.size() >= 4 && adjacent8(ch.pixels.back(), ch.pixels.front()), "loop closes",
                         [&] { return cn + ": " + std::to_string(ch.pixels.size()) + " pixels"; });
                continue;
            }
            const bool valid = ch.from >= 0 && ch.from < nn && ch.to >= 0 && ch.to < nn;
            c.expect(valid, "chain nodes valid", [&] { return cn; });
            if (!valid) continue;
            c.expect(ch.pixels.size() >= 2, "chain has two pixels at least", [&] { return cn; });
            if (ch.pixels.empty()) continue;
            ++ends[ch.from];
            ++ends[ch.to];  // a self-loop counts twice
            auto in_node = [&](Pixel p, int node) {
                for (const Pixel& q : s.nodes[node].pixels)
                    if (q == p) return true;
                return false;
            };
            c.expect(in_node(ch.pixels.front(), ch.from), "chain starts on its from node",
                     [&] { return cn + ": " + px(ch.pixels.front()); });
            c.expect(in_node(ch.pixels.back(), ch.to), "chain ends on its to node",
                     [&] { return cn + ": " + px(ch.pixels.back()); });
        }
        int end_points = 0, branch_points = 0;
        for (int ni = 0; ni < nn; ++ni) {
            const SkeletonNode& nd = s.nodes[ni];
            const std::string nname = sn + " node " + std::to_string(ni);
            c.expect(nd.id == ni, "node id");
            c.expect(!nd.pixels.empty(), "node has pixels", [&] { return nname; });
            for (const Pixel& p : nd.pixels) {
                c.expect(on_skeleton(p), "node pixels are skeleton pixels", [&] { return nname + " " + px(p); });
                if (in_crop(p)) covered.data[s.local_index(p)] = 1;
            }
            c.expect(int(nd.chains.size()) == ends[ni], "node's chain list matches the chains' ends", [&] {
                return nname + ": lists " + std::to_string(nd.chains.size()) + ", chains end there " +
                       std::to_string(ends[ni]) + " times";
            });
            if (!nd.chains.empty()) (nd.kind == NodeKind::end ? end_points : branch_points)++;
            if (nd.kind == NodeKind::end) {
                ++st.end_nodes;
                const bool isolated = ends[ni] == 0 && nn == 1 && nc == 0 && s.skeleton_pixels.size() == 1;
                if (isolated) ++st.isolated_end_nodes;
                c.expect(ends[ni] == 1 || isolated, "end node has exactly one chain end",
                         [&] { return nname + " at " + px(nd.pixels[0]) + ": " + std::to_string(ends[ni]); });
            } else {
                ++st.branch_nodes;
                if (ends[ni] == 2) ++st.branch_nodes_with_2;
                if (ends[ni] < 2) ++st.branch_nodes_under_2;
                // A pixel with one skeleton neighbour is an end point (the
                // graph's definition), never part of a junction.
                for (const Pixel& p : nd.pixels) {
                    int degree = 0;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx)
                            degree += (dx || dy) && on_skeleton({p.x + dx, p.y + dy});
                    c.expect(degree != 1, "a pixel with one skeleton neighbour is an end node",
                             [&] { return nname + " holds " + px(p); });
                }
                c.expect(ends[ni] >= 2, "branch node has >= 3 chain ends (2 allowed after pruning)",
                         [&] { return nname + " at " + px(nd.pixels[0]) + ": " + std::to_string(ends[ni]); });
            }
        }
        c.expect(end_points == s.end_points && branch_points == s.branch_points, "end/branch point counts",
                 [&] { return sn; });
        c.expect(covered.data == skel.data, "chains and nodes cover the skeleton pixels", [&] { return sn; });
        if (s.skeleton_vanished) ++st.vanished;
        c.expect(s.skeleton_vanished == s.chains.empty(), "skeleton_vanished == no chains", [&] { return sn; });

        // Skeleton curves.
        for (size_t k = 0; k < s.curves.size(); ++k) {
            const SkeletonCurve& cv = s.curves[k];
            const std::string kn = sn + " curve " + std::to_string(k);
            ++st.curves;
            c.expect(cv.id == int(k), "curve id");
            const bool chain_ok = cv.chain >= 0 && cv.chain < nc;
            c.expect(chain_ok, "curve chain valid", [&] { return kn; });
            c.expect(cv.t.size() >= 2 && cv.radius.size() == cv.t.size(), "curve covers two pixels at least",
                     [&] { return kn; });
            bool finite = true;
            for (auto& q : cv.bezier.p) finite = finite && std::isfinite(q.x) && std::isfinite(q.y);
            c.expect(finite, "curve control points finite", [&] { return kn; });
            for (size_t i = 0; i < cv.t.size(); ++i) {
                const double t = cv.t[i];
                c.expect(t >= 0.0 && t <= 1.0, "curve t in [0,1]", [&] { return kn + ": t " + std::to_string(t); });
                if (i > 0)
                    c.expect(t >= cv.t[i - 1], "curve t nondecreasing", [&] {
                        return kn + ": t[" + std::to_string(i - 1) + "] = " + std::to_string(cv.t[i - 1]) + ", t[" +
                               std::to_string(i) + "] = " + std::to_string(t);
                    });
            }
        }

        // Mapping.
        if (o.skeleton.mapping) {
            c.expect(s.mapping.size() == s.curves.size(), "one mapping per curve", [&] { return sn; });
            for (size_t k = 0; k < s.mapping.size() && k < s.curves.size(); ++k) {
                c.expect(s.mapping[k].size() == s.curves[k].t.size(), "one mapping sample per curve pixel",
                         [&] { return sn + " curve " + std::to_string(k); });
                for (const MappingSample& ms : s.mapping[k]) {
                    ++st.mapping_samples;
                    for (const auto* side : {&ms.left, &ms.right}) {
                        if (!*side) continue;
                        const FeaturePoint& fp = **side;
                        const Pixel p{int(std::lround(fp.pos.x)), int(std::lround(fp.pos.y))};
                        const bool integral = p.vec() == fp.pos;
                        const std::string where = sn + " curve " + std::to_string(k) + " sample t " +
                                                  std::to_string(ms.t) + " feature point (" +
                                                  std::to_string(fp.pos.x) + "," + std::to_string(fp.pos.y) + ")";
                        c.expect(integral && in_crop(p) && crop_at(p) == 0,
                                 "feature points are background pixels of the crop", [&] { return where; });
                        c.expect(fp.curve >= 0 && fp.curve < int(s.boundary_curves.size()),
                                 "feature point's boundary curve valid", [&] { return where; });
                    }
                }
            }
        }

        c.expect(s.reconstruction_error >= 0.0 && s.reconstruction_error <= 1.0, "reconstruction_error in [0,1]",
                 [&] { return sn + ": " + std::to_string(s.reconstruction_error); });
    }
    c.expect(area_sum == m.count(), "sum of shape areas == mask.count()",
             [&] { return std::to_string(area_sum) + " vs " + std::to_string(m.count()); });
    bool all_owned = true;
    for (size_t i = 0; i < m.data.size(); ++i) all_owned = all_owned && (!m.data[i] || owner[i] >= 0);
    c.expect(all_owned, "every mask pixel in some shape");
}

// First difference between two results, or "" when they are identical.
std::string difference(const SkeletonResult& a, const SkeletonResult& b) {
    if (a.shapes.size() != b.shapes.size()) return "number of shapes";
    for (size_t i = 0; i < a.shapes.size(); ++i) {
        const ShapeSkeleton &x = a.shapes[i], &y = b.shapes[i];
        const std::string sn = "shape " + std::to_string(i) + ": ";
        if (!(x.origin == y.origin) || x.mask.data != y.mask.data || x.area != y.area) return sn + "crop";
        if (x.holes != y.holes || x.cycles != y.cycles || x.components != y.components) return sn + "topology";
        if (x.medial_axis != y.medial_axis) return sn + "medial axis";
        if (x.skeleton_pixels != y.skeleton_pixels) return sn + "skeleton pixels";
        if (x.nodes.size() != y.nodes.size()) return sn + "nodes";
        for (size_t k = 0; k < x.nodes.size(); ++k)
            if (x.nodes[k].pixels != y.nodes[k].pixels || x.nodes[k].kind != y.nodes[k].kind ||
                x.nodes[k].chains != y.nodes[k].chains)
                return sn + "node " + std::to_string(k);
        if (x.chains.size() != y.chains.size()) return sn + "chains";
        for (size_t k = 0; k < x.chains.size(); ++k)
            if (x.chains[k].pixels != y.chains[k].pixels || x.chains[k].from != y.chains[k].from ||
                x.chains[k].to != y.chains[k].to)
                return sn + "chain " + std::to_string(k);
        if (x.boundary_curves.size() != y.boundary_curves.size()) return sn + "boundary curves";
        for (size_t k = 0; k < x.boundary_curves.size(); ++k)
            if (x.boundary_curves[k].bezier.p != y.boundary_curves[k].bezier.p ||
                x.boundary_curves[k].first != y.boundary_curves[k].first ||
                x.boundary_curves[k].count != y.boundary_curves[k].count)
                return sn + "boundary curve " + std::to_string(k);
        if (x.curves.size() != y.curves.size()) return sn + "curves";
        for (size_t k = 0; k < x.curves.size(); ++k)
            if (x.curves[k].bezier.p != y.curves[k].bezier.p || x.curves[k].t != y.curves[k].t ||
                x.curves[k].first != y.curves[k].first || x.curves[k].chain != y.curves[k].chain)
                return sn + "curve " + std::to_string(k);
        if (x.mapping.size() != y.mapping.size()) return sn + "mapping";
        for (size_t k = 0; k < x.mapping.size(); ++k) {
            if (x.mapping[k].size() != y.mapping[k].size()) return sn + "mapping " + std::to_string(k);
            for (size_t j = 0; j < x.mapping[k].size(); ++j) {
                const MappingSample &p = x.mapping[k][j], &q = y.mapping[k][j];
                auto same = [](const std::optional<FeaturePoint>& u, const std::optional<FeaturePoint>& v) {
                    if (u.has_value() != v.has_value()) return false;
                    return !u || (u->pos == v->pos && u->curve == v->curve && u->q == v->q);
                };
                if (p.t != q.t || !(p.pixel == q.pixel) || !same(p.left, q.left) || !same(p.right, q.right))
                    return sn + "mapping " + std::to_string(k) + " sample " + std::to_string(j);
            }
        }
        if (x.reconstruction_error != y.reconstruction_error) return sn + "reconstruction error";
    }
    return "";
}

// Everything that one generated mask goes through. `ordinal` picks the
// subsets: other thresholds, two threads, the unpadded alpha image.
void check_mask(const std::string& gen, unsigned seed, const Mask& m, size_t ordinal, bool border, Stats& st) {
    ++st.masks;
    std::ostringstream id;
    id << "generator " << gen << " seed " << seed << " (" << m.width << "x" << m.height << ")";
    const std::string what = id.str();

    if (m.count() == 0) {
        ++st.empty_masks;
        Checker c(st, what, m);
        bool input_error = false;
        std::string other;
        try {
            skeletonize_image(padded_image(m), options(2, false, 1));
        } catch (const InputError&) {
            input_error = true;
        } catch (const std::exception& e) {
            other = e.what();
        }
        c.expect(input_error, "empty mask throws InputError", [&] { return other.empty() ? "no throw" : other; });
        return;
    }

    auto run = [&](const Image& img, const PipelineOptions& o, Checker& c, SkeletonResult& out) {
        try {
            out = skeletonize_image(img, o);
            return true;
        } catch (const std::exception& e) {
            const std::string msg = e.what();
            c.expect(false, "no exception", [&] { return msg; });
        } catch (...) {
            c.expect(false, "no exception", [] { return std::string("unknown exception"); });
        }
        return false;
    };

    // Default options, padded.
    const PipelineOptions base = options(2.0, false, 1);
    Checker c(st, what + " " + option_text(base), m);
    SkeletonResult r;
    if (!run(padded_image(m), base, c, r)) return;
    check_result(m, r, {1, 1}, base, c, st);

    // Two threads: identical results (a subset, preferring several shapes).
    if (r.shapes.size() >= 2 ? ordinal % 3 == 0 : ordinal % 16 == 0) {
        const PipelineOptions o2 = options(2.0, false, 2);
        Checker c2(st, what + " " + option_text(o2), m);
        SkeletonResult r2;
        if (run(padded_image(m), o2, c2, r2)) {
            ++st.thread_comparisons;
            const std::string d = difference(r, r2);
            c2.expect(d.empty(), "threads=1 and threads=2 identical", [&] { return d; });
        }
    }

    // Other thresholds and straight boundary pieces (a subset).
    if (ordinal % 5 == 0) {
        for (double T : {1.0, 2.0, 5.0})
            for (bool linear : {false, true}) {
                if (T == 2.0 && !linear) continue;
                const PipelineOptions o = options(T, linear, 1);
                Checker co(st, what + " " + option_text(o), m);
                SkeletonResult ro;
                if (run(padded_image(m), o, co, ro)) check_result(m, ro, {1, 1}, o, co, st);
            }
    }

    // Unpadded, through an alpha channel: the shapes touch the image border.
    const bool constant = m.count() == m.data.size();
    if (!constant && (border || ordinal % 4 == 0)) {
        Checker ca(st, what + " unpadded alpha " + option_text(base), m);
        SkeletonResult ra;
        if (run(alpha_image(m), base, ca, ra)) {
            check_result(m, ra, {0, 0}, base, ca, st);
            ++st.border_comparisons;
            // Same shapes, one pixel up and left of the padded ones.
            bool same_crops = ra.shapes.size() == r.shapes.size();
            bool same_skeletons = same_crops;
            for (size_t i = 0; same_crops && i < r.shapes.size(); ++i) {
                const ShapeSkeleton &p = r.shapes[i], &q = ra.shapes[i];
                same_crops = q.origin.x + 1 == p.origin.x && q.origin.y + 1 == p.origin.y &&
                             q.mask.width == p.mask.width && q.mask.data == p.mask.data;
                if (!same_crops || p.skeleton_pixels.size() != q.skeleton_pixels.size()) {
                    same_skeletons = false;
                    continue;
                }
                for (size_t k = 0; k < p.skeleton_pixels.size(); ++k)
                    same_skeletons = same_skeletons && p.skeleton_pixels[k].x == q.skeleton_pixels[k].x + 1 &&
                                     p.skeleton_pixels[k].y == q.skeleton_pixels[k].y + 1;
            }
            ca.expect(same_crops, "unpadded shapes == padded shapes shifted by one pixel");
            if (same_crops && !same_skeletons) ++st.border_skeleton_differences;
        }
    }
}

void report(const std::string& name, const Stats& st, double seconds) {
    std::printf(
        "[%s] %zu masks (%zu empty), %zu pipeline runs, %zu shapes (%zu with holes), %zu vanished, "
        "%zu curves, %zu mapping samples; nodes: %zu end (%zu isolated pixels), %zu branch (%zu left with 2 "
        "chain ends, %zu with fewer); %zu thread comparisons, "
        "%zu unpadded comparisons (%zu with other skeleton pixels); %.2f s\n",
        name.c_str(), st.masks, st.empty_masks, st.runs, st.shapes, st.shapes_with_holes, st.vanished, st.curves,
        st.mapping_samples, st.end_nodes, st.isolated_end_nodes, st.branch_nodes, st.branch_nodes_with_2,
        st.branch_nodes_under_2, st.thread_comparisons, st.border_comparisons,
        st.border_skeleton_differences, seconds);
    for (auto& [property, n] : st.failures) std::printf("[%s]   FAILED %zu runs: %s\n", name.c_str(), n, property.c_str());
    std::fflush(stdout);
}

// `count` masks from one generator; mask i uses seed base + i.
void run_generator(const std::string& name, const Generator& gen, unsigned base, int count, bool border = false) {
    Stats st;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
        const unsigned seed = base + unsigned(i);
        std::mt19937 g(seed);
        const Mask m = gen(g);
        check_mask(name, seed, m, size_t(i), border, st);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report(name, st, s);
    size_t total = 0;
    for (auto& [property, n] : st.failures) total += n;
    EXPECT_EQ(total, 0u) << name << ": failing runs in total (first ones reported above with seeds)";
}

}  // namespace

TEST(RandomMasks, Blobs) { run_generator("blobs", gen_blobs, 100000, 1000); }
TEST(RandomMasks, SaltAndPepper) { run_generator("noise", gen_noise, 200000, 1200); }
TEST(RandomMasks, ThinLines) { run_generator("lines", gen_lines, 300000, 1500); }
TEST(RandomMasks, Checkerboards) { run_generator("checker", gen_checker, 400000, 1000); }
TEST(RandomMasks, Spirals) { run_generator("spiral", gen_spiral, 500000, 400); }
TEST(RandomMasks, Diagonals) { run_generator("diagonals", gen_diagonals, 600000, 1500); }
TEST(RandomMasks, Rings) { run_generator("rings", gen_rings, 700000, 1200); }
TEST(RandomMasks, Rectangles) { run_generator("rects", gen_rects, 800000, 1200); }
TEST(RandomMasks, TouchingTheBorder) { run_generator("border", gen_border, 900000, 1200, true); }
TEST(RandomMasks, Strips1xNAndNx1) { run_generator("strips", gen_strips, 1000000, 1000, true); }

// Tiny letters, 8 to 16 pixels high, upright or rotated.
TEST(RandomMasks, TinyLetters) {
    const char* files[] = {"LiberationSans-Regular.ttf", "LiberationSerif-Regular.ttf", "LiberationSans-Bold.ttf",
                           "LiberationMono-Regular.ttf"};
    std::vector<std::string> fonts;
    for (const char* f : files) {
        std::string p = liberation_font(f);
        ASSERT_FALSE(p.empty()) << f << " missing: install fonts-liberation";
        fonts.push_back(p);
    }
    const std::u32string chars = U"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789%&@#$?!";
    auto gen = [&](std::mt19937& g) {
        const std::string& font = fonts[uni(g, 0, int(fonts.size()) - 1)];
        const char32_t ch = chars[uni(g, 0, int(chars.size()) - 1)];
        const int size = uni(g, 8, 16);
        const double angle = coin(g, 0.4) ? 0.0 : unif(g, -45, 45);
        return render_glyph(font, ch, size, angle);
    };
    run_generator("letters", gen, 1100000, 1200);
}

// Every mask of up to 10 pixels (1x1 to 1x10, 2x2 to 2x5, 3x3, and the
// transposes): the seed is the bit pattern, bit y * w + x = pixel (x, y).
TEST(RandomMasks, EveryTinyMask) {
    Stats st;
    const auto t0 = std::chrono::steady_clock::now();
    size_t ordinal = 0;
    for (int w = 1; w <= 10; ++w)
        for (int h = 1; w * h <= 10; ++h) {
            const int n = w * h;
            for (unsigned code = 0; code < (1u << n); ++code) {
                Mask m(w, h);
                for (int i = 0; i < n; ++i) m.data[i] = (code >> i) & 1;
                check_mask("tiny " + std::to_string(w) + "x" + std::to_string(h), code, m, ordinal++, true, st);
            }
        }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report("tiny", st, s);
    size_t total = 0;
    for (auto& [property, n] : st.failures) total += n;
    EXPECT_EQ(total, 0u) << "tiny masks: failing runs in total (first ones reported above)";
}

// Empty input: every size of all-background mask, and a 0x0 image, throw
// InputError (and nothing else).
TEST(RandomMasks, EmptyMasksThrowInputError) {
    for (auto [w, h] : {std::pair{1, 1}, {1, 7}, {7, 1}, {2, 2}, {5, 3}, {64, 64}, {13, 40}}) {
        Mask m(w, h);
        EXPECT_THROW(skeletonize_image(padded_image(m), options(2, false, 1)), InputError) << w << "x" << h;
        EXPECT_THROW(skeletonize_image(alpha_image(m), options(2, false, 1)), InputError) << w << "x" << h;
        Image unpadded = padded_image(m);  // all black, any size
        unpadded.width = w;
        unpadded.height = h;
        unpadded.samples.resize(size_t(w) * h);
        EXPECT_THROW(skeletonize_image(unpadded, options(2, false, 2)), InputError) << w << "x" << h;
    }
    Image none;
    none.channels = 1;
    EXPECT_THROW(skeletonize_image(none, options(2, false, 1)), InputError) << "0x0 image";
}
