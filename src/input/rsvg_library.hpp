// librsvg, loaded when the first SVG document is read instead of with the
// program: with the libraries it brings (GIO, Pango, libxml2, ICU, ...) it
// is about half of what the program would otherwise load at every start
// (some 9 of 21 ms here), and most runs read no SVG.
#pragma once

#include <librsvg/rsvg.h>

namespace satinflow {

// The functions svg_render.cpp calls, by their names less the prefix.
struct RsvgLibrary {
    decltype(&rsvg_handle_new_from_stream_sync) handle_new_from_stream_sync;
    decltype(&rsvg_handle_set_dpi) handle_set_dpi;
    decltype(&rsvg_handle_get_intrinsic_dimensions) handle_get_intrinsic_dimensions;
    decltype(&rsvg_handle_get_intrinsic_size_in_pixels) handle_get_intrinsic_size_in_pixels;
    decltype(&rsvg_handle_get_geometry_for_layer) handle_get_geometry_for_layer;
    decltype(&rsvg_handle_render_document) handle_render_document;
    decltype(&g_memory_input_stream_new_from_data) memory_input_stream_new_from_data;
    decltype(&g_object_unref) object_unref;
    decltype(&g_error_free) error_free;
};

// Loaded on the first call (once, whichever thread asks first). Throws
// InputError naming the library when it or one of the functions cannot be
// found.
const RsvgLibrary& rsvg_library();

}  // namespace satinflow
