// Changing the working resolution of a weight raster. Upsampling interpolates
// smoothly (bicubic, clamped to [0, 1]) so that thresholding gives smooth
// edges rather than pixel staircases; downsampling averages the source area.
#pragma once

#include "satinflow/image.hpp"

namespace satinflow {

FloatRaster resample(const FloatRaster& src, double scale);

}  // namespace satinflow
