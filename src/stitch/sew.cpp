// The stitch plan of a design: every region of a shape sewn in turn, each
// starting near where the last ended (satin column, fill when too wide or
// not a column, running stitch when too thin); shapes ordered so that each
// starts near the last one's end, joined by a running stitch when closer
// than jump_mm, else tied off, trimmed, jumped to and tied in. Colour layers
// are sewn one after the other, each ending with a tie-off, a trim and a
// colour change. Lengths are
// then made legal: long stitches split, stitches under min_stitch_mm
// dropped (lock stitches excepted).
#include <algorithm>
#include <cmath>

#include "geometry/crop_cell.hpp"
#include "satinflow/sew.hpp"
#include "stitch/column.hpp"
#include "stitch/fill.hpp"
#include "stitch/polyline.hpp"
#include "stitch/satin.hpp"

namespace satinflow {
namespace {

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0 ? v / n : Vec2{1, 0};
}

bool inside(const ShapeDesign& s, Vec2 p) {
    const std::optional<Pixel> c = crop_cell(p, s.origin, s.width, s.height);
    return c && s.labels[size_t(c->y) * size_t(s.width) + size_t(c->x)] >= 0;
}

// Whether the straight way from a to b stays in the shape.
bool straight_inside(const ShapeDesign& s, Vec2 a, Vec2 b) {
    const int n = std::max(1, int(std::ceil(distance(a, b))));
    for (int k = 0; k <= n; ++k)
        if (!inside(s, a + (b - a) * (double(k) / n))) return false;
    return true;
}

// Whether a column's stitching stays in the shape: a column built on rungs
// that pair the wrong sides would cross a hole or the background.
bool stays_inside(const ShapeDesign& s, const NeedlePath& p) {
    // Within a pixel of the shape counts as in: rails run on its outline.
    auto near = [&](Vec2 q) {
        return inside(s, q) || inside(s, q + Vec2{1, 0}) || inside(s, q - Vec2{1, 0}) || inside(s, q + Vec2{0, 1}) ||
               inside(s, q - Vec2{0, 1});
    };
    int legs = 0, out = 0;
    for (size_t k = 1; k < p.points.size(); ++k) {
        ++legs;
        const Vec2 a = p.points[k - 1], b = p.points[k];
        if (!near((a + b) * 0.5) || !near(a * 0.75 + b * 0.25) || !near(a * 0.25 + b * 0.75)) ++out;
    }
    return out <= legs / 100;
}

// Whether p lies within `tol` pixels of the shape (a shape pixel is the
// unit square around its centre).
bool within(const ShapeDesign& s, Vec2 p, double tol) {
    if (inside(s, p)) return true;
    const double lx = p.x - s.origin.x, ly = p.y - s.origin.y, m = tol + 1;
    if (!(lx > -m && ly > -m && lx < s.width + m && ly < s.height + m)) return false;  // also keeps the ints below small
    const int r = int(std::ceil(tol + 0.5));
    const int cx = int(std::lround(p.x)), cy = int(std::lround(p.y));
    for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x) {
            const Vec2 c{double(x), double(y)};
            const double dx = std::max(0.0, std::abs(p.x - c.x) - 0.5), dy = std::max(0.0, std::abs(p.y - c.y) - 0.5);
            if (dx * dx + dy * dy <= tol * tol && inside(s, c)) return true;
        }
    return false;
}

// Needle points farther off the shape than `tol` (where a rail strays, at
// a thin tip) are pulled back along their stitch towards the point before.
void pull_inside(const ShapeDesign& s, NeedlePath& path, double tol) {
    for (size_t k = 1; k < path.points.size(); ++k) {
        Vec2& p = path.points[k];
        if (within(s, p, tol)) continue;
        const Vec2 q = path.points[k - 1];
        const int steps = std::max(1, int(std::ceil(distance(p, q) * 2)));
        for (int i = 1; i <= steps && !within(s, p, tol); ++i) p = path.points[k] + (q - path.points[k]) * (double(i) / steps);
    }
}

