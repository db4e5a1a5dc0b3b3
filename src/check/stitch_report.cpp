// Measures a stitch plan against its design. The shapes are merged into one
// mask over their bounding box (1 byte a pixel); coverage marks the pixels
// under each segment's band row by row, spill searches a grid of the
// shapes' boundary pixels, and the density count searches a grid of needle
// points sorted by cell.
#include "check/stitch_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include "io/design_json.hpp"
#include "preview/clip_segment.hpp"
#include "preview/stitch_segments.hpp"
#include "satinflow/error.hpp"

namespace satinflow {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The rules of ../shared/reference/embroidery.md.
constexpr double thread_width_mm = 0.4;
constexpr double short_stitch_mm = 0.3;
constexpr double spot_radius_mm = 0.5;
constexpr int hot_neighbours = 6;
constexpr int warm_neighbours = 3;
constexpr double stitches_per_minute = 800;

// Every shape pixel of the design, in working-image pixels.
struct ShapeMask {
    int ox = 0, oy = 0, width = 0, height = 0;
    std::vector<uint8_t> v;  // 0 background, 1 shape, 2 shape under thread
    int64_t pixels = 0;

    bool shape(int x, int y) const {
        x -= ox, y -= oy;
        return x >= 0 && y >= 0 && x < width && y < height && v[size_t(y) * width + x] != 0;
    }
};

// A design file may put a shape's crop anywhere an int reaches: the box of
// all crops is found in 64 bits, and refused beyond 2^30 pixels from the
// origin (so that it, its ends and its neighbours stay ints) or over the
// file's limit of label pixels (the mask takes a byte a pixel).
constexpr int64_t max_mask_coordinate = int64_t(1) << 30;

ShapeMask shape_mask(const Design& design) {
    ShapeMask m;
    int64_t x0 = std::numeric_limits<int64_t>::max(), y0 = x0, x1 = std::numeric_limits<int64_t>::min(), y1 = x1;
    for (const ShapeDesign& s : design.shapes) {
        if (s.width < 0 || s.height < 0 || s.labels.size() != size_t(s.width) * size_t(s.height))
            throw InputError("stitch report: shape " + std::to_string(s.index) +
                             ": the label image does not match its size");
        if (s.labels.empty()) continue;
        x0 = std::min<int64_t>(x0, s.origin.x), y0 = std::min<int64_t>(y0, s.origin.y);
        x1 = std::max(x1, int64_t(s.origin.x) + s.width), y1 = std::max(y1, int64_t(s.origin.y) + s.height);
    }
    if (x0 > x1) return m;
    if (x0 < -max_mask_coordinate || y0 < -max_mask_coordinate || x1 > max_mask_coordinate ||
        y1 > max_mask_coordinate)
        throw InputError("stitch report: a shape lies more than 2^30 pixels from the working image's origin");
    if ((x1 - x0) * (y1 - y0) > design_max_total_label_pixels)
        throw InputError("stitch report: the shapes span " + std::to_string(x1 - x0) + " x " +
                         std::to_string(y1 - y0) + " pixels, over the limit of " +
                         std::to_string(design_max_total_label_pixels));
    m.ox = int(x0), m.oy = int(y0), m.width = int(x1 - x0), m.height = int(y1 - y0);
    m.v.assign(size_t(m.width) * m.height, 0);
    for (const ShapeDesign& s : design.shapes)
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x)
                if (s.labels[size_t(y) * s.width + x] >= 0)
                    m.v[size_t(y + s.origin.y - m.oy) * m.width + (x + s.origin.x - m.ox)] = 1;
    for (uint8_t b : m.v) m.pixels += b;
    return m;
}

// The x range (possibly empty: lo > hi) where the row y meets the band of
// radius r around the segment a-b: the union of the two end disks and the
// strip between them, an interval because the band is convex.
void band_row(Vec2 a, Vec2 b, double r, double y, double& lo, double& hi) {
    lo = inf, hi = -inf;
    for (Vec2 c : {a, b}) {
        const double dy = y - c.y;
        if (std::abs(dy) > r) continue;
        const double half = std::sqrt(r * r - dy * dy);
        lo = std::min(lo, c.x - half), hi = std::max(hi, c.x + half);
    }
    const Vec2 d = b - a;
    const double len2 = norm2(d);
    if (len2 == 0) return;
    // Points (x, y) with 0 <= dot(p - a, d) <= len2 and |cross(d, p - a)| <= r |d|;
    // both are linear in x: k x + c.
    double slo = -inf, shi = inf;
    auto clip = [&](double k, double c, double from, double to) {
        if (k == 0) {
            if (c < from || c > to) slo = inf, shi = -inf;
            return;
        }
        double u = (from - c) / k, w = (to - c) / k;
        if (u > w) std::swap(u, w);
        slo = std::max(slo, u), shi = std::min(shi, w);
    };
    const double rl = r * std::sqrt(len2);
    clip(d.x, -d.x * a.x + d.y * (y - a.y), 0, len2);
    clip(-d.y, d.x * (y - a.y) + d.y * a.x, -rl, rl);
    if (slo <= shi) lo = std::min(lo, slo), hi = std::max(hi, shi);
}

