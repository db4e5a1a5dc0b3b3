// Point queries for the mouse tool. Curves: a bounding-volume tree each for
// the boundary and the skeleton curves. Chain pixels: the feature transform
// of the skeleton's complement gives every crop pixel its nearest skeleton
// pixel in O(1); points outside the crop fall back to a scan of the pixels.
#include "satinflow/query.hpp"

#include <cmath>
#include <unordered_map>

#include "geometry/crop_cell.hpp"
#include "geometry/curve_index.hpp"
#include "skeleton/feature_transform.hpp"

namespace satinflow {

struct ShapeQuery::Impl {
    const ShapeSkeleton* shape = nullptr;
    CurveIndex boundary, skeleton;
    std::vector<int32_t> nearest_skeleton_pixel;             // crop-indexed
    std::unordered_map<int32_t, std::pair<int, int>> chain_of;   // crop index -> (chain, index)
    std::unordered_map<int32_t, std::pair<int, int>> sample_of;  // crop index -> (curve, sample)
};

namespace {

std::vector<Bezier> beziers_of(const std::vector<BoundaryCurve>& cs) {
    std::vector<Bezier> out;
    for (auto& c : cs) out.push_back(c.bezier);
    return out;
}
std::vector<Bezier> beziers_of(const std::vector<SkeletonCurve>& cs) {
    std::vector<Bezier> out;
    for (auto& c : cs) out.push_back(c.bezier);
    return out;
}

CurvePoint to_curve_point(const CurveHit& h) {
    CurvePoint p;
    p.curve = h.curve;
    if (h.curve >= 0) {
        p.t = h.nearest.t;
        p.point = h.nearest.point;
        p.distance = std::sqrt(h.nearest.distance2);
    }
    return p;
}

}  // namespace

ShapeQuery::ShapeQuery(const ShapeSkeleton& s) : impl_(std::make_unique<Impl>()) {
    impl_->shape = &s;
    impl_->boundary = CurveIndex(beziers_of(s.boundary_curves));
    impl_->skeleton = CurveIndex(beziers_of(s.curves));
    Mask not_skeleton(s.mask.width, s.mask.height);
    for (auto& v : not_skeleton.data) v = 1;
    for (auto& p : s.skeleton_pixels) not_skeleton.data[s.local_index(p)] = 0;
    if (!s.skeleton_pixels.empty()) impl_->nearest_skeleton_pixel = feature_transform(not_skeleton);
    for (auto& c : s.chains)
        for (size_t i = 0; i < c.pixels.size(); ++i)
            impl_->chain_of.emplace(s.local_index(c.pixels[i]), std::make_pair(c.id, int(i)));
    for (size_t k = 0; k < s.mapping.size(); ++k)
        for (size_t i = 0; i < s.mapping[k].size(); ++i)
            impl_->sample_of.emplace(s.local_index(s.mapping[k][i].pixel), std::make_pair(int(k), int(i)));
}

ShapeQuery::~ShapeQuery() = default;
ShapeQuery::ShapeQuery(ShapeQuery&&) noexcept = default;
ShapeQuery& ShapeQuery::operator=(ShapeQuery&&) noexcept = default;

CurvePoint ShapeQuery::nearest_boundary(Vec2 p) const { return to_curve_point(impl_->boundary.nearest(p)); }
CurvePoint ShapeQuery::nearest_skeleton(Vec2 p) const { return to_curve_point(impl_->skeleton.nearest(p)); }

ChainPoint ShapeQuery::nearest_chain_pixel(Vec2 p) const {
    const ShapeSkeleton& s = *impl_->shape;
    ChainPoint out;
    if (s.skeleton_pixels.empty()) return out;
    Pixel best;
    if (const std::optional<Pixel> cell = crop_cell(p, s.origin, s.mask.width, s.mask.height)) {
        const int lx = cell->x, ly = cell->y;
        best = s.global_pixel(impl_->nearest_skeleton_pixel[size_t(ly) * s.mask.width + lx]);
        // The grid answer is exact for the rounded point; check its neighbours'
        // answers for the true point.
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                int x = lx + dx, y = ly + dy;
                if (x < 0 || y < 0 || x >= s.mask.width || y >= s.mask.height) continue;
                Pixel c = s.global_pixel(impl_->nearest_skeleton_pixel[size_t(y) * s.mask.width + x]);
                if (norm2(c.vec() - p) < norm2(best.vec() - p)) best = c;
            }
    } else {
        best = s.skeleton_pixels.front();
        for (auto& q : s.skeleton_pixels)
            if (norm2(q.vec() - p) < norm2(best.vec() - p)) best = q;
    }
    out.pixel = best;
    out.distance = distance(best.vec(), p);
    auto it = impl_->chain_of.find(s.local_index(best));
    if (it != impl_->chain_of.end()) {
        out.chain = it->second.first;
        out.index = it->second.second;
    }
    return out;
}

PointQuery ShapeQuery::at(Vec2 p) const {
    PointQuery q;
    q.boundary = nearest_boundary(p);
    q.skeleton = nearest_skeleton(p);
    q.chain = nearest_chain_pixel(p);
    if (q.chain.chain >= 0) {
        auto it = impl_->sample_of.find(impl_->shape->local_index(q.chain.pixel));
        if (it != impl_->sample_of.end()) {
            const auto& ms = impl_->shape->mapping[it->second.first][it->second.second];
            q.left = ms.left;
            q.right = ms.right;
        }
    }
    return q;
}

}  // namespace satinflow
