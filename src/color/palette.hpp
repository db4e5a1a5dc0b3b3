// The thread colours of a raster logo (issue: colour raster logos).
//
// Only "flat" pixels vote: a pixel whose four neighbours are all opaque and
// within a small colour step of it. Anti-aliased edge pixels mix two
// colours and are almost never flat, so they cannot become colours of their
// own; noise spreads a flat area's votes over near colours, which the
// grouping below joins.
//
// The votes are grouped greedily in CIE Lab: the colour with the most votes
// within `tolerance` of it becomes a thread colour and takes those votes;
// then the next, until the best has fewer than min_votes (or N colours are
// found). The background colour, when there is one, is taken first and is
// not a thread colour. A thread colour is the exact colour most of its votes
// have when over half of them agree (flat logos keep their colours), else
// their mean.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "color/lab.hpp"

namespace satinflow {

// A pixel's colour packed 0xRRGGBB.
inline uint32_t pack(Rgb8 c) { return uint32_t(c.r) << 16 | uint32_t(c.g) << 8 | c.b; }
inline Rgb8 unpack(uint32_t v) { return {uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)}; }

// Pixels as 8-bit colours with an opaque flag (row-major).
struct ColorRaster {
    int width = 0, height = 0;
    std::vector<uint32_t> rgb;
    std::vector<uint8_t> opaque;  // 1 opaque, 0 not (flat_pixels combines the flags bitwise)
};

// Whether a pixel's four neighbours are all opaque and within `step` (the
// largest channel difference) of it.
std::vector<uint8_t> flat_pixels(const ColorRaster& raster, int step);

struct PaletteOptions {
    int colors = 0;  // 0: automatic
    int max_colors = 32;
    double tolerance = 14.0;
    int64_t min_votes = 16;
    std::optional<Rgb8> background;  // taken first, not a thread colour
};

std::vector<Rgb8> find_palette(const ColorRaster& raster, const std::vector<uint8_t>& flat, const PaletteOptions& o);

}  // namespace satinflow
