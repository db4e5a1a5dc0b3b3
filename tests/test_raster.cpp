// Tests of the raster stage: PNG/PNM decoding (PNG test files are written
// here with libpng's write API), foreground weights, resampling and connected
// components, plus the real sample images under /work/shared/data.

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "raster/components.hpp"
#include "raster/foreground.hpp"
#include "raster/image_io.hpp"
#include "raster/resample.hpp"
#include "raster/row_divider.hpp"
#include "raster/runs.hpp"
#include "satinflow/error.hpp"

namespace fs = std::filesystem;
using namespace satinflow;

namespace {

// ---------------------------------------------------------------------------
// Helpers: PNG writing
// ---------------------------------------------------------------------------

// What to write: rows already packed in the file's format (big-endian 16-bit
// samples, sub-byte samples MSB first).
struct PngSpec {
    int width = 0;
    int height = 0;
    int bit_depth = 8;
    int color_type = PNG_COLOR_TYPE_GRAY;
    bool interlaced = false;
    std::vector<std::vector<uint8_t>> rows;
    std::vector<png_color> palette;
    std::vector<uint8_t> palette_alpha;  // tRNS for palette images
    bool has_trns_colour = false;        // tRNS for grey / RGB images
    png_color_16 trns_colour{};
};

void append_to_vector(png_structp png, png_bytep data, size_t length) {
    auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length);
}

void flush_nothing(png_structp) {}

// Kept free of C++ objects with destructors, since libpng errors longjmp here.
bool write_png_plain(png_structp png, png_infop info, const PngSpec* spec, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, spec->width, spec->height, spec->bit_depth, spec->color_type,
                 spec->interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!spec->palette.empty())
        png_set_PLTE(png, info, spec->palette.data(), int(spec->palette.size()));
    if (!spec->palette_alpha.empty())
        png_set_tRNS(png, info, spec->palette_alpha.data(), int(spec->palette_alpha.size()),
                     nullptr);
    if (spec->has_trns_colour) png_set_tRNS(png, info, nullptr, 0, &spec->trns_colour);
    png_write_info(png, info);
    png_write_image(png, rows);  // does the Adam7 passes itself when interlaced
    png_write_end(png, nullptr);
    return true;
}

std::vector<uint8_t> encode_png(const PngSpec& spec) {
    std::vector<uint8_t> bytes;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        ADD_FAILURE() << "png_create_write_struct failed";
        return bytes;
    }
    png_set_write_fn(png, &bytes, append_to_vector, flush_nothing);
    std::vector<png_bytep> rows;
    for (auto& row : spec.rows) rows.push_back(const_cast<png_bytep>(row.data()));
    bool ok = write_png_plain(png, info, &spec, rows.data());
    png_destroy_write_struct(&png, &info);
    EXPECT_TRUE(ok) << "libpng failed to write the test image";
    return bytes;
}

int file_channels(int color_type) {
    switch (color_type) {
        case PNG_COLOR_TYPE_GRAY:
        case PNG_COLOR_TYPE_PALETTE: return 1;
        case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
        case PNG_COLOR_TYPE_RGB: return 3;
        default: return 4;
    }
}

// Packs one row of samples (each < 2^depth) into PNG row bytes.
std::vector<uint8_t> pack_row(const std::vector<uint32_t>& samples, int depth) {
    std::vector<uint8_t> row;
    if (depth == 16) {
        for (uint32_t v : samples) {
            row.push_back(uint8_t(v >> 8));
            row.push_back(uint8_t(v & 0xFF));
        }
    } else if (depth == 8) {
        for (uint32_t v : samples) row.push_back(uint8_t(v));
    } else {
        row.assign((samples.size() * depth + 7) / 8, 0);
        for (size_t i = 0; i < samples.size(); ++i) {
            size_t bit = i * depth;
            row[bit / 8] |= uint8_t(samples[i] << (8 - depth - bit % 8));
        }
    }
    return row;
}

// A deterministic sample pattern that exercises both bytes of 16-bit values.
uint32_t pattern(int x, int y, int c, int depth) {
    uint32_t v = uint32_t(x) * 7919u + uint32_t(y) * 104729u + uint32_t(c) * 31337u +
                 uint32_t(x * y) * 13u;
    v ^= v >> 7;
    return v & ((1u << depth) - 1);
}

png_color palette_colour(int i) {
    return png_color{uint8_t(i * 37 + 11), uint8_t(i * 91 + 3), uint8_t(255 - i * 5)};
}

struct TestPng {
    std::vector<uint8_t> bytes;
    Image expected;  // what the decoder must produce
};

// Writes a w x h PNG of the given type with a known pattern and works out the
// decoded image independently of the decoder.
TestPng make_test_png(int color_type, int depth, int w, int h, bool interlaced, bool trns) {
    PngSpec spec;
    spec.width = w;
    spec.height = h;
    spec.bit_depth = depth;
    spec.color_type = color_type;
    spec.interlaced = interlaced;
    const int fc = file_channels(color_type);
    const uint32_t maxv = (1u << depth) - 1;
    const uint32_t unit = 65535u / maxv;  // exact for depths 1, 2, 4, 8, 16

    std::vector<uint32_t> raw(size_t(w) * h * fc);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < fc; ++c) raw[(size_t(y) * w + x) * fc + c] = pattern(x, y, c, depth);
    for (int y = 0; y < h; ++y)
        spec.rows.push_back(pack_row(
            std::vector<uint32_t>(raw.begin() + size_t(y) * w * fc, raw.begin() + size_t(y + 1) * w * fc),
            depth));

    TestPng out;
    Image& e = out.expected;
    e.width = w;
    e.height = h;
    if (color_type == PNG_COLOR_TYPE_PALETTE) {
        const int entries = 1 << depth;
        for (int i = 0; i < entries; ++i) spec.palette.push_back(palette_colour(i));
        if (trns)
            for (int i = 0; i < std::min(entries, 6); ++i) spec.palette_alpha.push_back(uint8_t(i * 40));
        e.channels = trns ? 4 : 3;
        for (uint32_t index : raw) {
            png_color c = palette_colour(int(index));
            e.samples.push_back(uint16_t(c.red * 257));
            e.samples.push_back(uint16_t(c.green * 257));
            e.samples.push_back(uint16_t(c.blue * 257));
            if (trns)
                e.samples.push_back(index < spec.palette_alpha.size()
                                        ? uint16_t(spec.palette_alpha[index] * 257)
                                        : uint16_t(65535));
        }
    } else if (trns) {
        // tRNS on grey or RGB: the colour of one chosen pixel becomes transparent.
        const size_t chosen = (size_t(h > 1 ? 1 : 0) * w + (w > 2 ? 2 : 0)) * fc;
        spec.has_trns_colour = true;
        if (color_type == PNG_COLOR_TYPE_GRAY) {
            spec.trns_colour.gray = uint16_t(raw[chosen]);
        } else {
            spec.trns_colour.red = uint16_t(raw[chosen]);
            spec.trns_colour.green = uint16_t(raw[chosen + 1]);
            spec.trns_colour.blue = uint16_t(raw[chosen + 2]);
        }
        e.channels = fc + 1;
        for (size_t p = 0; p < raw.size(); p += fc) {
            bool transparent = true;
            for (int c = 0; c < fc; ++c) {
                e.samples.push_back(uint16_t(raw[p + c] * unit));
                transparent = transparent && raw[p + c] == raw[chosen + c];
            }
            e.samples.push_back(transparent ? 0 : 65535);
        }
    } else {
        e.channels = fc;
        for (uint32_t v : raw) e.samples.push_back(uint16_t(v * unit));
    }
    out.bytes = encode_png(spec);
    return out;
}

// An 8-bit RGB PNG of random (incompressible) pixels.
std::vector<uint8_t> random_rgb_png(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    PngSpec spec;
    spec.width = w;
    spec.height = h;
    spec.color_type = PNG_COLOR_TYPE_RGB;
    for (int y = 0; y < h; ++y) {
        std::vector<uint8_t> row(size_t(w) * 3);
        for (auto& b : row) b = uint8_t(rng());
        spec.rows.push_back(row);
    }
    return encode_png(spec);
}

// CRC-32 as PNG uses it (bitwise; speed does not matter here).
uint32_t crc32_of(const uint8_t* data, size_t n) {
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

uint32_t get_be32(const uint8_t* p) {
    return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3];
}

void append_chunk(std::vector<uint8_t>& png, const char* type, const std::vector<uint8_t>& data) {
    put_be32(png, uint32_t(data.size()));
    size_t start = png.size();
    png.insert(png.end(), type, type + 4);
    png.insert(png.end(), data.begin(), data.end());
    put_be32(png, crc32_of(png.data() + start, png.size() - start));
}

