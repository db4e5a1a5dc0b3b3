#include "input/rsvg_library.hpp"

#include <dlfcn.h>

#include <string>
#include <type_traits>

#include "satinflow/error.hpp"

#ifndef SATINFLOW_RSVG_SONAME
#define SATINFLOW_RSVG_SONAME "librsvg-2.so.2"
#endif

namespace satinflow {
namespace {

struct Loaded {
    RsvgLibrary functions{};
    std::string error;  // empty when loaded
};

Loaded load() {
    Loaded l;
    // RTLD_LOCAL: its symbols serve only these lookups (which also search the
    // libraries it depends on: GLib's and GIO's functions come from there).
    void* library = ::dlopen(SATINFLOW_RSVG_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* why = ::dlerror();
        l.error = std::string("SVG input needs ") + SATINFLOW_RSVG_SONAME + " (Debian: librsvg2-2): " +
                  (why ? why : "not found");
        return l;
    }
    auto find = [&](auto& function, const char* name) {
        if (!l.error.empty()) return;
        ::dlerror();
        void* symbol = ::dlsym(library, name);
        if (!symbol) l.error = std::string("SVG input: ") + SATINFLOW_RSVG_SONAME + " has no " + name;
        function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(symbol);
    };
    RsvgLibrary& f = l.functions;
    find(f.handle_new_from_stream_sync, "rsvg_handle_new_from_stream_sync");
    find(f.handle_set_dpi, "rsvg_handle_set_dpi");
    find(f.handle_get_intrinsic_dimensions, "rsvg_handle_get_intrinsic_dimensions");
    find(f.handle_get_intrinsic_size_in_pixels, "rsvg_handle_get_intrinsic_size_in_pixels");
    find(f.handle_get_geometry_for_layer, "rsvg_handle_get_geometry_for_layer");
    find(f.handle_render_document, "rsvg_handle_render_document");
    find(f.memory_input_stream_new_from_data, "g_memory_input_stream_new_from_data");
    find(f.object_unref, "g_object_unref");
    find(f.error_free, "g_error_free");
    // (Never closed: its objects live as long as the documents read.)
    return l;
}

}  // namespace

const RsvgLibrary& rsvg_library() {
    static const Loaded loaded = load();  // thread-safe, once
    if (!loaded.error.empty()) throw InputError(loaded.error);
    return loaded.functions;
}

}  // namespace satinflow
