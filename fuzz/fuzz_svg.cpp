// fuzz_svg: the bytes are an SVG document, read by svg.hpp as `satinflow
// digitize` reads an SVG file: measured by svg_info, rendered by render_svg
// at a resolution that makes the drawing about 128 pixels on its larger side,
// and, when it renders, digitized and written into every output as a
// rendered document is (scale 1, the document's own millimetres).
//
// Legitimate outcomes: InputError from svg_info or render_svg (not SVG, no
// size, nothing drawn, too far out to render) or from digitizing (no
// shape); anything else is a finding (fuzz_support.hpp). svg.hpp promises
// that nothing outside the document is read: librsvg gets no base file, so
// references to files or URLs in the corpus draw nothing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "satinflow/svg.hpp"

using namespace satinflow;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    is_svg_data(bytes);
    SvgOptions so;
    so.max_bytes = 1 << 20;
    so.max_pixels = fuzz::max_pixels;

    SvgInfo info;
    if (!fuzz::accepted([&] { info = svg_info(bytes, so); })) return 0;
    FUZZ_CHECK(std::isfinite(info.width_mm) && std::isfinite(info.height_mm));
    FUZZ_CHECK(info.width_mm > 0 && info.height_mm > 0);
    if (info.empty) return 0;
    FUZZ_CHECK(info.ink_width_mm >= 0 && info.ink_height_mm >= 0);

    const double side = std::max(info.ink_width_mm, info.ink_height_mm);
    const double ppm = side > 0 ? std::clamp(128 / side, 1e-3, 1e6) : 1.0;
    RenderedSvg r;
    if (!fuzz::accepted([&] { r = render_svg(bytes, ppm, so); })) return 0;
    const Image& im = r.image;
    FUZZ_CHECK(r.px_per_mm == ppm);
    FUZZ_CHECK(im.channels == 4 && im.width > 8 && im.height > 8);
    FUZZ_CHECK(uint64_t(im.width) * uint64_t(im.height) <= fuzz::max_pixels);
    FUZZ_CHECK(im.samples.size() == size_t(im.width) * size_t(im.height) * 4);
    FUZZ_CHECK(!r.info.empty);

    const uint64_t h = fuzz::input_hash(data, size);
    DigitizeOptions o = fuzz::digitize_variant(h);
    // As digitize_file treats a rendered document.
    o.pipeline.scale = 1.0;
    o.dpi = 0;
    if (o.width_mm <= 0 && o.height_mm <= 0) o.px_per_mm = ppm;
    fuzz::digitize_everything(im, o, fuzz::stitch_variant(h));
    return 0;
}
