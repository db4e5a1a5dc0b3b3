// Colour separation (the rule is in separation.hpp).
#include "color/separation.hpp"

#include <algorithm>
#include <unordered_map>

#include "color/palette.hpp"
#include "raster/foreground.hpp"
#include "raster/resample.hpp"

namespace satinflow {
namespace {

constexpr int flat_step = 16;      // largest channel difference between flat neighbours (8-bit)
constexpr int edge_reach = 2;      // how far an edge pixel looks for flat colours

ColorRaster to_raster(const Image& im, bool use_alpha) {
    ColorRaster r;
    r.width = im.width, r.height = im.height;
    const size_t n = size_t(im.width) * im.height;
    r.rgb.resize(n);
    r.opaque.assign(n, 1);
    const int c = im.channels;
    for (size_t i = 0; i < n; ++i) {
        const uint16_t* p = im.samples.data() + i * c;
        const uint32_t red = p[0] >> 8, green = c >= 3 ? p[1] >> 8 : red, blue = c >= 3 ? p[2] >> 8 : red;
        r.rgb[i] = red << 16 | green << 8 | blue;
        if (use_alpha) r.opaque[i] = p[c - 1] > 32767;
    }
    return r;
}

// The most frequent colour on the image's border; ties to the smallest.
uint32_t border_colour(const ColorRaster& r) {
    std::vector<uint32_t> v;
    for (int x = 0; x < r.width; ++x) v.push_back(r.rgb[x]), v.push_back(r.rgb[size_t(r.height - 1) * r.width + x]);
    for (int y = 0; y < r.height; ++y) v.push_back(r.rgb[size_t(y) * r.width]), v.push_back(r.rgb[size_t(y) * r.width + r.width - 1]);
    std::sort(v.begin(), v.end());
    uint32_t best = v.front();
    size_t best_n = 0;
    for (size_t i = 0; i < v.size();) {
        size_t j = i;
        while (j < v.size() && v[j] == v[i]) ++j;
        if (j - i > best_n) best = v[i], best_n = j - i;
        i = j;
    }
    return best;
}

}  // namespace

ColorSeparation separate_colors(const Image& image, const ColorOptions& o, bool label_one_colour) {
    ColorSeparation out;
    LabelImage& li = out.image;
    li.width = image.width, li.height = image.height;
    const size_t n = size_t(image.width) * image.height;
    li.labels.assign(n, -1);
    if (n == 0) return out;
    const bool use_alpha = alpha_varies(image);
    const ColorRaster raster = to_raster(image, use_alpha);
    const std::vector<uint8_t> flat = flat_pixels(raster, flat_step);

    PaletteOptions po;
    po.colors = o.colors;
    po.max_colors = std::clamp(o.max_colors, 1, 32000);
    po.tolerance = o.tolerance;
    int64_t flat_votes = 0;
    for (uint8_t f : flat) flat_votes += f;
    po.min_votes = std::max<int64_t>(16, flat_votes / 1000);
    if (!use_alpha) po.background = unpack(border_colour(raster));
    out.colours = find_palette(raster, flat, po);
    if (out.colours.empty() || (out.colours.size() == 1 && !label_one_colour)) return out;

    // Thread colours in Lab, the background last (label -1).
    std::vector<Lab> labs;
    for (Rgb8 c : out.colours) labs.push_back(to_lab(c));
    if (po.background) labs.push_back(to_lab(*po.background));
    const int background = po.background ? int(out.colours.size()) : -1;
    auto to_label = [&](int k) { return int16_t(k == background ? -1 : k); };
    std::unordered_map<uint32_t, int16_t> nearest_of;
    auto nearest = [&](uint32_t c) {
        auto [it, fresh] = nearest_of.emplace(c, 0);
        if (fresh) {
            const Lab p = to_lab(unpack(c));
            int best = 0;
            for (int k = 1; k < int(labs.size()); ++k)
                if (delta_e2(p, labs[k]) < delta_e2(p, labs[best])) best = k;
            it->second = int16_t(best);
        }
        return it->second;
    };
    // Flat pixels first: the nearest colour (background included).
    std::vector<int16_t> choice(n, -2);  // index into labs; -2: not yet
    uint32_t last = 0;
    int16_t last_choice = -2;
    for (size_t i = 0; i < n; ++i) {
        if (!flat[i]) continue;
        if (last_choice == -2 || raster.rgb[i] != last) last = raster.rgb[i], last_choice = nearest(last);
        choice[i] = last_choice;
    }
    const int w = image.width, h = image.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!raster.opaque[i]) continue;
            int k = choice[i];
            if (k == -2) {
                // An edge pixel: the nearest of the flat colours around it.
                const Lab p = to_lab(unpack(raster.rgb[i]));
                double best_d = 1e300;
                for (int dy = -edge_reach; dy <= edge_reach; ++dy)
                    for (int dx = -edge_reach; dx <= edge_reach; ++dx) {
                        const int xx = x + dx, yy = y + dy;
                        if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                        const size_t j = size_t(yy) * w + xx;
                        const int c = flat[j] ? choice[j] : -2;
                        if (c < 0 || c == k) continue;
                        const double d = delta_e2(p, labs[c]);
                        if (d < best_d || (d == best_d && c < k)) best_d = d, k = c;
                    }
                if (k == -2) k = nearest(raster.rgb[i]);
            }
            li.labels[i] = to_label(k);
        }
    return out;
}

LabelImage resample_labels(const LabelImage& in, int layers, double scale) {
    FloatRaster weight;
    weight.width = in.width, weight.height = in.height;
    weight.values.resize(in.labels.size());
    LabelImage out;
    std::vector<float> best;
    for (int k = -1; k < layers; ++k) {
        for (size_t i = 0; i < in.labels.size(); ++i) weight.values[i] = in.labels[i] == k ? 1.0f : 0.0f;
        const FloatRaster r = resample(weight, scale);
        if (k == -1) {
            out.width = r.width, out.height = r.height;
            out.labels.assign(r.values.size(), -1);
            best = r.values;
            continue;
        }
        for (size_t i = 0; i < r.values.size(); ++i)
            if (r.values[i] > best[i]) best[i] = r.values[i], out.labels[i] = int16_t(k);
    }
    return out;
}

}  // namespace satinflow
