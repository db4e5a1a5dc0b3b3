// Appending fixed-width integers and floats to a byte string in a stated
// byte order, so that no writer depends on the host's endianness.
#pragma once

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>

namespace satinflow::machine {

inline void put_u8(std::string& out, uint32_t v) { out.push_back(char(v & 0xff)); }

inline void put_u16le(std::string& out, uint32_t v) {
    put_u8(out, v);
    put_u8(out, v >> 8);
}

inline void put_u16be(std::string& out, uint32_t v) {
    put_u8(out, v >> 8);
    put_u8(out, v);
}

inline void put_u24le(std::string& out, uint32_t v) {
    put_u16le(out, v);
    put_u8(out, v >> 16);
}

inline void put_u32le(std::string& out, uint32_t v) {
    put_u16le(out, v);
    put_u16le(out, v >> 16);
}

// Two's complement, as the formats store signed fields.
inline void put_s16le(std::string& out, int32_t v) { put_u16le(out, uint32_t(v)); }
inline void put_s32le(std::string& out, int32_t v) { put_u32le(out, uint32_t(v)); }

// IEEE 754 single precision, little-endian.
inline void put_f32le(std::string& out, float v) { put_u32le(out, std::bit_cast<uint32_t>(v)); }

// Overwrites 3 bytes at `at` (a length known only once the block is written).
inline void patch_u24le(std::string& out, size_t at, uint32_t v) {
    out[at] = char(v & 0xff);
    out[at + 1] = char((v >> 8) & 0xff);
    out[at + 2] = char((v >> 16) & 0xff);
}

inline void patch_u16le(std::string& out, size_t at, uint32_t v) {
    out[at] = char(v & 0xff);
    out[at + 1] = char((v >> 8) & 0xff);
}

inline void patch_u32le(std::string& out, size_t at, uint32_t v) {
    patch_u16le(out, at, v);
    patch_u16le(out, at + 2, v >> 16);
}

}  // namespace satinflow::machine
