#include "direction/direction_lines.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "direction/anchors.hpp"
#include "geometry/bezier_nearest.hpp"
#include "geometry/crossings.hpp"

namespace satinflow {
namespace {

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0 ? v / n : Vec2{0, 0};
}
Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }
Vec2 rotate(Vec2 v, double a) { return {v.x * std::cos(a) - v.y * std::sin(a), v.x * std::sin(a) + v.y * std::cos(a)}; }

// De Casteljau at t (5.2.2, Eq. 5.1): the point P13 and the last segment
// (P12, P22), whose direction is the tangent.
struct CasteljauPoint {
    Vec2 point, p12, p22;
};
CasteljauPoint de_casteljau(const Bezier& c, double t) {
    auto lerp = [t](Vec2 a, Vec2 b) { return a * (1 - t) + b * t; };
    const Vec2 p11 = lerp(c.p[0], c.p[1]), p21 = lerp(c.p[1], c.p[2]), p31 = lerp(c.p[2], c.p[3]);
    const Vec2 p12 = lerp(p11, p21), p22 = lerp(p21, p31);
    return {lerp(p12, p22), p12, p22};
}

class Builder {
public:
    Builder(const SkeletonView& view, const RayCaster& caster, const Segmentation& seg, RegionMap& regions)
        : view_(view), caster_(caster), seg_(seg), regions_(regions) {}

    // A line through `anchor` along `dir`: both half-lines cast.
    bool add_through(DirectionLineKind kind, Vec2 anchor, Vec2 dir, int curve = -1, double t = 0, int region = -1) {
        const auto a = caster_.cast(anchor, -dir), b = caster_.cast(anchor, dir);
        if (!a || !b || distance(a->pos, b->pos) < 0.5) return false;
        DirectionLine l;
        l.kind = kind;
        l.anchor = anchor;
        l.skeleton_curve = curve;
        l.skeleton_t = t;
        l.a = *a;
        l.b = *b;
        l.region = region >= 0 ? region : region_at((a->pos + b->pos) * 0.5, anchor);
        lines.push_back(l);
        return true;
    }

    // The region of a point (a line's middle), else of a fallback point,
    // else of the nearest labelled pixel.
    int region_at(Vec2 p, Vec2 fallback) const {
        for (Vec2 q : {p, fallback}) {
            const Pixel px{int(std::lround(q.x)), int(std::lround(q.y))};
            if (view_.in_crop(px)) {
                const int v = regions_.labels[view_.shape().local_index(px)];
                if (v >= 0) return v;
            }
        }
        const ShapeSkeleton& s = view_.shape();
        int best = -1;
        double best_d = 1e300;
        for (int y = 0; y < s.mask.height; ++y)
            for (int x = 0; x < s.mask.width; ++x) {
                const int v = regions_.labels[size_t(y) * s.mask.width + x];
                if (v < 0) continue;
                const double d = norm2(Vec2{double(x + s.origin.x), double(y + s.origin.y)} - p);
                if (d < best_d) {
                    best_d = d;
                    best = v;
                }
            }
        return best;
    }

    bool crosses_any(const DirectionLine& l) const {
        for (const auto& o : lines)
            if (segments_cross(l.a.pos, l.b.pos, o.a.pos, o.b.pos)) return true;
        for (const auto& sb : seg_.boundaries)
            if (segments_cross(l.a.pos, l.b.pos, sb.a.pos, sb.b.pos)) return true;
        return false;
    }

    std::vector<DirectionLine> lines;

private:
    const SkeletonView& view_;
    const RayCaster& caster_;
    const Segmentation& seg_;
    RegionMap& regions_;
};

int kind_rank(DirectionLineKind k) {
    switch (k) {
        case DirectionLineKind::segment_boundary: return 3;
        case DirectionLineKind::joint: return 2;
        default: return 1;
    }
}

}  // namespace