// Marks the shape pixels whose centre lies in the segment's band (a, b, r in
// working pixels).
void cover(ShapeMask& m, Vec2 a, Vec2 b, double r) {
    const double fy0 = std::ceil(std::min(a.y, b.y) - r), fy1 = std::floor(std::max(a.y, b.y) + r);
    const double y0 = std::max(fy0, double(m.oy)), y1 = std::min(fy1, double(m.oy + m.height - 1));
    for (double y = y0; y <= y1; ++y) {
        double lo, hi;
        band_row(a, b, r, y, lo, hi);
        lo = std::max(std::ceil(lo), double(m.ox));
        hi = std::min(std::floor(hi), double(m.ox + m.width - 1));
        if (lo > hi) continue;
        uint8_t* row = m.v.data() + size_t(int(y) - m.oy) * m.width;
        for (int x = int(lo) - m.ox; x <= int(hi) - m.ox; ++x)
            if (row[x] == 1) row[x] = 2;
    }
}

// Distance from a point to the shape: the nearest unit square of a boundary
// pixel (a shape pixel with a 4-neighbour outside), found by rings of cells
// near the shapes and by a pass over all cells far from them.
class ShapeDistance {
public:
    explicit ShapeDistance(const ShapeMask& m) : m_(m) {
        nx_ = (m.width + cell - 1) / cell, ny_ = (m.height + cell - 1) / cell;
        start_.assign(size_t(nx_) * ny_ + 1, 0);
        auto boundary = [&](int x, int y) {
            return m.shape(x, y) && !(m.shape(x - 1, y) && m.shape(x + 1, y) && m.shape(x, y - 1) &&
                                      m.shape(x, y + 1));
        };
        auto cell_of = [&](int x, int y) { return size_t((y - m.oy) / cell) * nx_ + (x - m.ox) / cell; };
        for (int y = m.oy; y < m.oy + m.height; ++y)
            for (int x = m.ox; x < m.ox + m.width; ++x)
                if (boundary(x, y)) ++start_[cell_of(x, y) + 1];
        for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
        pixels_.resize(start_.back());
        std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
        for (int y = m.oy; y < m.oy + m.height; ++y)
            for (int x = m.ox; x < m.ox + m.width; ++x)
                if (boundary(x, y)) pixels_[fill[cell_of(x, y)]++] = {x, y};
    }

    // 0 inside the shape (the pixel the point falls in is a shape pixel).
    double operator()(Vec2 q) const {
        const double px = std::floor(q.x + 0.5), py = std::floor(q.y + 0.5);
        if (px >= m_.ox && py >= m_.oy && px < m_.ox + m_.width && py < m_.oy + m_.height &&
            m_.shape(int(px), int(py)))
            return 0;
        // Cell coordinates relative to the grid, clamped so far points stay integers.
        const double fx = std::clamp(std::floor((q.x - m_.ox) / cell), -1e9, 1e9);
        const double fy = std::clamp(std::floor((q.y - m_.oy) / cell), -1e9, 1e9);
        const int64_t cx = int64_t(fx), cy = int64_t(fy);
        const int64_t reach = std::max({-cx, cx - (nx_ - 1), -cy, cy - (ny_ - 1), int64_t(0)});
        return reach <= 2 ? rings(q, cx, cy) : scan(q);
    }

private:
    static constexpr int cell = 16;

    double in_cell(Vec2 q, int64_t i, double best) const {
        for (uint32_t k = start_[i]; k < start_[i + 1]; ++k) {
            const double dx = std::max(0.0, std::abs(q.x - pixels_[k].x) - 0.5);
            const double dy = std::max(0.0, std::abs(q.y - pixels_[k].y) - 0.5);
            best = std::min(best, std::sqrt(dx * dx + dy * dy));
        }
        return best;
    }

