// The PEC block's thumbnails: 48 x 38 pixels, 1 bit a pixel, 6 bytes a row
// with the leftmost pixel in the low bit, 228 bytes an image. Each has a
// frame with cut corners (rows 0 and 37, columns 0 and 47 stay clear) round the
// design, scaled to fit pixels 4..44 x 4..34 (centre 24, 19) and centred;
// every stitch is drawn as a line from the needle's previous position.
#pragma once

#include <string>
#include <vector>

#include "io/machine/encoding.hpp"

namespace satinflow::machine {

inline constexpr int thumbnail_width = 48, thumbnail_height = 38;
inline constexpr size_t thumbnail_bytes = thumbnail_width / 8 * thumbnail_height;

// blocks + 1 images: the whole design, then each colour block's stitches.
// `steps` are y down with the needle starting at (0, 0); `bounds` theirs.
std::string pec_thumbnails(const std::vector<Step>& steps, const Bounds& bounds, size_t blocks);

}  // namespace satinflow::machine
