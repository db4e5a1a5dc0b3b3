// A Cairo image surface as PNG bytes, written with libpng: 8-bit RGB when
// every pixel is opaque (a preview always is: the fabric covers it), else
// RGBA with the colours un-premultiplied as Cairo's own writer does. Rows
// go unfiltered at zlib's fastest level, which for these pictures (flat
// fabric, antialiased thread) is both several times faster and smaller
// than the adaptive filters at the default level (Cairo's writer): the
// badge sample's preview 23 ms and 512 KB against 109 ms and 574 KB.
#pragma once

#include <cairo.h>

#include <string>

namespace satinflow {

// Throws std::runtime_error for a surface that is not ARGB32 or RGB24 image
// data, or when libpng fails.
std::string surface_png(cairo_surface_t* surface);

}  // namespace satinflow