    // Rings of cells around the point's cell; a cell k rings out is at least
    // (k - 1) cells + half a pixel away.
    double rings(Vec2 q, int64_t cx, int64_t cy) const {
        const int64_t last = std::max({cx, nx_ - 1 - cx, cy, ny_ - 1 - cy});
        double best = inf;
        for (int64_t k = 0; k <= last && best > (k - 1) * double(cell) - 0.5; ++k) {
            for (int64_t y = std::max<int64_t>(cy - k, 0); y <= std::min<int64_t>(cy + k, ny_ - 1); ++y) {
                const bool edge = y == cy - k || y == cy + k;
                for (int64_t x = cx - k; x <= cx + k; x += edge ? 1 : 2 * k) {
                    if (x >= 0 && x < nx_) best = in_cell(q, y * nx_ + x, best);
                    if (k == 0) break;
                }
            }
        }
        return best;
    }

    // Far from the grid: the nearest non-empty cell gives a bound, then only
    // cells that could beat it are searched.
    double box_distance(Vec2 q, int64_t i) const {
        const double x0 = m_.ox + double(i % nx_) * cell - 0.5, y0 = m_.oy + double(i / nx_) * cell - 0.5;
        const double dx = std::max({0.0, x0 - q.x, q.x - (x0 + cell)});
        const double dy = std::max({0.0, y0 - q.y, q.y - (y0 + cell)});
        return std::sqrt(dx * dx + dy * dy);
    }
    double scan(Vec2 q) const {
        const int64_t cells = int64_t(nx_) * ny_;
        int64_t nearest = -1;
        double nearest_d = inf;
        for (int64_t i = 0; i < cells; ++i)
            if (start_[i] != start_[i + 1] && box_distance(q, i) < nearest_d) nearest = i, nearest_d = box_distance(q, i);
        if (nearest < 0) return inf;
        double best = in_cell(q, nearest, inf);
        for (int64_t i = 0; i < cells; ++i)
            if (start_[i] != start_[i + 1] && box_distance(q, i) < best) best = in_cell(q, i, best);
        return best;
    }

    const ShapeMask& m_;
    int64_t nx_ = 0, ny_ = 0;
    std::vector<uint32_t> start_;  // cell i's pixels: pixels_[start_[i] .. start_[i + 1])
    std::vector<Pixel> pixels_;
};

// Linear between the sorted values.
double percentile(const std::vector<double>& sorted, double p) {
    const double pos = p * double(sorted.size() - 1);
    const size_t i = size_t(pos);
    if (i + 1 >= sorted.size()) return sorted.back();
    return sorted[i] + (pos - double(i)) * (sorted[i + 1] - sorted[i]);
}

// Needle points with at least `warm` / `hot` others within `radius`, by
// cells of the radius's size sorted row by row: only the 3 x 3 cells around
// a point can hold its neighbours. Counting stops at `hot`, so even a pile
// of needle points on one spot costs linear time.
void count_spots(const std::vector<Vec2>& points, double radius, int warm, int hot, int& warm_out,
                 int& hot_out) {
    struct Entry {
        int64_t cy, cx;
        uint32_t i;
        bool operator<(const Entry& o) const { return cy != o.cy ? cy < o.cy : cx < o.cx; }
    };
    auto cell = [&](double v) { return int64_t(std::clamp(std::floor(v / radius), -1e15, 1e15)); };
    std::vector<Entry> e(points.size());
    for (size_t i = 0; i < points.size(); ++i) e[i] = {cell(points[i].y), cell(points[i].x), uint32_t(i)};
    std::sort(e.begin(), e.end());
    const double r2 = radius * radius;
    warm_out = hot_out = 0;
    for (const Entry& p : e) {
        const Vec2 q = points[p.i];
        int n = 0;
        for (int64_t dy = -1; dy <= 1 && n < hot; ++dy) {
            auto first = std::lower_bound(e.begin(), e.end(), Entry{p.cy + dy, p.cx - 1, 0});
            auto end = std::upper_bound(first, e.end(), Entry{p.cy + dy, p.cx + 1, 0});
            for (auto it = first; it != end && n < hot; ++it)
                if (it->i != p.i && norm2(points[it->i] - q) <= r2) ++n;
        }
        warm_out += n >= warm;
        hot_out += n >= hot;
    }
}

}  // namespace

