// Text to an image: each line shaped by HarfBuzz with the font's own
// metrics (FreeType), glyphs rendered anti-aliased by FreeType and laid on
// a canvas at their shaped positions, lines a fixed spacing apart.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "input/text_libraries.hpp"
#include "satinflow/error.hpp"
#include "satinflow/text.hpp"

namespace satinflow {
namespace {

// A family name to a font file through fontconfig; empty when none matches
// the family itself (fontconfig would otherwise substitute any font).
std::string lookup_font_file(const std::string& family) {
    // A configuration of our own, destroyed after the lookup: nothing of
    // fontconfig's stays behind.
    FcConfig* config = fontconfig().FcInitLoadConfigAndFonts();
    if (!config) return {};
    std::unique_ptr<FcConfig, decltype(&FcConfigDestroy)> config_guard(config, fontconfig().FcConfigDestroy);
    FcPattern* pat = fontconfig().FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
    if (!pat) return {};
    fontconfig().FcConfigSubstitute(config, pat, FcMatchPattern);
    fontconfig().FcDefaultSubstitute(pat);
    FcResult result;
    FcPattern* match = fontconfig().FcFontMatch(config, pat, &result);
    std::string file;
    FcChar8* path = nullptr;
    FcChar8* found_family = nullptr;
    if (match && fontconfig().FcPatternGetString(match, FC_FILE, 0, &path) == FcResultMatch &&
        fontconfig().FcPatternGetString(match, FC_FAMILY, 0, &found_family) == FcResultMatch) {
        std::string a = reinterpret_cast<const char*>(found_family), b = family;
        auto lower = [](std::string s) {
            for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
            return s;
        };
        // Only the family asked for (a style after ':' or '-' may follow).
        if (lower(b).rfind(lower(a), 0) == 0) file = reinterpret_cast<const char*>(path);
    }
    if (match) fontconfig().FcPatternDestroy(match);
    fontconfig().FcPatternDestroy(pat);
    return file;
}

// The same, remembered for the life of the process: loading fontconfig's
// configuration costs more than rendering a word.
std::string font_file_for(const std::string& family) {
    static std::mutex mutex;
    static std::map<std::string, std::string> known;
    std::lock_guard<std::mutex> lock(mutex);
    auto it = known.find(family);
    if (it == known.end()) it = known.emplace(family, lookup_font_file(family)).first;
    return it->second;
}

// UTF-8 to code points; throws on malformed input.
std::vector<char32_t> decode_utf8(const std::string& s) {
    std::vector<char32_t> out;
    for (size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len == 0 || i + len > s.size()) throw InputError("text: not valid UTF-8");
        char32_t cp = len == 1 ? c : c & (0x7f >> len);
        for (int k = 1; k < len; ++k) {
            const auto d = static_cast<unsigned char>(s[i + k]);
            if ((d >> 6) != 2) throw InputError("text: not valid UTF-8");
            cp = (cp << 6) | (d & 0x3f);
        }
        if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10ffff)) ||
            (cp >= 0xd800 && cp <= 0xdfff))
            throw InputError("text: not valid UTF-8");
        out.push_back(cp);
        i += len;
    }
    return out;
}

// A glyph's coverage as 8-bit grey, top row first, w x h. An outline
// renders to grey, but a bitmap font's strike is 1, 2 or 4 bits a pixel
// (rows of fewer bytes than pixels) or colour, and rows may be stored
// bottom first (a negative pitch): each is converted first. Empty when
// FreeType cannot convert it.
std::vector<uint8_t> grey_coverage(FT_Library lib, const FT_Bitmap& glyph) {
    FT_Bitmap converted;
    freetype().FT_Bitmap_Init(&converted);
    const bool convert = glyph.pixel_mode != FT_PIXEL_MODE_GRAY;
    if (convert && freetype().FT_Bitmap_Convert(lib, &glyph, &converted, 1)) {
        freetype().FT_Bitmap_Done(lib, &converted);
        return {};
    }
    const FT_Bitmap& b = convert ? converted : glyph;
    const int w = int(b.width), h = int(b.rows);
    const int full = std::max(2, int(b.num_grays)) - 1;  // the value of full coverage
    const size_t stride = size_t(b.pitch < 0 ? -b.pitch : b.pitch);
    std::vector<uint8_t> out(size_t(w) * size_t(h));
    for (int r = 0; r < h; ++r) {
        const unsigned char* row = b.buffer + stride * size_t(b.pitch < 0 ? h - 1 - r : r);
        for (int c = 0; c < w; ++c) out[size_t(r) * w + c] = uint8_t(std::min(255, row[c] * 255 / full));
    }
    freetype().FT_Bitmap_Done(lib, &converted);
    return out;
}

