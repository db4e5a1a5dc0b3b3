#include "skeleton/medial_axis.hpp"

namespace satinflow {

Mask integer_medial_axis(const Mask& shape, const std::vector<int32_t>& feature,
                         const std::vector<int32_t>& curve_of) {
    const int w = shape.width, h = shape.height;
    Mask out(w, h);
    auto compare = [&](int x, int y) {
        const uint8_t sx = shape.data[x], sy = shape.data[y];
        if (!sx && !sy) return;
        const int32_t fx = feature[x], fy = feature[y];
        if (fx == fy || fx < 0 || fy < 0) return;
        if (curve_of[fx] == curve_of[fy]) return;  // the common case: decided without coordinates
        const int fxx = fx % w, fxy = fx / w, fyx = fy % w, fyy = fy / w;
        const int64_t dx = fxx - fyx, dy = fxy - fyy;
        if (dx * dx + dy * dy <= 1) return;
        const int64_t px = x % w, py = x / w, qx = y % w, qy = y / w;
        const int64_t c = dx * (fxx + fyx - px - qx) + dy * (fxy + fyy - py - qy);
        if (c >= 0 && sx) out.data[x] = 1;
        if (c <= 0 && sy) out.data[y] = 1;
    };
    for (int r = 0; r < h; ++r) {
        for (int col = 0; col < w; ++col) {
            const int i = r * w + col;
            if (col + 1 < w) compare(i, i + 1);
            if (r + 1 < h) compare(i, i + w);
        }
    }
    return out;
}

}  // namespace satinflow
