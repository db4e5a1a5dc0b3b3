// Which pixels are the shape. The result is a weight in [0, 1] per pixel
// (shape where the weight is over 0.5) so that resampling stays smooth.
//  - alpha channel present and not the same everywhere: weight = alpha (a
//    constant alpha carries no shape and is ignored);
//  - otherwise: the border colour is the most frequent colour on the image
//    border, and the weight is the colour distance to it divided by the largest
//    such distance in the image (anti-aliased edges land near 0.5);
//  - threshold given (0..1): weight is 1 where luminance < threshold, else 0
//    (dark shapes on light paper);
//  - invert: weight = 1 - weight.
#pragma once

#include "satinflow/image.hpp"

namespace satinflow {

// Whether the image has an alpha channel that varies (a constant alpha
// says nothing about the shape).
bool alpha_varies(const Image& image);

FloatRaster foreground_weight(const Image& image, const ForegroundOptions& options);
// Shape = weight > 0.5.
Mask threshold_weight(const FloatRaster& weight);
// The same as threshold_weight(foreground_weight(image, options)), without the
// intermediate raster (for the working resolution of the input).
Mask foreground_mask(const Image& image, const ForegroundOptions& options);

}  // namespace satinflow
