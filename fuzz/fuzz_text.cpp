// fuzz_text: lettering, in three modes chosen by the first byte (mod 3):
//
//   0  text: the rest is the text (UTF-8, lines split at '\n'; the second
//      byte sets the size), set in the bundled Liberation font; every
//      fourth rendering small enough is digitized and sewn as `satinflow
//      text` does (one layer, reading order).
//   1  damaged font: a copy of the Liberation font with bytes replaced:
//      after the mode byte, a length byte and that many bytes of text
//      ("Satin Hq" when none), then patches of 4 bytes each, a 3-byte
//      offset (big-endian, modulo the font's size) and the new byte.
//   2  font file: the rest is a whole font file (the corpus holds small
//      subsets of Liberation fonts), set with a fixed text.
//
// A font reaches render_text as a file (TextOptions::font takes a path),
// written for each run to a file of this process in $TMPDIR.
//
// Legitimate outcome: InputError (invalid UTF-8, empty text, a font that
// cannot be read or has no glyph for any character, a rendering over 1e8
// pixels), or a rendering. Anything else is a finding (fuzz_support.hpp).
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz_support.hpp"
#include "satinflow/text.hpp"

using namespace satinflow;

namespace {

const std::string& seed_font() {
    static const std::string bytes = [] {
        std::ifstream in(SATINFLOW_FUZZ_FONT, std::ios::binary);
        std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (b.empty()) {
            std::fprintf(stderr, "fuzz_text: cannot read %s (install fonts-liberation)\n", SATINFLOW_FUZZ_FONT);
            std::abort();
        }
        return b;
    }();
    return bytes;
}

// The font file of this process, rewritten for each run.
const std::string& font_path() {
    static const std::string path = [] {
        const char* tmp = std::getenv("TMPDIR");
        const std::filesystem::path dir = tmp && *tmp ? tmp : "/tmp";
        return (dir / ("satinflow-fuzz-text-" + std::to_string(getpid()) + ".ttf")).string();
    }();
    return path;
}

const std::string& write_font(const std::string& bytes) {
    std::ofstream out(font_path(), std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    FUZZ_CHECK(bool(out));
    return font_path();
}

// Renders and checks what render_text promises of a rendering.
void render(const std::string& text, const TextOptions& o, uint64_t h, bool digitize) {
    RenderedText r;
    if (!fuzz::accepted([&] { r = render_text(text, o); })) return;
    const Image& im = r.image;
    FUZZ_CHECK(im.channels == 1 && im.width > 0 && im.height > 0);
    FUZZ_CHECK(im.samples.size() == size_t(im.width) * size_t(im.height));
    FUZZ_CHECK(double(im.width) * im.height <= 1e8);
    FUZZ_CHECK(r.em_px > 0 && r.em_px <= std::max(o.em_px, 4000));
    if (!digitize || h % 4 != 0 || uint64_t(im.width) * uint64_t(im.height) > fuzz::max_pixels) return;
    DigitizeOptions d = fuzz::digitize_variant(h >> 2);
    d.one_layer = true;
    d.pipeline.scale = 1;
    d.width_mm = d.height_mm = d.dpi = 0;
    d.px_per_mm = text_px_per_mm;
    StitchOptions s = fuzz::stitch_variant(h >> 2);
    s.order = ShapeOrder::reading;
    fuzz::digitize_everything(im, d, s);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    const uint64_t h = fuzz::input_hash(data, size);
    const int mode = data[0] % 3;
    const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
    TextOptions o;
    o.max_chars = 200;
    o.min_em_px = 8;

    if (mode == 0) {
        o.font = SATINFLOW_FUZZ_FONT;
        if (rest.empty()) return 0;
        o.em_px = 8 + static_cast<unsigned char>(rest[0]) % 64;
        // Now and then a size from the ink's height, as lettering sizes it.
        if (static_cast<unsigned char>(rest[0]) >= 192) o.height_px = o.em_px;
        render(rest.substr(1), o, h, true);
    } else if (mode == 1) {
        const size_t length = rest.empty() ? 0 : std::min(size_t(static_cast<unsigned char>(rest[0])), rest.size() - 1);
        const std::string text = length ? rest.substr(1, length) : "Satin Hq";
        std::string font = seed_font();
        for (size_t at = 1 + length; at + 4 <= rest.size(); at += 4) {
            const auto byte = [&](size_t k) { return size_t(static_cast<unsigned char>(rest[at + k])); };
            font[((byte(0) << 16) | (byte(1) << 8) | byte(2)) % font.size()] = char(byte(3));
        }
        o.font = write_font(font);
        o.em_px = 32;
        render(text, o, h, false);
    } else {
        o.font = write_font(rest);
        o.em_px = 32;
        render("Satin Hq\nAO", o, h, false);
    }
    return 0;
}