StitchReport measure_stitches(const StitchPlan& plan, const Design& design) {
    const double ppm = design.px_per_mm;
    if (!(std::isfinite(ppm) && ppm > 0 && ppm <= 1e6))
        throw InputError("stitch report: px_per_mm must be positive and at most 1e6");
    // Finite and near enough that no difference or pixel position overflows.
    for (const Stitch& s : plan.stitches)
        if (!(std::abs(s.at.x) <= 1e9 && std::abs(s.at.y) <= 1e9))
            throw InputError("stitch report: a stitch position is not finite or beyond 1000 km");

    StitchReport r;
    bool after_jump = false;
    std::vector<Vec2> needles, sewn;  // every needle point; those but the lock stitches'
    for (const Stitch& s : plan.stitches) {
        switch (s.command) {
            case StitchCommand::stitch:
                ++r.stitches, needles.push_back(s.at);
                if (s.role != StitchRole::lock) sewn.push_back(s.at);
                break;
            case StitchCommand::jump: r.jumps += !after_jump; break;
            case StitchCommand::trim: ++r.trims; break;
            case StitchCommand::color_change: ++r.color_changes; break;
        }
        after_jump = s.command == StitchCommand::jump;
    }

    ShapeMask mask = shape_mask(design);
    const double band_mm = thread_width_mm / 2;
    // The mask's pixel squares in mm, widened by the band.
    Box near_mask;
    near_mask.add({(mask.ox - 0.5) / ppm - band_mm, (mask.oy - 0.5) / ppm - band_mm});
    near_mask.add({(mask.ox + mask.width - 0.5) / ppm + band_mm, (mask.oy + mask.height - 0.5) / ppm + band_mm});
    std::vector<double> lengths;
    for_each_stitch_segment(plan, [&](StitchSegment s) {
        const double len = distance(s.a, s.b);
        lengths.push_back(len);
        r.thread_mm += len;
        r.short_stitches += len < short_stitch_mm && s.role != StitchRole::lock;
        if (mask.pixels > 0 && clip_segment(s.a, s.b, near_mask)) cover(mask, s.a * ppm, s.b * ppm, band_mm * ppm);
    });

    if (mask.pixels > 0) {
        int64_t covered = 0;
        for (uint8_t b : mask.v) covered += b == 2;
        r.coverage = double(covered) / double(mask.pixels);
        const ShapeDistance to_shape(mask);
        double spill = 0;
        for (Vec2 p : needles) spill = std::max(spill, to_shape(p * ppm));
        r.spill_mm = spill / ppm;
    }

    if (!lengths.empty()) {
        std::sort(lengths.begin(), lengths.end());
        r.min_stitch_mm = lengths.front();
        r.max_stitch_mm = lengths.back();
        r.p01_stitch_mm = percentile(lengths, 0.01);
        r.p99_stitch_mm = percentile(lengths, 0.99);
    }
    // Tie-ins and tie-offs are a pile of stitches by design: density counts
    // the needle points of everything else.
    count_spots(sewn, spot_radius_mm, warm_neighbours, hot_neighbours, r.warm_spots, r.hot_spots);
    r.sewing_minutes = r.stitches / stitches_per_minute;
    return r;
}

nlohmann::json stitch_report_to_json(const StitchReport& r) {
    return nlohmann::json{{"coverage", r.coverage},
                          {"spill_mm", r.spill_mm},
                          {"min_stitch_mm", r.min_stitch_mm},
                          {"max_stitch_mm", r.max_stitch_mm},
                          {"p01_stitch_mm", r.p01_stitch_mm},
                          {"p99_stitch_mm", r.p99_stitch_mm},
                          {"short_stitches", r.short_stitches},
                          {"hot_spots", r.hot_spots},
                          {"warm_spots", r.warm_spots},
                          {"stitches", r.stitches},
                          {"jumps", r.jumps},
                          {"trims", r.trims},
                          {"color_changes", r.color_changes},
                          {"thread_mm", r.thread_mm},
                          {"sewing_minutes", r.sewing_minutes}};
}

std::string stitch_report_text(const StitchReport& r) {
    char buf[512];
    std::string s;
    std::snprintf(buf, sizeof buf, "coverage %.1f %%, spill %.2f mm\n", r.coverage * 100, r.spill_mm);
    s += buf;
    std::snprintf(buf, sizeof buf,
                  "stitch length %.2f mm (min), %.2f (1 %%), %.2f (99 %%), %.2f (max); %d under %.1f mm\n",
                  r.min_stitch_mm, r.p01_stitch_mm, r.p99_stitch_mm, r.max_stitch_mm, r.short_stitches,
                  short_stitch_mm);
    s += buf;
    std::snprintf(buf, sizeof buf, "%d hot spots, %d warm spots (%d / %d other needle points within %.1f mm)\n",
                  r.hot_spots, r.warm_spots, hot_neighbours, warm_neighbours, spot_radius_mm);
    s += buf;
    std::snprintf(buf, sizeof buf,
                  "%d stitches, %d jumps, %d trims, %d colour changes; %.2f m of thread, %.1f minutes at %.0f a minute\n",
                  r.stitches, r.jumps, r.trims, r.color_changes, r.thread_mm / 1000, r.sewing_minutes,
                  stitches_per_minute);
    s += buf;
    return s;
}

}  // namespace satinflow
