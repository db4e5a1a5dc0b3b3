// Generators of random masks for the property tests (test_random_masks.cpp,
// test_random_designs.cpp): random blobs, salt-and-pepper noise, thin lines,
// checkerboards, spirals, one-pixel diagonals, rings, rectangles, masks
// touching the border and 1xN strips. Each draws from the std::mt19937 it is
// given and maps the raw 32-bit outputs to ranges itself, so the masks do
// not depend on the standard library's distributions.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <utility>

#include "satinflow/image.hpp"
#include "test_support.hpp"

namespace satinflow::test {

// ---------------------------------------------------------------------------
// Random numbers, independent of the standard library's distributions.

inline int uni(std::mt19937& g, int lo, int hi) {  // inclusive
    return lo + int(g() % uint32_t(hi - lo + 1));
}
inline double unif(std::mt19937& g, double lo, double hi) { return lo + (hi - lo) * (g() / 4294967296.0); }
inline bool coin(std::mt19937& g, double p) { return unif(g, 0, 1) < p; }

// ---------------------------------------------------------------------------
// Drawing helpers.

inline void set_px(Mask& m, int x, int y, uint8_t v = 1) {
    if (x >= 0 && y >= 0 && x < m.width && y < m.height) m.at(x, y) = v;
}

// An 8-connected Bresenham line; pixels outside the mask are dropped, and
// every pixel is stamped as a k x k square.
inline void draw_line(Mask& m, int x0, int y0, int x1, int y1, int k = 1) {
    const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
    const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    while (true) {
        for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b) set_px(m, x0 + a - k / 2, y0 + b - k / 2);
        if (x0 == x1 && y0 == y1) break;
        const int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += sy;
        }
    }
}

// Sets (or clears) the pixels of a rotated ellipse.
inline void draw_ellipse(Mask& m, double cx, double cy, double rx, double ry, double angle, uint8_t v) {
    const double c = std::cos(angle), s = std::sin(angle);
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) {
            const double dx = x - cx, dy = y - cy;
            const double u = (dx * c + dy * s) / rx, w = (-dx * s + dy * c) / ry;
            if (u * u + w * w <= 1.0) m.at(x, y) = v;
        }
}

inline void draw_rect(Mask& m, int x0, int y0, int x1, int y1, int thickness /* 0: filled */) {
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const bool edge = thickness == 0 || x - x0 < thickness || x1 - x < thickness ||
                              y - y0 < thickness || y1 - y < thickness;
            if (edge) set_px(m, x, y);
        }
}

// ---------------------------------------------------------------------------
// Generators: each makes one mask from its generator.

using Generator = std::function<Mask(std::mt19937&)>;

// Unions of random disks and rotated ellipses, some carved out again (holes).
inline Mask gen_blobs(std::mt19937& g) {
    Mask m(uni(g, 4, 64), uni(g, 4, 64));
    const int n = uni(g, 1, 6);
    for (int i = 0; i < n; ++i) {
        const double cx = unif(g, 0, m.width - 1), cy = unif(g, 0, m.height - 1);
        const double rx = unif(g, 0.5, std::max(1.0, m.width / 3.0));
        const double ry = coin(g, 0.4) ? rx : unif(g, 0.5, std::max(1.0, m.height / 3.0));
        const bool carve = i > 0 && coin(g, 0.3);
        draw_ellipse(m, cx, cy, rx, ry, unif(g, 0, M_PI), carve ? 0 : 1);
    }
    return m;
}

// Salt-and-pepper noise over a whole image, or over a blob.
inline Mask gen_noise(std::mt19937& g) {
    static const double densities[] = {0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98};
    const double density = densities[uni(g, 0, 6)];
    const int w = uni(g, 1, 48), h = uni(g, 1, 48);
    Mask m(w, h);
    if (coin(g, 0.7)) {
        for (auto& v : m.data) v = coin(g, density);
    } else {
        // Flip pixels of a disk with the given probability.
        draw_ellipse(m, unif(g, 0, w - 1), unif(g, 0, h - 1), unif(g, 1, 20), unif(g, 1, 20), unif(g, 0, M_PI), 1);
        for (auto& v : m.data)
            if (coin(g, density * 0.5)) v = !v;
    }
    return m;
}

// One to four 1-pixel lines at random angles (crossings included).
inline Mask gen_lines(std::mt19937& g) {
    Mask m(uni(g, 3, 64), uni(g, 3, 64));
    const int n = uni(g, 1, 4);
    for (int i = 0; i < n; ++i) {
        const int x0 = uni(g, 0, m.width - 1), y0 = uni(g, 0, m.height - 1);
        const double a = unif(g, 0, 2 * M_PI), len = unif(g, 1, std::max(m.width, m.height));
        draw_line(m, x0, y0, int(std::lround(x0 + len * std::cos(a))), int(std::lround(y0 + len * std::sin(a))));
    }
    return m;
}