std::vector<DirectionLine> place_direction_lines(const SkeletonView& view, const RayCaster& caster,
                                                 const Segmentation& seg, RegionMap& regions,
                                                 const DesignOptions& options, double scale) {
    const ShapeSkeleton& s = view.shape();
    Builder b(view, caster, seg, regions);
    auto is_branch = [&](int node) {
        return node >= 0 && s.nodes[node].kind == NodeKind::branch && view.branches(node).size() >= 3;
    };

    // 5.2: anchors on every skeleton curve.
    for (const auto& c : s.curves) {
        AnchorRule rule;
        rule.length = arc_length(c.bezier);
        rule.from_branch = is_branch(view.curve_from(c.id));
        rule.to_branch = is_branch(view.curve_to(c.id));
        rule.long_curve = options.long_curve_px * scale;
        rule.long_cut_curve = options.long_cut_curve_px * scale;
        for (const auto& sb : seg.boundaries)
            if (sb.skeleton_curve == c.id && sb.skeleton_t >= 0) rule.cuts.push_back(sb.skeleton_t);
        for (double t : anchor_parameters(rule)) {
            const CasteljauPoint cp = de_casteljau(c.bezier, t);
            Vec2 tangent = cp.p22 - cp.p12;
            if (norm2(tangent) < 1e-18) tangent = c.bezier.p[3] - c.bezier.p[0];
            if (norm2(tangent) < 1e-18) continue;
            b.add_through(DirectionLineKind::skeleton_curve, cp.point, perpendicular(unit(tangent)), c.id, t);
        }
    }

    // 5.3: from the boundary across the branch point to the segment
    // boundary's midpoint; the boundary point is the feature point whose
    // line from the branch point is nearest to orthogonal to the cut.
    for (size_t k = 0; k < seg.boundaries.size(); ++k) {
        const SegmentBoundary& sb = seg.boundaries[k];
        const Vec2 bp = s.nodes[sb.node].position;
        const Vec2 mid = (sb.a.pos + sb.b.pos) * 0.5;
        const Vec2 ln = unit(sb.b.pos - sb.a.pos);
        int pick = -1;
        double best = 1e300;
        for (int i = 0; i < int(seg.candidates[k].size()); ++i) {
            const Vec2 p = seg.candidates[k][i];
            if (dot(p - bp, mid - bp) >= 0) continue;  // on the branch point's far side only
            const double angle = std::acos(std::clamp(std::abs(dot(ln, unit(p - bp))), 0.0, 1.0));
            const double dif = std::abs(std::numbers::pi / 2 - angle);
            if (dif < best) {
                best = dif;
                pick = i;
            }
        }
        if (pick < 0) continue;
        DirectionLine l;
        l.kind = DirectionLineKind::segment_boundary;
        l.anchor = bp;
        // Its skeleton is the stroke that continues through the branch
        // point (a merged curve), not the branch the cut takes off.
        for (const auto& m : seg.merges)
            if (m.node == sb.node) {
                l.skeleton_curve = m.curve_a;
                l.skeleton_t = view.curve_from(m.curve_a) == sb.node ? 0.0 : 1.0;
            }
        l.a = caster.nearest_boundary(seg.candidates[k][pick]);
        l.b = {EndOn::segment_boundary, sb.id, 0.5, mid};
        if (l.a.id < 0 || distance(l.a.pos, l.b.pos) < 0.5) continue;
        l.region = b.region_at((l.a.pos + l.b.pos) * 0.5, bp);
        b.lines.push_back(l);
    }

    // 5.4: at a sharp joint of two curves of one chain, along the normal of
    // their mean tangent.
    const double cos_limit = std::cos(options.joint_angle_deg * std::numbers::pi / 180);
    for (const auto& ch : s.chains) {
        const auto& list = view.chain_curves(ch.id);
        const size_t n = list.size();
        for (size_t i = 0; i + 1 < n + (ch.loop() && n > 1 ? 1 : 0); ++i) {
            const Bezier& c1 = s.curves[list[i]].bezier;
            const Bezier& c2 = s.curves[list[(i + 1) % n]].bezier;
            const Vec2 t1 = unit(c1.derivative(1)), t2 = unit(c2.derivative(0));
            if (norm2(t1) == 0 || norm2(t2) == 0 || dot(t1, t2) >= cos_limit) continue;
            const Vec2 mean = unit(t1 + t2);
            if (norm2(mean) == 0) continue;
            b.add_through(DirectionLineKind::joint, c1.p[3], perpendicular(mean), list[i], 1.0);
        }
    }

    // Fig. 5.11: no usable skeleton.
    if (s.curves.empty()) {
        const int w = s.mask.width, h = s.mask.height;
        Pixel mp{s.origin.x + w / 2, s.origin.y + h / 2};
        if (!view.inside(mp)) {
            int x0 = w, y0 = h, x1 = -1, y1 = -1;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (s.mask.at(x, y)) {
                        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
                    }
            mp = {s.origin.x + (x0 + x1) / 2, s.origin.y + (y0 + y1) / 2};
        }
        if (view.inside(mp)) {
            Vec2 dir = unit(view.feature_point(mp).vec() - mp.vec());
            if (norm2(dir) == 0) dir = {1, 0};
            b.add_through(DirectionLineKind::no_skeleton, mp.vec(), dir);
        }
    }

    // 5.5.2: crossing lines go, most crossings first (segment boundaries
    // stay; lines at segment boundaries and joints go before the others).
    {
        std::vector<const SegmentBoundary*> sbs;
        for (const auto& sb : seg.boundaries) sbs.push_back(&sb);
        const int nl = int(b.lines.size()), ns = int(sbs.size());
        auto seg_of = [&](int i, Vec2& p, Vec2& q) {
            if (i < nl) p = b.lines[i].a.pos, q = b.lines[i].b.pos;
            else p = sbs[i - nl]->a.pos, q = sbs[i - nl]->b.pos;
        };
        const std::vector<int> kept = remove_crossings(
            nl + ns,
            [&](int i, int j) {
                if (i >= nl && j >= nl) return false;  // segment boundaries never cross each other
                Vec2 a0, a1, b0, b1;
                seg_of(i, a0, a1);
                seg_of(j, b0, b1);
                return segments_cross(a0, a1, b0, b1);
            },
            [&](int i) {
                // Segment boundaries rank lowest: a line always goes first.
                return i < nl ? 1e6 * kind_rank(b.lines[i].kind) + i : -1.0;
            });
        std::vector<DirectionLine> survivors;
        for (int i : kept)
            if (i < nl) survivors.push_back(b.lines[i]);
        b.lines = std::move(survivors);
    }

    // Every region gets a line: through one of its deepest points (far from
    // the background and from its segment boundaries), across its skeleton,
    // turned until it crosses nothing. A region where no such line exists
    // keeps none (the thesis's error 4) rather than a crossing (error 3).
    const int w = s.mask.width, h = s.mask.height;
    constexpr size_t fill_points = 8;  // deepest points tried, each 12 turns
    // A region's pixels (crop indices, raster order), from a scan of the
    // box around its outline (which encloses it) rather than of the crop.
    auto pixels_of = [&](const Region& reg) {
        int x0 = 0, y0 = 0, x1 = w - 1, y1 = h - 1;
        Box box;
        for (const auto& loop : reg.outline)
            for (const Vec2& q : loop) box.add(q);
        if (box.lo.x <= box.hi.x) {  // corners at pixel centres -+ 0.5; rounded outwards, kept in the crop
            auto in = [](double v, int n) { return std::clamp(v, -1.0, double(n)); };
            x0 = std::max(x0, int(std::floor(in(box.lo.x - s.origin.x, w))));
            y0 = std::max(y0, int(std::floor(in(box.lo.y - s.origin.y, h))));
            x1 = std::min(x1, int(std::ceil(in(box.hi.x - s.origin.x, w))));
            y1 = std::min(y1, int(std::ceil(in(box.hi.y - s.origin.y, h))));
        }
        std::vector<int32_t> out;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if (regions.labels[size_t(y) * w + x] == reg.id) out.push_back(y * w + x);
        return out;
    };
    for (auto& reg : regions.regions) {
        bool has = false;
        for (const auto& l : b.lines) has = has || l.region == reg.id;
        if (has) continue;
        const std::vector<int32_t> pixels = pixels_of(reg);
        std::vector<std::pair<double, Pixel>> depths;  // (depth, pixel), deepest first
        depths.reserve(pixels.size());
        for (const int32_t i : pixels) {
            const Pixel p{i % w + s.origin.x, i / w + s.origin.y};
            double d = view.radius(p);
            for (int sid : reg.segment_boundaries) {
                const auto& sb = seg.boundaries[sid];
                const Vec2 ab = sb.b.pos - sb.a.pos;
                const double u = std::clamp(dot(p.vec() - sb.a.pos, ab) / std::max(1e-12, norm2(ab)), 0.0, 1.0);
                d = std::min(d, distance(p.vec(), sb.a.pos + ab * u));
            }
            depths.push_back({d, p});
        }
        // Deepest first; among equals the first in raster order. Only the
        // head of that order can matter: each point taken below rules out at
        // most its four 4-neighbours, so the first 5 * fill_points candidates
        // always hold fill_points points (or all there are).
        const size_t head = std::min(depths.size(), 5 * fill_points);
        auto deeper = [](const std::pair<double, Pixel>& a, const std::pair<double, Pixel>& b) {
            if (a.first != b.first) return a.first > b.first;
            return a.second.y != b.second.y ? a.second.y < b.second.y : a.second.x < b.second.x;
        };
        if (head < depths.size()) std::nth_element(depths.begin(), depths.begin() + ptrdiff_t(head), depths.end(), deeper);
        depths.resize(head);
        std::sort(depths.begin(), depths.end(), deeper);  // a total order: the same as a stable sort by depth
        std::vector<Pixel> points;  // at least 2 px apart
        for (const auto& [d, p] : depths) {
            if (points.size() == fill_points) break;
            bool near = false;
            for (const Pixel& q : points) near = near || std::abs(q.x - p.x) + std::abs(q.y - p.y) < 2;
            if (!near) points.push_back(p);
        }
        bool placed = false;
        for (const Pixel& deepest : points) {
            Vec2 dir = unit(view.feature_point(deepest).vec() - deepest.vec());
            double best = 1e300;
            for (int cid : reg.skeleton_curves) {
                const NearestPoint np = nearest_point(s.curves[cid].bezier, deepest.vec());
                if (np.distance2 < best) {
                    best = np.distance2;
                    dir = perpendicular(unit(s.curves[cid].bezier.derivative(np.t)));
                }
            }
            if (norm2(dir) == 0) dir = {1, 0};
            for (int k = 0; k < 12 && !placed; ++k) {
                const size_t before = b.lines.size();
                if (!b.add_through(DirectionLineKind::region_fill, deepest.vec(),
                                   rotate(dir, k * std::numbers::pi / 12), -1, 0, reg.id))
                    continue;
                const DirectionLine l = b.lines.back();
                b.lines.pop_back();
                if (b.crosses_any(l)) continue;
                b.lines.resize(before);
                b.lines.push_back(l);
                placed = true;
            }
            if (placed) break;
        }
    }

    for (size_t i = 0; i < b.lines.size(); ++i) {
        b.lines[i].id = int(i);
        const int r = b.lines[i].region;
        if (r >= 0 && r < int(regions.regions.size())) regions.regions[r].direction_lines.push_back(int(i));
    }
    return b.lines;
}

}  // namespace satinflow
