// PNG: the IHDR chunk that must follow the signature. PNM: the magic number,
// then width and height as decimal numbers between whitespace and comments.
#include "raster/image_size.hpp"

#include <filesystem>
#include <fstream>

namespace satinflow {
namespace {

uint64_t big_endian32(std::string_view d, size_t at) {
    uint64_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(d[at + k]);
    return v;
}

std::optional<ImageSize> png_size(std::string_view d) {
    if (d.size() < 24 || d.substr(12, 4) != "IHDR") return std::nullopt;
    return ImageSize{big_endian32(d, 16), big_endian32(d, 20)};
}

std::optional<ImageSize> pnm_size(std::string_view d) {
    size_t pos = 2;
    auto number = [&]() -> std::optional<uint64_t> {
        for (;;) {
            while (pos < d.size() && (d[pos] == ' ' || d[pos] == '\t' || d[pos] == '\r' || d[pos] == '\n' ||
                                      d[pos] == '\f' || d[pos] == '\v'))
                ++pos;
            if (pos < d.size() && d[pos] == '#') {
                while (pos < d.size() && d[pos] != '\n' && d[pos] != '\r') ++pos;
                continue;
            }
            break;
        }
        uint64_t v = 0;
        size_t digits = 0;
        while (pos < d.size() && d[pos] >= '0' && d[pos] <= '9') {
            if (++digits > 12) return std::nullopt;
            v = v * 10 + uint64_t(d[pos++] - '0');
        }
        if (digits == 0) return std::nullopt;
        return v;
    };
    const auto w = number();
    if (!w) return std::nullopt;
    const auto h = number();
    if (!h) return std::nullopt;
    return ImageSize{*w, *h};
}

}  // namespace

std::optional<ImageSize> declared_image_size(std::string_view d) {
    if (d.starts_with("\x89PNG\r\n\x1a\n")) return png_size(d);
    if (d.size() >= 3 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6') return pnm_size(d);
    return std::nullopt;
}

std::optional<ImageSize> declared_image_size_of_file(const std::string& path) {
    // Regular files only: a pipe's bytes read here would be gone for the
    // decoder.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    // (A PNM header's comments may be long; 64 KiB holds any sensible one.)
    std::string head(size_t(64) << 10, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(size_t(in.gcount()));
    return declared_image_size(head);
}

}  // namespace satinflow
