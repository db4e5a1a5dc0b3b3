// The design pipeline over a whole image: colour layers at the working
// resolution, specks dropped, every layer's shapes in sewing order, their
// skeletons, then every shape's design, in parallel (results in shape order).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "color/specks.hpp"
#include "io/svg_writer.hpp"
#include "pipeline/working_layers.hpp"
#include "raster/image_io.hpp"
#include "raster/resample.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "satinflow/svg.hpp"
#include "util/parallel.hpp"

namespace satinflow {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Working pixels per millimetre from the options; the bounding box of the
// shapes' pixels sets the size for width_mm and height_mm.
double pixels_per_mm(const LabelImage& li, double scale, const DigitizeOptions& o) {
    if (o.width_mm > 0 || o.height_mm > 0) {
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
        for (int y = 0; y < li.height; ++y)
            for (int x = 0; x < li.width; ++x)
                if (li.at(x, y) >= 0) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        if (x1 >= x0) return o.width_mm > 0 ? (x1 - x0 + 1) / o.width_mm : (y1 - y0 + 1) / o.height_mm;
    }
    if (o.dpi > 0) return o.dpi / 25.4 * scale;
    return o.px_per_mm;
}

struct Layered {
    SkeletonResult skeleton;
    double px_per_mm = 0;
};

Layered skeletonize_layers(const Image& image, const DigitizeOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    const PipelineOptions& po = o.pipeline;
    Layered out;
    SkeletonResult& r = out.skeleton;
    r.image_width = image.width;
    r.image_height = image.height;
    r.scale = po.scale;
    check_working_size(image.width, image.height, po.scale, po.load.max_pixels);

    check_deadline(po, "the colour layers");
    auto t = std::chrono::steady_clock::now();
    WorkingLayers w = working_layers(image, o);
    r.working_width = w.labels.width;
    r.working_height = w.labels.height;
    out.px_per_mm = pixels_per_mm(w.labels, po.scale, o);
    const double min_px = o.colors.min_area_mm2 * out.px_per_mm * out.px_per_mm;
    if (std::isfinite(min_px) && min_px > 1) {
        const SpeckReport s = drop_specks(w.labels, int64_t(std::ceil(min_px)));
        r.specks = {s.specks, s.speck_pixels, s.pinholes, s.pinhole_pixels};
    }
    r.mask_ms = ms_since(t);

    t = std::chrono::steady_clock::now();
    std::vector<LayeredCrop> crops = layer_shapes(w.labels, int(w.layers.size()));
    w.labels = {};
    if (crops.empty())
        throw InputError("no shape left: all " + std::to_string(r.specks.shapes) + " shapes are specks under " +
                         svg_number(o.colors.min_area_mm2) + " mm2 (--min-area)");
    // Layers in sewing order, empty ones (all specks) left out.
    std::vector<int> id(w.layers.size(), -1);
    for (int l : layer_order(crops, int(w.layers.size()))) {
        const bool used = std::any_of(crops.begin(), crops.end(), [&](const LayeredCrop& c) { return c.layer == l; });
        if (!used) continue;
        id[l] = int(r.layers.size());
        r.layers.push_back(w.layers[l]);
        r.layers.back().id = id[l];
    }
    for (auto& c : crops) c.layer = id[c.layer];
    std::stable_sort(crops.begin(), crops.end(), [](const LayeredCrop& a, const LayeredCrop& b) { return a.layer < b.layer; });
    r.components_ms = ms_since(t);

    r.shapes.resize(crops.size());
    parallel_for(crops.size(), po.threads, [&](size_t i) {
        check_deadline(po, "a shape's skeleton");
        r.shapes[i] = skeletonize_shape(std::move(crops[i].crop.mask), crops[i].crop.origin, po.skeleton, int(i));
        r.shapes[i].layer = crops[i].layer;
    });
    r.wall_ms = ms_since(t0);
    return out;
}

DigitizeResult design_all(Layered layered, const DigitizeOptions& o) {
    SkeletonResult& skel = layered.skeleton;
    DigitizeResult r;
    Design& d = r.design;
    d.source = skel.source;
    d.image_width = skel.image_width;
    d.image_height = skel.image_height;
    d.working_width = skel.working_width;
    d.working_height = skel.working_height;
    d.scale = skel.scale;
    d.px_per_mm = layered.px_per_mm;
    d.skeleton_options = o.pipeline.skeleton;
    d.options = o.design;
    d.layers = skel.layers;
    d.min_area_mm2 = o.colors.min_area_mm2;
    d.specks = skel.specks;
    d.shapes.resize(skel.shapes.size());
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> ms(skel.shapes.size(), 0.0);
    parallel_for(skel.shapes.size(), o.pipeline.threads, [&](size_t i) {
        check_deadline(o.pipeline, "a shape's design");
        const auto t0 = std::chrono::steady_clock::now();
        d.shapes[i] = design_shape(skel.shapes[i], o.design, skel.scale);
        d.shapes[i].layer = skel.shapes[i].layer;
        ms[i] = ms_since(t0);
    });
    r.design_wall_ms = ms_since(start);
    for (double v : ms) r.design_ms += v;
    for (const auto& s : skel.shapes) r.skeleton_ms += s.times.total_ms();
    r.skeleton = std::move(skel);
    return r;
}

}  // namespace

DigitizeResult digitize_image(const Image& image, const DigitizeOptions& o) {
    return design_all(skeletonize_layers(image, o), o);
}

namespace {

// The first bytes of a file (fewer when it is shorter; none when unreadable,
// which load_image then reports).
std::string file_head(const std::string& path, size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string head(n, '\0');
    in.read(head.data(), std::streamsize(n));
    head.resize(size_t(std::max<std::streamsize>(0, in.gcount())));
    return head;
}

}  // namespace

Image render_svg_document(const std::string& bytes, DigitizeOptions& o) {
    SvgOptions so;
    so.max_pixels = o.pipeline.load.max_pixels;
    double ppm = o.px_per_mm * o.pipeline.scale;
    if (o.width_mm > 0 || o.height_mm > 0) {
        // The drawing's size is measured only when a size is asked for.
        const SvgInfo info = svg_info(bytes, so);
        if (info.empty) throw InputError("SVG: nothing is drawn");
        ppm *= o.width_mm > 0 ? o.width_mm / info.ink_width_mm : o.height_mm / info.ink_height_mm;
    }
    RenderedSvg r = render_svg(bytes, ppm, so);
    // Rendered at the working resolution: no resampling, and the document's
    // own millimetres give the size unless one was asked for.
    o.pipeline.scale = 1.0;
    o.dpi = 0;
    if (o.width_mm <= 0 && o.height_mm <= 0) o.px_per_mm = ppm;
    return std::move(r.image);
}

DigitizeResult digitize_file(const std::string& path, const DigitizeOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    DigitizeOptions o = options;
    Image image;
    if (is_svg_data(file_head(path, 4096))) {
        SvgOptions so;
        so.max_pixels = o.pipeline.load.max_pixels;
        image = render_svg_document(read_svg_file(path, so), o);
    } else {
        image = load_image(path, o.pipeline.load);
    }
    const double load_ms = ms_since(t0);
    Layered layered = skeletonize_layers(image, o);
    layered.skeleton.source = path;
    layered.skeleton.load_ms = load_ms;
    layered.skeleton.wall_ms += load_ms;
    return design_all(std::move(layered), o);
}

}  // namespace satinflow