// A region's stitching, made once: one or two ways to sew it (a column from
// either end).
struct RegionPlan {
    std::vector<NeedlePath> ways;
    // The way whose start is nearest to p, and that distance.
    std::pair<const NeedlePath*, double> nearest(Vec2 p) const {
        const NeedlePath* best = nullptr;
        double d = 1e300;
        for (const auto& w : ways)
            if (!w.points.empty() && distance(w.points.front(), p) < d) {
                d = distance(w.points.front(), p);
                best = &w;
            }
        return {best, d};
    }
};

RegionPlan plan_region(const ShapeDesign& s, const Region& r, const StitchOptions& o, double ppm) {
    RegionPlan plan;
    const std::optional<Column> col = build_column(s, r);
    if (col && col->width_px < o.min_satin_width_mm * ppm && !r.outline.empty()) {
        NeedlePath out;
        std::vector<Vec2> loop = r.outline[0];
        loop.push_back(loop.front());
        for (const Vec2& p : Polyline(loop).running(o.running_stitch_mm * ppm)) out.add(p, StitchRole::running);
        plan.ways.push_back(std::move(out));
        return plan;
    }
    if (col && (col->width_px <= o.max_satin_width_mm * ppm || o.wide == WideRegion::split_satin)) {
        NeedlePath fwd = sew_column(*col, o, ppm, false);
        NeedlePath back = sew_column(*col, o, ppm, true);
        // Pull compensation may take a needle point past the edge by half
        // its width; a little more is tolerated (embroidery.md: 0.2 mm).
        const double tol = (o.pull_compensation_mm / 2 + 0.15) * ppm;
        pull_inside(s, fwd, tol);
        pull_inside(s, back, tol);
        if (!fwd.points.empty() && !back.points.empty() && stays_inside(s, fwd)) {
            plan.ways.push_back(std::move(fwd));
            plan.ways.push_back(std::move(back));
            return plan;
        }
        // Not a column after all: filled.
    }
    plan.ways.push_back(tatami_fill(r.outline, region_direction(s, r), o, ppm));
    return plan;
}

// A shape's regions, each planned once.
struct ShapePlan {
    const ShapeDesign* shape = nullptr;
    std::vector<RegionPlan> regions;
    // Where sewing it from p would start, and how far that is.
    double nearest_start(Vec2 p) const {
        double d = 1e300;
        for (const auto& r : regions) d = std::min(d, r.nearest(p).second);
        return d;
    }
};

// All regions of a shape, each next one the unsewn neighbour (else any
// unsewn region) whose stitching starts nearest.
NeedlePath sew_shape(const ShapePlan& sp, Vec2 from, const StitchOptions& o, double ppm) {
    const ShapeDesign& s = *sp.shape;
    NeedlePath out;
    std::vector<char> done(s.regions.size(), 0);
    Vec2 at = from;
    int current = -1;
    for (size_t count = 0; count < s.regions.size(); ++count) {
        std::vector<int> candidates;
        if (current >= 0)
            for (int nb : s.regions[current].neighbours)
                if (!done[nb]) candidates.push_back(nb);
        if (candidates.empty())
            for (size_t k = 0; k < s.regions.size(); ++k)
                if (!done[k]) candidates.push_back(int(k));
        int best = -1;
        const NeedlePath* best_path = nullptr;
        double best_d = 1e300;
        for (int k : candidates) {
            const auto [path, d] = sp.regions[k].nearest(at);
            if (!path) {
                done[k] = 1;
                continue;
            }
            if (d < best_d) {
                best_d = d;
                best = k;
                best_path = path;
            }
        }
        if (best < 0) break;
        done[best] = 1;
        current = best;
        NeedlePath next = *best_path;
        // Travel to it inside the shape, else jump.
        if (!out.points.empty()) {
            const Vec2 start = next.points.front();
            if (straight_inside(s, at, start)) {
                const auto run = Polyline({at, start}).running(o.running_stitch_mm * ppm);
                for (size_t k = 1; k + 1 < run.size(); ++k) out.add(run[k], StitchRole::travel);
            } else {
                next.roles.front() = StitchRole::jump;
            }
        }
        out.append(next);
        at = out.points.back();
    }
    return out;
}

