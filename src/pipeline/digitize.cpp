// The design pipeline over a whole image: the skeletons of all shapes, then
// every shape's design, in parallel (results in shape order).
#include <chrono>

#include "raster/image_io.hpp"
#include "satinflow/digitize.hpp"
#include "util/parallel.hpp"

namespace satinflow {
namespace {

DigitizeResult design_all(SkeletonResult skel, const DigitizeOptions& o) {
    DigitizeResult r;
    Design& d = r.design;
    d.source = skel.source;
    d.image_width = skel.image_width;
    d.image_height = skel.image_height;
    d.working_width = skel.working_width;
    d.working_height = skel.working_height;
    d.scale = skel.scale;
    d.px_per_mm = o.px_per_mm;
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
