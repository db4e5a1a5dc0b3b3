// FreeType, HarfBuzz and Fontconfig, loaded when text is first set or fonts
// first listed: see util/shared_library.hpp.
#pragma once

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_BITMAP_H
#include <hb-ft.h>
#include <hb.h>

#include "util/shared_library.hpp"

namespace satinflow {

#define SATINFLOW_FREETYPE_FUNCTIONS(X)                                                                    \
    X(FT_Bitmap_Convert) X(FT_Bitmap_Done) X(FT_Bitmap_Init) X(FT_Done_Face) X(FT_Done_FreeType)         \
    X(FT_Init_FreeType) X(FT_Load_Glyph) X(FT_New_Face) X(FT_Render_Glyph) X(FT_Set_Pixel_Sizes)

#define SATINFLOW_HARFBUZZ_FUNCTIONS(X)                                                                 \
    X(hb_buffer_add_utf32) X(hb_buffer_create) X(hb_buffer_destroy) X(hb_buffer_get_glyph_infos)       \
    X(hb_buffer_get_glyph_positions) X(hb_buffer_guess_segment_properties) X(hb_font_destroy)           \
    X(hb_font_get_glyph_extents) X(hb_ft_font_changed) X(hb_ft_font_create_referenced) X(hb_shape)

#define SATINFLOW_FONTCONFIG_FUNCTIONS(X)                                                                \
    X(FcConfigDestroy) X(FcConfigSubstitute) X(FcDefaultSubstitute) X(FcFontList) X(FcFontMatch)         \
    X(FcFontSetDestroy) X(FcInitLoadConfigAndFonts) X(FcNameParse) X(FcObjectSetBuild)                   \
    X(FcObjectSetDestroy) X(FcPatternCreate) X(FcPatternDestroy) X(FcPatternGetBool) X(FcPatternGetString)

struct FreetypeLibrary {
    SATINFLOW_FREETYPE_FUNCTIONS(SATINFLOW_LIBRARY_FUNCTION)
};
struct HarfbuzzLibrary {
    SATINFLOW_HARFBUZZ_FUNCTIONS(SATINFLOW_LIBRARY_FUNCTION)
};
struct FontconfigLibrary {
    SATINFLOW_FONTCONFIG_FUNCTIONS(SATINFLOW_LIBRARY_FUNCTION)
};

// Each loaded on its first call (once, whichever thread asks first). They
// throw std::runtime_error naming the library when it or a function is
// missing.
const FreetypeLibrary& freetype();
const HarfbuzzLibrary& harfbuzz();
const FontconfigLibrary& fontconfig();

}  // namespace satinflow
