// Test readers of DST, EXP, JEF and PES/PEC (see machine_decoders.hpp).
#include "machine_decoders.hpp"

#include <cstring>
#include <stdexcept>

namespace satinflow::test {

namespace {

[[noreturn]] void bad(const std::string& what, size_t at) {
    throw std::runtime_error(what + " at byte " + std::to_string(at));
}

// Bounds-checked little-endian reads from a cursor.
class Reader {
public:
    Reader(const std::string& b, size_t at = 0) : b_(b), at_(at) {}
    size_t at() const { return at_; }
    bool done() const { return at_ >= b_.size(); }
    size_t left() const { return b_.size() - at_; }
    uint8_t u8() {
        if (at_ >= b_.size()) bad("unexpected end of file", at_);
        return uint8_t(b_[at_++]);
    }
    int s8() { return int(int8_t(u8())); }
    uint32_t u16() {
        uint32_t lo = u8();
        return lo | uint32_t(u8()) << 8;
    }
    int s16() { return int(int16_t(uint16_t(u16()))); }
    uint32_t u24() {
        uint32_t lo = u16();
        return lo | uint32_t(u8()) << 16;
    }
    uint32_t u32() {
        uint32_t lo = u16();
        return lo | u16() << 16;
    }
    int32_t s32() { return int32_t(u32()); }
    float f32() {
        uint32_t v = u32();
        float f;
        std::memcpy(&f, &v, 4);
        return f;
    }
    std::string text(size_t n) {
        if (left() < n) bad("unexpected end of file", at_);
        std::string s = b_.substr(at_, n);
        at_ += n;
        return s;
    }
    void expect(const std::string& s, const char* what) {
        const size_t at = at_;
        if (text(s.size()) != s) bad(std::string("expected ") + what, at);
    }

private:
    const std::string& b_;
    size_t at_;
};

// A DST header field "NAME:" + `width` characters + '\r'.
std::string dst_field(Reader& r, const char* name, size_t width) {
    r.expect(name, name);
    std::string v = r.text(width);
    r.expect("\r", "CR after a DST field");
    return v;
}

long dst_number(const std::string& s, size_t at) {
    // Right-aligned: spaces, then digits; an optional sign first.
    size_t i = 0;
    int sign = 1;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        sign = s[0] == '-' ? -1 : 1;
        i = 1;
    }
    while (i < s.size() && s[i] == ' ') ++i;
    if (i == s.size()) bad("empty DST number", at);
    long v = 0;
    for (; i < s.size(); ++i) {
        if (s[i] < '0' || s[i] > '9') bad("bad DST number '" + s + "'", at);
        v = v * 10 + (s[i] - '0');
    }
    return sign * v;
}

// The value of one balanced-ternary DST record's bits (embroidery.md).
void dst_move(uint8_t b0, uint8_t b1, uint8_t b2, int& dx, int& dy) {
    auto bit = [](uint8_t b, int n) { return (b >> n) & 1; };
    dx = bit(b0, 0) - bit(b0, 1) + 9 * bit(b0, 2) - 9 * bit(b0, 3) + 3 * bit(b1, 0) - 3 * bit(b1, 1) +
         27 * bit(b1, 2) - 27 * bit(b1, 3) + 81 * bit(b2, 2) - 81 * bit(b2, 3);
    dy = bit(b0, 7) - bit(b0, 6) + 9 * bit(b0, 5) - 9 * bit(b0, 4) + 3 * bit(b1, 7) - 3 * bit(b1, 6) +
         27 * bit(b1, 5) - 27 * bit(b1, 4) + 81 * bit(b2, 5) - 81 * bit(b2, 4);
}

int signed12(uint32_t v) {
    v &= 0x0fff;
    return v >= 0x800 ? int(v) - 0x1000 : int(v);
}

int signed7(uint32_t v) { return v >= 0x40 ? int(v) - 0x80 : int(v); }

}  // namespace

std::string to_string(const Record& r) {
    static const char* names[] = {"stitch", "jump", "trim", "color_change", "end"};
    return std::string(names[int(r.kind)]) + "(" + std::to_string(r.x) + "," + std::to_string(r.y) + ")";
}