// 1x1 or 2x2 checkerboards (one 8-connected shape with a hole per interior
// background cell), sometimes cut to a rectangle or with pixels flipped.
inline Mask gen_checker(std::mt19937& g) {
    const int cell = uni(g, 1, 2);
    Mask m(uni(g, 1, 40), uni(g, 1, 40));
    const int px = uni(g, 0, 3), py = uni(g, 0, 3);
    int x0 = 0, y0 = 0, x1 = m.width - 1, y1 = m.height - 1;
    if (coin(g, 0.3)) {
        x0 = uni(g, 0, m.width - 1);
        x1 = uni(g, x0, m.width - 1);
        y0 = uni(g, 0, m.height - 1);
        y1 = uni(g, y0, m.height - 1);
    }
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) m.at(x, y) = ((x + px) / cell + (y + py) / cell) % 2;
    if (coin(g, 0.3)) {
        const int flips = uni(g, 1, 6);
        for (int i = 0; i < flips; ++i) {
            uint8_t& v = m.at(uni(g, 0, m.width - 1), uni(g, 0, m.height - 1));
            v = !v;
        }
    }
    return m;
}

// Archimedean spirals 1 to 3 pixels wide, turns 2 to 4 pixels apart (or
// touching now and then, when the pitch is small).
inline Mask gen_spiral(std::mt19937& g) {
    const int size = uni(g, 12, 64);
    Mask m(size + uni(g, 0, 8), size + uni(g, 0, 8));
    const int k = uni(g, 1, 3);
    const double pitch = k + uni(g, 1, 4);
    const double cx = m.width / 2.0 + unif(g, -2, 2), cy = m.height / 2.0 + unif(g, -2, 2);
    const double rmax = size / 2.0 - 1.5, phase = unif(g, 0, 2 * M_PI), dir = coin(g, 0.5) ? 1 : -1;
    int lx = int(std::lround(cx)), ly = int(std::lround(cy));
    for (double th = 0;; th += 0.05) {
        const double r = pitch * th / (2 * M_PI);
        if (r > rmax) break;
        const int x = int(std::lround(cx + r * std::cos(dir * th + phase)));
        const int y = int(std::lround(cy + r * std::sin(dir * th + phase)));
        draw_line(m, lx, ly, x, y, k);
        lx = x;
        ly = y;
    }
    return m;
}

// One-pixel diagonals: slope +1 or -1, crossing on a pixel or between pixels,
// and diagonal staircases.
inline Mask gen_diagonals(std::mt19937& g) {
    Mask m(uni(g, 2, 64), uni(g, 2, 64));
    const int n = uni(g, 1, 3);
    for (int i = 0; i < n; ++i) {
        const int x = uni(g, 0, m.width - 1), y = uni(g, 0, m.height - 1);
        const int len = uni(g, 1, std::max(m.width, m.height));
        const int sx = coin(g, 0.5) ? 1 : -1, sy = coin(g, 0.5) ? 1 : -1;
        if (coin(g, 0.25)) {
            // A staircase: runs of `step` pixels along x, then one diagonal step.
            const int step = uni(g, 1, 3);
            int cx = x, cy = y;
            for (int j = 0; j < len; ++j) {
                set_px(m, cx, cy);
                if (j % (step + 1) == step) cy += sy;
                cx += sx;
            }
        } else {
            for (int j = 0; j < len; ++j) set_px(m, x + sx * j, y + sy * j);
        }
    }
    return m;
}

// Round, elliptical and square rings, thin and thick, one or two of them.
inline Mask gen_rings(std::mt19937& g) {
    Mask m(uni(g, 5, 64), uni(g, 5, 64));
    const int n = coin(g, 0.7) ? 1 : 2;
    for (int i = 0; i < n; ++i) {
        const int kind = uni(g, 0, 2);
        const double cx = unif(g, 0, m.width - 1), cy = unif(g, 0, m.height - 1);
        const double r1 = unif(g, 1.0, std::max(1.5, std::min(m.width, m.height) / 2.0));
        const double r0 = std::max(0.0, r1 - unif(g, 0.5, 5));
        if (kind == 0) {
            Mask r = ring_mask(std::max(m.width, m.height), cx, cy, r0, r1);
            for (int y = 0; y < m.height; ++y)
                for (int x = 0; x < m.width; ++x) m.at(x, y) |= r.at(x, y);
        } else if (kind == 1) {
            const double q = unif(g, 0.4, 1.0), a = unif(g, 0, M_PI);
            Mask outer(m.width, m.height), inner(m.width, m.height);
            draw_ellipse(outer, cx, cy, r1, r1 * q, a, 1);
            if (r0 > 0) draw_ellipse(inner, cx, cy, r0, std::max(0.3, r0 * q - (r1 - r0) * (1 - q)), a, 1);
            for (size_t j = 0; j < m.data.size(); ++j) m.data[j] |= outer.data[j] & !inner.data[j];
        } else {
            const int x0 = uni(g, 0, m.width - 1), y0 = uni(g, 0, m.height - 1);
            draw_rect(m, x0, y0, uni(g, x0, m.width - 1), uni(g, y0, m.height - 1), uni(g, 1, 3));
        }
    }
    return m;
}

