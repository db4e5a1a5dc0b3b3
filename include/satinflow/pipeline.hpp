// From an image file to the skeletons of all its shapes.
#pragma once

#include <chrono>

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
    // Past this moment the work stops with TimeLimitError: checked between
    // stages and before each shape's skeleton and design (a shape that has
    // begun is finished). The default never comes.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    double limit_s = 0;  // the limit the deadline stands for, for the message
};

// Sets options.deadline to limit_s seconds from now (none when limit_s is 0).
void start_time_limit(PipelineOptions& options);

// Throws TimeLimitError when options.deadline has passed; `stage` names the
// work about to begin.
void check_deadline(const PipelineOptions& options, const char* stage);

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
