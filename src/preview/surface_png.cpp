#include "preview/surface_png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "util/cairo_library.hpp"

namespace satinflow {
namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void no_flush(png_structp) {}

// Cairo's pixels are native-endian 32-bit words, alpha in the top byte,
// colours premultiplied by it.
uint8_t unpremultiply(uint32_t channel, uint32_t alpha) {
    return alpha == 0 ? 0 : uint8_t((channel * 255 + alpha / 2) / alpha);
}


struct Picture {
    int width = 0, height = 0, stride = 0;
    const unsigned char* data = nullptr;
    bool opaque = true;
    const uint32_t* row(int y) const { return reinterpret_cast<const uint32_t*>(data + ptrdiff_t(y) * stride); }
};

void write_picture(png_structp png, png_infop info, const Picture& p, std::vector<png_byte>& row) {
    png_set_IHDR(png, info, png_uint_32(p.width), png_uint_32(p.height), 8,
                 p.opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_compression_level(png, 1);
    png_write_info(png, info);
    for (int y = 0; y < p.height; ++y) {
        const uint32_t* pixels = p.row(y);
        png_byte* o = row.data();
        if (p.opaque) {
            for (int x = 0; x < p.width; ++x, o += 3) {
                const uint32_t v = pixels[x];
                o[0] = png_byte(v >> 16), o[1] = png_byte(v >> 8), o[2] = png_byte(v);
            }
        } else {
            for (int x = 0; x < p.width; ++x, o += 4) {
                const uint32_t v = pixels[x], a = v >> 24;
                o[0] = unpremultiply((v >> 16) & 0xff, a);
                o[1] = unpremultiply((v >> 8) & 0xff, a);
                o[2] = unpremultiply(v & 0xff, a);
                o[3] = png_byte(a);
            }
        }
        png_write_row(png, row.data());
    }
    png_write_end(png, info);
}

// libpng reports an error by a longjmp to its jump buffer, set here: false
// then. (Kept apart, with nothing that has a destructor.)
bool write_guarded(png_structp png, png_infop info, const Picture& p, std::vector<png_byte>& row) {
    if (setjmp(png_jmpbuf(png))) return false;
    write_picture(png, info, p, row);
    return true;
}

}  // namespace

std::string surface_png(cairo_surface_t* surface) {
    cairo().cairo_surface_flush(surface);
    const cairo_format_t format = cairo().cairo_image_surface_get_format(surface);
    if (cairo().cairo_surface_get_type(surface) != CAIRO_SURFACE_TYPE_IMAGE ||
        (format != CAIRO_FORMAT_ARGB32 && format != CAIRO_FORMAT_RGB24))
        throw std::runtime_error("PNG: not an ARGB32 or RGB24 image surface");
    Picture p;
    p.width = cairo().cairo_image_surface_get_width(surface);
    p.height = cairo().cairo_image_surface_get_height(surface);
    p.stride = cairo().cairo_image_surface_get_stride(surface);
    p.data = cairo().cairo_image_surface_get_data(surface);
    for (int y = 0; y < p.height && p.opaque && format == CAIRO_FORMAT_ARGB32; ++y)
        for (int x = 0; x < p.width; ++x) p.opaque = p.opaque && (p.row(y)[x] >> 24) == 0xff;

    std::string out;
    std::vector<png_byte> row(size_t(p.width) * (p.opaque ? 3 : 4));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    bool written = false;
    if (info) {
        png_set_write_fn(png, &out, append, no_flush);
        written = write_guarded(png, info, p, row);
    }
    png_destroy_write_struct(&png, &info);
    if (!written) throw std::runtime_error("PNG: libpng could not encode the picture");
    return out;
}

}  // namespace satinflow
