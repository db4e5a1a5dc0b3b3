// Plain geometric types shared by every stage: points in pixel coordinates
// (x = column, y = row, the centre of pixel (i, j) is at (i, j)) and cubic
// Bezier curves.
#pragma once

#include <array>
#include <cmath>

namespace satinflow {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    constexpr Vec2() = default;
    constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

    constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
    constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
    constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
    constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
    constexpr Vec2 operator-() const { return {-x, -y}; }
    Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
    Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
    constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) { return {s * v.x, s * v.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
constexpr double norm2(Vec2 a) { return dot(a, a); }
inline double norm(Vec2 a) { return std::sqrt(norm2(a)); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }

// Integer pixel position.
struct Pixel {
    int x = 0;
    int y = 0;
    constexpr bool operator==(const Pixel&) const = default;
    constexpr Vec2 vec() const { return {double(x), double(y)}; }
};

// Axis-aligned box.
struct Box {
    Vec2 lo{1e300, 1e300};
    Vec2 hi{-1e300, -1e300};
    void add(Vec2 p) {
        lo.x = std::fmin(lo.x, p.x); lo.y = std::fmin(lo.y, p.y);
        hi.x = std::fmax(hi.x, p.x); hi.y = std::fmax(hi.y, p.y);
    }
    void add(const Box& b) { add(b.lo); add(b.hi); }
    // Squared distance from p to the box (0 inside).
    double distance2(Vec2 p) const {
        double dx = std::fmax(0.0, std::fmax(lo.x - p.x, p.x - hi.x));
        double dy = std::fmax(0.0, std::fmax(lo.y - p.y, p.y - hi.y));
        return dx * dx + dy * dy;
    }
};

// Cubic Bezier curve C(t) = sum_i p[i] B_i^3(t), t in [0, 1].
struct Bezier {
    std::array<Vec2, 4> p{};

    Vec2 eval(double t) const {
        double u = 1.0 - t;
        double b0 = u * u * u, b1 = 3 * u * u * t, b2 = 3 * u * t * t, b3 = t * t * t;
        return p[0] * b0 + p[1] * b1 + p[2] * b2 + p[3] * b3;
    }
    // First derivative C'(t).
    Vec2 derivative(double t) const {
        double u = 1.0 - t;
        return (p[1] - p[0]) * (3 * u * u) + (p[2] - p[1]) * (6 * u * t) +
               (p[3] - p[2]) * (3 * t * t);
    }
    // The polynomial form C(t) = a[0] + a[1] t + a[2] t^2 + a[3] t^3.
    std::array<Vec2, 4> power() const {
        return {p[0], (p[1] - p[0]) * 3.0, (p[2] - p[1]) * 3.0 - (p[1] - p[0]) * 3.0,
                (p[3] - p[0]) + (p[1] - p[2]) * 3.0};
    }
    // Second derivative C''(t).
    Vec2 second_derivative(double t) const {
        return (p[2] - p[1] * 2.0 + p[0]) * (6 * (1.0 - t)) + (p[3] - p[2] * 2.0 + p[1]) * (6 * t);
    }
    // Bounding box of the control polygon (contains the curve).
    Box hull_box() const {
        Box b;
        for (auto& q : p) b.add(q);
        return b;
    }
    // A straight segment a-b as a cubic (control points at the thirds).
    static Bezier line(Vec2 a, Vec2 b) {
        return Bezier{{a, a + (b - a) / 3.0, a + (b - a) * (2.0 / 3.0), b}};
    }
};

}  // namespace satinflow
