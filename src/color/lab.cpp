// sRGB <-> XYZ (D65) <-> L*a*b*, with the sRGB transfer curve.
#include "color/lab.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {
namespace {

constexpr double xn = 0.95047, zn = 1.08883;  // D65 white
constexpr double delta = 6.0 / 29.0;

double linear(uint8_t c8) {
    const double c = c8 / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

uint8_t encoded(double c) {
    c = std::clamp(c, 0.0, 1.0);
    const double v = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}

double f(double t) { return t > delta * delta * delta ? std::cbrt(t) : t / (3 * delta * delta) + 4.0 / 29.0; }
double f_inverse(double t) { return t > delta ? t * t * t : 3 * delta * delta * (t - 4.0 / 29.0); }

}  // namespace

Lab to_lab(Rgb8 c) {
    const double r = linear(c.r), g = linear(c.g), b = linear(c.b);
    const double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / xn;
    const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / zn;
    const double fx = f(x), fy = f(y), fz = f(z);
    return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

Rgb8 to_srgb(const Lab& c) {
    const double fy = (c.l + 16) / 116, fx = fy + c.a / 500, fz = fy - c.b / 200;
    const double x = f_inverse(fx) * xn, y = f_inverse(fy), z = f_inverse(fz) * zn;
    const double r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
    const double g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
    const double b = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
    return {encoded(r), encoded(g), encoded(b)};
}

}  // namespace satinflow