// A hand-made PNG with the given IHDR and a few bytes of (bogus) image data.
std::vector<uint8_t> png_with_header(uint32_t w, uint32_t h, uint8_t depth, uint8_t color_type) {
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<uint8_t> ihdr;
    put_be32(ihdr, w);
    put_be32(ihdr, h);
    ihdr.insert(ihdr.end(), {depth, color_type, 0, 0, 0});
    append_chunk(png, "IHDR", ihdr);
    append_chunk(png, "IDAT", {0x78, 0x9C, 0x63, 0x00, 0x00, 0x00, 0x01, 0x00, 0x01});
    append_chunk(png, "IEND", {});
    return png;
}

// Offset of the first chunk of the given type's data (0 if none).
size_t find_chunk_data(const std::vector<uint8_t>& png, const char* type, uint32_t* length) {
    for (size_t pos = 8; pos + 12 <= png.size();) {
        uint32_t len = get_be32(&png[pos]);
        if (std::memcmp(&png[pos + 4], type, 4) == 0) {
            *length = len;
            return pos + 8;
        }
        pos += 12 + size_t(len);
    }
    return 0;
}

// ---------------------------------------------------------------------------
// Other helpers
// ---------------------------------------------------------------------------

std::vector<uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

Image decode(const std::vector<uint8_t>& bytes, LoadOptions options = {}) {
    return decode_image(bytes.data(), bytes.size(), options);
}

