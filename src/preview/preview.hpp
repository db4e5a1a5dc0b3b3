// A picture of a stitch plan as it will sew (PNG, drawn with Cairo): every
// stitch segment as a round-capped band of the thread's width in its
// colour, lightly shaded so a satin column reads as thread.
//
// The picture covers the plan's frame (width_mm x height_mm) at px_per_mm;
// as in the design, the centre of pixel (i, j) is the point
// (i / px_per_mm, j / px_per_mm) mm. Thread beyond the frame is cut off.
// The same plan and options always give the same bytes.
#pragma once

#include <string>

#include "satinflow/stitch.hpp"

namespace satinflow {

struct PreviewOptions {
    double px_per_mm = 10.0;
    double thread_width_mm = 0.4;
    bool show_jumps = false;          // jumps as thin dashed lines
    bool show_needle_points = false;  // a small dot at every needle point
    // Threads drawing it (0: all cores); the picture is the same for any.
    int threads = 0;
};

// Largest picture preview_png draws, in pixels.
inline constexpr double max_preview_pixels = 1e8;

// PNG bytes (8-bit RGB: the picture is opaque; on white fabric, or dark grey when a thread has CIE L*
// over 90 and would not show on white). Colour block k (after k colour
// changes) sews with threads[k]; blocks past the last thread use the last
// one, and a plan without threads sews in dark grey. A frame of zero size
// gives a 1 x 1 picture. Throws InputError for options that are not
// positive and finite, a frame or stitch that is not finite, or a picture
// over max_preview_pixels pixels or 32767 pixels on a side (Cairo's limit).
std::string preview_png(const StitchPlan& plan, const PreviewOptions& options = {});

// preview_png written with write_file_atomic (OutputError on failure).
void write_preview(const std::string& path, const StitchPlan& plan, const PreviewOptions& options = {});

}  // namespace satinflow
