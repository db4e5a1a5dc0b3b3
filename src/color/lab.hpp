// CIE L*a*b* (D65) from and to 8-bit sRGB, and the CIE76 colour difference
// (Delta E: Euclidean distance in Lab; about 2.3 is a just noticeable
// difference). Thread colours are matched and image colours grouped in it.
#pragma once

#include <cstdint>

namespace satinflow {

struct Lab {
    double l = 0, a = 0, b = 0;
};

struct Rgb8 {
    uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb8&) const = default;
};

Lab to_lab(Rgb8 c);
// The nearest 8-bit sRGB colour (out-of-gamut values clamped).
Rgb8 to_srgb(const Lab& c);

inline double delta_e2(const Lab& p, const Lab& q) {
    return (p.l - q.l) * (p.l - q.l) + (p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b);
}

}  // namespace satinflow
