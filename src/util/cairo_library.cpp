#include "util/cairo_library.hpp"

namespace satinflow {

const CairoLibrary& cairo() {
    static const LoadedLibrary<CairoLibrary> loaded = load_library<CairoLibrary>(
        "libcairo.so.2", "drawing needs Cairo (Debian: libcairo2),",
        [](auto& find, CairoLibrary& l) { SATINFLOW_CAIRO_FUNCTIONS(SATINFLOW_FIND_FUNCTION) });
    return functions_or_throw(loaded);
}

}  // namespace satinflow
