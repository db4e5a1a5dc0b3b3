#include "input/rsvg_library.hpp"

#include "satinflow/error.hpp"
#include "util/shared_library.hpp"

#ifndef SATINFLOW_RSVG_SONAME
#define SATINFLOW_RSVG_SONAME "librsvg-2.so.2"
#endif

namespace satinflow {

const RsvgLibrary& rsvg_library() {
    // (GLib's and GIO's functions come from the libraries librsvg depends on.)
    static const LoadedLibrary<RsvgLibrary> loaded = load_library<RsvgLibrary>(
        SATINFLOW_RSVG_SONAME, "SVG input needs librsvg (Debian: librsvg2-2),", [](auto& find, RsvgLibrary& f) {
            find(f.handle_new_from_stream_sync, "rsvg_handle_new_from_stream_sync");
            find(f.handle_set_dpi, "rsvg_handle_set_dpi");
            find(f.handle_get_intrinsic_dimensions, "rsvg_handle_get_intrinsic_dimensions");
            find(f.handle_get_intrinsic_size_in_pixels, "rsvg_handle_get_intrinsic_size_in_pixels");
            find(f.handle_get_geometry_for_layer, "rsvg_handle_get_geometry_for_layer");
            find(f.handle_render_document, "rsvg_handle_render_document");
            find(f.memory_input_stream_new_from_data, "g_memory_input_stream_new_from_data");
            find(f.object_unref, "g_object_unref");
            find(f.error_free, "g_error_free");
        });
    if (!loaded.error.empty()) throw InputError(loaded.error);
    return loaded.functions;
}

}  // namespace satinflow