// The InputError message from decoding, or "" if decoding succeeded.
std::string decode_error(const std::vector<uint8_t>& bytes, LoadOptions options = {}) {
    try {
        decode(bytes, options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expect_one_line_lower_case(const std::string& message) {
    ASSERT_FALSE(message.empty());
    EXPECT_TRUE(std::islower(static_cast<unsigned char>(message[0]))) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

Image grey_image(int w, int h, uint16_t value) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    img.samples.assign(size_t(w) * h, value);
    return img;
}

Mask mask_from(const std::vector<std::string>& rows) {
    Mask m(int(rows[0].size()), int(rows.size()));
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) m.at(x, y) = rows[y][x] == '#';
    return m;
}

FloatRaster constant_raster(int w, int h, float v) {
    FloatRaster r;
    r.width = w;
    r.height = h;
    r.values.assign(size_t(w) * h, v);
    return r;
}

// A scratch directory, removed afterwards.
class TempDir {
public:
    TempDir() {
        std::random_device rd;
        path_ = fs::temp_directory_path() / ("satinflow_raster_" + std::to_string(rd()));
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    fs::path file(const std::string& name, const std::vector<uint8_t>& bytes) const {
        fs::path p = path_ / name;
        std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                 std::streamsize(bytes.size()));
        return p;
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

}  // namespace

// ===========================================================================
// PNG decoding
// ===========================================================================

TEST(DecodePng, EveryColourTypeAndBitDepth) {
    struct Case {
        int color_type;
        int depth;
        bool trns;
    };
    const Case cases[] = {
        {PNG_COLOR_TYPE_GRAY, 1, false},       {PNG_COLOR_TYPE_GRAY, 2, false},
        {PNG_COLOR_TYPE_GRAY, 4, false},       {PNG_COLOR_TYPE_GRAY, 8, false},
        {PNG_COLOR_TYPE_GRAY, 16, false},      {PNG_COLOR_TYPE_GRAY_ALPHA, 8, false},
        {PNG_COLOR_TYPE_GRAY_ALPHA, 16, false}, {PNG_COLOR_TYPE_RGB, 8, false},
        {PNG_COLOR_TYPE_RGB, 16, false},       {PNG_COLOR_TYPE_RGB_ALPHA, 8, false},
        {PNG_COLOR_TYPE_RGB_ALPHA, 16, false}, {PNG_COLOR_TYPE_PALETTE, 1, false},
        {PNG_COLOR_TYPE_PALETTE, 2, false},    {PNG_COLOR_TYPE_PALETTE, 4, false},
        {PNG_COLOR_TYPE_PALETTE, 8, false},    {PNG_COLOR_TYPE_PALETTE, 1, true},
        {PNG_COLOR_TYPE_PALETTE, 2, true},     {PNG_COLOR_TYPE_PALETTE, 4, true},
        {PNG_COLOR_TYPE_PALETTE, 8, true},     {PNG_COLOR_TYPE_GRAY, 1, true},
        {PNG_COLOR_TYPE_GRAY, 2, true},        {PNG_COLOR_TYPE_GRAY, 8, true},
        {PNG_COLOR_TYPE_GRAY, 16, true},       {PNG_COLOR_TYPE_RGB, 8, true},
        {PNG_COLOR_TYPE_RGB, 16, true},
    };
    // Odd sizes exercise row padding of sub-byte depths and partial Adam7 passes.
    const std::pair<int, int> sizes[] = {{13, 9}, {1, 1}, {3, 17}};
    int checked = 0;
    for (const Case& c : cases)
        for (bool interlaced : {false, true})
            for (auto [w, h] : sizes) {
                SCOPED_TRACE("colour type " + std::to_string(c.color_type) + ", depth " +
                             std::to_string(c.depth) + (c.trns ? ", tRNS" : "") +
                             (interlaced ? ", interlaced" : "") + ", " + std::to_string(w) +
                             " x " + std::to_string(h));
                TestPng png = make_test_png(c.color_type, c.depth, w, h, interlaced, c.trns);
                Image img = decode_png(png.bytes.data(), png.bytes.size(), {});
                EXPECT_EQ(img.width, w);
                EXPECT_EQ(img.height, h);
                EXPECT_EQ(img.channels, png.expected.channels);
                EXPECT_EQ(img.samples, png.expected.samples);
                ++checked;
            }
    EXPECT_EQ(checked, 25 * 2 * 3);
}

TEST(DecodePng, SixteenBitSamplesKeepBothBytes) {
    PngSpec spec;
    spec.width = 4;
    spec.height = 1;
    spec.bit_depth = 16;
    spec.color_type = PNG_COLOR_TYPE_GRAY;
    spec.rows.push_back(pack_row({0x0000, 0x0102, 0xFF00, 0xFFFF}, 16));
    auto bytes = encode_png(spec);
    Image img = decode(bytes);
    EXPECT_EQ(img.samples, (std::vector<uint16_t>{0x0000, 0x0102, 0xFF00, 0xFFFF}));
}

TEST(DecodePng, LowDepthGreyScalesToFullRange) {
    PngSpec spec;
    spec.width = 4;
    spec.height = 1;
    spec.bit_depth = 2;
    spec.color_type = PNG_COLOR_TYPE_GRAY;
    spec.rows.push_back(pack_row({0, 1, 2, 3}, 2));
    Image img = decode(encode_png(spec));
    EXPECT_EQ(img.samples, (std::vector<uint16_t>{0, 21845, 43690, 65535}));
}

TEST(DecodePng, TruncatedDataThrows) {
    auto png = random_rgb_png(64, 64, 1);
    ASSERT_NO_THROW(decode(png));
    std::vector<uint8_t> half(png.begin(), png.begin() + png.size() / 2);
    std::string message = decode_error(half);
    EXPECT_EQ(message.rfind("truncated PNG data", 0), 0u) << message;
    expect_one_line_lower_case(message);

    // Cut just before IEND and inside the signature too.
    for (size_t keep : {png.size() - 12, png.size() - 1, size_t(40), size_t(20), size_t(9), size_t(5)}) {
        std::vector<uint8_t> cut(png.begin(), png.begin() + keep);
        EXPECT_NE(decode_error(cut), "") << "kept " << keep << " bytes";
    }
}

TEST(DecodePng, CorruptedCrcThrows) {
    auto png = random_rgb_png(16, 16, 2);
    uint32_t length = 0;
    size_t idat = find_chunk_data(png, "IDAT", &length);
    ASSERT_GT(idat, 0u);
    ASSERT_GT(length, 10u);
    png[idat + length / 2] ^= 0x55;  // data changed, CRC left as it was
    std::string message = decode_error(png);
    EXPECT_NE(message, "");
    expect_one_line_lower_case(message);
}

TEST(DecodePng, CorruptedImageDataWithValidCrcThrows) {
    auto png = random_rgb_png(16, 16, 3);
    uint32_t length = 0;
    size_t idat = find_chunk_data(png, "IDAT", &length);
    ASSERT_GT(idat, 0u);
    // Break the zlib stream header and keep the chunk's CRC consistent.
    png[idat] = 0x00;
    png[idat + 1] = 0x00;
    uint32_t crc = crc32_of(&png[idat - 4], length + 4);
    for (int k = 0; k < 4; ++k) png[idat + length + k] = uint8_t(crc >> (24 - 8 * k));
    std::string message = decode_error(png);
    EXPECT_NE(message, "");
    expect_one_line_lower_case(message);

    // And a stream that inflates to too little data: rows missing.
    auto tiny = png_with_header(16, 16, 8, PNG_COLOR_TYPE_RGB);
    EXPECT_NE(decode_error(tiny), "");
}

TEST(DecodePng, PixelLimitIsCheckedBeforeDecoding) {
    // 100000 x 100000 with only a few bytes of data: refused from the header.
    auto huge = png_with_header(100000, 100000, 8, PNG_COLOR_TYPE_RGB_ALPHA);
    std::string message = decode_error(huge);
    EXPECT_NE(message.find("100000 x 100000 = 10000000000 pixels, over the limit of 100000000"),
              std::string::npos)
        << message;
    expect_one_line_lower_case(message);

    // A valid image over a small limit.
    auto png = make_test_png(PNG_COLOR_TYPE_GRAY, 8, 20, 20, false, false).bytes;
    LoadOptions small;
    small.max_pixels = 100;
    message = decode_error(png, small);
    EXPECT_NE(message.find("over the limit of 100"), std::string::npos) << message;
    small.max_pixels = 400;
    EXPECT_NO_THROW(decode(png, small));

    // With no limit at all, a header that the data cannot back is still
    // refused before allocating its (80 GB of) pixels.
    LoadOptions unlimited;
    unlimited.max_pixels = UINT64_MAX;
    message = decode_error(huge, unlimited);
    EXPECT_EQ(message.rfind("truncated PNG data", 0), 0u) << message;
}

TEST(DecodePng, BadHeadersThrow) {
    EXPECT_NE(decode_error(png_with_header(0, 10, 8, PNG_COLOR_TYPE_GRAY)), "");
    EXPECT_NE(decode_error(png_with_header(10, 0, 8, PNG_COLOR_TYPE_GRAY)), "");
    EXPECT_NE(decode_error(png_with_header(0x80000000u, 1, 8, PNG_COLOR_TYPE_GRAY)), "");
    EXPECT_NE(decode_error(png_with_header(10, 10, 3, PNG_COLOR_TYPE_GRAY)), "");   // bad depth
    EXPECT_NE(decode_error(png_with_header(10, 10, 16, PNG_COLOR_TYPE_PALETTE)), "");
    EXPECT_NE(decode_error(png_with_header(10, 10, 8, 5)), "");  // bad colour type
    // Palette image without a PLTE chunk.
    EXPECT_NE(decode_error(png_with_header(4, 4, 8, PNG_COLOR_TYPE_PALETTE)), "");
    // Signature only.
    EXPECT_NE(decode_error({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'}), "");
}

// ===========================================================================
// PNM decoding
// ===========================================================================

TEST(DecodePnm, PlainBitmapWithComments) {
    Image img = decode(bytes_of("P1\n# a comment\n3 # width\n2\n1 0 1\n0 1 0\n"));
    EXPECT_EQ(img.width, 3);
    EXPECT_EQ(img.height, 2);
    EXPECT_EQ(img.channels, 1);
    EXPECT_EQ(img.samples, (std::vector<uint16_t>{0, 65535, 0, 65535, 0, 65535}));
    // Bits need no separators in P1.
    Image packed = decode(bytes_of("P1 3 2 101010"));
    EXPECT_EQ(packed.samples, img.samples);
}

TEST(DecodePnm, PlainGreyAndColour) {
    Image grey = decode(bytes_of("P2\n#c\n3 1\n# maxval next\n15\n0 15 5\n"));
    EXPECT_EQ(grey.channels, 1);
    EXPECT_EQ(grey.samples, (std::vector<uint16_t>{0, 65535, 21845}));

    Image rgb = decode(bytes_of("P3 2 1 255\n255 0 0   0 128 255\n"));
    EXPECT_EQ(rgb.channels, 3);
    EXPECT_EQ(rgb.samples, (std::vector<uint16_t>{65535, 0, 0, 0, 128 * 257, 65535}));

    Image wide = decode(bytes_of("P2 2 1 65535\n65535 258\n"));
    EXPECT_EQ(wide.samples, (std::vector<uint16_t>{65535, 258}));
}

TEST(DecodePnm, RawBitmapRowsArePadded) {
    // 10 x 2: two bytes per row, the 6 padding bits set to catch misuse.
    std::string data = "P4\n# comment\n10 2\n";
    data += char(0b10110000);
    data += char(0b01111111);  // x = 8 is 0 (white), x = 9 is 1 (black), then padding
    data += char(0b00000000);
    data += char(0b11000000);
    Image img = decode(bytes_of(data));
    ASSERT_EQ(img.width, 10);
    ASSERT_EQ(img.height, 2);
    const uint16_t B = 0, W = 65535;
    EXPECT_EQ(img.samples, (std::vector<uint16_t>{B, W, B, B, W, W, W, W, W, B,  //
                                                  W, W, W, W, W, W, W, W, B, B}));
}

TEST(DecodePnm, RawGreyAndColour8And16Bit) {
    std::string p5 = "P5 3 1 255\n";
    p5 += std::string("\x00\x80\xff", 3);
    EXPECT_EQ(decode(bytes_of(p5)).samples, (std::vector<uint16_t>{0, 128 * 257, 65535}));

    std::string p5_100 = "P5 2 1 100\n";
    p5_100 += std::string("\x00\x64", 2);
    EXPECT_EQ(decode(bytes_of(p5_100)).samples, (std::vector<uint16_t>{0, 65535}));

    std::string p5_16 = "P5\n#16 bit\n3 1\n65535\n";
    p5_16 += std::string("\x01\x02\xff\x00\xff\xff", 6);  // big-endian
    EXPECT_EQ(decode(bytes_of(p5_16)).samples, (std::vector<uint16_t>{0x0102, 0xFF00, 0xFFFF}));

    std::string p5_1000 = "P5 2 1 1000\n";
    p5_1000 += std::string("\x03\xe8\x01\xf4", 4);  // 1000, 500
    EXPECT_EQ(decode(bytes_of(p5_1000)).samples, (std::vector<uint16_t>{65535, 32768}));

    std::string p6 = "P6 2 1 255\n";
    p6 += std::string("\xff\x00\x10\x00\x20\xff", 6);
    Image rgb = decode(bytes_of(p6));
    EXPECT_EQ(rgb.channels, 3);
    EXPECT_EQ(rgb.samples, (std::vector<uint16_t>{65535, 0, 16 * 257, 0, 32 * 257, 65535}));

    std::string p6_16 = "P6 1 1 65535\n";
    p6_16 += std::string("\x12\x34\x56\x78\x9a\xbc", 6);
    EXPECT_EQ(decode(bytes_of(p6_16)).samples, (std::vector<uint16_t>{0x1234, 0x5678, 0x9ABC}));
}

TEST(DecodePnm, BadInputThrows) {
    const std::vector<std::string> bad = {
        "P5 0 10 255\n",                        // zero width
        "P5 10 0 255\n",                        // zero height
        "P2 2 1 0\n0 0\n",                      // maxval 0
        "P2 2 1 70000\n0 0\n",                  // maxval too large
        "P5 -3 2 255\n",                        // negative
        "P5 99999999999999999999 1 255\n",      // overflow
        "P5 4 4 255\n\x01\x02",                 // truncated raw data
        "P6 2 2 65535\n\x01\x02\x03",           // truncated 16-bit data
        "P4 9 2\n\x01\x02\x03",                 // truncated bitmap (needs 4 bytes)
        "P2 2 1 10\n5 11\n",                    // sample over maxval
        "P2 2 2 10\n1 2 3\n",                   // too few samples
        "P3 1 1 255\n1 2 x\n",                  // not a number
        "P1 2 1\n1 2\n",                        // P1 pixel not 0/1
        "P5 2 1 255",                           // nothing after the header
        "P5 2 1 255x\x01\x02",                  // no whitespace after maxval
        "P5 2",                                 // header cut short
        "P6 1 1 255\n\x01\x02",                 // 2 of 3 samples
        "P5 1 1 15\n\x10",                      // raw sample over maxval
    };
    for (const std::string& s : bad) {
        std::string message = decode_error(bytes_of(s));
        EXPECT_NE(message, "") << s;
        if (!message.empty()) expect_one_line_lower_case(message);
    }
}

TEST(DecodePnm, PixelLimitIsCheckedBeforeAllocating) {
    std::string message = decode_error(bytes_of("P6 100000 100000 255\n\x01\x02\x03"));
    EXPECT_NE(message.find("100000 x 100000 = 10000000000 pixels, over the limit of 100000000"),
              std::string::npos)
        << message;
    LoadOptions small;
    small.max_pixels = 100;
    message = decode_error(bytes_of("P5 20 20 255\n" + std::string(400, 'x')), small);
    EXPECT_NE(message.find("over the limit of 100"), std::string::npos) << message;
    message = decode_error(bytes_of("P2 20 20 255\n0\n"), small);
    EXPECT_NE(message.find("over the limit"), std::string::npos) << message;

    // Without a limit the data length still guards the allocation.
    LoadOptions unlimited;
    unlimited.max_pixels = UINT64_MAX;
    for (const char* header : {"P6 100000 100000 255\n1", "P3 100000 100000 255\n1",
                               "P1 100000 100000\n1", "P4 100000 100000\n1"}) {
        message = decode_error(bytes_of(header), unlimited);
        EXPECT_EQ(message.rfind("truncated PNM data", 0), 0u) << header << ": " << message;
    }
}

// ===========================================================================
// Format sniffing, loading files, robustness
// ===========================================================================

TEST(DecodeImage, RejectsOtherData) {
    std::string message = decode_error(bytes_of("hello, world"));
    EXPECT_EQ(message, "not a PNG or PNM image");
    EXPECT_EQ(decode_error({}), "empty image data");
    message = decode_error({0xFF, 0xD8, 0xFF, 0xE0, 0, 0x10});
    EXPECT_EQ(message.rfind("not a PNG or PNM image", 0), 0u) << message;
    EXPECT_NE(message.find("JPEG"), std::string::npos) << message;
    const std::string webp("RIFF\x10\0\0\0WEBPVP8 ", 16);
    EXPECT_NE(decode_error(bytes_of(webp)).find("WebP"), std::string::npos) << decode_error(bytes_of(webp));
    // A RIFF header too short for its form type (found by fuzzing: the
    // sniffing read past the data).
    for (const size_t length : {4u, 6u, 11u})
        EXPECT_EQ(decode_error(bytes_of(webp.substr(0, length))), "not a PNG or PNM image") << length;
    EXPECT_NE(decode_error(bytes_of("P7\nWIDTH 1\n")), "");
    EXPECT_NE(decode_error(bytes_of("P5")), "");
    EXPECT_NE(decode_error(bytes_of("Pictures of cats")), "");
}

TEST(LoadImage, ReadsFilesAndReportsProblems) {
    TempDir dir;
    auto png = make_test_png(PNG_COLOR_TYPE_RGB, 8, 5, 4, false, false);
    fs::path good = dir.file("good.png", png.bytes);
    Image img = load_image(good.string(), {});
    EXPECT_EQ(img.samples, png.expected.samples);

    fs::path pnm = dir.file("good.pgm", bytes_of("P2 2 1 255\n0 255\n"));
    EXPECT_EQ(load_image(pnm.string(), {}).samples, (std::vector<uint16_t>{0, 65535}));

    auto message_of = [](const fs::path& p) -> std::string {
        try {
            load_image(p.string(), {});
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    std::string empty = message_of(dir.file("empty.png", {}));
    EXPECT_EQ(empty.rfind("image file is empty", 0), 0u) << empty;
    std::string missing = message_of(dir.path() / "missing.png");
    EXPECT_EQ(missing.rfind("image file not found", 0), 0u) << missing;
    std::string directory = message_of(dir.path());
    EXPECT_NE(directory, "");
    std::string text = message_of(dir.file("notes.txt", bytes_of("just text\n")));
    EXPECT_EQ(text, "not a PNG or PNM image");
    for (const std::string& m : {empty, missing, directory, text}) expect_one_line_lower_case(m);
}

TEST(DecodeImage, MutatedFilesNeverCrash) {
    // Random byte damage to valid files: decoding either works or throws
    // InputError (the sanitizers catch anything worse).
    std::vector<std::vector<uint8_t>> seeds = {
        make_test_png(PNG_COLOR_TYPE_PALETTE, 4, 11, 7, true, true).bytes,
        make_test_png(PNG_COLOR_TYPE_RGB_ALPHA, 16, 9, 5, false, false).bytes,
        make_test_png(PNG_COLOR_TYPE_GRAY, 1, 17, 3, true, false).bytes,
        bytes_of("P6 3 2 65535\n" + std::string(36, '\x7f')),
        bytes_of("P3 2 2 255\n1 2 3 4 5 6 7 8 9 10 11 12\n"),
        bytes_of("P4 9 3\n" + std::string(6, '\x5a')),
    };
    std::mt19937 rng(12345);
    LoadOptions options;
    options.max_pixels = 1 << 20;
    int decoded = 0, refused = 0;
    for (const auto& seed : seeds) {
        for (int round = 0; round < 400; ++round) {
            std::vector<uint8_t> bytes = seed;
            int edits = 1 + int(rng() % 4);
            for (int e = 0; e < edits; ++e) {
                size_t at = rng() % bytes.size();
                switch (rng() % 3) {
                    case 0: bytes[at] = uint8_t(rng()); break;
                    case 1: bytes.resize(at + 1); break;
                    default: bytes[at] ^= uint8_t(1u << (rng() % 8)); break;
                }
            }
            try {
                Image img = decode(bytes, options);
                EXPECT_EQ(img.samples.size(), size_t(img.width) * img.height * img.channels);
                ++decoded;
            } catch (const InputError&) {
                ++refused;
            }
        }
    }
    EXPECT_GT(refused, 0);
    EXPECT_EQ(decoded + refused, 6 * 400);
}

// ===========================================================================
// Foreground
// ===========================================================================

TEST(Foreground, BlackDrawingOnWhitePaper) {
    Image img = grey_image(8, 8, 65535);
    for (int y = 2; y < 6; ++y)
        for (int x = 2; x < 6; ++x) img.samples[y * 8 + x] = 0;
    img.samples[2 * 8 + 6] = 32768;  // anti-aliased edge pixel
    FloatRaster w = foreground_weight(img, {});
    EXPECT_FLOAT_EQ(w.at(0, 0), 0.0f);
    EXPECT_FLOAT_EQ(w.at(3, 3), 1.0f);
    EXPECT_NEAR(w.at(6, 2), 0.5f, 1e-3);
    Mask m = threshold_weight(w);
    EXPECT_EQ(m.count(), 16u);
    EXPECT_EQ(m.at(2, 2), 1);
    EXPECT_EQ(m.at(6, 2), 0);  // 32767/65535 is just under half
}

TEST(Foreground, WhiteSilhouetteOnBlack) {
    Image img;
    img.width = 6;
    img.height = 5;
    img.channels = 3;
    img.samples.assign(6 * 5 * 3, 0);
    for (int y = 1; y < 4; ++y)
        for (int x = 2; x < 5; ++x)
            for (int c = 0; c < 3; ++c) img.samples[(y * 6 + x) * 3 + c] = 65535;
    Mask m = threshold_weight(foreground_weight(img, {}));
    EXPECT_EQ(m.count(), 9u);
    EXPECT_EQ(m.at(2, 1), 1);
    EXPECT_EQ(m.at(0, 0), 0);
}

TEST(Foreground, AntiAliasedDiskWeightsFollowCoverage) {
    // A black disk on white with exact-ish coverage from 8x8 supersampling.
    const int n = 32;
    Image img = grey_image(n, n, 65535);
    std::vector<double> coverage(n * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            int inside = 0;
            for (int sy = 0; sy < 8; ++sy)
                for (int sx = 0; sx < 8; ++sx) {
                    double px = x + (sx + 0.5) / 8 - 0.5, py = y + (sy + 0.5) / 8 - 0.5;
                    inside += std::hypot(px - 15.3, py - 16.1) < 10.0;
                }
            coverage[y * n + x] = inside / 64.0;
            img.samples[y * n + x] = uint16_t(std::lround(65535 * (1 - coverage[y * n + x])));
        }
    FloatRaster w = foreground_weight(img, {});
    int edge_pixels = 0;
    for (int i = 0; i < n * n; ++i) {
        EXPECT_NEAR(w.values[i], coverage[i], 1e-4);
        edge_pixels += coverage[i] > 0.4 && coverage[i] < 0.6;
    }
    EXPECT_GT(edge_pixels, 0);
}

TEST(Foreground, AlphaChannelIsTheWeight) {
    Image img;
    img.width = 3;
    img.height = 1;
    img.channels = 4;
    // Colours are irrelevant when there is alpha.
    img.samples = {0, 0, 0, 0, 65535, 65535, 65535, 65535, 100, 200, 300, 32768};
    FloatRaster w = foreground_weight(img, {});
    EXPECT_FLOAT_EQ(w.at(0, 0), 0.0f);
    EXPECT_FLOAT_EQ(w.at(1, 0), 1.0f);
    EXPECT_NEAR(w.at(2, 0), 0.5f, 1e-4);

    Image ga;
    ga.width = 2;
    ga.height = 1;
    ga.channels = 2;
    ga.samples = {65535, 65535, 0, 0};
    FloatRaster wg = foreground_weight(ga, {});
    EXPECT_FLOAT_EQ(wg.at(0, 0), 1.0f);
    EXPECT_FLOAT_EQ(wg.at(1, 0), 0.0f);
}

TEST(Foreground, ConstantAlphaIsIgnored) {
    // Fully opaque grey + alpha, light square on black: the colour rule applies.
    Image img;
    img.width = 5;
    img.height = 5;
    img.channels = 2;
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) {
            bool inside = x >= 1 && x < 4 && y >= 2 && y < 4;
            img.samples.push_back(inside ? 60000 : 0);
            img.samples.push_back(65535);
        }
    Mask m = threshold_weight(foreground_weight(img, {}));
    EXPECT_EQ(m.count(), 6u);
    EXPECT_EQ(m.at(1, 2), 1);
    // The threshold rule then looks at luminance only.
    ForegroundOptions dark;
    dark.threshold = 0.5;
    EXPECT_EQ(threshold_weight(foreground_weight(img, dark)).count(), 19u);
}

TEST(Foreground, InvertSwapsShapeAndBackground) {
    Image img = grey_image(4, 4, 0);
    img.samples[5] = 65535;
    img.samples[6] = 16384;
    ForegroundOptions invert;
    invert.invert = true;
    FloatRaster plain = foreground_weight(img, {});
    FloatRaster inverted = foreground_weight(img, invert);
    for (size_t i = 0; i < plain.values.size(); ++i)
        EXPECT_FLOAT_EQ(inverted.values[i], 1.0f - plain.values[i]);
    EXPECT_EQ(threshold_weight(inverted).count(), 15u);
}

TEST(Foreground, ThresholdOnLuminance) {
    Image grey;
    grey.width = 5;
    grey.height = 1;
    grey.channels = 1;
    grey.samples = {0, 16384, 32767, 32768, 65535};
    ForegroundOptions half;
    half.threshold = 0.5;
    FloatRaster w = foreground_weight(grey, half);
    EXPECT_EQ(w.values, (std::vector<float>{1, 1, 1, 0, 0}));

    Image rgb;
    rgb.width = 3;
    rgb.height = 1;
    rgb.channels = 3;
    rgb.samples = {65535, 0, 0, 0, 65535, 0, 0, 0, 65535};  // luminance .2126, .7152, .0722
    EXPECT_EQ(foreground_weight(rgb, half).values, (std::vector<float>{1, 0, 1}));
    ForegroundOptions low;
    low.threshold = 0.1;
    EXPECT_EQ(foreground_weight(rgb, low).values, (std::vector<float>{0, 0, 1}));
    low.invert = true;
    EXPECT_EQ(foreground_weight(rgb, low).values, (std::vector<float>{1, 1, 0}));

    // With alpha: only opaque dark pixels.
    Image ga;
    ga.width = 4;
    ga.height = 1;
    ga.channels = 2;
    ga.samples = {0, 65535, 0, 1000, 65535, 65535, 0, 32768};
    EXPECT_EQ(foreground_weight(ga, half).values, (std::vector<float>{1, 0, 0, 1}));

    ForegroundOptions bad;
    bad.threshold = 1.5;
    EXPECT_THROW(foreground_weight(grey, bad), InputError);
    bad.threshold = std::nan("");
    EXPECT_THROW(foreground_weight(grey, bad), InputError);
}

// foreground_mask decides with integer cuts what thresholding the weights
// decides with floats: the same pixels on random images of every channel
// count, with few and with many levels (so that the cut falls between
// samples and on them), alpha varying or not, inverted or not.
TEST(Foreground, RunsOfOneColourAreMaskedLikeSinglePixels) {
    // Colour images made of runs (1 to 40 pixels, across rows too) of a few
    // colours, with and without a constant alpha: the mask, which measures a
    // run once, equals thresholding every pixel's weight. Runs end at every
    // position of a 16-byte comparison, and a colour differs from its
    // neighbour run in one channel only as often as in all.
    std::mt19937 rng(53);
    for (int trial = 0; trial < 300; ++trial) {
        Image img;
        img.width = 1 + int(rng() % 70);
        img.height = 1 + int(rng() % 30);
        img.channels = 3 + int(rng() % 2);
        std::vector<std::array<uint16_t, 3>> palette(2 + rng() % 5);
        for (auto& c : palette)
            for (auto& v : c) v = uint16_t(rng() % 3 * 30000);
        const size_t n = size_t(img.width) * img.height;
        img.samples.resize(n * img.channels);
        std::array<uint16_t, 3> colour = palette[0];
        for (size_t i = 0; i < n;) {
            const size_t run = std::min(n - i, size_t(1 + rng() % 40));
            if (rng() % 2) colour = palette[rng() % palette.size()];
            else colour[rng() % 3] = uint16_t(rng() % 3 * 30000);  // one channel changes
            for (size_t k = i; k < i + run; ++k) {
                for (int c = 0; c < 3; ++c) img.samples[k * img.channels + c] = colour[size_t(c)];
                if (img.channels == 4) img.samples[k * 4 + 3] = 65535;
            }
            i += run;
        }
        for (const bool invert : {false, true}) {
            ForegroundOptions o;
            o.invert = invert;
            ASSERT_EQ(foreground_mask(img, o).data, threshold_weight(foreground_weight(img, o)).data)
                << "trial " << trial << ", " << img.channels << " channels, invert " << invert;
        }
    }
}

TEST(Foreground, MaskIsTheThresholdedWeight) {
    std::mt19937 rng(31);
    for (int trial = 0; trial < 400; ++trial) {
        Image img;
        img.width = 1 + int(rng() % 40);
        img.height = 1 + int(rng() % 40);
        img.channels = 1 + int(rng() % 4);
        const int levels = std::array{2, 3, 17, 256, 65536}[rng() % 5];
        const bool constant_alpha = rng() % 4 == 0;
        img.samples.resize(size_t(img.width) * img.height * img.channels);
        for (size_t i = 0; i < img.samples.size(); ++i) {
            const bool alpha = img.has_alpha() && i % img.channels == size_t(img.channels - 1);
            const uint32_t level = rng() % levels;
            img.samples[i] = alpha && constant_alpha ? 40000 : uint16_t(level * 65535 / (levels - 1));
        }
        for (const bool invert : {false, true}) {
            for (const double threshold : {-1.0, 0.5}) {
                ForegroundOptions o;
                o.invert = invert;
                o.threshold = threshold;
                const Mask fast = foreground_mask(img, o);
                const Mask slow = threshold_weight(foreground_weight(img, o));
                ASSERT_EQ(fast.width, slow.width);
                ASSERT_EQ(fast.height, slow.height);
                ASSERT_EQ(fast.data, slow.data) << "trial " << trial << ", " << img.channels << " channels, "
                                                << levels << " levels, invert " << invert;
            }
        }
    }
    // Every value of the measure round the cut present, so that a cut one
    // off shows: every grey sample and every alpha (256 x 256, black border
    // row), and an RGB cube of all colours 0..8 inside a black frame (the
    // squared distances 0..192 to black, one half at 48).
    const auto same = [](const Image& img) {
        for (const bool invert : {false, true}) {
            ForegroundOptions o;
            o.invert = invert;
            EXPECT_EQ(foreground_mask(img, o).data, threshold_weight(foreground_weight(img, o)).data)
                << img.channels << " channels, invert " << invert;
        }
    };
    for (const int channels : {1, 2}) {
        Image all;
        all.width = 256, all.height = 258, all.channels = channels;
        all.samples.assign(size_t(all.width) * all.height * channels, 0);
        for (int v = 0; v < 65536; ++v) {
            uint16_t* p = all.samples.data() + (size_t(all.width) + v) * channels;  // from row 1
            p[0] = uint16_t(v);
            if (channels == 2) p[0] = 0, p[1] = uint16_t(v);
        }
        same(all);
    }
    Image cube;
    cube.width = 29, cube.height = 29, cube.channels = 3;
    cube.samples.assign(29 * 29 * 3, 0);
    for (int c = 0; c < 729; ++c) {
        uint16_t* p = cube.samples.data() + (size_t(1 + c / 27) * 29 + 1 + c % 27) * 3;
        p[0] = uint16_t(c % 9), p[1] = uint16_t(c / 9 % 9), p[2] = uint16_t(c / 81);
    }
    same(cube);
}

TEST(Foreground, BorderColourTieGoesToSmallestColour) {
    // Two black and two white border pixels: black (smaller) is the border.
    Image img = grey_image(2, 2, 0);
    img.samples[1] = 65535;
    img.samples[2] = 65535;
    EXPECT_EQ(foreground_weight(img, {}).values, (std::vector<float>{0, 1, 1, 0}));

    // The most frequent border colour wins over a frequent interior colour.
    Image framed = grey_image(5, 5, 1000);
    for (int y = 1; y < 4; ++y)
        for (int x = 1; x < 4; ++x) framed.samples[y * 5 + x] = 50000;
    framed.samples[0] = 50000;
    FloatRaster w = foreground_weight(framed, {});
    EXPECT_FLOAT_EQ(w.at(2, 2), 1.0f);
    EXPECT_FLOAT_EQ(w.at(4, 4), 0.0f);
}

TEST(Foreground, UniformImageHasNoShape) {
    Image img = grey_image(7, 3, 1234);
    FloatRaster w = foreground_weight(img, {});
    EXPECT_EQ(w.values, std::vector<float>(21, 0.0f));
    EXPECT_EQ(threshold_weight(w).count(), 0u);
    Image one = grey_image(1, 1, 9);
    EXPECT_EQ(foreground_weight(one, {}).values, std::vector<float>{0.0f});
}

// ===========================================================================
// Resampling
// ===========================================================================

TEST(Resample, ConstantStaysConstant) {
    FloatRaster r = constant_raster(10, 7, 0.7f);
    for (double scale : {2.0, 1.5, 3.7, 0.5, 0.3, 0.9, 1.0}) {
        FloatRaster out = resample(r, scale);
        ASSERT_EQ(out.values.size(), size_t(out.width) * out.height);
        for (float v : out.values) ASSERT_NEAR(v, 0.7f, 1e-5) << "scale " << scale;
    }
}

TEST(Resample, OutputSize) {
    FloatRaster r = constant_raster(10, 7, 0.0f);
    FloatRaster up = resample(r, 1.5);
    EXPECT_EQ(up.width, 15);
    EXPECT_EQ(up.height, 11);  // round(10.5)
    FloatRaster down = resample(r, 0.01);
    EXPECT_EQ(down.width, 1);
    EXPECT_EQ(down.height, 1);
    FloatRaster same = resample(r, 1.0);
    EXPECT_EQ(same.width, 10);
    EXPECT_EQ(same.values, r.values);
    for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
        EXPECT_THROW(resample(r, bad), InputError) << bad;
}

TEST(Resample, DownsampleAveragesArea) {
    FloatRaster r;
    r.width = 4;
    r.height = 2;
    r.values = {0.0f, 1.0f, 0.5f, 0.5f,  //
                1.0f, 0.0f, 0.25f, 0.25f};
    FloatRaster out = resample(r, 0.5);
    ASSERT_EQ(out.width, 2);
    ASSERT_EQ(out.height, 1);
    EXPECT_NEAR(out.values[0], 0.5f, 1e-6);
    EXPECT_NEAR(out.values[1], 0.375f, 1e-6);

    // A footprint cut by the raster edge averages what is inside.
    FloatRaster row;
    row.width = 3;
    row.height = 1;
    row.values = {0.0f, 1.0f, 0.8f};
    FloatRaster half = resample(row, 0.5);
    ASSERT_EQ(half.width, 2);
    EXPECT_NEAR(half.values[0], 0.5f, 1e-6);
    EXPECT_NEAR(half.values[1], 0.8f, 1e-6);

    // Fractional footprints: 3 -> 2 pixels covering 1.5 source pixels each.
    row.values = {0.0f, 1.0f, 0.0f};
    FloatRaster two = resample(row, 2.0 / 3.0);
    ASSERT_EQ(two.width, 2);
    EXPECT_NEAR(two.values[0], 1.0f / 3.0f, 1e-6);
    EXPECT_NEAR(two.values[1], 1.0f / 3.0f, 1e-6);
}

namespace {
// A disk of the given radius; anti-aliased: weights are the pixel coverage
// (16 x 16 supersampling), otherwise 1 where the pixel centre is inside.
FloatRaster disk_raster(int n, double cx, double cy, double radius, bool anti_aliased) {
    FloatRaster disk = constant_raster(n, n, 0.0f);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (!anti_aliased) {
                disk.values[y * n + x] = std::hypot(x - cx, y - cy) < radius;
                continue;
            }
            int inside = 0;
            for (int sy = 0; sy < 16; ++sy)
                for (int sx = 0; sx < 16; ++sx)
                    inside += std::hypot(x + (sx + 0.5) / 16 - 0.5 - cx,
                                         y + (sy + 0.5) / 16 - 0.5 - cy) < radius;
            disk.values[y * n + x] = inside / 256.0f;
        }
    return disk;
}

// Pixels where thresholding `up` (src upsampled by `scale`) disagrees with the
// ideal disk; and the same for plain pixel repetition of `src`.
std::pair<int, int> disk_errors(const FloatRaster& src, const FloatRaster& up, double scale,
                                double cx, double cy, double radius) {
    Mask mask = threshold_weight(up);
    int interpolated = 0, repeated = 0;
    for (int v = 0; v < up.height; ++v)
        for (int u = 0; u < up.width; ++u) {
            double sx = (u + 0.5) / scale - 0.5, sy = (v + 0.5) / scale - 0.5;
            bool ideal = std::hypot(sx - cx, sy - cy) < radius;
            interpolated += mask.at(u, v) != ideal;
            repeated += (src.at(int(u / scale), int(v / scale)) > 0.5f) != ideal;
        }
    return {interpolated, repeated};
}
}  // namespace

TEST(Resample, UpsampledDiskKeepsItsArea) {
    const int n = 48;
    const double cx = 23.3, cy = 24.1, radius = 15.2;
    for (bool anti_aliased : {false, true}) {
        FloatRaster disk = disk_raster(n, cx, cy, radius, anti_aliased);
        const double area = double(threshold_weight(disk).count());
        FloatRaster up = resample(disk, 2.0);
        ASSERT_EQ(up.width, 2 * n);
        ASSERT_EQ(up.height, 2 * n);
        for (float v : up.values) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
        const double up_area = double(threshold_weight(up).count());
        EXPECT_NEAR(up_area, 4.0 * area, 0.02 * 4.0 * area);
        const double ideal_area = std::numbers::pi * (2 * radius) * (2 * radius);
        EXPECT_NEAR(up_area, ideal_area, 0.02 * ideal_area);
    }
}

TEST(Resample, UpsampledEdgeIsSmootherThanPixelRepetition) {
    const int n = 48;
    const double cx = 23.3, cy = 24.1, radius = 15.2;
    // With anti-aliased weights (what foreground_weight gives for smooth
    // drawings) the interpolated edge follows the true circle far better.
    FloatRaster smooth = disk_raster(n, cx, cy, radius, true);
    auto [interpolated, repeated] = disk_errors(smooth, resample(smooth, 2.0), 2.0, cx, cy, radius);
    EXPECT_LT(2 * interpolated, repeated) << interpolated << " vs " << repeated;
    // A hard-edged disk carries less information; interpolation still helps
    // at larger factors (at exactly 2 it reproduces the staircase).
    FloatRaster hard = disk_raster(n, cx, cy, radius, false);
    for (double scale : {3.0, 4.0}) {
        auto [i, r] = disk_errors(hard, resample(hard, scale), scale, cx, cy, radius);
        EXPECT_LT(i, r) << "scale " << scale;
    }
}

TEST(Resample, UpsampleInterpolatesAndClamps) {
    FloatRaster r;
    r.width = 2;
    r.height = 1;
    r.values = {0.0f, 1.0f};
    FloatRaster up = resample(r, 4.0);
    ASSERT_EQ(up.width, 8);
    for (int x = 1; x < 8; ++x) EXPECT_GE(up.values[x], up.values[x - 1]);  // monotone ramp
    EXPECT_FLOAT_EQ(up.values[0], 0.0f);
    EXPECT_FLOAT_EQ(up.values[7], 1.0f);

    // A checkerboard overshoots under a cubic kernel; the output is clamped.
    FloatRaster check = constant_raster(6, 6, 0.0f);
    for (int i = 0; i < 36; ++i) check.values[i] = float(((i % 6) + (i / 6)) % 2);
    for (float v : resample(check, 3.0).values) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

// ===========================================================================
// Components
// ===========================================================================

TEST(Components, TwoBlobsInRasterOrder) {
    Mask m = mask_from({
        "..........",
        "......###.",
        "..........",
        ".##.......",
        ".##.......",
    });
    auto crops = split_shapes(m, 2);
    ASSERT_EQ(crops.size(), 2u);
    // The top-right blob's first pixel comes first in raster order.
    EXPECT_EQ(crops[0].origin, (Pixel{4, -1}));
    EXPECT_EQ(crops[0].mask.width, 7);
    EXPECT_EQ(crops[0].mask.height, 5);
    EXPECT_EQ(crops[0].area, 3u);
    EXPECT_EQ(crops[1].origin, (Pixel{-1, 1}));
    EXPECT_EQ(crops[1].mask.width, 6);
    EXPECT_EQ(crops[1].mask.height, 6);
    EXPECT_EQ(crops[1].area, 4u);
    for (const auto& c : crops) {
        EXPECT_EQ(c.mask.count(), c.area);
        for (int y = 0; y < c.mask.height; ++y)
            for (int x = 0; x < c.mask.width; ++x)
                if (c.mask.at(x, y)) {
                    EXPECT_EQ(m.get(x + c.origin.x, y + c.origin.y), 1);
                }
    }
    EXPECT_EQ(count_components8(m), 2);
}

TEST(Components, NestedShapeIsAloneInItsCrop) {
    Mask m = mask_from({
        "#######",
        "#.....#",
        "#.....#",
        "#..#..#",
        "#.....#",
        "#.....#",
        "#######",
    });
    auto crops = split_shapes(m, 1);
    ASSERT_EQ(crops.size(), 2u);
    const ShapeCrop& ring = crops[0];
    const ShapeCrop& dot = crops[1];
    EXPECT_EQ(ring.area, 24u);
    EXPECT_EQ(ring.mask.count(), 24u);
    EXPECT_EQ(ring.origin, (Pixel{-1, -1}));
    EXPECT_EQ(ring.mask.at(3 + 1, 3 + 1), 0);  // the dot is not in the ring's crop
    EXPECT_EQ(dot.area, 1u);
    EXPECT_EQ(dot.origin, (Pixel{2, 2}));
    EXPECT_EQ(dot.mask.width, 3);
    EXPECT_EQ(dot.mask.count(), 1u);
    EXPECT_EQ(dot.mask.at(1, 1), 1);
    EXPECT_EQ(count_components8(m), 2);
    EXPECT_EQ(count_holes4(m), 1);
    EXPECT_EQ(count_holes4(ring.mask), 1);
    EXPECT_EQ(count_holes4(dot.mask), 0);
}

TEST(Components, DiagonalContactJoins) {
    Mask m = mask_from({
        "....",
        ".#..",
        "..#.",
        "....",
    });
    EXPECT_EQ(count_components8(m), 1);
    auto crops = split_shapes(m);
    ASSERT_EQ(crops.size(), 1u);
    EXPECT_EQ(crops[0].area, 2u);
    EXPECT_EQ(count_holes4(m), 0);  // touching diagonally encloses nothing
    Mask apart = mask_from({"#.#"});
    EXPECT_EQ(count_components8(apart), 2);
}

TEST(Components, BorderTouchingShapeGetsMarginOfZeros) {
    Mask m = mask_from({
        "##...",
        "##...",
        ".....",
    });
    auto crops = split_shapes(m, 2);
    ASSERT_EQ(crops.size(), 1u);
    const ShapeCrop& c = crops[0];
    EXPECT_EQ(c.origin, (Pixel{-2, -2}));
    ASSERT_EQ(c.mask.width, 6);
    ASSERT_EQ(c.mask.height, 6);
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) {
            bool inside = x >= 2 && x < 4 && y >= 2 && y < 4;
            EXPECT_EQ(c.mask.at(x, y), inside ? 1 : 0) << x << "," << y;
        }
    EXPECT_THROW(split_shapes(m, 0), std::invalid_argument);
}

TEST(Components, HolesUseFourConnectedBackground) {
    EXPECT_EQ(count_holes4(mask_from({
                  ".....",
                  ".###.",
                  ".#.#.",
                  ".###.",
                  ".....",
              })),
              1);
    // The ring's corners are open diagonally: still a hole for 4-connected
    // background, and still one 8-connected shape.
    Mask open_corners = mask_from({
        ".......",
        "..###..",
        ".#...#.",
        ".#...#.",
        ".#...#.",
        "..###..",
        ".......",
    });
    EXPECT_EQ(count_holes4(open_corners), 1);
    EXPECT_EQ(count_components8(open_corners), 1);
    // The same right at the mask border: outside the mask is background.
    Mask at_border = mask_from({
        ".###.",
        "#...#",
        "#...#",
        ".###.",
    });
    EXPECT_EQ(count_holes4(at_border), 1);
    // A gap in the shape that reaches the mask border is not a hole.
    EXPECT_EQ(count_holes4(mask_from({
                  "#.#",
                  "#.#",
                  "###",
              })),
              0);
    // A full square with an interior hole, touching every border.
    EXPECT_EQ(count_holes4(mask_from({"###", "#.#", "###"})), 1);
    // Figure eight.
    EXPECT_EQ(count_holes4(mask_from({
                  "###",
                  "#.#",
                  "###",
                  "#.#",
                  "###",
              })),
              2);
    // Two holes touching diagonally are two holes under 4-connectivity.
    EXPECT_EQ(count_holes4(mask_from({
                  "####",
                  "#.##",
                  "##.#",
                  "####",
              })),
              2);
}

namespace {
// Reference labelling by breadth-first flood fill: component number per pixel
// (0 = other value), numbered in raster order of first pixels.
std::vector<int> reference_labels(const Mask& m, bool value, bool eight, int* count) {
    std::vector<int> label(m.data.size(), 0);
    *count = 0;
    for (int sy = 0; sy < m.height; ++sy)
        for (int sx = 0; sx < m.width; ++sx) {
            size_t s = size_t(sy) * m.width + sx;
            if ((m.data[s] != 0) != value || label[s]) continue;
            label[s] = ++*count;
            std::vector<Pixel> queue = {{sx, sy}};
            for (size_t head = 0; head < queue.size(); ++head)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
                        int x = queue[head].x + dx, y = queue[head].y + dy;
                        if (x < 0 || y < 0 || x >= m.width || y >= m.height) continue;
                        size_t q = size_t(y) * m.width + x;
                        if ((m.data[q] != 0) != value || label[q]) continue;
                        label[q] = *count;
                        queue.push_back({x, y});
                    }
        }
    return label;
}
}  // namespace

TEST(Components, AgreeWithFloodFillOnRandomMasks) {
    std::mt19937 rng(7);
    for (int round = 0; round < 300; ++round) {
        const int w = 1 + int(rng() % 40), h = 1 + int(rng() % 40);
        const unsigned density = 20 + rng() % 60;  // percent of 1-pixels
        Mask m(w, h);
        for (auto& v : m.data) v = rng() % 100 < density;

        int shapes = 0;
        std::vector<int> label = reference_labels(m, true, true, &shapes);
        ASSERT_EQ(count_components8(m), shapes);

        int background = 0;
        std::vector<int> bg = reference_labels(m, false, false, &background);
        std::vector<bool> touches(background + 1, false);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (x == 0 || y == 0 || x == w - 1 || y == h - 1) touches[bg[size_t(y) * w + x]] = true;
        int holes = 0;
        for (int c = 1; c <= background; ++c) holes += !touches[c];
        ASSERT_EQ(count_holes4(m), holes);

        auto crops = split_shapes(m, 1 + int(rng() % 3));
        ASSERT_EQ(int(crops.size()), shapes);
        for (int c = 0; c < shapes; ++c) {
            const ShapeCrop& crop = crops[c];
            size_t area = 0;
            for (size_t i = 0; i < label.size(); ++i) area += label[i] == c + 1;
            ASSERT_EQ(crop.area, area);
            ASSERT_EQ(crop.mask.count(), area);
            for (int y = 0; y < crop.mask.height; ++y)
                for (int x = 0; x < crop.mask.width; ++x) {
                    int fx = x + crop.origin.x, fy = y + crop.origin.y;
                    bool mine = fx >= 0 && fy >= 0 && fx < w && fy < h &&
                                label[size_t(fy) * w + fx] == c + 1;
                    ASSERT_EQ(crop.mask.at(x, y) != 0, mine);
                }
        }
    }
}

TEST(Components, EmptyFullAndLargeMasks) {
    Mask empty(5, 4);
    EXPECT_EQ(count_components8(empty), 0);
    EXPECT_EQ(count_holes4(empty), 0);
    EXPECT_TRUE(split_shapes(empty).empty());
    Mask nothing;
    EXPECT_EQ(count_components8(nothing), 0);
    EXPECT_EQ(count_holes4(nothing), 0);

    // Large enough that a recursive fill would overflow the stack: a serpentine.
    const int n = 1500;
    Mask snake(n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            bool wall_row = y % 2 == 0;
            bool link = (y % 4 == 1) ? x == n - 1 : (y % 4 == 3) ? x == 0 : false;
            snake.at(x, y) = wall_row || link;
        }
    EXPECT_EQ(count_components8(snake), 1);
    auto crops = split_shapes(snake, 1);
    ASSERT_EQ(crops.size(), 1u);
    EXPECT_EQ(crops[0].area, snake.count());
    EXPECT_EQ(count_holes4(snake), 0);
    Mask full(n, n);
    std::fill(full.data.begin(), full.data.end(), 1);
    EXPECT_EQ(count_components8(full), 1);
    EXPECT_EQ(count_holes4(full), 0);
}

// ===========================================================================
// Real images
// ===========================================================================

namespace {
const fs::path kSharedData = "/work/shared/data";
}

TEST(RealImages, AsolisLetterB) {
    fs::path path = kSharedData / "asolis" / "B.png";
#ifdef SATINFLOW_SOURCE_DIR
    if (!fs::exists(path)) path = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
#endif
    if (!fs::exists(path)) GTEST_SKIP() << "no copy of B.png";
    Image img = load_image(path.string(), {});
    // Grey + alpha, but the alpha is opaque everywhere: the shape is the light
    // letter on black, found by the border-colour rule.
    ASSERT_EQ(img.channels, 2);
    for (size_t i = 1; i < img.samples.size(); i += 2) ASSERT_EQ(img.samples[i], 65535);
    FloatRaster w = foreground_weight(img, {});
    EXPECT_FLOAT_EQ(w.at(0, 0), 0.0f);
    Mask m = threshold_weight(w);
    EXPECT_EQ(count_components8(m), 1);
    EXPECT_EQ(count_holes4(m), 2);
    auto crops = split_shapes(m);
    ASSERT_EQ(crops.size(), 1u);
    EXPECT_EQ(crops[0].area, m.count());
    EXPECT_EQ(count_holes4(crops[0].mask), 2);
}

TEST(RealImages, Mpeg7Silhouettes) {
    const fs::path dir = kSharedData / "mpeg7";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no " << dir;
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".png") continue;
        SCOPED_TRACE(entry.path().string());
        Image img = load_image(entry.path().string(), {});
        Mask m = threshold_weight(foreground_weight(img, {}));
        // White on black: the shape is the minority and the corners are not in it.
        EXPECT_GT(m.count(), 0u);
        EXPECT_LT(m.count(), m.data.size());
        EXPECT_EQ(m.at(0, 0), 0);
        int components = count_components8(m);
        EXPECT_GE(components, 1);
        auto crops = split_shapes(m);
        EXPECT_EQ(int(crops.size()), components);
        size_t total = 0;
        for (const auto& c : crops) total += c.area;
        EXPECT_EQ(total, m.count());
        ++files;
    }
    std::cout << "[          ] checked " << files << " MPEG-7 images\n";
    EXPECT_GT(files, 0);
}

TEST(RowDivider, SplitsLikeDivisionAndRemainder) {
    // Every width's extremes (1, powers of two and their neighbours, the
    // largest) and random ones, each with indices at the ends of the 32-bit
    // range, at multiples of the width and next to them, and at random.
    std::mt19937 rng(97);
    std::vector<uint32_t> widths = {1, 2, 3, 7, 512, 632, 4096, 65535, 65536, 1u << 31, 0xFFFFFFFFu};
    for (int k = 0; k < 200; ++k) widths.push_back(1 + rng() % 100000);
    for (uint32_t w : widths) {
        const RowDivider divider(w);
        std::vector<uint32_t> indices = {0, 1, w - 1, w, 0xFFFFFFFFu, 0xFFFFFFFEu, 0x7FFFFFFFu};
        for (int k = 0; k < 2000; ++k) {
            const uint32_t i = uint32_t(rng());
            indices.push_back(i);
            indices.push_back(i - i % w);
            indices.push_back(i - i % w - 1);
        }
        for (uint32_t i : indices) {
            uint32_t x = 0, y = 0;
            divider.split(i, x, y);
            ASSERT_EQ(x, i % w) << "index " << i << " width " << w;
            ASSERT_EQ(y, i / w) << "index " << i << " width " << w;
        }
    }
}

TEST(Mask, CountIsTheNumberOfNonzeroBytes) {
    // Eight bytes at a time: every byte value, and sizes that leave a tail.
    std::mt19937 rng(3);
    for (int k = 0; k < 300; ++k) {
        Mask m(1 + int(rng() % 40), 1 + int(rng() % 9));
        const unsigned zeros = rng() % 4;  // how often a byte is 0
        for (auto& v : m.data) v = rng() % 4 < zeros ? 0 : uint8_t(rng());
        const size_t plain = size_t(std::count_if(m.data.begin(), m.data.end(), [](uint8_t v) { return v != 0; }));
        EXPECT_EQ(m.count(), plain) << "mask " << k;
    }
    Mask all(16, 1);
    all.data = {0x01, 0x02, 0x7f, 0x80, 0x81, 0xfe, 0xff, 0x40, 0x01, 0x10, 0x08, 0xc0, 0x3f, 0x55, 0xaa, 0x7e};
    EXPECT_EQ(all.count(), 16u);
}

TEST(Runs, NextPixelAgreesWithAPlainScan) {
    // Rows of every length up to 200 (so that the 32- and 8-pixel steps end
    // everywhere), sparse and dense, with values other than 1 among the set
    // pixels: from every start, the first set (or unset) pixel is what a
    // pixel-by-pixel scan finds.
    std::mt19937 rng(404);
    for (int trial = 0; trial < 600; ++trial) {
        const int w = int(rng() % 201);
        const int density = std::array{0, 2, 50, 98, 100}[rng() % 5];
        std::vector<uint8_t> row(size_t(w) + 1, 0);
        for (int x = 0; x < w; ++x)
            row[size_t(x)] = int(rng() % 100) < density ? uint8_t(1 + rng() % 255) : 0;
        for (const bool set : {false, true})
            for (int x = 0; x <= w; ++x) {
                int truth = x;
                while (truth < w && (row[size_t(truth)] != 0) != set) ++truth;
                ASSERT_EQ(next_pixel(row.data(), x, w, set), truth) << "w " << w << " from " << x << " set " << set;
            }
    }
}

TEST(Runs, RunsOfAreTheMaximalRunsOfAPlainScan) {
    // Masks up to 200 wide (the 32-pixel steps end everywhere, and runs
    // cross them), from empty to full, with values other than 1: runs_of
    // lists, row by row, exactly the maximal runs of set (or unset) pixels,
    // and complement_runs of the set ones gives the unset ones.
    std::mt19937 rng(406);
    for (int trial = 0; trial < 300; ++trial) {
        const int w = int(rng() % 201), h = 1 + int(rng() % 4);
        const int density = std::array{0, 3, 50, 97, 100}[rng() % 5];
        Mask m(w, h);
        for (auto& v : m.data) v = int(rng() % 100) < density ? uint8_t(1 + rng() % 255) : 0;
        for (const bool set : {false, true}) {
            std::vector<satinflow::Run> truth;
            std::vector<size_t> begin;
            for (int y = 0; y < h; ++y) {
                begin.push_back(truth.size());
                for (int x = 0; x < w;) {
                    if ((m.at(x, y) != 0) != set) {
                        ++x;
                        continue;
                    }
                    const int x0 = x;
                    while (x < w && (m.at(x, y) != 0) == set) ++x;
                    truth.push_back({y, x0, x - 1});
                }
            }
            begin.push_back(truth.size());
            const Runs r = runs_of(m, set);
            ASSERT_EQ(r.runs.size(), truth.size()) << "w " << w << " set " << set;
            for (size_t i = 0; i < truth.size(); ++i) {
                EXPECT_EQ(r.runs[i].y, truth[i].y);
                EXPECT_EQ(r.runs[i].x0, truth[i].x0);
                EXPECT_EQ(r.runs[i].x1, truth[i].x1);
            }
            EXPECT_EQ(r.row_begin, begin);
            if (!set) continue;
            // The gaps between the set runs are the unset runs.
            const Runs gaps = complement_runs(r, w), unset = runs_of(m, false);
            ASSERT_EQ(gaps.runs.size(), unset.runs.size()) << "w " << w;
            for (size_t i = 0; i < gaps.runs.size(); ++i) {
                EXPECT_EQ(gaps.runs[i].y, unset.runs[i].y);
                EXPECT_EQ(gaps.runs[i].x0, unset.runs[i].x0);
                EXPECT_EQ(gaps.runs[i].x1, unset.runs[i].x1);
            }
            EXPECT_EQ(gaps.row_begin, unset.row_begin);
        }
    }
}

TEST(Runs, EachSetPixelIsVisitedOnceInOrder) {
    // Rows of every length up to 200 (the 32-pixel steps end everywhere),
    // from empty to full, with values other than 1 among the set pixels:
    // for_each_set_pixel visits exactly the nonzero columns (without those
    // set in a second row, when one is given), in increasing order, as a
    // pixel-by-pixel scan lists them.
    std::mt19937 rng(405);
    for (int trial = 0; trial < 600; ++trial) {
        const int w = int(rng() % 201);
        const int density = std::array{0, 2, 50, 98, 100}[rng() % 5];
        std::vector<uint8_t> row(size_t(w) + 1, 7);  // a set byte past the end must not be visited
        std::vector<int> truth, visited;
        for (int x = 0; x < w; ++x) {
            row[size_t(x)] = int(rng() % 100) < density ? uint8_t(1 + rng() % 255) : 0;
            if (row[size_t(x)]) truth.push_back(x);
        }
        for_each_set_pixel(row.data(), w, [&](int x) { visited.push_back(x); });
        ASSERT_EQ(visited, truth) << "w " << w << " density " << density;
        // With a second row whose set pixels are left out.
        std::vector<uint8_t> unset(size_t(w) + 1, 0);
        std::vector<int> truth2, visited2;
        for (int x = 0; x < w; ++x) {
            unset[size_t(x)] = rng() % 3 == 0 ? uint8_t(1 + rng() % 255) : 0;
            if (row[size_t(x)] && !unset[size_t(x)]) truth2.push_back(x);
        }
        for_each_set_pixel(row.data(), w, [&](int x) { visited2.push_back(x); }, unset.data());
        ASSERT_EQ(visited2, truth2) << "w " << w << " density " << density;
    }
}
