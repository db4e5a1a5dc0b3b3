// Vector input: SVG documents rendered with librsvg into an image whose
// drawn shapes are the shapes of the design, with the document's size in
// millimetres.
//
// A document is read from memory only and librsvg is given no base file, so
// nothing outside its bytes is ever read: references to files or URLs
// (<image>, <use>, xi:include, CSS @import) draw nothing; data: URLs inside
// the document do. Scripts are never run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "satinflow/image.hpp"

namespace satinflow {

struct SvgOptions {
    uint64_t max_bytes = 32ull << 20;   // larger documents are refused
    // Largest rendered raster, and largest page at the rendering's
    // resolution (librsvg draws filters and masks on page-sized surfaces),
    // both checked before rendering; measuring the drawing takes renderings
    // of at most 1024 x 1024 pixels besides, with the page at most 16
    // million pixels at their scale.
    uint64_t max_pixels = 100'000'000;
};

// Sizes and positions in document millimetres: x to the right, y down, from
// the page's top left corner.
struct SvgInfo {
    // The page: width and height in mm, cm, in, pt or pc (physical), or else
    // CSS pixels (px, em, ex, or the viewBox's user units when there is no
    // width or height) at 96 per inch. A width or height missing or 100%
    // follows from the other one and the viewBox's aspect ratio, or from the
    // viewBox alone.
    double width_mm = 0, height_mm = 0;
    bool physical = false;
    // The bounding box of what is drawn on the page (the drawing is clipped
    // to it), measured on a rendering: by svg_info to about 1/500 of its
    // larger side or a pixel of the page rendered at 16 million pixels,
    // whichever is larger, by render_svg to a pixel of its raster; exactly for
    // straight edges along the axes. Invisible elements do not count; clip
    // paths, markers and filters do.
    double ink_x_mm = 0, ink_y_mm = 0, ink_width_mm = 0, ink_height_mm = 0;
    bool empty = true;  // nothing is drawn
};

struct RenderedSvg {
    // RGBA (4 channels, 16-bit samples, not premultiplied) on a transparent
    // background: the drawn part with a margin of 4 transparent pixels on
    // every side.
    Image image;
    SvgInfo info;
    double px_per_mm = 0;                     // raster pixels per document millimetre
    double origin_x_mm = 0, origin_y_mm = 0;  // document position of pixel (0, 0)'s top left corner
};

// Whether the leading bytes of a file look like SVG: "<svg" after an
// optional UTF-8 byte order mark, whitespace, XML declaration, processing
// instructions, comments and doctype, or anywhere in the first 4 KiB when
// they are text.
bool is_svg_data(std::string_view head);

// Every failure is an InputError with a one-line message: a document over
// max_bytes, empty or not SVG, without a size (no width and height and no
// viewBox), of zero size, with a width or height that is a percentage
// other than 100%, or in em or ex with the other one missing.
SvgInfo svg_info(const std::string& bytes, const SvgOptions& options = {});

// Renders the drawn part at px_per_mm pixels per document millimetre; pixel
// (i, j) covers [origin_x_mm + i / px_per_mm, origin_x_mm + (i + 1) /
// px_per_mm) and the same down. Throws InputError as svg_info does, and when
// px_per_mm is not positive and finite, nothing is drawn, the page or the
// raster would be over max_pixels or the raster over 32767 pixels on a side, or the document reaches
// over 4 million pixels from it (Cairo's coordinates would overflow).
RenderedSvg render_svg(const std::string& bytes, double px_per_mm, const SvgOptions& options = {});

// A file's bytes, the size limit checked before it is read (InputError
// when it cannot be opened or read or is over max_bytes).
std::string read_svg_file(const std::string& path, const SvgOptions& options = {});

// render_svg of a file's bytes; the size limit is checked before the file is
// read. The file's path is not given to librsvg.
RenderedSvg render_svg_file(const std::string& path, double px_per_mm, const SvgOptions& options = {});

}  // namespace satinflow
