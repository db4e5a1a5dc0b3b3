// From an image file to the skeletons of all its shapes.
#pragma once

#include <string>
#include <vector>

#include "satinflow/colors.hpp"
#include "satinflow/image.hpp"
#include "satinflow/skeleton.hpp"

namespace satinflow {

struct PipelineOptions {
    LoadOptions load;
    ForegroundOptions foreground;
    SkeletonOptions skeleton;
    double scale = 1.0;  // working resolution = input size * scale
    int threads = 0;     // 0: all cores
};

struct SkeletonResult {
    std::string source;
    int image_width = 0, image_height = 0;      // input image
    int working_width = 0, working_height = 0;  // after scaling
    double scale = 1.0;
    std::vector<ShapeSkeleton> shapes;  // by layer, then in raster order of their first pixel
    std::vector<ColorLayer> layers;     // digitize: thread colours in sewing order
    Specks specks;                      // digitize: what speck removal took away
    double load_ms = 0, mask_ms = 0, components_ms = 0, wall_ms = 0;
};

// Throws InputError for unreadable or unusable input.
SkeletonResult skeletonize_image(const Image& image, const PipelineOptions& options);
SkeletonResult skeletonize_file(const std::string& path, const PipelineOptions& options);

}  // namespace satinflow