// Where lock stitches at p go: towards the first of `pts` (walked from
// `from` by `step`) at least `len` away, else the farthest of them, and no
// farther than it, so they stay on stitching already there or to come.
std::pair<Vec2, double> towards(const std::vector<Vec2>& pts, int from, int step, Vec2 p, double len) {
    Vec2 far = p;
    for (int k = from; k >= 0 && k < int(pts.size()); k += step) {
        if (distance(pts[k], p) >= len) return {unit(pts[k] - p), len};
        if (distance(pts[k], p) > distance(far, p)) far = pts[k];
    }
    return {unit(far - p), distance(far, p)};
}

// Lock stitches: back and forth along `dir` from p, ending at p.
void lock(StitchPlan& plan, Vec2 p, std::pair<Vec2, double> way) {
    const auto [dir, len] = way;
    if (len <= 0) return;
    for (int k = 0; k < 2; ++k) {
        plan.stitches.push_back({p + dir * len, StitchCommand::stitch, StitchRole::lock});
        plan.stitches.push_back({p, StitchCommand::stitch, StitchRole::lock});
    }
}

// Lock stitches back along the stitching just sewn, then a trim.
void tie_off(StitchPlan& plan, double len) {
    // A jump with nothing sewn after it leads nowhere.
    while (plan.stitches.size() > 1 && plan.stitches.back().command == StitchCommand::jump) plan.stitches.pop_back();
    const Vec2 end = plan.stitches.back().at;
    // The stitching just sewn, back to where it began (a jump's landing).
    std::vector<Vec2> recent;
    for (size_t k = plan.stitches.size(); k-- > 0 && recent.size() < 64;) {
        if (plan.stitches[k].command == StitchCommand::trim || plan.stitches[k].command == StitchCommand::color_change) break;
        recent.push_back(plan.stitches[k].at);
        if (plan.stitches[k].command == StitchCommand::jump) break;
    }
    lock(plan, end, towards(recent, 0, 1, end, len));
    plan.stitches.push_back({end, StitchCommand::trim, StitchRole::jump});
}

// Splits stitches over the limit and drops those under the minimum.
std::vector<Stitch> legal_lengths(const std::vector<Stitch>& in, const StitchOptions& o) {
    std::vector<Stitch> out;
    Vec2 at{0, 0};
    bool have = false;
    for (const Stitch& st : in) {
        if (st.command != StitchCommand::stitch) {
            out.push_back(st);
            if (st.command == StitchCommand::jump) at = st.at, have = true;
            continue;
        }
        const double len = have ? distance(at, st.at) : 0;
        if (have && len < o.min_stitch_mm && st.role != StitchRole::lock) continue;
        if (have && len > o.max_stitch_mm) {
            const int n = int(std::ceil(len / o.max_stitch_mm));
            for (int k = 1; k < n; ++k) out.push_back({at + (st.at - at) * (double(k) / n), StitchCommand::stitch, st.role});
        }
        out.push_back(st);
        at = st.at;
        have = true;
    }
    return out;
}

// Reading order of shapes: lines are runs of shapes whose vertical middles
// fall within the line's extent so far (taken top down), each line left to
// right by the shapes' horizontal middles.
std::vector<int> reading_order(const Design& d) {
    struct Box {
        int shape;
        double x, y, y0, y1;
    };
    std::vector<Box> boxes;
    for (size_t k = 0; k < d.shapes.size(); ++k) {
        const ShapeDesign& s = d.shapes[k];
        boxes.push_back({int(k), s.origin.x + s.width / 2.0, s.origin.y + s.height / 2.0, double(s.origin.y),
                         double(s.origin.y + s.height)});
    }
    std::stable_sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.y < b.y; });
    std::vector<int> order;
    for (size_t i = 0; i < boxes.size();) {
        size_t j = i + 1;
        double y1 = boxes[i].y1;
        while (j < boxes.size() && boxes[j].y <= y1) y1 = std::max(y1, boxes[j++].y1);
        std::stable_sort(boxes.begin() + i, boxes.begin() + j, [](const Box& a, const Box& b) { return a.x < b.x; });
        for (size_t k = i; k < j; ++k) order.push_back(boxes[k].shape);
        i = j;
    }
    return order;
}

}  // namespace

