// The font families fontconfig knows, for choosing a lettering font.
#include <algorithm>
#include <memory>
#include <mutex>

#include "input/text_libraries.hpp"
#include "satinflow/text.hpp"

namespace satinflow {
namespace {

std::vector<std::string> list_families() {
    // A configuration of our own, destroyed after the listing (as the font
    // lookups of text_render.cpp do).
    FcConfig* config = fontconfig().FcInitLoadConfigAndFonts();
    if (!config) return {};
    std::unique_ptr<FcConfig, decltype(&FcConfigDestroy)> config_guard(config, fontconfig().FcConfigDestroy);
    FcPattern* pattern = fontconfig().FcPatternCreate();
    FcObjectSet* objects = fontconfig().FcObjectSetBuild(FC_FAMILY, FC_OUTLINE, nullptr);
    FcFontSet* fonts = pattern && objects ? fontconfig().FcFontList(config, pattern, objects) : nullptr;
    std::vector<std::string> out;
    for (int i = 0; fonts && i < fonts->nfont; ++i) {
        FcBool outline = FcFalse;
        FcChar8* family = nullptr;
        // Outline fonts only: their glyphs scale to any height.
        if (fontconfig().FcPatternGetBool(fonts->fonts[i], FC_OUTLINE, 0, &outline) != FcResultMatch || !outline) continue;
        if (fontconfig().FcPatternGetString(fonts->fonts[i], FC_FAMILY, 0, &family) == FcResultMatch)
            out.emplace_back(reinterpret_cast<const char*>(family));
    }
    if (fonts) fontconfig().FcFontSetDestroy(fonts);
    if (objects) fontconfig().FcObjectSetDestroy(objects);
    if (pattern) fontconfig().FcPatternDestroy(pattern);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

std::vector<std::string> font_families() {
    static std::once_flag once;
    static std::vector<std::string> families;
    std::call_once(once, [] { families = list_families(); });
    return families;
}

}  // namespace satinflow
