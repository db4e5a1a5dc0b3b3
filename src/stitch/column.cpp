#include "stitch/column.hpp"

#include <algorithm>
#include <cmath>

#include "stitch/rail_loop.hpp"

namespace satinflow {
namespace {

struct Chord {
    Vec2 a, b;
};

// The region's rungs: its direction lines and its segment boundaries.
std::vector<Chord> chords_of(const ShapeDesign& s, const Region& r) {
    std::vector<Chord> out;
    for (int id : r.direction_lines) out.push_back({s.direction_lines[id].a.pos, s.direction_lines[id].b.pos});
    for (int id : r.segment_boundaries) out.push_back({s.segment_boundaries[id].a.pos, s.segment_boundaries[id].b.pos});
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// A cap is flat (a cut, nothing to sew beyond its rung) when its arc stays
// within a pixel and a half of the rung's line.
bool flat(const std::vector<Vec2>& arc, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double len = norm(d);
    if (len == 0) return false;
    double depth = 0;
    for (const Vec2& p : arc) depth = std::max(depth, std::abs(cross(d, p - a)) / len);
    return depth < 1.5;
}

// The stretch of a cap's arc farthest from its rung's line (within a
// pixel of the deepest point): a square end's edge, a round end's tip. The
// cap is sewn towards it, so a square end ends on its edge, not in a fan.
std::pair<size_t, size_t> deepest_stretch(const std::vector<Vec2>& arc, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double len = std::max(norm(d), 1e-12);
    std::vector<double> depth(arc.size());
    double deepest = 0;
    for (size_t k = 0; k < arc.size(); ++k) deepest = std::max(deepest, depth[k] = std::abs(cross(d, arc[k] - a)) / len);
    size_t i1 = 0, i2 = arc.size() - 1;
    while (i1 + 1 < arc.size() && depth[i1] < deepest - 1.0) ++i1;
    while (i2 > i1 && depth[i2] < deepest - 1.0) --i2;
    return {i1, i2};
}

std::optional<Column> simple_column(const RailLoop& loop, const std::vector<Chord>& chords) {
    const double L = loop.length();
    struct End {
        double s;
        int chord;
    };
    std::vector<End> ends;
    std::vector<std::pair<double, double>> at;  // per chord: arc positions of a and b
    for (const Chord& c : chords) {
        const double sa = loop.project(c.a), sb = loop.project(c.b);
        if (std::min(loop.forward_distance(sa, sb), loop.forward_distance(sb, sa)) < 1.0) continue;
        at.push_back({sa, sb});
    }
    if (at.empty()) return std::nullopt;
    for (int i = 0; i < int(at.size()); ++i) ends.push_back({at[i].first, i}), ends.push_back({at[i].second, i});
    std::sort(ends.begin(), ends.end(), [](const End& x, const End& y) { return x.s < y.s || (x.s == y.s && x.chord < y.chord); });
    // A cap: two neighbouring ends of one chord. With the loop cut in a
    // cap's middle, the rungs of a column nest, outermost first; rungs that
    // do not (a cut along one side, where a branch was taken off) are not
    // rungs of this column. The cap that keeps the most rungs wins.
    struct Rung {
        double lo, hi;  // forward distances from the origin
    };
    double origin = 0;
    std::vector<Rung> kept;
    for (int k = 0; k < int(ends.size()); ++k) {
        if (ends[k].chord != ends[(k + 1) % ends.size()].chord) continue;
        const double s0 = ends[k].s, s1 = ends[(k + 1) % ends.size()].s;
        const double o = s0 + loop.forward_distance(s0, s1) / 2;
        std::vector<Rung> rungs;
        for (auto [sa, sb] : at) {
            const double ua = loop.forward_distance(o, sa), ub = loop.forward_distance(o, sb);
            rungs.push_back({std::min(ua, ub), std::max(ua, ub)});
        }
        std::sort(rungs.begin(), rungs.end(),
                  [](const Rung& x, const Rung& y) { return x.lo < y.lo || (x.lo == y.lo && x.hi > y.hi); });
        // The longest chain of nested rungs (by dynamic programming: rungs
        // are few); a repeat of the previous rung does not count.
        const int n = int(rungs.size());
        std::vector<int> len(n, 1), prev(n, -1);
        auto nests = [&](const Rung& outer, const Rung& inner) {
            // Rungs may share an end (lines fanning out from one boundary point).
            return inner.lo >= outer.lo - 0.5 && inner.hi <= outer.hi + 0.5 &&
                   (inner.lo - outer.lo >= 0.5 || outer.hi - inner.hi >= 0.5);
        };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < i; ++j)
                if (nests(rungs[j], rungs[i]) && len[j] + 1 > len[i]) {
                    len[i] = len[j] + 1;
                    prev[i] = j;
                }
        int tail = 0;
        for (int i = 1; i < n; ++i)
            if (len[i] > len[tail]) tail = i;
        std::vector<Rung> chain;
        for (int i = tail; i >= 0; i = prev[i]) chain.push_back(rungs[i]);
        std::reverse(chain.begin(), chain.end());
        if (chain.size() > kept.size()) {
            kept = std::move(chain);
            origin = o;
        }
    }
    if (kept.empty()) return std::nullopt;
    Column col;
    std::vector<double> widths;
    auto pos = [&](double u) { return loop.at(origin + u); };
    for (const Rung& r : kept) widths.push_back(distance(pos(r.lo), pos(r.hi)));
    col.width_px = median(widths);
    // The cap at the origin, then between rungs, then the far cap.
    const Rung& first = kept.front();
    {
        // The arc runs from the rung's b end round the cap to its a end.
        const std::vector<Vec2> arc = loop.piece(origin + first.hi, origin + L + first.lo, true);
        if (!flat(arc, pos(first.lo), pos(first.hi))) {
            const auto [i1, i2] = deepest_stretch(arc, pos(first.lo), pos(first.hi));
            std::vector<Vec2> a(arc.begin() + long(i2), arc.end()), b(arc.begin(), arc.begin() + long(i1) + 1);
            std::reverse(b.begin(), b.end());
            col.sections.push_back({std::move(a), std::move(b)});
        }
    }
    for (size_t i = 0; i + 1 < kept.size(); ++i)
        col.sections.push_back({loop.piece(origin + kept[i].lo, origin + kept[i + 1].lo, true),
                                loop.piece(origin + kept[i].hi, origin + kept[i + 1].hi, false)});
    const Rung& last = kept.back();
    {
        // The arc runs from the rung's a end round the cap to its b end.
        const std::vector<Vec2> arc = loop.piece(origin + last.lo, origin + last.hi, true);
        if (!flat(arc, pos(last.lo), pos(last.hi))) {
            const auto [i1, i2] = deepest_stretch(arc, pos(last.lo), pos(last.hi));
            std::vector<Vec2> a(arc.begin(), arc.begin() + long(i1) + 1), b(arc.begin() + long(i2), arc.end());
            std::reverse(b.begin(), b.end());
            col.sections.push_back({std::move(a), std::move(b)});
        }
    }
    if (col.sections.empty()) {
        // Only flat caps and one rung: sew across the rung's two sides.
        col.sections.push_back({loop.piece(origin, origin + first.lo, true), loop.piece(origin, origin + first.hi, false)});
    }
    return col;
}

std::optional<Column> ring_column(const RailLoop& outer, const RailLoop& inner, const std::vector<Chord>& chords) {
    struct Rung {
        double a, b;  // on the outer loop, on the hole's
    };
    std::vector<Rung> rungs;
    for (const Chord& c : chords) {
        const double ao = distance(outer.at(outer.project(c.a)), c.a), ai = distance(inner.at(inner.project(c.a)), c.a);
        const double bo = distance(outer.at(outer.project(c.b)), c.b), bi = distance(inner.at(inner.project(c.b)), c.b);
        if (ao <= ai && bi <= bo) rungs.push_back({outer.project(c.a), inner.project(c.b)});
        else if (ai < ao && bo < bi) rungs.push_back({outer.project(c.b), inner.project(c.a)});
        // a chord with both ends on one loop does not fit a ring: ignored
    }
    if (rungs.size() < 2) return std::nullopt;
    std::sort(rungs.begin(), rungs.end(), [](const Rung& x, const Rung& y) { return x.a < y.a; });
    // The hole's ends must run round one way as the outer ends do.
    double fwd = 0, bwd = 0;
    for (size_t i = 0; i < rungs.size(); ++i) {
        const Rung &p = rungs[i], &q = rungs[(i + 1) % rungs.size()];
        fwd += inner.forward_distance(p.b, q.b);
        bwd += inner.forward_distance(q.b, p.b);
    }
    const bool forward = fwd < bwd;
    const double total = std::min(fwd, bwd);
    if (std::abs(total - inner.length()) > 0.05 * inner.length() + 2) return std::nullopt;
    Column col;
    col.ring = true;
    std::vector<double> widths;
    for (const Rung& r : rungs) widths.push_back(distance(outer.at(r.a), inner.at(r.b)));
    col.width_px = median(widths);
    for (size_t i = 0; i < rungs.size(); ++i) {
        const Rung &p = rungs[i], &q = rungs[(i + 1) % rungs.size()];
        const double da = outer.forward_distance(p.a, q.a);
        const double db = forward ? inner.forward_distance(p.b, q.b) : inner.forward_distance(q.b, p.b);
        col.sections.push_back({outer.piece(p.a, p.a + da, true), inner.piece(p.b, forward ? p.b + db : p.b - db, forward)});
    }
    return col;
}

}  // namespace

std::optional<Column> build_column(const ShapeDesign& shape, const Region& region) {
    const std::vector<Chord> chords = chords_of(shape, region);
    if (chords.empty() || region.outline.empty()) return std::nullopt;
    if (region.outline.size() == 1) {
        const RailLoop loop(region.outline[0]);
        if (loop.empty()) return std::nullopt;
        return simple_column(loop, chords);
    }
    if (region.outline.size() == 2) {
        const RailLoop outer(region.outline[0]), inner(region.outline[1]);
        if (outer.empty() || inner.empty()) return std::nullopt;
        return ring_column(outer, inner, chords);
    }
    return std::nullopt;
}

}  // namespace satinflow
