// render_text with fonts other than a well-formed outline font: a bitmap
// font (glyphs stored 1 bit a pixel, rows of fewer bytes than pixels) and
// damaged font files, which must give InputError and never a crash (cases
// found by fuzz/fuzz_text.cpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "satinflow/error.hpp"
#include "satinflow/text.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace satinflow {
namespace {

class TextFonts : public test::ScratchFolderTest {};

// A BDF bitmap font of one strike, 32 pixels, with one glyph 'A': a 16 x 24
// box whose outer two columns and rows 0, 1, 12 and 13 are set (144 pixels).
std::string box_font() {
    std::string rows;
    for (int y = 0; y < 24; ++y) rows += (y < 2 || y == 12 || y == 13) ? "FFFF\n" : "C003\n";
    return "STARTFONT 2.1\n"
           "FONT -satinflow-box-medium-r-normal--32-320-75-75-c-160-iso10646-1\n"
           "SIZE 32 75 75\n"
           "FONTBOUNDINGBOX 16 32 0 -8\n"
           "STARTPROPERTIES 5\n"
           "PIXEL_SIZE 32\n"
           "FONT_ASCENT 24\n"
           "FONT_DESCENT 8\n"
           "CHARSET_REGISTRY \"ISO10646\"\n"
           "CHARSET_ENCODING \"1\"\n"
           "ENDPROPERTIES\n"
           "CHARS 1\n"
           "STARTCHAR A\n"
           "ENCODING 65\n"
           "SWIDTH 500 0\n"
           "DWIDTH 18 0\n"
           "BBX 16 24 0 0\n"
           "BITMAP\n" +
           rows + "ENDCHAR\nENDFONT\n";
}

TEST_F(TextFonts, BitmapFontGlyphsAreTheirBits) {
    TextOptions o;
    o.font = write("box.bdf", box_font()).string();
    o.em_px = 32;  // the strike's size
    o.min_em_px = 8;
    const RenderedText t = render_text("AA", o);
    // Two boxes 18 pixels apart (their advance) with the 4-pixel margin:
    // every pixel fully on or off, 2 x 144 on, in the box's pattern.
    ASSERT_EQ(t.image.channels, 1);
    EXPECT_EQ(t.image.width, 18 + 16 + 8);
    EXPECT_EQ(t.image.height, 24 + 8);
    int on = 0;
    for (int y = 0; y < t.image.height; ++y)
        for (int x = 0; x < t.image.width; ++x) {
            const uint16_t v = t.image.pixel(x, y)[0];
            ASSERT_TRUE(v == 0 || v == 65535) << x << "," << y << ": " << v;
            const int gx = x - 4 - (x - 4 >= 18 ? 18 : 0), gy = y - 4;
            const bool inside = gx >= 0 && gx < 16 && gy >= 0 && gy < 24;
            const bool set = inside && (gy < 2 || gy == 12 || gy == 13 || gx < 2 || gx >= 14);
            EXPECT_EQ(v == 65535, set) << x << "," << y;
            on += v == 65535;
        }
    EXPECT_EQ(on, 2 * 144);
}

TEST_F(TextFonts, DamagedFontFilesAreInputErrors) {
    std::ifstream in("/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf", std::ios::binary);
    const std::string font((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(font.size(), 10000u) << "fonts-liberation is not installed";
    TextOptions o;
    o.em_px = 32;
    for (const std::string& bytes : {std::string(), font.substr(0, 12), font.substr(0, 2000), std::string(500, 'x'),
                                     box_font().substr(0, 300)}) {
        o.font = write("damaged.ttf", bytes).string();
        EXPECT_THROW(render_text("Satin", o), InputError) << bytes.size() << " bytes";
    }
}

}  // namespace
}  // namespace satinflow
