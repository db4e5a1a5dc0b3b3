// Thumbnail drawing: integer lines (Bresenham) on a bitmap.
#include "io/machine/pec_thumbnails.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace satinflow::machine {

namespace {

using Image = std::array<uint8_t, thumbnail_bytes>;

// The area the design is scaled into, inside the frame.
constexpr int area_x0 = 4, area_x1 = 44, area_y0 = 4, area_y1 = 34;

void set(Image& img, int x, int y) {
    img[size_t(y * (thumbnail_width / 8) + x / 8)] |= uint8_t(1u << (x % 8));
}

void line(Image& img, Point a, Point b) {
    const int dx = std::abs(b.x - a.x), dy = -std::abs(b.y - a.y);
    const int sx = a.x < b.x ? 1 : -1, sy = a.y < b.y ? 1 : -1;
    int err = dx + dy;
    for (Point p = a;;) {
        set(img, p.x, p.y);
        if (p == b) break;
        const int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            p.x += sx;
        }
        if (e2 <= dx) {
            err += dx;
            p.y += sy;
        }
    }
}

// A rectangle with cut corners, like the machines' own design icons. Row 0
// stays clear, so the stitch block's end FF is followed by 00, which some
// readers take as the end mark.
Image framed() {
    Image img{};
    line(img, {4, 1}, {43, 1});
    line(img, {4, 36}, {43, 36});
    line(img, {1, 4}, {1, 33});
    line(img, {46, 4}, {46, 33});
    line(img, {3, 2}, {2, 3});
    line(img, {44, 2}, {45, 3});
    line(img, {2, 34}, {3, 35});
    line(img, {45, 34}, {44, 35});
    return img;
}

// Design coordinates (0.1 mm) to pixels: one scale for both axes, centred.
class Projection {
public:
    explicit Projection(const Bounds& b) : b_(b) {
        const double w = std::max(b.width(), 1), h = std::max(b.height(), 1);
        scale_ = std::min((area_x1 - area_x0) / w, (area_y1 - area_y0) / h);
        ox_ = area_x0 + ((area_x1 - area_x0) - b.width() * scale_) / 2;
        oy_ = area_y0 + ((area_y1 - area_y0) - b.height() * scale_) / 2;
    }
    Point operator()(Point p) const {
        const int x = int(std::floor(ox_ + (p.x - b_.min_x) * scale_ + 0.5));
        const int y = int(std::floor(oy_ + (p.y - b_.min_y) * scale_ + 0.5));
        return {std::clamp(x, area_x0, area_x1), std::clamp(y, area_y0, area_y1)};
    }

private:
    Bounds b_;
    double scale_, ox_, oy_;
};

}  // namespace

std::string pec_thumbnails(const std::vector<Step>& steps, const Bounds& bounds, size_t blocks) {
    const Projection to_pixel(bounds);
    std::vector<Image> images(blocks + 1, framed());
    size_t block = 0;
    Point pen;
    for (const Step& s : steps) {
        if (s.op == Op::stitch) {
            const Point a = to_pixel(pen), b = to_pixel(s.at);
            line(images[0], a, b);
            if (block + 1 < images.size()) line(images[block + 1], a, b);
        }
        if (s.op == Op::color_change) ++block;
        pen = s.at;
    }
    std::string out;
    out.reserve(images.size() * thumbnail_bytes);
    for (const Image& img : images) out.append(reinterpret_cast<const char*>(img.data()), img.size());
    return out;
}

}  // namespace satinflow::machine
