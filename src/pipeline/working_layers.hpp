// From a decoded image to the labelled working image of digitize: the colour
// layers (or the one layer of the foreground rule) at the working
// resolution, and the shapes of every layer, cropped.
#pragma once

#include <vector>

#include "color/layer_order.hpp"
#include "color/separation.hpp"
#include "satinflow/digitize.hpp"

namespace satinflow {

struct WorkingLayers {
    LabelImage labels;               // working resolution; -1 background
    std::vector<ColorLayer> layers;  // by label, not yet in sewing order
};

// Throws InputError for an image with nothing in it.
WorkingLayers working_layers(const Image& image, const DigitizeOptions& options);

// Every layer's shapes (8-connected, cropped alone with `margin`), layer by
// layer, each in raster order of its first pixel.
std::vector<LayeredCrop> layer_shapes(const LabelImage& labels, int layers, int margin = 2);

}  // namespace satinflow
