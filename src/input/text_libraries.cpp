#include "input/text_libraries.hpp"

namespace satinflow {

const FreetypeLibrary& freetype() {
    static const LoadedLibrary<FreetypeLibrary> loaded = load_library<FreetypeLibrary>(
        "libfreetype.so.6", "text needs FreeType (Debian: libfreetype6),",
        [](auto& find, FreetypeLibrary& l) { SATINFLOW_FREETYPE_FUNCTIONS(SATINFLOW_FIND_FUNCTION) });
    return functions_or_throw(loaded);
}

const HarfbuzzLibrary& harfbuzz() {
    static const LoadedLibrary<HarfbuzzLibrary> loaded = load_library<HarfbuzzLibrary>(
        "libharfbuzz.so.0", "text needs HarfBuzz (Debian: libharfbuzz0b),",
        [](auto& find, HarfbuzzLibrary& l) { SATINFLOW_HARFBUZZ_FUNCTIONS(SATINFLOW_FIND_FUNCTION) });
    return functions_or_throw(loaded);
}

const FontconfigLibrary& fontconfig() {
    static const LoadedLibrary<FontconfigLibrary> loaded = load_library<FontconfigLibrary>(
        "libfontconfig.so.1", "fonts are found with Fontconfig (Debian: libfontconfig1),",
        [](auto& find, FontconfigLibrary& l) { SATINFLOW_FONTCONFIG_FUNCTIONS(SATINFLOW_FIND_FUNCTION) });
    return functions_or_throw(loaded);
}

}  // namespace satinflow
