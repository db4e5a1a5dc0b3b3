#include "stitch/satin.hpp"

#include <algorithm>
#include <cmath>

#include "stitch/polyline.hpp"

namespace satinflow {
namespace {

struct Zig {
    Vec2 a, b;  // a point on rail a and its partner on rail b
};

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0 ? v / n : Vec2{0, 0};
}

// The rung pairs of the whole column, `spacing` apart on the longer rail.
std::vector<Zig> zigs(const Column& c, double spacing) {
    std::vector<Zig> out;
    for (const auto& sec : c.sections) {
        const Polyline a(sec.rail_a), b(sec.rail_b);
        const int n = std::max(1, int(std::ceil(std::max(a.length(), b.length()) / spacing)));
        for (int k = out.empty() ? 0 : 1; k <= n; ++k) out.push_back({a.at(double(k) / n), b.at(double(k) / n)});
    }
    // A ring ends on the rung it began with: sewn once.
    if (c.ring && out.size() > 1) out.pop_back();
    return out;
}

// Rails moved towards each other by `inset` (never past the middle).
std::vector<Zig> inset(const std::vector<Zig>& z, double by) {
    std::vector<Zig> out;
    for (const Zig& q : z) {
        const double w = distance(q.a, q.b);
        const double d = std::min(by, 0.45 * w);
        const Vec2 u = unit(q.b - q.a);
        out.push_back({q.a + u * d, q.b - u * d});
    }
    return out;
}

void running_along(NeedlePath& out, std::vector<Vec2> pts, double step, StitchRole role) {
    for (const Vec2& p : Polyline(std::move(pts)).running(step)) out.add(p, role);
}

}  // namespace

NeedlePath sew_column(const Column& column, const StitchOptions& o, double ppm, bool reversed) {
    std::vector<Zig> z = zigs(column, o.zigzag_spacing_mm * ppm);
    if (reversed) std::reverse(z.begin(), z.end());
    NeedlePath out;
    if (z.empty()) return out;
    const double width_mm = column.width_px / ppm;

    UnderlayChoice u = o.underlay;
    if (u == UnderlayChoice::automatic)
        u = width_mm < o.center_walk_below_mm      ? UnderlayChoice::center_walk
            : width_mm < o.zigzag_underlay_above_mm ? UnderlayChoice::edge_walk
                                                    : UnderlayChoice::edge_zigzag;
    const double walk = 3.0 * ppm;  // underlay stitch length
    bool at_far_end = false;
    if (u == UnderlayChoice::center_walk) {
        std::vector<Vec2> spine;
        for (const Zig& q : z) spine.push_back((q.a + q.b) * 0.5);
        running_along(out, spine, walk, StitchRole::underlay);
        std::reverse(spine.begin(), spine.end());
        running_along(out, spine, walk, StitchRole::underlay);
    } else if (u == UnderlayChoice::edge_walk || u == UnderlayChoice::edge_zigzag) {
        const std::vector<Zig> in = inset(z, 0.4 * ppm);
        std::vector<Vec2> a, b;
        for (const Zig& q : in) a.push_back(q.a), b.push_back(q.b);
        std::reverse(b.begin(), b.end());
        running_along(out, a, walk, StitchRole::underlay);
        running_along(out, b, walk, StitchRole::underlay);
        if (u == UnderlayChoice::edge_zigzag) {
            // Zig-zag 3 mm peak to peak, forward again.
            const std::vector<Zig> zz = inset(z, 0.2 * ppm);
            const size_t every = std::max<size_t>(1, size_t(std::lround(1.5 / o.zigzag_spacing_mm)));
            for (size_t k = 0; k < zz.size(); k += every) out.add(k / every % 2 ? zz[k].b : zz[k].a, StitchRole::underlay);
            at_far_end = true;
        }
    }
    if (at_far_end) std::reverse(z.begin(), z.end());

    // Top stitching: pull compensation widens every stitch about its middle;
    // on the inside of a curve, needle points crowding the previous one on
    // the same rail are pulled in.
    const double pull = o.pull_compensation_mm * ppm / 2;
    const double crowd = o.short_stitch_distance_mm * ppm;
    const double max_leg = o.max_satin_width_mm * ppm;
    Vec2 prev_a{1e300, 1e300}, prev_b{1e300, 1e300};
    bool short_a = false, short_b = false;
    Vec2 last{1e300, 1e300};
    auto leg_to = [&](Vec2 p, int k) {
        // Split satin: a leg wider than the limit gets needle points inside,
        // staggered from one leg to the next.
        const double len = distance(last, p);
        if (last.x < 1e299 && len > max_leg) {
            // Pieces of len / m, shifted by up to a quarter piece: m leaves
            // room for the shift under the limit.
            const int m = int(std::ceil(1.25 * len / max_leg));
            const double shift = (k % 3) / 3.0;
            for (int j = 1; j < m; ++j) out.add(last + (p - last) * ((j - 0.5 + shift * 0.5) / m + 0.25 / m), StitchRole::satin);
        }
        out.add(p, StitchRole::satin);
        last = p;
    };
    for (int k = 0; k < int(z.size()); ++k) {
        const Vec2 d = unit(z[k].b - z[k].a);
        Vec2 a = z[k].a - d * pull, b = z[k].b + d * pull;
        const double w = distance(a, b);
        if (distance(a, prev_a) < crowd && !short_a) {
            a = a + d * (o.short_stitch_inset * w);
            short_a = true;
        } else {
            short_a = false;
        }
        if (distance(b, prev_b) < crowd && !short_b) {
            b = b - d * (o.short_stitch_inset * w);
            short_b = true;
        } else {
            short_b = false;
        }
        prev_a = z[k].a - d * pull;
        prev_b = z[k].b + d * pull;
        leg_to(a, k);
        leg_to(b, k);
    }
    return out;
}

}  // namespace satinflow
