// PEC: a 512-byte header, the stitch block, the thumbnails.
//
// Stitch records, y down: a stitch within -64..63 on both axes is two
// 7-bit bytes; anything else takes the long form, 12-bit two's complement
// with 0x8000 per axis (big-endian), plus 0x1000 for a jump or 0x2000 for a
// trim on both axes. A trim is a trim-flagged jump of zero length, so every
// jump keeps the plan's meaning (a jump alone does not cut).
#include "io/machine/pec.hpp"

#include "io/machine/bytes.hpp"
#include "io/machine/pec_thumbnails.hpp"

namespace satinflow::machine {

namespace {

constexpr int32_t pec_limit = 2047;
constexpr uint32_t long_form = 0x8000, jump_flag = 0x1000, trim_flag = 0x2000;

void put_long(std::string& out, int32_t dx, int32_t dy, uint32_t flags) {
    put_u16be(out, long_form | flags | (uint32_t(dx) & 0x0fff));
    put_u16be(out, long_form | flags | (uint32_t(dy) & 0x0fff));
}

bool short_form(int32_t d) { return d >= -64 && d <= 63; }

void put_header(std::string& out, const std::vector<int>& palette, const std::string& label) {
    std::string la = "LA:" + sanitize_label(label, 8);
    la.resize(3 + 16, ' ');
    out += la + '\r';
    out += std::string(12, ' ') + std::string("\xff\x00", 2);
    put_u8(out, thumbnail_width / 8);
    put_u8(out, thumbnail_height);
    out += std::string(12, ' ');
    put_u8(out, uint32_t(palette.size() - 1));
    for (int index : palette) put_u8(out, uint32_t(index));
    out.resize(pec_header_size, ' ');
}

void put_stitches(std::string& out, const EncodedPlan& enc) {
    // The leading jump: machines place the needle at the design's top-left
    // corner and expect the first record to move it to the design's origin.
    const Bounds& b = enc.bounds;
    std::vector<Step> steps;
    steps.reserve(enc.steps.size() + 1);
    steps.push_back({Op::jump, {0, 0}});
    steps.insert(steps.end(), enc.steps.begin(), enc.steps.end());

    bool second_colour = true;  // colour changes count 2, 1, 2, ...
    Point pen{b.min_x, b.min_y};
    for (const Step& s : split_moves(steps, pec_limit, pen)) {
        const int32_t dx = s.at.x - pen.x, dy = s.at.y - pen.y;
        switch (s.op) {
            case Op::stitch:
                if (short_form(dx) && short_form(dy)) {
                    put_u8(out, uint32_t(dx) & 0x7f);
                    put_u8(out, uint32_t(dy) & 0x7f);
                } else {
                    put_long(out, dx, dy, 0);
                }
                break;
            case Op::jump: put_long(out, dx, dy, jump_flag); break;
            case Op::trim: put_long(out, 0, 0, trim_flag); break;
            case Op::color_change:
                out += std::string("\xfe\xb0", 2);
                put_u8(out, second_colour ? 2 : 1);
                second_colour = !second_colour;
                break;
        }
        pen = s.at;
    }
    put_u8(out, 0xff);
}

}  // namespace

std::string pec_block(const EncodedPlan& enc, const std::vector<int>& palette, const std::string& label) {
    std::string out;
    put_header(out, palette, label);

    const size_t start = out.size();
    out += std::string("\x00\x00", 2);
    put_u24le(out, 0);  // the block's length, patched below
    out += std::string("\x31\xff\xf0", 3);
    put_s16le(out, enc.bounds.width());
    put_s16le(out, enc.bounds.height());
    put_u16le(out, 0x1e0);
    put_u16le(out, 0x1b0);
    put_stitches(out, enc);
    patch_u24le(out, start + 2, uint32_t(out.size() - start));

    out += pec_thumbnails(enc.steps, enc.bounds, palette.size());
    return out;
}

}  // namespace satinflow::machine
