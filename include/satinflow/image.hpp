// Raster input: decoded images, the shape mask and the rules that pick the
// shape's pixels out of an image.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace satinflow {

// A decoded image. Samples are normalised to 16 bits (0..65535) whatever the
// file's bit depth; channels are interleaved: 1 = grey, 2 = grey+alpha,
// 3 = RGB, 4 = RGBA.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<uint16_t> samples;

    bool has_alpha() const { return channels == 2 || channels == 4; }
    const uint16_t* pixel(int x, int y) const {
        return samples.data() + (size_t(y) * width + x) * channels;
    }
};

// A real-valued single-channel raster (row-major).
struct FloatRaster {
    int width = 0;
    int height = 0;
    std::vector<float> values;
    float at(int x, int y) const { return values[size_t(y) * width + x]; }
};

// A binary mask, row-major, 1 = shape, 0 = background.
struct Mask {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> data;

    Mask() = default;
    Mask(int w, int h) : width(w), height(h), data(size_t(w) * h, 0) {}
    uint8_t at(int x, int y) const { return data[size_t(y) * width + x]; }
    uint8_t& at(int x, int y) { return data[size_t(y) * width + x]; }
    // 0 outside the raster.
    uint8_t get(int x, int y) const {
        return (x < 0 || y < 0 || x >= width || y >= height) ? 0 : at(x, y);
    }
    // The number of nonzero pixels (eight at a time: a byte's high bit is
    // set where any of its bits is).
    size_t count() const {
        constexpr uint64_t kLows = 0x7f7f7f7f7f7f7f7full, kHighs = 0x8080808080808080ull;
        size_t n = 0, i = 0;
        for (; i + 8 <= data.size(); i += 8) {
            uint64_t v;
            std::memcpy(&v, data.data() + i, 8);
            n += size_t(std::popcount((((v & kLows) + kLows) | v) & kHighs));
        }
        for (; i < data.size(); ++i) n += data[i] != 0;
        return n;
    }
};

struct LoadOptions {
    // Largest accepted width * height, checked before decoding.
    uint64_t max_pixels = 100'000'000;
};

// How the shape's pixels are chosen.
struct ForegroundOptions {
    bool invert = false;      // swap shape and background after the rule below
    double threshold = -1.0;  // in [0,1]: shape = luminance below it; < 0: automatic
};

}  // namespace satinflow
