// Cairo, loaded when a picture is first drawn (the preview, an SVG document
// rendered): see shared_library.hpp.
#pragma once

#include <cairo.h>

#include "util/shared_library.hpp"

namespace satinflow {

#define SATINFLOW_CAIRO_FUNCTIONS(X)                                                                   \
    X(cairo_arc) X(cairo_clip) X(cairo_create) X(cairo_destroy) X(cairo_fill)                          \
    X(cairo_image_surface_create) X(cairo_image_surface_create_for_data) X(cairo_image_surface_get_data) \
    X(cairo_image_surface_get_format) X(cairo_image_surface_get_height) X(cairo_image_surface_get_stride) \
    X(cairo_image_surface_get_width) X(cairo_line_to) X(cairo_move_to) X(cairo_new_sub_path)            \
    X(cairo_paint) X(cairo_rectangle) X(cairo_scale) X(cairo_set_dash) X(cairo_set_line_cap)            \
    X(cairo_set_line_join) X(cairo_set_line_width) X(cairo_set_source_rgb) X(cairo_status)              \
    X(cairo_status_to_string) X(cairo_stroke) X(cairo_surface_destroy) X(cairo_surface_flush)           \
    X(cairo_surface_get_type) X(cairo_surface_mark_dirty) X(cairo_surface_status) X(cairo_translate)

struct CairoLibrary {
    SATINFLOW_CAIRO_FUNCTIONS(SATINFLOW_LIBRARY_FUNCTION)
};

// Loaded on the first call (once, whichever thread asks first). Throws
// std::runtime_error naming the library when it or a function is missing.
const CairoLibrary& cairo();

}  // namespace satinflow