DstFile decode_dst(const std::string& bytes) {
    if (bytes.size() < 512) bad("DST shorter than its header", bytes.size());
    DstFile f;
    Reader r(bytes);
    f.label = dst_field(r, "LA:", 16);
    f.st = dst_number(dst_field(r, "ST:", 7), r.at());
    f.co = dst_number(dst_field(r, "CO:", 3), r.at());
    f.plus_x = dst_number(dst_field(r, "+X:", 5), r.at());
    f.minus_x = dst_number(dst_field(r, "-X:", 5), r.at());
    f.plus_y = dst_number(dst_field(r, "+Y:", 5), r.at());
    f.minus_y = dst_number(dst_field(r, "-Y:", 5), r.at());
    const std::string ax = dst_field(r, "AX:", 6), ay = dst_field(r, "AY:", 6);
    if ((ax[0] != '+' && ax[0] != '-') || (ay[0] != '+' && ay[0] != '-')) bad("AX/AY without a sign", r.at());
    f.ax = dst_number(ax, r.at());
    f.ay = dst_number(ay, r.at());
    f.mx = dst_field(r, "MX:", 6);
    f.my = dst_field(r, "MY:", 6);
    f.pd = dst_field(r, "PD:", 6);
    r.expect("\x1a", "0x1A after the DST fields");
    while (r.at() < 512)
        if (r.u8() != ' ') bad("DST header padding is not spaces", r.at() - 1);

    int x = 0, y = 0;
    while (true) {
        if (r.left() < 3) bad("DST records end without END", r.at());
        const size_t at = r.at();
        const uint8_t b0 = r.u8(), b1 = r.u8(), b2 = r.u8();
        if ((b2 & 0x03) != 0x03) bad("DST record without its two set bits", at);
        if (b2 == 0xf3 && b0 == 0 && b1 == 0) {
            f.records.push_back({Rec::end, x, y});
            break;
        }
        if (b2 & 0x40) {
            if (b2 != 0xc3 || b0 != 0 || b1 != 0) bad("DST colour change with movement", at);
            f.records.push_back({Rec::color_change, x, y});
            continue;
        }
        int dx, dy;
        dst_move(b0, b1, b2, dx, dy);
        x += dx;
        y += dy;
        f.records.push_back({(b2 & 0x80) ? Rec::jump : Rec::stitch, x, y});
    }
    if (!r.done()) bad("bytes after the DST END record", r.at());
    return f;
}

std::vector<Record> decode_exp(const std::string& bytes) {
    std::vector<Record> out;
    Reader r(bytes);
    int x = 0, y = 0;
    while (!r.done()) {
        const size_t at = r.at();
        const uint8_t a = r.u8();
        if (a != 0x80) {
            x += int8_t(a);
            y += r.s8();
            out.push_back({Rec::stitch, x, y});
            continue;
        }
        const uint8_t c = r.u8();
        if (c == 0x04) {
            x += r.s8();
            y += r.s8();
            out.push_back({Rec::jump, x, y});
        } else if (c == 0x01) {
            if (r.u8() != 0 || r.u8() != 0) bad("EXP colour change with arguments", at);
            out.push_back({Rec::color_change, x, y});
        } else if (c == 0x80) {
            if (r.u8() != 0x07 || r.u8() != 0) bad("EXP trim is not 80 80 07 00", at);
            out.push_back({Rec::trim, x, y});
        } else {
            bad("unknown EXP command", at);
        }
    }
    return out;
}

JefFile decode_jef(const std::string& bytes) {
    JefFile f;
    Reader r(bytes);
    f.stitch_offset = r.u32();
    f.flags = r.u32();
    f.date = r.text(14);
    if (r.u8() != 0 || r.u8() != 0) bad("JEF date not followed by two zero bytes", r.at());
    f.colours = r.u32();
    f.points = r.u32();
    f.hoop = r.u32();
    for (auto& v : f.extents) v = r.s32();
    for (auto& block : f.edges)
        for (auto& v : block) v = r.s32();
    if (r.at() != 0x74) bad("JEF header is not 0x74 bytes", r.at());
    for (uint32_t i = 0; i < f.colours; ++i) f.palette.push_back(r.u32());
    for (uint32_t i = 0; i < f.colours; ++i) f.block_kinds.push_back(r.u32());
    if (r.at() != f.stitch_offset) bad("JEF stitches do not start at the stated offset", r.at());
    f.data_bytes = r.left();

    int x = 0, y = 0;
    while (true) {
        const size_t at = r.at();
        const uint8_t a = r.u8();
        if (a != 0x80) {
            x += int8_t(a);
            y += r.s8();
            f.records.push_back({Rec::stitch, x, y});
            continue;
        }
        const uint8_t c = r.u8();
        if (c == 0x10) {
            f.records.push_back({Rec::end, x, y});
            break;
        }
        if (c == 0x01) {
            if (r.u8() != 0 || r.u8() != 0) bad("JEF colour change with movement", at);
            f.records.push_back({Rec::color_change, x, y});
        } else if (c == 0x02) {
            x += r.s8();
            y += r.s8();
            f.records.push_back({Rec::jump, x, y});
        } else {
            bad("unknown JEF command", at);
        }
    }
    if (!r.done()) bad("bytes after the JEF end", r.at());
    return f;
}

bool pixel(const Thumbnail& t, int x, int y) { return (t[size_t(y * 6 + x / 8)] >> (x % 8)) & 1; }

