// Colour layers or one layer, at the working resolution (the rules are in
// digitize.hpp and color/separation.hpp). One colour found is one layer by
// the foreground rule, exactly as the skeleton command picks the shape.
#include "pipeline/working_layers.hpp"

#include <algorithm>
#include <cstdio>

#include "raster/foreground.hpp"
#include "raster/resample.hpp"
#include "satinflow/error.hpp"

namespace satinflow {
namespace {

Thread image_thread(Rgb8 c) {
    char name[8];
    std::snprintf(name, sizeof name, "#%02x%02x%02x", c.r, c.g, c.b);
    return {c.r, c.g, c.b, name};
}

LabelImage from_mask(const Mask& m) {
    LabelImage li;
    li.width = m.width, li.height = m.height;
    li.labels.resize(m.data.size());
    for (size_t i = 0; i < m.data.size(); ++i) li.labels[i] = m.data[i] ? 0 : -1;
    return li;
}

}  // namespace

WorkingLayers working_layers(const Image& image, const DigitizeOptions& o) {
    const ForegroundOptions& fg = o.pipeline.foreground;
    const bool grey = image.channels <= 2;
    const bool forced = o.one_layer || fg.invert || !(fg.threshold < 0.0);
    WorkingLayers w;
    ColorSeparation sep;
    if (!forced) sep = separate_colors(image, o.colors, false);
    if (forced || sep.colours.size() <= 1) {
        const double scale = o.pipeline.scale;
        const Mask mask = scale == 1.0 ? foreground_mask(image, fg) : threshold_weight(resample(foreground_weight(image, fg), scale));
        w.labels = from_mask(mask);
        ColorLayer layer;
        layer.from_image = !grey && !sep.colours.empty();
        layer.thread = layer.from_image ? image_thread(sep.colours[0]) : o.thread;
        w.layers.push_back(layer);
    } else {
        w.labels = o.pipeline.scale == 1.0 ? std::move(sep.image)
                                           : resample_labels(sep.image, int(sep.colours.size()), o.pipeline.scale);
        for (Rgb8 c : sep.colours) w.layers.push_back({-1, image_thread(c), true});
    }
    if (std::none_of(w.labels.labels.begin(), w.labels.labels.end(), [](int16_t l) { return l >= 0; }))
        throw InputError("no shape found: every pixel is background (try --invert or --threshold)");
    return w;
}

std::vector<LayeredCrop> layer_shapes(const LabelImage& li, int layers, int margin) {
    struct Box {
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    };
    std::vector<Box> box(layers);
    const int w = li.width;
    for (int y = 0; y < li.height; ++y) {
        // Runs of one label along the row: a box grows once a run.
        const int16_t* row = li.labels.data() + size_t(y) * w;
        for (int x = 0; x < w;) {
            const int16_t l = row[x];
            int end = x + 1;
            while (end < w && row[end] == l) ++end;
            if (l >= 0) {
                Box& b = box[l];
                b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, end - 1);
                b.y0 = std::min(b.y0, y), b.y1 = y;
            }
            x = end;
        }
    }
    std::vector<LayeredCrop> out;
    for (int l = 0; l < layers; ++l) {
        const Box& b = box[l];
        if (b.x1 < 0) continue;
        // The layer's box alone, so memory follows the layer's extent.
        Mask m(b.x1 - b.x0 + 1, b.y1 - b.y0 + 1);
        for (int y = b.y0; y <= b.y1; ++y) {
            const int16_t* src = li.labels.data() + size_t(y) * w + b.x0;
            uint8_t* dst = m.data.data() + size_t(y - b.y0) * m.width;
            for (int x = 0; x < m.width; ++x) dst[x] = src[x] == l;
        }
        for (ShapeCrop& c : split_shapes(m, margin)) {
            c.origin.x += b.x0, c.origin.y += b.y0;
            out.push_back({std::move(c), l});
        }
    }
    return out;
}

}  // namespace satinflow
