#include "stitch/fill.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {

Vec2 region_direction(const ShapeDesign& s, const Region& r) {
    double c = 0, sn = 0;
    for (int id : r.direction_lines) {
        const Vec2 d = s.direction_lines[id].b.pos - s.direction_lines[id].a.pos;
        const double a = std::atan2(d.y, d.x);
        c += std::cos(2 * a);
        sn += std::sin(2 * a);
    }
    if (c == 0 && sn == 0) return {1, 0};
    const double a = 0.5 * std::atan2(sn, c);
    return {std::cos(a), std::sin(a)};
}

NeedlePath tatami_fill(const std::vector<std::vector<Vec2>>& outline, Vec2 d, const StitchOptions& o, double ppm) {
    NeedlePath out;
    const Vec2 n{-d.y, d.x};
    double lo = 1e300, hi = -1e300;
    for (const auto& loop : outline)
        for (const Vec2& p : loop) lo = std::min(lo, dot(p, n)), hi = std::max(hi, dot(p, n));
    if (!(hi > lo)) return out;
    const double spacing = o.fill_row_spacing_mm * ppm;
    const double step = o.fill_stitch_mm * ppm;
    // Where the outline crosses the row at offset c, as positions along d.
    auto crossings = [&](double c) {
        std::vector<double> xs;
        for (const auto& loop : outline)
            for (size_t i = 0; i < loop.size(); ++i) {
                const Vec2 p = loop[i], q = loop[(i + 1) % loop.size()];
                const double hp = dot(p, n) - c, hq = dot(q, n) - c;
                if ((hp > 0) == (hq > 0)) continue;
                const double u = hp / (hp - hq);
                xs.push_back(dot(p + (q - p) * u, d));
            }
        std::sort(xs.begin(), xs.end());
        return xs;
    };
    int row = 0;
    Vec2 last{1e300, 1e300};
    for (double c = lo + spacing / 2; c < hi; c += spacing, ++row) {
        const std::vector<double> xs = crossings(c);
        std::vector<std::pair<double, double>> pieces;
        for (size_t k = 0; k + 1 < xs.size(); k += 2) pieces.push_back({xs[k], xs[k + 1]});
        if (row % 2) {
            std::reverse(pieces.begin(), pieces.end());
            for (auto& pc : pieces) std::swap(pc.first, pc.second);
        }
        const double phase = (row % 4) * step / 4;
        for (auto [t0, t1] : pieces) {
            if (std::abs(t1 - t0) < o.min_stitch_mm * ppm) continue;  // too short to sew
            const double dir_sign = t1 >= t0 ? 1 : -1;
            // The turn from the last row would be under the shortest stitch
            // and dropped; starting the row a little in keeps it, so the
            // rows' ends stay one row apart.
            if (last.x < 1e299) {
                const double hop = distance(last, n * c + d * t0), min_hop = 1.05 * o.min_stitch_mm * ppm;
                if (hop < min_hop) t0 += dir_sign * std::min(std::sqrt(min_hop * min_hop - hop * hop), 0.5 * std::abs(t1 - t0));
            }
            const Vec2 start = n * c + d * t0;
            // A short hop to the next row or piece is sewn; a longer one jumps.
            const bool jump = last.x < 1e299 && distance(last, start) > 2 * spacing + 1;
            out.add(start, jump ? StitchRole::jump : StitchRole::fill);
            const double dir = dir_sign;
            // Stitch ends on a grid along d shifted by the phase: neighbouring
            // rows' ends do not line up.
            double t = dir > 0 ? std::floor((t0 - phase) / step) * step + phase + step
                               : std::ceil((t0 - phase) / step) * step + phase - step;
            for (; dir > 0 ? t < t1 - 0.3 * ppm : t > t1 + 0.3 * ppm; t += dir * step)
                if (std::abs(t - t0) > 0.3 * ppm) out.add(n * c + d * t, StitchRole::fill);
            out.add(n * c + d * t1, StitchRole::fill);
            last = n * c + d * t1;
        }
    }
    return out;
}

}  // namespace satinflow