struct FtLibrary {
    FT_Library lib = nullptr;
    FtLibrary() {
        if (freetype().FT_Init_FreeType(&lib)) throw std::runtime_error("FreeType cannot start");
    }
    ~FtLibrary() { freetype().FT_Done_FreeType(lib); }
};

}  // namespace

void size_lettering(TextOptions& text, double& height_mm, double& width_mm, double px_per_mm) {
    if (height_mm <= 0 && width_mm <= 0) height_mm = 10;
    text.height_px = height_mm > 0 ? height_mm * px_per_mm : 0;
    text.width_px = height_mm > 0 ? 0 : width_mm * px_per_mm;
}

RenderedText render_text(const std::string& utf8, const TextOptions& o) {
    const std::vector<char32_t> text = decode_utf8(utf8);
    if (text.size() > o.max_chars) throw InputError("text: over " + std::to_string(o.max_chars) + " characters");
    bool any = false;
    for (char32_t c : text) any = any || (c != '\n' && c != ' ' && c != '\t' && c != '\r');
    if (!any) throw InputError("text: nothing to sew (the text is empty)");

    RenderedText out;
    out.font_file = std::filesystem::exists(o.font) ? o.font : font_file_for(o.font);
    if (out.font_file.empty()) throw InputError("text: no font \"" + o.font + "\" (a font file or an installed family)");

    FtLibrary ft;
    FT_Face face = nullptr;
    if (freetype().FT_New_Face(ft.lib, out.font_file.c_str(), 0, &face) || !face)
        throw InputError("text: cannot read the font " + out.font_file);
    std::unique_ptr<FT_FaceRec_, decltype(&FT_Done_Face)> face_guard(face, freetype().FT_Done_Face);
    hb_font_t* font = nullptr;
    std::unique_ptr<hb_font_t, decltype(&hb_font_destroy)> font_guard(nullptr, harfbuzz().hb_font_destroy);
    auto set_size = [&](int em) {
        if (freetype().FT_Set_Pixel_Sizes(face, 0, FT_UInt(em))) throw InputError("text: the font " + out.font_file + " has no scalable size");
        if (!font) {
            font = harfbuzz().hb_ft_font_create_referenced(face);
            font_guard.reset(font);
        } else {
            harfbuzz().hb_ft_font_changed(font);
        }
    };

    // Every line shaped; glyphs with their pen positions (pixels, y down,
    // baseline of line k at k * spacing).
    struct Placed {
        unsigned glyph;
        double x, y;
    };
    std::vector<std::vector<char32_t>> lines(1);
    for (char32_t c : text) {
        if (c == '\n') lines.emplace_back();
        else if (c != '\r') lines.back().push_back(c);
    }
    auto shape = [&](int em, bool note_missing) {
        std::vector<Placed> placed;
        const double spacing = o.line_spacing * em;
        for (size_t li = 0; li < lines.size(); ++li) {
            const auto& line = lines[li];
            if (line.empty()) continue;
            hb_buffer_t* buf = harfbuzz().hb_buffer_create();
            std::unique_ptr<hb_buffer_t, decltype(&hb_buffer_destroy)> buf_guard(buf, harfbuzz().hb_buffer_destroy);
            harfbuzz().hb_buffer_add_utf32(buf, reinterpret_cast<const uint32_t*>(line.data()), int(line.size()), 0, int(line.size()));
            harfbuzz().hb_buffer_guess_segment_properties(buf);
            harfbuzz().hb_shape(font, buf, nullptr, 0);
            unsigned n = 0;
            const hb_glyph_info_t* info = harfbuzz().hb_buffer_get_glyph_infos(buf, &n);
            const hb_glyph_position_t* pos = harfbuzz().hb_buffer_get_glyph_positions(buf, &n);
            double x = 0;
            for (unsigned k = 0; k < n; ++k) {
                if (info[k].codepoint == 0) {
                    const char32_t c = line[info[k].cluster];
                    if (note_missing && c != ' ' && c != '\t' &&
                        std::find(out.missing.begin(), out.missing.end(), c) == out.missing.end())
                        out.missing.push_back(c);
                } else {
                    placed.push_back({info[k].codepoint, x + pos[k].x_offset / 64.0, li * spacing - pos[k].y_offset / 64.0});
                }
                x += pos[k].x_advance / 64.0;
            }
        }
        return placed;
    };

    int em = o.em_px;
    set_size(em);
    std::vector<Placed> placed = shape(em, true);
    if (o.height_px > 0 || o.width_px > 0) {
        // The ink's extent at this size, from the glyphs' outline boxes.
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const Placed& p : placed) {
            hb_glyph_extents_t e;
            if (!harfbuzz().hb_font_get_glyph_extents(font, p.glyph, &e) || e.width == 0 || e.height == 0) continue;
            x0 = std::min(x0, p.x + e.x_bearing / 64.0), x1 = std::max(x1, p.x + (e.x_bearing + e.width) / 64.0);
            y0 = std::min(y0, p.y - e.y_bearing / 64.0), y1 = std::max(y1, p.y - (e.y_bearing + e.height) / 64.0);
        }
        if (x1 > x0 && y1 > y0) {
            const double want = o.height_px > 0 ? o.height_px / (y1 - y0) : o.width_px / (x1 - x0);
            const int sized = int(std::clamp(std::round(em * want), double(std::max(1, o.min_em_px)), 4000.0));
            if (sized != em) {
                em = sized;
                set_size(em);
                placed = shape(em, false);
            }
        }
    }
    out.em_px = em;

    // Render, first to find the extent, then onto the canvas.
    struct Bitmap {
        int left, top, w, h;
        std::vector<uint8_t> px;
    };
    std::vector<Bitmap> bitmaps;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Placed& p : placed) {
        if (freetype().FT_Load_Glyph(face, p.glyph, FT_LOAD_DEFAULT) || freetype().FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL)) continue;
        const FT_Bitmap& b = face->glyph->bitmap;
        Bitmap bm;
        bm.left = int(std::lround(p.x)) + face->glyph->bitmap_left;
        bm.top = int(std::lround(p.y)) - face->glyph->bitmap_top;
        bm.w = int(b.width);
        bm.h = int(b.rows);
        if (bm.w == 0 || bm.h == 0) continue;
        bm.px = grey_coverage(ft.lib, b);
        if (bm.px.empty()) continue;
        x0 = std::min(x0, double(bm.left)), y0 = std::min(y0, double(bm.top));
        x1 = std::max(x1, double(bm.left + bm.w)), y1 = std::max(y1, double(bm.top + bm.h));
        bitmaps.push_back(std::move(bm));
    }
    if (bitmaps.empty()) throw InputError("text: the font has no glyph for any of the characters");
    const int margin = 4;
    const double width = x1 - x0 + 2 * margin, height = y1 - y0 + 2 * margin;
    if (width * height > 1e8) throw InputError("text: the rendered text would be over 1e8 pixels");
    Image& img = out.image;
    img.width = int(width);
    img.height = int(height);
    img.channels = 1;
    img.samples.assign(size_t(img.width) * img.height, 0);
    for (const Bitmap& bm : bitmaps)
        for (int r = 0; r < bm.h; ++r)
            for (int c = 0; c < bm.w; ++c) {
                const int X = bm.left - int(x0) + margin + c, Y = bm.top - int(y0) + margin + r;
                uint16_t& v = img.samples[size_t(Y) * img.width + X];
                v = std::max<uint16_t>(v, uint16_t(bm.px[size_t(r) * bm.w + c] * 257));
            }
    return out;
}

}  // namespace satinflow
