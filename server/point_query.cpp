// The mouse tool's answer from the shapes' point queries (query.hpp).
#include "point_query.hpp"

namespace satinflow::server {
namespace {

using nlohmann::json;

json xy(Vec2 p) { return json::array({p.x, p.y}); }

json curve_point(const CurvePoint& c, const char* parameter) {
    if (c.curve < 0) return nullptr;
    return {{"curve", c.curve}, {parameter, c.t}, {"point", xy(c.point)}, {"distance", c.distance}};
}

json feature_point(const std::optional<FeaturePoint>& f) {
    if (!f) return nullptr;
    return {{"pos", xy(f->pos)}, {"curve", f->curve}, {"q", f->q}};
}

}  // namespace

json point_answer(const StoredDesign& design, Vec2 p) {
    const auto& shapes = design.skeleton->result().shapes;
    int best = -1;
    double best_d = 0;
    for (size_t i = 0; i < shapes.size(); ++i) {
        const CurvePoint c = design.skeleton->query(i).nearest_boundary(p);
        if (c.curve >= 0 && (best < 0 || c.distance < best_d)) {
            best = int(i);
            best_d = c.distance;
        }
    }
    if (best < 0) return {{"shape", nullptr}};
    const PointQuery q = design.skeleton->query(size_t(best)).at(p);
    json chain = nullptr;
    if (q.chain.chain >= 0)
        chain = {{"chain", q.chain.chain},
                 {"index", q.chain.index},
                 {"pixel", json::array({q.chain.pixel.x, q.chain.pixel.y})},
                 {"distance", q.chain.distance}};
    return {{"shape", best},
            {"boundary", curve_point(q.boundary, "q")},
            {"skeleton", curve_point(q.skeleton, "t")},
            {"chain", std::move(chain)},
            {"left", feature_point(q.left)},
            {"right", feature_point(q.right)}};
}

}  // namespace satinflow::server
