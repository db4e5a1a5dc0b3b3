// Janome JEF: a little-endian header (counts, extents, hoop, palette), then
// 2-byte stitches (dx, dy up, signed) and 0x80-escaped commands.
#include <array>
#include <string>

#include "io/machine/bytes.hpp"
#include "io/machine/encoding.hpp"
#include "io/machine/machine_files.hpp"
#include "io/machine/palettes.hpp"

namespace satinflow {

namespace {

using namespace machine;

constexpr int32_t jef_limit = 127;  // a stitch byte is never 0x80, the escape
constexpr uint32_t jef_header_size = 0x74;

// A fixed date: the machines show it, but a clock would make every run's
// file differ.
constexpr char jef_date[] = "20000101000000";

struct Hoop {
    int32_t code, half_width, half_height;  // 0.1 mm from the centre to the edges
};
constexpr Hoop hoop_110x110{0, 550, 550};
constexpr Hoop hoop_50x50{1, 250, 250};
constexpr Hoop hoop_140x200{2, 700, 1000};
constexpr Hoop hoop_126x110{3, 630, 550};
constexpr Hoop hoop_200x200{4, 1000, 1000};

// Distances from the design's centre to its edges, y up.
struct Extents {
    int32_t left, top, right, bottom;
};

bool fits(const Hoop& h, const Extents& e) {
    return e.left <= h.half_width && e.right <= h.half_width && e.top <= h.half_height &&
           e.bottom <= h.half_height;
}

// The smallest hoop (by area) the design fits; the largest when none does,
// as the nearest to fitting.
int32_t hoop_code(const Extents& e) {
    for (const Hoop& h : {hoop_50x50, hoop_110x110, hoop_126x110, hoop_140x200, hoop_200x200})
        if (fits(h, e)) return h.code;
    return hoop_200x200.code;
}

// The design's distances to the hoop's edges, or -1 four times.
void put_edge_distances(std::string& out, const Hoop& h, const Extents& e) {
    const bool ok = fits(h, e);
    put_s32le(out, ok ? h.half_width - e.left : -1);
    put_s32le(out, ok ? h.half_height - e.top : -1);
    put_s32le(out, ok ? h.half_width - e.right : -1);
    put_s32le(out, ok ? h.half_height - e.bottom : -1);
}

}  // namespace

std::string jef_bytes(const StitchPlan& plan) {
    const EncodedPlan enc = encode_plan(plan, YAxis::up);

    std::string data;
    Point pen;
    for (const Step& s : split_moves(enc.steps, jef_limit)) {
        const char dx = char(s.at.x - pen.x), dy = char(s.at.y - pen.y);
        switch (s.op) {
            case Op::stitch: data += {dx, dy}; break;
            case Op::jump: data += {'\x80', '\x02', dx, dy}; break;
            // Three empty jumps: how Janome machines read a trim.
            case Op::trim: data += std::string("\x80\x02\x00\x00\x80\x02\x00\x00\x80\x02\x00\x00", 12); break;
            case Op::color_change: data += std::string("\x80\x01\x00\x00", 4); break;
        }
        pen = s.at;
    }
    data += std::string("\x80\x10", 2);

    const std::vector<int> palette = jef_palette_indices(enc.block_threads);
    const uint32_t colours = uint32_t(palette.size());
    const Extents e{-enc.bounds.min_x, enc.bounds.max_y, enc.bounds.max_x, -enc.bounds.min_y};

    std::string out;
    put_u32le(out, jef_header_size + 8 * colours);  // where the stitches start
    put_u32le(out, 0x14);
    out += jef_date;
    out += std::string(2, '\0');
    put_u32le(out, colours);
    put_u32le(out, uint32_t(data.size() / 2));  // the point count counts 2-byte words
    put_u32le(out, uint32_t(hoop_code(e)));
    put_s32le(out, e.left);
    put_s32le(out, e.top);
    put_s32le(out, e.right);
    put_s32le(out, e.bottom);
    for (const Hoop& h : {hoop_110x110, hoop_50x50, hoop_140x200, hoop_126x110}) put_edge_distances(out, h, e);
    for (int index : palette) put_u32le(out, uint32_t(index));
    for (uint32_t i = 0; i < colours; ++i) put_u32le(out, 0x0d);
    return out + data;
}

}  // namespace satinflow
