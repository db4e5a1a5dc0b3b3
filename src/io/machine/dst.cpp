// Tajima DST: a 512-byte text header, then 3-byte balanced-ternary records.
#include <array>
#include <string>

#include "io/machine/encoding.hpp"
#include "io/machine/machine_files.hpp"
#include "satinflow/error.hpp"

namespace satinflow {

namespace {

using machine::Op;
using machine::Point;

constexpr int32_t dst_limit = 121;  // 1 + 3 + 9 + 27 + 81
constexpr size_t dst_header_size = 512;

// Where the digit of each power of three goes: byte, then the bits for
// x +1, x -1, y +1, y -1 (y up).
struct TritBits {
    int byte;
    uint8_t x_plus, x_minus, y_plus, y_minus;
};
constexpr std::array<TritBits, 5> trit_bits = {{
    {0, 0x01, 0x02, 0x80, 0x40},  // 1
    {1, 0x01, 0x02, 0x80, 0x40},  // 3
    {0, 0x04, 0x08, 0x20, 0x10},  // 9
    {1, 0x04, 0x08, 0x20, 0x10},  // 27
    {2, 0x04, 0x08, 0x20, 0x10},  // 81
}};

// Next balanced-ternary digit (-1, 0, 1) of v; v becomes the rest.
int take_trit(int32_t& v) {
    int r = ((v % 3) + 3) % 3;
    if (r == 2) r = -1;
    v = (v - r) / 3;
    return r;
}

// A stitch or jump by (dx, dy), y up, each within +-121.
void put_move(std::string& out, int32_t dx, int32_t dy, bool jump) {
    std::array<uint8_t, 3> b = {0, 0, uint8_t(jump ? 0x83 : 0x03)};
    for (const TritBits& t : trit_bits) {
        const int tx = take_trit(dx), ty = take_trit(dy);
        if (tx > 0) b[size_t(t.byte)] |= t.x_plus;
        if (tx < 0) b[size_t(t.byte)] |= t.x_minus;
        if (ty > 0) b[size_t(t.byte)] |= t.y_plus;
        if (ty < 0) b[size_t(t.byte)] |= t.y_minus;
    }
    out.append(reinterpret_cast<const char*>(b.data()), b.size());
}

// `value` right-aligned in `width` characters (the header's fixed columns).
std::string column(long value, size_t width, const char* field) {
    std::string s = std::to_string(value);
    if (s.size() > width) throw InputError(std::string("the design is too large for the DST header field ") + field);
    return std::string(width - s.size(), ' ') + s;
}

std::string signed_column(long value, const char* field) {
    std::string s(1, value < 0 ? '-' : '+');
    s += column(value < 0 ? -value : value, 5, field);
    return s;
}

}  // namespace

std::string dst_bytes(const StitchPlan& plan, const std::string& label) {
    const machine::EncodedPlan enc = machine::encode_plan(plan, machine::YAxis::up);
    const std::vector<machine::Step> steps = machine::split_moves(enc.steps, dst_limit);

    std::string records;
    long count = 0, color_changes = 0;
    Point pen;
    for (const machine::Step& s : steps) {
        switch (s.op) {
            case Op::stitch:
            case Op::jump:
                put_move(records, s.at.x - pen.x, s.at.y - pen.y, s.op == Op::jump);
                ++count;
                pen = s.at;
                break;
            case Op::trim:
                // DST has no trim code: machines trim on three jumps in a row.
                put_move(records, 2, 2, true);
                put_move(records, -4, -4, true);
                put_move(records, 2, 2, true);
                count += 3;
                break;
            case Op::color_change:
                records += std::string("\x00\x00\xc3", 3);
                ++count;
                ++color_changes;
                break;
        }
    }
    records += std::string("\x00\x00\xf3", 3);

    const machine::Bounds& b = enc.bounds;
    std::string h;
    h += "LA:" + machine::sanitize_label(label, 16);
    h.resize(3 + 16, ' ');
    h += '\r';
    h += "ST:" + column(count, 7, "ST") + '\r';
    h += "CO:" + column(color_changes, 3, "CO") + '\r';
    h += "+X:" + column(b.max_x, 5, "+X") + '\r';
    h += "-X:" + column(-long(b.min_x), 5, "-X") + '\r';
    h += "+Y:" + column(b.max_y, 5, "+Y") + '\r';  // y is up here: the upward extent
    h += "-Y:" + column(-long(b.min_y), 5, "-Y") + '\r';
    h += "AX:" + signed_column(enc.end.x, "AX") + '\r';
    h += "AY:" + signed_column(enc.end.y, "AY") + '\r';
    h += "MX:+    0\r";
    h += "MY:+    0\r";
    h += "PD:******\r";
    h += '\x1a';
    h.resize(dst_header_size, ' ');
    return h + records;
}

}  // namespace satinflow