PecBlock decode_pec(const std::string& bytes, size_t offset) {
    PecBlock p;
    Reader r(bytes, offset);
    r.expect("LA:", "LA: at the PEC start");
    p.label = r.text(16);
    r.expect("\r", "CR after the PEC label");
    r.expect(std::string(12, ' ') + std::string("\xff\x00", 2), "12 spaces and FF 00");
    p.stride = r.u8();
    p.icon_height = r.u8();
    r.expect(std::string(12, ' '), "12 spaces before the colours");
    const int colours = r.u8() + 1;
    for (int i = 0; i < colours; ++i) p.palette.push_back(r.u8());
    while (r.at() < offset + 512)
        if (r.u8() != ' ') bad("PEC header padding is not spaces", r.at() - 1);

    const size_t block = r.at();
    r.expect(std::string("\x00\x00", 2), "00 00 at the stitch block");
    p.block_length = r.u24();
    r.expect("\x31\xff\xf0", "31 FF F0");
    p.width = r.s16();
    p.height = r.s16();
    r.expect("\xe0\x01\xb0\x01", "E0 01 B0 01");

    int x = 0, y = 0;
    int next_colour_code = 2;
    while (true) {
        const size_t at = r.at();
        const uint8_t a = r.u8();
        if (a == 0xff) {
            p.records.push_back({Rec::end, x, y});
            break;
        }
        if (a == 0xfe) {
            if (r.u8() != 0xb0) bad("PEC colour change without B0", at);
            if (r.u8() != next_colour_code) bad("PEC colour change codes do not alternate 2, 1", at);
            next_colour_code = 3 - next_colour_code;
            p.records.push_back({Rec::color_change, x, y});
            continue;
        }
        uint32_t flags = 0;
        int dx, dy;
        if (a & 0x80) {
            flags |= a & 0x70;
            dx = signed12(uint32_t(a) << 8 | r.u8());
        } else {
            dx = signed7(a);
        }
        const uint8_t b = r.u8();
        if (b & 0x80) {
            flags |= b & 0x70;
            dy = signed12(uint32_t(b) << 8 | r.u8());
        } else {
            dy = signed7(b);
        }
        x += dx;
        y += dy;
        if (flags & 0x40) bad("PEC record with flag 0x40", at);
        p.records.push_back({(flags & 0x20) ? Rec::trim : (flags & 0x10) ? Rec::jump : Rec::stitch, x, y});
    }
    if (r.at() - block != p.block_length) bad("PEC stitch block length does not match", r.at());
    const size_t size = size_t(p.stride) * size_t(p.icon_height);
    if (size != 228) bad("PEC thumbnails are not 6 x 38 bytes", r.at());
    for (int i = 0; i < colours + 1; ++i) {
        const std::string img = r.text(size);
        Thumbnail t;
        std::memcpy(t.data(), img.data(), size);
        p.thumbnails.push_back(t);
    }
    if (!r.done()) bad("bytes after the PEC thumbnails", r.at());
    return p;
}

PesFile decode_pes(const std::string& bytes) {
    PesFile f;
    Reader r(bytes);
    r.expect("#PES0001", "#PES0001");
    f.pec_offset = r.u32();
    f.hoop = int(r.u16());
    f.design_area = int(r.u16());
    f.objects = int(r.u16());
    const uint32_t more = r.u16();
    if (r.u16() != 0) bad("PES control code", r.at());
    if (more == 0xffff) {
        r.expect(std::string("\x07\x00", 2) + "CEmbOne", "CEmbOne");
        for (auto& v : f.extents) v = r.s16();
        for (auto& v : f.transform) v = r.f32();
        if (r.u16() != 1) bad("CEmbOne: 1 expected", r.at());
        f.object_x = r.s16();
        f.object_y = r.s16();
        f.object_width = int(r.u16());
        f.object_height = int(r.u16());
        r.expect(std::string(8, '\0'), "8 zero bytes");
        f.sections = int(r.u16());
        if (r.u16() != 0xffff || r.u16() != 0) bad("CEmbOne not followed by FF FF 00 00", r.at());
        r.expect(std::string("\x07\x00", 2) + "CSewSeg", "CSewSeg");
        for (int i = 0; i < f.sections; ++i) {
            if (i > 0 && r.u16() != 0x8003) bad("CSewSeg segments not separated by 0x8003", r.at());
            PesSegment s;
            s.type = int(r.u16());
            s.colour = int(r.u16());
            const uint32_t n = r.u16();
            for (uint32_t k = 0; k < n; ++k) {
                const int x = r.s16();
                s.points.push_back({x, r.s16()});
            }
            f.segments.push_back(s);
        }
        const uint32_t colours = r.u16();
        for (uint32_t i = 0; i < colours; ++i) {
            const int segment = int(r.u16());
            f.colour_starts.push_back({segment, int(r.u16())});
        }
        if (r.u16() != 0 || r.u16() != 0) bad("CSewSeg not closed by 00 00 00 00", r.at());
    } else if (more != 0) {
        bad("PES control code neither FFFF nor 0000", r.at());
    }
    if (r.at() != f.pec_offset) bad("the PEC block does not start at the stated offset", r.at());
    f.pec = decode_pec(bytes, f.pec_offset);
    return f;
}

}  // namespace satinflow::test
