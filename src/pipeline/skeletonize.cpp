// The skeleton pipeline over a whole image: decode, pick the shape's pixels,
// resample to the working resolution, split into shapes, and skeletonize the
// shapes in parallel (results in a fixed order, so output never depends on
// the thread count).
#include <chrono>
#include <cstdio>
#include <string>

#include "raster/components.hpp"
#include "raster/foreground.hpp"
#include "raster/image_io.hpp"
#include "raster/resample.hpp"
#include "raster/runs.hpp"
#include "satinflow/error.hpp"
#include "satinflow/pipeline.hpp"
#include "util/parallel.hpp"

namespace satinflow {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Whether any pixel is set: the search ends at the first one.
bool any_set(const Mask& m) {
    for (int y = 0; y < m.height; ++y)
        if (next_pixel(m.data.data() + size_t(y) * m.width, 0, m.width, true) < m.width) return true;
    return false;
}

}  // namespace

void start_time_limit(PipelineOptions& o) {
    using namespace std::chrono;
    o.deadline = steady_clock::time_point::max();
    if (o.limit_s > 0)
        o.deadline = steady_clock::now() + duration_cast<steady_clock::duration>(duration<double>(o.limit_s));
}

void check_deadline(const PipelineOptions& o, const char* stage) {
    if (std::chrono::steady_clock::now() <= o.deadline) return;
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", o.limit_s);
    throw TimeLimitError(std::string("over the time limit of ") + limit + " s; stopped before " + stage);
}

SkeletonResult skeletonize_image(const Image& image, const PipelineOptions& o) {
    auto t0 = std::chrono::steady_clock::now();
    SkeletonResult r;
    r.image_width = image.width;
    r.image_height = image.height;
    r.scale = o.scale;
    check_working_size(image.width, image.height, o.scale, o.load.max_pixels);

    auto t = std::chrono::steady_clock::now();
    Mask mask = o.scale == 1.0 ? foreground_mask(image, o.foreground)
                               : threshold_weight(resample(foreground_weight(image, o.foreground), o.scale));
    r.working_width = mask.width;
    r.working_height = mask.height;
    r.mask_ms = ms_since(t);
    if (!any_set(mask))
        throw InputError("no shape found: every pixel is background (try --invert or --threshold)");

    t = std::chrono::steady_clock::now();
    std::vector<ShapeCrop> crops = split_shapes(mask, 2);
    mask = {};
    r.components_ms = ms_since(t);

    r.shapes.resize(crops.size());
    parallel_for(crops.size(), o.threads, [&](size_t i) {
        check_deadline(o, "a shape's skeleton");
        r.shapes[i] = skeletonize_shape(std::move(crops[i].mask), crops[i].origin, o.skeleton, int(i));
    });
    r.wall_ms = ms_since(t0);
    return r;
}

SkeletonResult skeletonize_file(const std::string& path, const PipelineOptions& o) {
    auto t0 = std::chrono::steady_clock::now();
    Image image = load_image(path, o.load);
    double load_ms = ms_since(t0);
    SkeletonResult r = skeletonize_image(image, o);
    r.source = path;
    r.load_ms = load_ms;
    r.wall_ms += load_ms;
    return r;
}

}  // namespace satinflow
