// Lettering: text set in a font (FreeType, with HarfBuzz shaping: kerning,
// ligatures, any script the font covers; fontconfig for family names),
// rendered as an image whose glyphs are the shapes of the design.
#pragma once

#include <string>
#include <vector>

#include "satinflow/image.hpp"

namespace satinflow {

struct TextOptions {
    std::string font = "Liberation Serif";  // a font file, or a family name for fontconfig
    int em_px = 240;                         // rendering size: pixels per em ...
    // ... unless one of these is set (> 0): the size that makes the ink of
    // the whole text this many pixels tall, or else wide; never under
    // min_em_px pixels per em, so that small text keeps its thin strokes.
    double height_px = 0;
    double width_px = 0;
    int min_em_px = 96;
    double line_spacing = 1.25;              // baseline to baseline, in ems
    size_t max_chars = 10000;
};

struct RenderedText {
    Image image;                 // grey: glyphs white on black, with a margin
    std::string font_file;       // the font used
    int em_px = 0;               // the size it was rendered at
    std::vector<char32_t> missing;  // characters the font has no glyph for
};

// Lettering's working resolution when none is asked for: strokes of 20 mm
// text are still 3 pixels and more (and min_em_px keeps small text finer).
inline constexpr double text_px_per_mm = 8.0;

// The rendering size of lettering whose design is `height_mm` tall (else
// `width_mm` wide; both 0: 10 mm tall, which is then set in them) at
// px_per_mm working pixels a millimetre.
void size_lettering(TextOptions& text, double& height_mm, double& width_mm, double px_per_mm);

// Lines are separated by '\n'. Throws InputError for empty text, text over
// max_chars, invalid UTF-8, or a font that cannot be found or read.
RenderedText render_text(const std::string& utf8, const TextOptions& options = {});

// The families of the installed outline fonts (fontconfig), sorted, each
// once; read once per process.
std::vector<std::string> font_families();

}  // namespace satinflow
