// Image decoding: PNG through libpng, PNM (P1-P6) by hand, and the file
// loading around them. Every sample comes out as 16 bits (0..65535).
//
// libpng reports errors with longjmp. The functions that call setjmp are kept
// plain (no C++ objects with destructors in their frames or in any frame the
// jump crosses, no exceptions thrown through libpng); they report failure by
// return value and the C++ caller turns it into an InputError.

#include "raster/image_io.hpp"
#include "raster/image_size.hpp"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <string_view>

#include "satinflow/error.hpp"

namespace satinflow {
namespace {

constexpr size_t kMaxFileBytes = size_t(1) << 30;  // 1 GiB

// Throws unless width x height is a non-empty image within the pixel limit.
void check_dimensions(uint64_t width, uint64_t height, const LoadOptions& options) {
    if (width == 0 || height == 0)
        throw InputError("image has zero size (" + std::to_string(width) + " x " +
                         std::to_string(height) + ")");
    // Both factors are below 2^32 here, so the product cannot overflow.
    uint64_t pixels = width * height;
    if (pixels > options.max_pixels)
        throw InputError("image is " + std::to_string(width) + " x " + std::to_string(height) +
                         " = " + std::to_string(pixels) + " pixels, over the limit of " +
                         std::to_string(options.max_pixels) + " (--max-pixels)");
    if (width > uint64_t(INT32_MAX) || height > uint64_t(INT32_MAX))
        throw InputError("image is " + std::to_string(width) + " x " + std::to_string(height) +
                         ", too large a side");
}

// ---------------------------------------------------------------------------
// PNG
// ---------------------------------------------------------------------------

// State shared with the libpng callbacks. Trivial on purpose: it lives in the
// C++ caller's frame and is only touched through a pointer below setjmp.
struct PngState {
    const uint8_t* data;
    size_t size;
    size_t pos;
    bool truncated;
    char message[256];
};

void png_on_error(png_structp png, png_const_charp message) {
    auto* state = static_cast<PngState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", message ? message : "unknown error");
    png_longjmp(png, 1);
}

void png_on_warning(png_structp, png_const_charp) {}  // warnings are not fatal; stay quiet

void png_read_from_memory(png_structp png, png_bytep out, size_t length) {
    auto* state = static_cast<PngState*>(png_get_io_ptr(png));
    if (length > state->size - state->pos) {
        state->truncated = true;
        png_error(png, "unexpected end of data");
    }
    std::memcpy(out, state->data + state->pos, length);
    state->pos += length;
}

// Header facts collected by png_read_header.
struct PngHeader {
    png_uint_32 width;
    png_uint_32 height;
    int bit_depth;       // as stored in the file
    int color_type;      // as stored in the file
    int channels;        // after the transforms
    size_t row_bytes;    // after the transforms
    bool eight_bit;      // rows come as 8-bit samples, widened to 16 bits by the caller
};

// Reads the chunks up to the image data and sets up the transforms that turn
// every format into native-endian 16-bit samples: 16-bit files by libpng,
// 8-bit and smaller ones (not interlaced) as 8-bit rows that the caller
// widens (v * 257, as libpng would, but on vectors). Returns false on a
// libpng error (the message is in the PngState).
bool png_read_header(png_structp png, png_infop info, PngHeader* header) {
    if (setjmp(png_jmpbuf(png))) return false;

    // Our own pixel limit applies instead of libpng's default 1e6 per side.
    png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
    png_read_info(png, info);

    header->width = png_get_image_width(png, info);
    header->height = png_get_image_height(png, info);
    header->bit_depth = png_get_bit_depth(png, info);
    header->color_type = png_get_color_type(png, info);

    // Palette -> RGB, grey < 8 bits -> 8 bits, tRNS -> alpha channel, then
    // 8 -> 16 bits (by replicating the byte: v * 257, so 255 -> 65535).
    png_set_expand(png);
    header->eight_bit = header->bit_depth < 16 && png_get_interlace_type(png, info) == PNG_INTERLACE_NONE;
    if (!header->eight_bit) {
        png_set_expand_16(png);
        if constexpr (std::endian::native == std::endian::little) png_set_swap(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);

    header->channels = png_get_channels(png, info);
    header->row_bytes = png_get_rowbytes(png, info);
    return true;
}

// Decodes every row into the preallocated rows and checks the rest of the
// file up to IEND. Returns false on a libpng error.
bool png_read_pixels(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    return true;
}

// The same for 8-bit rows: each read into `row` (row_samples bytes), then
// widened into its 16-bit row of `out`.
bool png_read_pixels_8(png_structp png, uint8_t* row, size_t row_samples, uint16_t* out, png_uint_32 height) {
    if (setjmp(png_jmpbuf(png))) return false;
    for (png_uint_32 y = 0; y < height; ++y) {
        png_read_row(png, row, nullptr);
        uint16_t* dst = out + size_t(y) * row_samples;
        for (size_t i = 0; i < row_samples; ++i) dst[i] = uint16_t(row[i] * 257u);
    }
    png_read_end(png, nullptr);
    return true;
}

[[noreturn]] void throw_png_error(const PngState& state) {
    if (state.truncated)
        throw InputError("truncated PNG data: the data ends after " + std::to_string(state.size) +
                         " bytes");
    throw InputError(std::string("invalid PNG data: ") + state.message);
}

// Owns the libpng read and info structures.
struct PngReader {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// ---------------------------------------------------------------------------
// PNM
// ---------------------------------------------------------------------------

bool is_pnm_space(uint8_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// A cursor over PNM bytes with the token rules of the netpbm formats.
class PnmScanner {
public:
    PnmScanner(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    size_t pos() const { return pos_; }
    size_t remaining() const { return size_ - pos_; }
    const uint8_t* here() const { return data_ + pos_; }
    void advance(size_t n) { pos_ += n; }

    // Skips whitespace and '#' comments (which run to the end of the line).
    void skip_space_and_comments() {
        while (pos_ < size_) {
            uint8_t c = data_[pos_];
            if (c == '#') {
                while (pos_ < size_ && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
            } else if (is_pnm_space(c)) {
                ++pos_;
            } else {
                break;
            }
        }
    }

    // Reads an unsigned decimal number no larger than `limit`.
    uint64_t number(const char* what, uint64_t limit) {
        skip_space_and_comments();
        if (pos_ >= size_) throw InputError(std::string("truncated PNM header: missing ") + what);
        if (data_[pos_] < '0' || data_[pos_] > '9')
            throw InputError(std::string("invalid PNM header: the ") + what +
                             " is not a non-negative decimal number");
        uint64_t value = 0;
        while (pos_ < size_ && data_[pos_] >= '0' && data_[pos_] <= '9') {
            value = value * 10 + (data_[pos_] - '0');
            if (value > limit)
                throw InputError(std::string("invalid PNM header: the ") + what +
                                 " is over " + std::to_string(limit));
            ++pos_;
        }
        return value;
    }

    // The single whitespace byte that separates a binary header from the data.
    void header_end() {
        if (pos_ >= size_) throw InputError("truncated PNM data: no pixel data after the header");
        if (!is_pnm_space(data_[pos_]))
            throw InputError("invalid PNM header: expected whitespace after the header");
        ++pos_;
    }

    // Reads one plain-format sample (decimal number) no larger than maxval.
    uint32_t plain_sample(uint32_t maxval) {
        skip_space_and_comments();
        if (pos_ >= size_) throw InputError("truncated PNM data: too few samples");
        if (data_[pos_] < '0' || data_[pos_] > '9')
            throw InputError("invalid PNM data: a sample is not a decimal number");
        uint64_t value = 0;
        while (pos_ < size_ && data_[pos_] >= '0' && data_[pos_] <= '9') {
            value = value * 10 + (data_[pos_] - '0');
            if (value > maxval)
                throw InputError("invalid PNM data: a sample is over the maxval of " +
                                 std::to_string(maxval));
            ++pos_;
        }
        return uint32_t(value);
    }

    // Reads one plain PBM bit ('0' or '1'; no separator needed between bits).
    bool plain_bit() {
        skip_space_and_comments();
        if (pos_ >= size_) throw InputError("truncated PNM data: too few pixels");
        uint8_t c = data_[pos_++];
        if (c != '0' && c != '1') throw InputError("invalid PNM data: a P1 pixel is not 0 or 1");
        return c == '1';
    }

private:
    const uint8_t* data_;
    size_t size_;
    size_t pos_ = 0;
};

// Scales a sample in 0..maxval to 0..65535, rounding to nearest.
uint16_t scale_sample(uint32_t value, uint32_t maxval) {
    return uint16_t((uint64_t(value) * 65535 + maxval / 2) / maxval);
}

constexpr uint16_t kPbmBlack = 0;
constexpr uint16_t kPbmWhite = 65535;

}  // namespace

// ---------------------------------------------------------------------------

Image decode_png(const uint8_t* data, size_t size, const LoadOptions& options) {
    constexpr size_t kSignatureBytes = 8;
    if (size < kSignatureBytes || png_sig_cmp(data, 0, kSignatureBytes) != 0)
        throw InputError("not a PNG image (bad signature)");
    // libpng reports a zero size only as "Invalid IHDR data"; say what it is.
    if (size >= 24 && std::memcmp(data + 12, "IHDR", 4) == 0) {
        auto be32 = [](const uint8_t* p) {
            return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3];
        };
        uint32_t width = be32(data + 16), height = be32(data + 20);
        if (width == 0 || height == 0) check_dimensions(width, height, options);
    }

    PngState state{data, size, 0, false, {}};
    PngReader reader;
    reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, png_on_error, png_on_warning);
    if (!reader.png) throw std::bad_alloc();
    reader.info = png_create_info_struct(reader.png);
    if (!reader.info) throw std::bad_alloc();
    png_set_read_fn(reader.png, &state, png_read_from_memory);

    PngHeader header{};
    if (!png_read_header(reader.png, reader.info, &header)) throw_png_error(state);
    check_dimensions(header.width, header.height, options);

    // Deflate cannot expand data more than about 1032:1, so a file too small
    // to hold the filtered rows is truncated; say so before allocating.
    const int stored_samples = header.color_type == PNG_COLOR_TYPE_GA    ? 2
                               : header.color_type == PNG_COLOR_TYPE_RGB  ? 3
                               : header.color_type == PNG_COLOR_TYPE_RGBA ? 4
                                                                          : 1;  // grey, palette
    const uint64_t bits_per_pixel = uint64_t(header.bit_depth) * stored_samples;
    uint64_t min_raw_bytes = uint64_t(header.height) * (1 + (header.width * bits_per_pixel + 7) / 8);
    if (min_raw_bytes > uint64_t(size) * 1040 + 4096)
        throw InputError("truncated PNG data: " + std::to_string(size) +
                         " bytes cannot hold a " + std::to_string(header.width) + " x " +
                         std::to_string(header.height) + " image");

    const int channels = header.channels;
    const size_t row_samples = size_t(header.width) * channels;
    if (channels < 1 || channels > 4 || header.row_bytes != row_samples * (header.eight_bit ? 1 : sizeof(uint16_t)))
        throw InputError("invalid PNG data: unsupported pixel layout");

    Image image;
    image.width = int(header.width);
    image.height = int(header.height);
    image.channels = channels;
    image.samples.resize(row_samples * header.height);
    if (header.eight_bit) {
        std::vector<uint8_t> row(row_samples);
        if (!png_read_pixels_8(reader.png, row.data(), row_samples, image.samples.data(), header.height))
            throw_png_error(state);
        return image;
    }
    std::vector<png_bytep> rows(header.height);
    for (size_t y = 0; y < header.height; ++y)
        rows[y] = reinterpret_cast<png_bytep>(image.samples.data() + y * row_samples);

    if (!png_read_pixels(reader.png, rows.data())) throw_png_error(state);
    return image;
}

Image decode_pnm(const uint8_t* data, size_t size, const LoadOptions& options) {
    if (size < 2 || data[0] != 'P' || data[1] < '1' || data[1] > '6')
        throw InputError("not a PNM image (bad magic number)");
    const int kind = data[1] - '0';  // 1..6
    const bool plain = kind <= 3;
    const bool bitmap = kind == 1 || kind == 4;
    const int channels = (kind == 3 || kind == 6) ? 3 : 1;

    PnmScanner in(data, size);
    in.advance(2);
    if (in.remaining() > 0 && !is_pnm_space(*in.here()) && *in.here() != '#')
        throw InputError("invalid PNM header: expected whitespace after the magic number");
    const uint64_t width = in.number("width", UINT32_MAX);
    const uint64_t height = in.number("height", UINT32_MAX);
    uint32_t maxval = 1;
    if (!bitmap) {
        maxval = uint32_t(in.number("maxval", UINT32_MAX));
        if (maxval == 0 || maxval > 65535)
            throw InputError("invalid PNM header: maxval " + std::to_string(maxval) +
                             " is not in 1..65535");
    }
    check_dimensions(width, height, options);
    if (!plain) in.header_end();

    const uint64_t pixel_count = width * height;
    const uint64_t sample_count = pixel_count * channels;

    // Every size is checked against the data before the pixels are allocated.
    if (plain) {
        // A plain sample takes at least one byte (P1) or a digit plus a separator.
        uint64_t min_bytes = bitmap ? sample_count : sample_count * 2 - 1;
        if (in.remaining() < min_bytes)
            throw InputError("truncated PNM data: " + std::to_string(in.remaining()) +
                             " bytes cannot hold " + std::to_string(sample_count) + " samples");
    } else {
        uint64_t need = bitmap ? (width + 7) / 8 * height
                               : sample_count * (maxval > 255 ? 2 : 1);
        if (in.remaining() < need)
            throw InputError("truncated PNM data: expected " + std::to_string(need) +
                             " bytes of pixels, got " + std::to_string(in.remaining()));
    }

    Image image;
    image.width = int(width);
    image.height = int(height);
    image.channels = channels;
    image.samples.resize(size_t(sample_count));
    uint16_t* out = image.samples.data();

    switch (kind) {
        case 1:  // plain bitmap: '1' is black
            for (uint64_t i = 0; i < pixel_count; ++i) out[i] = in.plain_bit() ? kPbmBlack : kPbmWhite;
            break;
        case 2:
        case 3:
            for (uint64_t i = 0; i < sample_count; ++i) out[i] = scale_sample(in.plain_sample(maxval), maxval);
            break;
        case 4: {  // raw bitmap: rows padded to whole bytes, MSB first, 1 is black
            const size_t row_bytes = size_t((width + 7) / 8);
            for (uint64_t y = 0; y < height; ++y) {
                const uint8_t* row = in.here() + y * row_bytes;
                for (uint64_t x = 0; x < width; ++x) {
                    bool black = (row[x / 8] >> (7 - x % 8)) & 1;
                    out[y * width + x] = black ? kPbmBlack : kPbmWhite;
                }
            }
            break;
        }
        default: {  // P5, P6: raw samples, big-endian 16-bit when maxval > 255
            const uint8_t* src = in.here();
            const bool wide = maxval > 255;
            for (uint64_t i = 0; i < sample_count; ++i) {
                uint32_t v = wide ? (uint32_t(src[2 * i]) << 8) | src[2 * i + 1] : src[i];
                if (v > maxval)
                    throw InputError("invalid PNM data: a sample is over the maxval of " +
                                     std::to_string(maxval));
                out[i] = scale_sample(v, maxval);
            }
            break;
        }
    }
    return image;
}

Image decode_image(const uint8_t* data, size_t size, const LoadOptions& options) {
    if (size == 0) throw InputError("empty image data");
    std::string_view head(reinterpret_cast<const char*>(data), std::min<size_t>(size, 16));
    if (head.starts_with("\x89PNG")) return decode_png(data, size, options);
    if (size >= 3 && data[0] == 'P' && data[1] >= '1' && data[1] <= '6' &&
        (is_pnm_space(data[2]) || data[2] == '#'))
        return decode_pnm(data, size, options);

    // Name a few common formats to make the error more useful.
    const char* guess = nullptr;
    if (head.starts_with("\xFF\xD8\xFF")) guess = "JPEG";
    else if (head.starts_with("GIF8")) guess = "GIF";
    else if (head.starts_with("BM")) guess = "BMP";
    else if (head.starts_with(std::string_view("II*\0", 4)) || head.starts_with(std::string_view("MM\0*", 4)))
        guess = "TIFF";
    else if (head.starts_with("RIFF") && head.size() >= 12 && head.substr(8, 4) == "WEBP") guess = "WebP";
    else if (head.starts_with("P7")) guess = "PAM";
    else if (head.starts_with("<?xml") || head.starts_with("<svg")) guess = "SVG";
    if (guess) throw InputError(std::string("not a PNG or PNM image (it looks like ") + guess + ")");
    throw InputError("not a PNG or PNM image");
}

Image load_image(const std::string& path, const LoadOptions& options) {
    struct FileCloser {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };
    errno = 0;
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        int err = errno;
        if (err == ENOENT) throw InputError("image file not found: " + path);
        throw InputError("cannot open image file " + path + ": " + std::strerror(err ? err : EIO));
    }

    // A regular file's size is known up front; refuse a huge one before
    // reading it. Reading below is still chunked and bounded, so pipes and
    // special files work and the limit holds whatever the file is; the
    // header in the first chunk is checked against the pixel limit before
    // the rest is read.
    std::vector<uint8_t> bytes;
    std::error_code ec;
    uintmax_t file_size = 0;
    if (std::filesystem::is_regular_file(path, ec)) {
        file_size = std::filesystem::file_size(path, ec);
        if (ec) file_size = 0;
        if (file_size > kMaxFileBytes) throw InputError("image file is over the 1 GiB limit: " + path);
    }
    constexpr size_t kChunk = size_t(1) << 20;
    for (;;) {
        size_t old_size = bytes.size();
        bytes.resize(old_size + kChunk);
        size_t got = std::fread(bytes.data() + old_size, 1, kChunk, file.get());
        bytes.resize(old_size + got);
        if (old_size == 0) {
            // (Sides of zero or beyond 32 bits are left to the decoder's
            // own messages.)
            const auto size =
                declared_image_size(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
            if (size && size->width > 0 && size->height > 0 && size->width <= UINT32_MAX &&
                size->height <= UINT32_MAX)
                check_dimensions(size->width, size->height, options);
            // Room for the last read of a chunk past the end, so the buffer is
            // never reallocated (which took twice the file at the peak).
            if (file_size > bytes.size()) bytes.reserve(size_t(file_size) + kChunk);
        }
        if (bytes.size() > kMaxFileBytes)
            throw InputError("image file is over the 1 GiB limit: " + path);
        if (got < kChunk) {
            if (std::ferror(file.get())) {
                int err = errno;
                throw InputError("cannot read image file " + path + ": " +
                                 std::strerror(err ? err : EIO));
            }
            break;
        }
    }
    if (bytes.empty()) throw InputError("image file is empty: " + path);
    return decode_image(bytes.data(), bytes.size(), options);
}

}  // namespace satinflow
