// Changing the working resolution of a weight raster. Upsampling interpolates
// smoothly (bicubic, clamped to [0, 1]) so that thresholding gives smooth
// edges rather than pixel staircases; downsampling averages the source area.
#pragma once

#include <cstdint>

#include "satinflow/image.hpp"

namespace satinflow {

FloatRaster resample(const FloatRaster& src, double scale);

// Throws InputError when `scale` is not in (0, 64] or the working image
// (width x height, times scale squared) is over max_pixels.
void check_working_size(int width, int height, double scale, uint64_t max_pixels);

}  // namespace satinflow
