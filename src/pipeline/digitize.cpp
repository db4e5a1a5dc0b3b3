// The design pipeline over a whole image: the skeletons of all shapes, then
// every shape's design, in parallel (results in shape order).
#include <algorithm>
#include <chrono>

#include "raster/image_io.hpp"
#include "satinflow/digitize.hpp"
#include "util/parallel.hpp"

namespace satinflow {
namespace {

// Working pixels per millimetre from the options; the bounding box of the
// shapes' pixels sets the size for width_mm and height_mm.
double pixels_per_mm(const SkeletonResult& skel, const DigitizeOptions& o) {
    if (o.width_mm > 0 || o.height_mm > 0) {
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
        for (const auto& s : skel.shapes)
            for (int y = 0; y < s.mask.height; ++y)
                for (int x = 0; x < s.mask.width; ++x)
                    if (s.mask.at(x, y)) {
                        x0 = std::min(x0, x + s.origin.x), x1 = std::max(x1, x + s.origin.x);
                        y0 = std::min(y0, y + s.origin.y), y1 = std::max(y1, y + s.origin.y);
                    }
        if (x1 >= x0) return o.width_mm > 0 ? (x1 - x0 + 1) / o.width_mm : (y1 - y0 + 1) / o.height_mm;
    }
    if (o.dpi > 0) return o.dpi / 25.4 * skel.scale;
    return o.px_per_mm;
}

DigitizeResult design_all(SkeletonResult skel, const DigitizeOptions& o) {
    DigitizeResult r;
    Design& d = r.design;
    d.source = skel.source;
    d.image_width = skel.image_width;
    d.image_height = skel.image_height;
    d.working_width = skel.working_width;
    d.working_height = skel.working_height;
    d.scale = skel.scale;
    d.px_per_mm = pixels_per_mm(skel, o);
    d.skeleton_options = o.pipeline.skeleton;
    d.options = o.design;
    d.shapes.resize(skel.shapes.size());
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> ms(skel.shapes.size(), 0.0);
    parallel_for(skel.shapes.size(), o.pipeline.threads, [&](size_t i) {
        const auto t0 = std::chrono::steady_clock::now();
        d.shapes[i] = design_shape(skel.shapes[i], o.design, skel.scale);
        ms[i] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    });
    r.design_wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (double v : ms) r.design_ms += v;
    for (const auto& s : skel.shapes) r.skeleton_ms += s.times.total_ms();
    r.skeleton = std::move(skel);
    return r;
}

}  // namespace

DigitizeResult digitize_image(const Image& image, const DigitizeOptions& o) {
    return design_all(skeletonize_image(image, o.pipeline), o);
}

DigitizeResult digitize_file(const std::string& path, const DigitizeOptions& o) {
    return design_all(skeletonize_file(path, o.pipeline), o);
}

}  // namespace satinflow
