// From an image file to its design: the skeleton of every shape (chapter 3,
// with the extra pruning of square ends of 4.3.1), its segmentation
// (chapter 4) and its direction lines (chapter 5).
#pragma once

#include <string>

#include "satinflow/colors.hpp"
#include "satinflow/design.hpp"
#include "satinflow/pipeline.hpp"

namespace satinflow {

struct DigitizeOptions {
    PipelineOptions pipeline = [] {
        PipelineOptions p;
        p.skeleton.square_end_s = 1.41421356237309515;
        return p;
    }();
    DesignOptions design;
    // Colour layers: the image's colours as threads (colors.hpp). With a
    // threshold or invert (pipeline.foreground), or one_layer, the image is
    // one layer by the foreground rule of image.hpp.
    ColorOptions colors;
    bool one_layer = false;
    // The thread of a grey image (a mask carries no thread colour).
    Thread thread{20, 60, 160, "satinflow blue"};
    // The physical size, first that is set (> 0) of: the width or the
    // height of the shapes' bounding box in mm, the input's resolution in
    // dots per inch, else px_per_mm working pixels per millimetre.
    double width_mm = 0;
    double height_mm = 0;
    double dpi = 0;
    double px_per_mm = 10.0;
};

struct DigitizeResult {
    SkeletonResult skeleton;
    Design design;
    double skeleton_ms = 0;     // the skeleton stages, summed over shapes
    double design_ms = 0;       // segmentation and direction lines, summed over shapes
    double design_wall_ms = 0;  // wall time of the design step (all shapes, in parallel)
};

// Throws InputError for unreadable or unusable input.
DigitizeResult digitize_image(const Image& image, const DigitizeOptions& options);
// Recognises an SVG document by its content (svg.hpp) and renders it as
// render_svg_document does.
DigitizeResult digitize_file(const std::string& path, const DigitizeOptions& options);

// An SVG document (its bytes) rendered at the working resolution, to be
// digitized with `options` as it leaves them: px_per_mm pixels a millimetre
// of the document, or, with a width or height asked for, so that the
// drawing has that size at px_per_mm; scale becomes 1 (no resampling) and
// px_per_mm the rendering's. The raster is at most
// options.pipeline.load.max_pixels. Throws InputError.
Image render_svg_document(const std::string& bytes, DigitizeOptions& options);

}  // namespace satinflow