StitchPlan sew_design(const Design& d, const StitchOptions& o) {
    StitchPlan plan;
    const double ppm = d.px_per_mm;
    plan.width_mm = d.working_width / ppm;
    plan.height_mm = d.working_height / ppm;
    const double lock_len = 0.7;

    std::vector<ShapePlan> shapes(d.shapes.size());
    for (size_t k = 0; k < d.shapes.size(); ++k) {
        shapes[k].shape = &d.shapes[k];
        for (const auto& r : d.shapes[k].regions) shapes[k].regions.push_back(plan_region(d.shapes[k], r, o, ppm));
    }
    // A design without layers (written by hand or by an older version) is
    // one layer in the default thread.
    const int layers = std::max<int>(1, int(d.layers.size()));
    auto layer_of = [&](size_t k) { return d.layers.empty() ? 0 : d.shapes[k].layer; };
    std::vector<char> done(d.shapes.size(), 0);
    const std::vector<int> reading = o.order == ShapeOrder::reading ? reading_order(d) : std::vector<int>{};
    Vec2 at{0, 0};  // pixels
    bool started = false;
    for (int layer = 0; layer < layers; ++layer) {
        bool layer_started = false;
        for (size_t count = 0; count < d.shapes.size(); ++count) {
            // The unsewn shape of this layer next in reading order, or whose
            // stitching starts nearest.
            int best = -1;
            double best_d = 1e300;
            if (reading.empty()) {
                for (size_t k = 0; k < d.shapes.size(); ++k) {
                    if (done[k] || layer_of(k) != layer) continue;
                    const double dist = shapes[k].nearest_start(at);
                    if (dist < best_d) {
                        best_d = dist;
                        best = int(k);
                    }
                }
            } else {
                for (int k : reading)
                    if (!done[k] && layer_of(k) == layer) {
                        best = k;
                        best_d = shapes[k].nearest_start(at);
                        break;
                    }
            }
            if (best < 0) break;
            done[best] = 1;
            const NeedlePath best_path = sew_shape(shapes[best], at, o, ppm);
            if (best_path.points.empty()) continue;
            if (!layer_started) {
                // A new thread: the last one tied off and trimmed, then the change.
                if (started) {
                    tie_off(plan, lock_len);
                    plan.stitches.push_back({plan.stitches.back().at, StitchCommand::color_change, StitchRole::jump});
                }
                plan.threads.push_back(d.layers.empty() ? o.thread : d.layers[layer].thread);
            }
            const auto& pts = best_path.points;
            const Vec2 first = pts.front() / ppm;
            if (layer_started && best_d / ppm < o.jump_mm) {
                // Close enough: sewn straight through.
                plan.stitches.push_back({first, StitchCommand::stitch, StitchRole::travel});
            } else {
                if (layer_started) tie_off(plan, lock_len);
                plan.stitches.push_back({first, StitchCommand::jump, StitchRole::jump});
                std::vector<Vec2> mm;
                for (size_t k = 0; k < std::min<size_t>(pts.size(), 64); ++k) mm.push_back(pts[k] / ppm);
                lock(plan, first, towards(mm, 1, 1, first, lock_len));
            }
            for (size_t k = 1; k < pts.size(); ++k) {
                const bool jump = best_path.roles[k] == StitchRole::jump;
                plan.stitches.push_back({pts[k] / ppm, jump ? StitchCommand::jump : StitchCommand::stitch, best_path.roles[k]});
            }
            at = pts.back();
            started = layer_started = true;
        }
    }
    if (started) tie_off(plan, lock_len);
    if (plan.threads.empty()) plan.threads = {d.layers.empty() ? o.thread : d.layers.front().thread};
    plan.stitches = legal_lengths(plan.stitches, o);
    return plan;
}

}  // namespace satinflow
