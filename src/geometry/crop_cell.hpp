// The pixel of a crop under a point, for points that may come from outside
// (a request, an edit, a design file): any finite number, far past an int.
#pragma once

#include <cmath>
#include <optional>

#include "satinflow/geometry.hpp"

namespace satinflow {

// The pixel of the crop at `origin` (width x height pixels) whose unit square
// holds p, in the crop's own coordinates; none when p lies outside it (or is
// not a number). The test runs in doubles, before any conversion to int.
inline std::optional<Pixel> crop_cell(Vec2 p, Pixel origin, int width, int height) {
    const double x = std::round(p.x) - origin.x, y = std::round(p.y) - origin.y;
    if (!(x >= 0 && y >= 0 && x < width && y < height)) return std::nullopt;
    return Pixel{int(x), int(y)};
}

}  // namespace satinflow
