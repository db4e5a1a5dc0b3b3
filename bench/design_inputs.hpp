// Deterministic inputs in the thesis's design categories (chapter 6, Table
// 6.1) for the design benchmarks: a star (special shape), a logo of a few
// shapes (basic logo) and a logo of many shapes with more than 20 branch
// points (complex logo). Lettering comes from the authors' letter B. Shapes
// are painted in pixel coordinates with plain double arithmetic, so the
// pixels are the same wherever they are built.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"

namespace satinflow::bench {

// Pixels whose centre lies inside the polygon (even-odd rule).
inline void paint_polygon(Mask& m, const std::vector<Vec2>& pts) {
    double y0 = 1e300, y1 = -1e300;
    for (const Vec2& p : pts) y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    for (int y = std::max(0, int(std::floor(y0))); y <= std::min(m.height - 1, int(std::ceil(y1))); ++y) {
        std::vector<double> xs;
        for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
            const Vec2 a = pts[i], b = pts[j];
            if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y));
        }
        std::sort(xs.begin(), xs.end());
        for (size_t k = 0; k + 1 < xs.size(); k += 2)
            for (int x = std::max(0, int(std::ceil(xs[k]))); x < std::min<double>(m.width, xs[k + 1]); ++x) m.at(x, y) = 1;
    }
}

// Pixels within width / 2 of the segment a-b.
inline void paint_stroke(Mask& m, Vec2 a, Vec2 b, double width) {
    const double r = width / 2;
    const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - r))), x1 = std::min(m.width - 1, int(std::ceil(std::max(a.x, b.x) + r)));
    const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - r))), y1 = std::min(m.height - 1, int(std::ceil(std::max(a.y, b.y) + r)));
    const Vec2 d = b - a;
    const double len2 = std::max(1e-12, norm2(d));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const Vec2 p{double(x), double(y)};
            const double u = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
            if (norm2(p - (a + d * u)) <= r * r) m.at(x, y) = 1;
        }
}

inline void paint_ring(Mask& m, Vec2 c, double r0, double r1) {
    for (int y = std::max(0, int(c.y - r1) - 1); y <= std::min(m.height - 1, int(c.y + r1) + 1); ++y)
        for (int x = std::max(0, int(c.x - r1) - 1); x <= std::min(m.width - 1, int(c.x + r1) + 1); ++x) {
            const double d2 = norm2(Vec2{double(x), double(y)} - c);
            if (d2 >= r0 * r0 && d2 <= r1 * r1) m.at(x, y) = 1;
        }
}

inline void paint_star(Mask& m, Vec2 c, double outer, double inner, int points = 5) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 2 * points; ++k) {
        const double a = -std::numbers::pi / 2 + k * std::numbers::pi / points;
        const double r = k % 2 == 0 ? outer : inner;
        pts.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    paint_polygon(m, pts);
}

// One of six motifs, each with branch points, centred at c in a cell of
// size s: a star, a Q (ring and tail), an X, a T, an E and a Y.
inline void paint_motif(Mask& m, int kind, Vec2 c, double s) {
    const double w = 0.11 * s;
    switch (kind % 6) {
        case 0: paint_star(m, c, 0.45 * s, 0.19 * s); break;
        case 1:
            paint_ring(m, c, 0.24 * s, 0.36 * s);
            paint_stroke(m, c + Vec2{0.1, 0.15} * s, c + Vec2{0.42, 0.42} * s, w);
            break;
        case 2:
            paint_stroke(m, c - Vec2{0.38, 0.38} * s, c + Vec2{0.38, 0.38} * s, w);
            paint_stroke(m, c - Vec2{0.38, -0.38} * s, c + Vec2{0.38, -0.38} * s, w);
            break;
        case 3:
            paint_stroke(m, c + Vec2{-0.4, -0.35} * s, c + Vec2{0.4, -0.35} * s, w);
            paint_stroke(m, c + Vec2{0, -0.35} * s, c + Vec2{0, 0.42} * s, w);
            break;
        case 4:
            paint_stroke(m, c + Vec2{-0.3, -0.4} * s, c + Vec2{-0.3, 0.4} * s, w);
            for (double y : {-0.4, 0.0, 0.4}) paint_stroke(m, c + Vec2{-0.3, y} * s, c + Vec2{0.35, y} * s, w);
            break;
        default:
            paint_stroke(m, c + Vec2{0, 0.05} * s, c + Vec2{-0.35, -0.4} * s, w);
            paint_stroke(m, c + Vec2{0, 0.05} * s, c + Vec2{0.35, -0.4} * s, w);
            paint_stroke(m, c + Vec2{0, 0.05} * s, c + Vec2{0, 0.45} * s, w);
            break;
    }
}

// The star alone, 400 x 400.
inline Mask star_input() {
    Mask m(400, 400);
    paint_star(m, {200, 210}, 180, 76);
    return m;
}

// Four motifs in a row, 800 x 240.
inline Mask few_shapes_input() {
    Mask m(800, 240);
    for (int k = 0; k < 4; ++k) paint_motif(m, k + 1, {100.0 + 200 * k, 120}, 190);
    return m;
}

// A 6 x 5 grid of motifs, 1200 x 1000: 30 shapes, well over 20 branch points.
inline Mask many_shapes_input() {
    Mask m(1200, 1000);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 6; ++i) paint_motif(m, i + j, {100.0 + 200 * i, 100.0 + 200 * j}, 180);
    return m;
}

}  // namespace satinflow::bench
