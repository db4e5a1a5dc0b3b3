// A deterministic synthetic test shape for the benchmarks, shared by
// satinflow_bench and satinflow_stage_times (which also writes it as PNG for
// the Python peers, so every tool sees exactly the same pixels).
//
// The shape is defined in the unit square and scaled to n x n pixels: a 4 x 4
// grid of thick rings (holes) joined to their neighbours by bars (so the space
// between four rings is a hole too), a thin diagonal cross through the whole
// grid reaching nearly to the corners, disks at the inner grid corners with tapered limbs (end points), and a
// thick sine wave across the middle (curves). It is one 8-connected shape
// covering roughly 40 % of the image, with a bounding box close to the whole
// image, so the per-shape crop is about the full image at every size.
//
// Pixel (x, y) is in the shape when its centre ((x + 0.5) / n, (y + 0.5) / n)
// lies in the union of the primitives. Only plain double arithmetic is used,
// so the mask is the same for a given n wherever it is built.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow::bench {

namespace detail {

// Sets the mask pixels whose centres lie in an annulus r_in <= |p - c| <= r_out.
inline void paint_annulus(Mask& m, double cx, double cy, double r_in, double r_out) {
    const int n = m.width;
    const double s = n;
    const int x0 = std::max(0, int(std::floor((cx - r_out) * s)) - 1);
    const int x1 = std::min(n - 1, int(std::ceil((cx + r_out) * s)) + 1);
    const int y0 = std::max(0, int(std::floor((cy - r_out) * s)) - 1);
    const int y1 = std::min(n - 1, int(std::ceil((cy + r_out) * s)) + 1);
    const double ri2 = r_in * r_in, ro2 = r_out * r_out;
    for (int y = y0; y <= y1; ++y) {
        const double v = (y + 0.5) / s - cy;
        for (int x = x0; x <= x1; ++x) {
            const double u = (x + 0.5) / s - cx;
            const double d2 = u * u + v * v;
            if (d2 <= ro2 && d2 >= ri2) m.at(x, y) = 1;
        }
    }
}

// Sets the pixels within a tapered capsule: the points whose distance to the
// segment a-b is at most the radius interpolated linearly from ra (at a) to
// rb (at b) at their projection on the segment.
inline void paint_capsule(Mask& m, double ax, double ay, double bx, double by, double ra,
                          double rb) {
    const int n = m.width;
    const double s = n;
    const double r = std::max(ra, rb);
    const int x0 = std::max(0, int(std::floor((std::min(ax, bx) - r) * s)) - 1);
    const int x1 = std::min(n - 1, int(std::ceil((std::max(ax, bx) + r) * s)) + 1);
    const int y0 = std::max(0, int(std::floor((std::min(ay, by) - r) * s)) - 1);
    const int y1 = std::min(n - 1, int(std::ceil((std::max(ay, by) + r) * s)) + 1);
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y) {
        const double py = (y + 0.5) / s;
        for (int x = x0; x <= x1; ++x) {
            const double px = (x + 0.5) / s;
            double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const double qx = ax + t * dx - px, qy = ay + t * dy - py;
            const double rad = ra + t * (rb - ra);
            if (qx * qx + qy * qy <= rad * rad) m.at(x, y) = 1;
        }
    }
}

}  // namespace detail

// The synthetic shape at n x n pixels (n >= 64 gives a meaningful shape).
inline Mask synthetic_mask(int n) {
    using detail::paint_annulus;
    using detail::paint_capsule;
    Mask m(n, n);
    const double cell = 0.25;
    const double r_out = 0.08, r_in = 0.045;

    // Rings on a 4 x 4 grid, joined to their right and lower neighbours.
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double cx = (i + 0.5) * cell, cy = (j + 0.5) * cell;
            paint_annulus(m, cx, cy, r_in, r_out);
            if (i < 3) paint_capsule(m, cx + r_out - 0.01, cy, cx + cell - r_out + 0.01, cy, 0.012, 0.012);
            if (j < 3) paint_capsule(m, cx, cy + r_out - 0.01, cx, cy + cell - r_out + 0.01, 0.012, 0.012);
        }

    // A thin cross along both diagonals (through the rings' holes).
    // It runs almost to the image corners, so the shape's crop is about the
    // whole image.
    paint_capsule(m, 0.015, 0.015, 0.985, 0.985, 0.007, 0.007);
    paint_capsule(m, 0.015, 0.985, 0.985, 0.015, 0.007, 0.007);

    // Disks at the inner grid corners, each with two tapered limbs; the ones
    // off the diagonals hang from the bar above by a short neck.
    for (int l = 1; l <= 3; ++l)
        for (int k = 1; k <= 3; ++k) {
            const double cx = k * cell, cy = l * cell;
            paint_annulus(m, cx, cy, 0.0, 0.04);
            paint_capsule(m, cx + 0.03, cy, cx + 0.085, cy + 0.01, 0.018, 0.004);
            paint_capsule(m, cx - 0.03, cy, cx - 0.085, cy - 0.01 * (k - 2), 0.018, 0.004);
            if (k != l && k + l != 4) paint_capsule(m, cx, cy, cx, cy - 0.5 * cell, 0.01, 0.01);
        }

    // A thick sine wave across the middle, as a chain of short capsules.
    const int pieces = 96;
    auto wave = [](double u) { return 0.5 + 0.30 * std::sin(2.0 * M_PI * 1.25 * (u - 0.05)); };
    for (int p = 0; p < pieces; ++p) {
        const double u0 = 0.05 + 0.9 * p / pieces, u1 = 0.05 + 0.9 * (p + 1) / pieces;
        paint_capsule(m, u0, wave(u0), u1, wave(u1), 0.011, 0.011);
    }
    return m;
}

}  // namespace satinflow::bench