// One to six random rectangles, filled or outlined (thickness 1 or 2).
inline Mask gen_rects(std::mt19937& g) {
    Mask m(uni(g, 1, 64), uni(g, 1, 64));
    const int n = uni(g, 1, 6);
    for (int i = 0; i < n; ++i) {
        const int x0 = uni(g, 0, m.width - 1), y0 = uni(g, 0, m.height - 1);
        const int x1 = std::min(m.width - 1, x0 + uni(g, 0, 24)), y1 = std::min(m.height - 1, y0 + uni(g, 0, 24));
        draw_rect(m, x0, y0, x1, y1, coin(g, 0.6) ? 0 : uni(g, 1, 2));
    }
    return m;
}

// Shapes that touch the image border.
inline Mask gen_border(std::mt19937& g) {
    Mask m(uni(g, 1, 64), uni(g, 1, 64));
    const int w = m.width, h = m.height;
    switch (uni(g, 0, 6)) {
        case 0: {  // blobs centred on the edges and corners
            const int n = uni(g, 1, 4);
            for (int i = 0; i < n; ++i) {
                const double cx = coin(g, 0.5) ? (coin(g, 0.5) ? 0 : w - 1) : unif(g, 0, w - 1);
                const double cy = coin(g, 0.5) ? (coin(g, 0.5) ? 0 : h - 1) : unif(g, 0, h - 1);
                draw_ellipse(m, cx, cy, unif(g, 0.5, w / 2.0 + 1), unif(g, 0.5, h / 2.0 + 1), unif(g, 0, M_PI), 1);
            }
            break;
        }
        case 1:  // the whole image
            for (auto& v : m.data) v = 1;
            break;
        case 2:  // a frame along the image border (a hole when there is room)
            draw_rect(m, 0, 0, w - 1, h - 1, uni(g, 1, 3));
            break;
        case 3: {  // a half-plane
            const double a = unif(g, 0, 2 * M_PI), c = std::cos(a), s = std::sin(a);
            const double off = unif(g, -0.5, 0.5) * (w + h);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) m.at(x, y) = c * (x - w / 2.0) + s * (y - h / 2.0) < off;
            break;
        }
        case 4: {  // noise with some border rows and columns all set
            const double d = unif(g, 0.1, 0.9);
            for (auto& v : m.data) v = coin(g, d);
            for (int x = 0; x < w; ++x) {
                if (coin(g, 0.5)) m.at(x, 0) = 1;
                if (coin(g, 0.5)) m.at(x, h - 1) = 1;
            }
            if (coin(g, 0.5))
                for (int y = 0; y < h; ++y) m.at(0, y) = 1;
            if (coin(g, 0.5))
                for (int y = 0; y < h; ++y) m.at(w - 1, y) = 1;
            break;
        }
        case 5: {  // lines from edge to edge, 1 to 3 wide
            const int n = uni(g, 1, 3);
            for (int i = 0; i < n; ++i) {
                if (coin(g, 0.5)) draw_line(m, 0, uni(g, 0, h - 1), w - 1, uni(g, 0, h - 1), uni(g, 1, 3));
                else draw_line(m, uni(g, 0, w - 1), 0, uni(g, 0, w - 1), h - 1, uni(g, 1, 3));
            }
            break;
        }
        default: {  // rectangles flush with one or more sides
            const int n = uni(g, 1, 3);
            for (int i = 0; i < n; ++i) {
                int x0 = uni(g, 0, w - 1), x1 = uni(g, x0, w - 1), y0 = uni(g, 0, h - 1), y1 = uni(g, y0, h - 1);
                if (coin(g, 0.5)) x0 = 0;
                if (coin(g, 0.5)) y1 = h - 1;
                draw_rect(m, x0, y0, x1, y1, coin(g, 0.5) ? 0 : 1);
            }
            break;
        }
    }
    return m;
}

// 1xN and Nx1 images: random runs, or all set.
inline Mask gen_strips(std::mt19937& g) {
    const int n = uni(g, 1, 64);
    const bool row = coin(g, 0.5);
    Mask m(row ? n : 1, row ? 1 : n);
    const double d = coin(g, 0.2) ? 1.0 : unif(g, 0.1, 0.95);
    for (auto& v : m.data) v = coin(g, d);
    return m;
}

// The mask as rows of 0 and 1, for failure messages.
inline std::string rows_of(const Mask& m) {
    std::string out;
    for (int y = 0; y < m.height; ++y) {
        for (int x = 0; x < m.width; ++x) out += m.at(x, y) ? '1' : '0';
        out += '\n';
    }
    return out;
}

}  // namespace satinflow::test
