// Machine-file writers: golden bytes worked out by hand from
// ../shared/reference/embroidery.md, and random plans read back by the
// independent decoders of machine_decoders.cpp against an expectation
// computed here from the plan (centring, rounding, y flip, splitting).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/machine/machine_files.hpp"
#include "machine_decoders.hpp"
#include "satinflow/error.hpp"
#include "satinflow/stitch.hpp"

namespace satinflow {
namespace {

using test::Rec;
using test::Record;

Stitch at(double x, double y, StitchCommand c = StitchCommand::stitch, StitchRole role = StitchRole::satin) {
    return {{x, y}, c, role};
}
Stitch jump(double x, double y) { return at(x, y, StitchCommand::jump, StitchRole::jump); }
Stitch trim() { return {{0, 0}, StitchCommand::trim, StitchRole::jump}; }
Stitch color_change() { return {{0, 0}, StitchCommand::color_change, StitchRole::jump}; }

std::string bytes(std::initializer_list<int> v) {
    std::string s;
    for (int b : v) s.push_back(char(b));
    return s;
}

std::string hex(const std::string& s) {
    static const char* digits = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : s) {
        if (!out.empty()) out += ' ';
        out += digits[c >> 4];
        out += digits[c & 15];
    }
    return out;
}

// ---------------------------------------------------------------------------
// The golden plan. In mm, y down:
//   jump (10, 10), stitch (11, 10), stitch (11, 12.04), stitch (24, 12),
//   trim, colour change, jump (10, 14), stitch (10.06, 14); black, then white.
// Bounding box x 10..24, y 10..14: centre (17, 12). Centred, in 0.1 mm,
// rounded (y down):
//   P0 (-70,-20)  P1 (-60,-20)  P2 (-60, 0) [0.4 -> 0]  P3 (70, 0)
//   P6 (-70, 20)  P7 (-69, 20) [-69.4 -> -69]
// Bounds x -70..70, y -20..20: 140 x 40.
StitchPlan golden_plan() {
    StitchPlan p;
    p.stitches = {jump(10, 10), at(11, 10), at(11, 12.04), at(24, 12), trim(),
                  color_change(), jump(10, 14), at(10.06, 14)};
    p.threads = {{0, 0, 0, "black"}, {255, 255, 255, "white"}};
    p.width_mm = 30;
    p.height_mm = 20;
    return p;
}

const std::string golden_label = "Golden Test-1!";  // sanitized: "GoldenTest1"

TEST(MachineFileGolden, Dst) {
    std::string header =
        "LA:GoldenTest1     \r"
        "ST:     12\r"  // 13 records, the last is END
        "CO:  1\r"
        "+X:   70\r-X:   70\r+Y:   20\r-Y:   20\r"
        "AX:-   69\rAY:-   20\r"  // the last needle point P7, y up: (-69, -20)
        "MX:+    0\rMY:+    0\rPD:******\r\x1a";
    header.resize(512, ' ');
    // y up: P0 (-70, 20), P1 (-60, 20), P2 (-60, 0), P3 (70, 0), P6 (-70, -20), P7 (-69, -20).
    const std::string records = bytes({
        // jump (-70, +20): x = -81 + 9 + 3 - 1, y = 27 - 9 + 3 - 1
        //   byte 0: x-1 02, x+9 04, y-1 40, y-9 10 = 56; byte 1: x+3 01, y+3 80, y+27 20 = A1;
        //   byte 2: jump 80, x-81 08, 03 = 8B
        0x56, 0xA1, 0x8B,
        0x05, 0x00, 0x03,  // stitch (10, 0): x+9 04, x+1 01
        0xA0, 0x50, 0x03,  // stitch (0, -20): y = -27 + 9 - 3 + 1: y+1 80, y+9 20 | y-3 40, y-27 10
        // stitch (130, 0) > 121: ceil(130/121) = 2 stitches of 65 = 81 - 27 + 9 + 3 - 1:
        //   byte 0: x-1 02, x+9 04 = 06; byte 1: x+3 01, x-27 08 = 09; byte 2: x+81 04 | 03 = 07
        0x06, 0x09, 0x07, 0x06, 0x09, 0x07,
        // trim: jumps (+2, +2) = (3 - 1, 3 - 1), (-4, -4) = (-3 - 1, -3 - 1), (+2, +2)
        0x42, 0x81, 0x83, 0x42, 0x42, 0x83, 0x42, 0x81, 0x83,
        0x00, 0x00, 0xC3,  // colour change
        // jump (-140, -20): 2 jumps of (-70, -10), y = -9 - 1: byte 0 06 | 50 = 56, byte 1 01, byte 2 8B
        0x56, 0x01, 0x8B, 0x56, 0x01, 0x8B,
        0x01, 0x00, 0x03,  // stitch (1, 0)
        0x00, 0x00, 0xF3,  // END
    });
    const std::string got = dst_bytes(golden_plan(), golden_label);
    ASSERT_EQ(got.size(), 512u + records.size());
    EXPECT_EQ(got.substr(0, 512), header);
    EXPECT_EQ(hex(got.substr(512)), hex(records));
}

TEST(MachineFileGolden, DstUnevenSplit) {
    // (0, 0) and (0, 25): centre (0, 12.5), y down -125 and 125, y up 125 and -125.
    StitchPlan p;
    p.stitches = {at(0, 0), at(0, 25)};
    const std::string got = dst_bytes(p, "split");
    const std::string records = bytes({
        // 125 in ceil(125/121) = 2: 0 + round(62.5) = 63 (half away from zero), then 62.
        0x20, 0x10, 0x23,  // (0, 63) = 81 - 27 + 9: y+9 20 | y-27 10 | y+81 20, 03
        0x60, 0x10, 0x23,  // (0, 62) = 81 - 27 + 9 - 1: y+9 20, y-1 40
        // -250 in 3: round(-83.3) = -83, round(-166.7) = -167: steps -83, -84, -83.
        0x80, 0x40, 0x13,  // (0, -83) = -81 - 3 + 1: y+1 80 | y-3 40 | y-81 10, 03
        0x00, 0x40, 0x13,  // (0, -84) = -81 - 3
        0x80, 0x40, 0x13,  // (0, -83)
        0x00, 0x00, 0xF3,
    });
    EXPECT_EQ(hex(got.substr(512)), hex(records));
    EXPECT_EQ(got.substr(0, 20), "LA:split           \r");
    EXPECT_EQ(got.substr(20, 11), "ST:      5\r");
    EXPECT_EQ(got.substr(38, 36), "+X:    0\r-X:    0\r+Y:  125\r-Y:  125\r");
    EXPECT_EQ(got.substr(74, 20), "AX:+    0\rAY:-  125\r");
}

TEST(MachineFileGolden, Exp) {
    const std::string expected = bytes({
        0x80, 0x04, 0xBA, 0x14,  // jump (-70, +20): -70 = 0xBA
        0x0A, 0x00,              // stitch (10, 0)
        0x00, 0xEC,              // stitch (0, -20): -20 = 0xEC
        0x41, 0x00, 0x41, 0x00,  // stitch (130, 0) > 127: 2 x 65
        0x80, 0x80, 0x07, 0x00,  // trim
        0x80, 0x01, 0x00, 0x00,  // colour change
        0x80, 0x04, 0xBA, 0xF6,  // jump (-140, -20) > 127: 2 x (-70, -10)
        0x80, 0x04, 0xBA, 0xF6,
        0x01, 0x00,  // stitch (1, 0); EXP has no end record
    });
    EXPECT_EQ(hex(exp_bytes(golden_plan())), hex(expected));
}

TEST(MachineFileGolden, Jef) {
    const std::string data = bytes({
        0x80, 0x02, 0xBA, 0x14,  // jump (-70, +20)
        0x0A, 0x00, 0x00, 0xEC,  // stitches (10, 0), (0, -20)
        0x41, 0x00, 0x41, 0x00,  // stitch (130, 0) as 2 x 65
        0x80, 0x02, 0x00, 0x00, 0x80, 0x02, 0x00, 0x00, 0x80, 0x02, 0x00, 0x00,  // trim
        0x80, 0x01, 0x00, 0x00,  // colour change
        0x80, 0x02, 0xBA, 0xF6, 0x80, 0x02, 0xBA, 0xF6,  // jump (-140, -20) as 2 x (-70, -10)
        0x01, 0x00,  // stitch (1, 0)
        0x80, 0x10,  // end
    });  // 40 bytes: 20 words
    std::string header = bytes({
        0x84, 0, 0, 0,  // stitches at 0x74 + 8 * 2 colours
        0x14, 0, 0, 0,
    });
    header += "20000101000000";
    header += bytes({
        0, 0,
        2, 0, 0, 0,     // colours
        20, 0, 0, 0,    // point count: 2-byte words of stitch data
        1, 0, 0, 0,     // hoop 1 = 50 x 50 mm, the smallest that holds 14 x 4 mm
        70, 0, 0, 0, 20, 0, 0, 0, 70, 0, 0, 0, 20, 0, 0, 0,  // left, top, right, bottom
        // 110 x 110: 550 - 70 = 480 = 0x1E0, 550 - 20 = 530 = 0x212
        0xE0, 0x01, 0, 0, 0x12, 0x02, 0, 0, 0xE0, 0x01, 0, 0, 0x12, 0x02, 0, 0,
        // 50 x 50: 250 - 70 = 180 = 0xB4, 250 - 20 = 230 = 0xE6
        0xB4, 0, 0, 0, 0xE6, 0, 0, 0, 0xB4, 0, 0, 0, 0xE6, 0, 0, 0,
        // 140 x 200: 700 - 70 = 630 = 0x276, 1000 - 20 = 980 = 0x3D4
        0x76, 0x02, 0, 0, 0xD4, 0x03, 0, 0, 0x76, 0x02, 0, 0, 0xD4, 0x03, 0, 0,
        // 126 x 110: 630 - 70 = 560 = 0x230, 550 - 20 = 530
        0x30, 0x02, 0, 0, 0x12, 0x02, 0, 0, 0x30, 0x02, 0, 0, 0x12, 0x02, 0, 0,
        1, 0, 0, 0, 2, 0, 0, 0,          // palette: black 1, white 2
        0x0D, 0, 0, 0, 0x0D, 0, 0, 0,
    });
    ASSERT_EQ(header.size(), 0x84u);
    EXPECT_EQ(hex(jef_bytes(golden_plan())), hex(header + data));
}

// The golden design's first thumbnail: the frame, then the stitch lines.
// Scale min(40 / 140, 30 / 40) = 2/7 into pixels 4..44 x 4..34, offset
// x 4, y 4 + (30 - 40 * 2/7) / 2 = 13.29. Relative to the top-left corner
// P0 (0,0) -> (4,13), P1 (10,0) -> (6.86 -> 7, 13), P2 (10,20) -> (7,19),
// P3 (140,20) -> (44,19), P6 (0,40) and P7 (1,40) -> (4, 24.71 -> 25) and
// (4.29 -> 4, 25). Stitches: P0-P1, P1-P2, P2-P3, P6-P7.
const std::vector<std::string> golden_thumbnail = {
    "................................................",
    "....########################################....",
    "...#........................................#...",
    "..#..........................................#..",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#..####......................................#.",
    ".#.....#......................................#.",
    ".#.....#......................................#.",
    ".#.....#......................................#.",
    ".#.....#......................................#.",
    ".#.....#......................................#.",
    ".#.....######################################.#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#..#.........................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    ".#............................................#.",
    "..#..........................................#..",
    "...#........................................#...",
    "....########################################....",
    "................................................",
};

std::string thumbnail_bytes(std::vector<std::string> art) {
    std::string out(228, '\0');
    for (int y = 0; y < 38; ++y)
        for (int x = 0; x < 48; ++x)
            if (art[size_t(y)][size_t(x)] == '#') out[size_t(y * 6 + x / 8)] |= char(1 << (x % 8));
    return out;
}

TEST(MachineFileGolden, Pes) {
    // PES part. CEmbOne: w 140, h 40 -> page box left 1000 - 70 = 930 (A2 03),
    // top 1000 - 20 = 980 (D4 03), right 1070 (2E 04), bottom 1020 (FC 03);
    // transform identity, translation (930, 1020): 930.0f = 0x44688000,
    // 1020.0f = 0x447F0000. CSewSeg points relative to (min_x, max_y) =
    // (-70, 20): P0 (0,-40), P1 (10,-40), P2 (10,-20), P3 (140,-20),
    // P6 (0,0), P7 (1,0); the origin (0,0) is (70,-20).
    const std::string pes = bytes({
        '#', 'P', 'E', 'S', '0', '0', '0', '1',
        0xBC, 0, 0, 0,           // the PEC block at 188
        1, 0, 1, 0, 1, 0,        // hoop 130 x 180, design area, 1 object
        0xFF, 0xFF, 0, 0,
        7, 0, 'C', 'E', 'm', 'b', 'O', 'n', 'e',
        0xA2, 0x03, 0xD4, 0x03, 0x2E, 0x04, 0xFC, 0x03,
        0xA2, 0x03, 0xD4, 0x03, 0x2E, 0x04, 0xFC, 0x03,
        0, 0, 0x80, 0x3F, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x3F,
        0, 0x80, 0x68, 0x44, 0, 0, 0x7F, 0x44,
        1, 0, 0, 0, 0, 0, 140, 0, 40, 0,
        0, 0, 0, 0, 0, 0, 0, 0,
        4, 0,                    // 4 segments
        0xFF, 0xFF, 0, 0,
        7, 0, 'C', 'S', 'e', 'w', 'S', 'e', 'g',
        1, 0, 20, 0, 2, 0, 70, 0, 0xEC, 0xFF, 0, 0, 0xD8, 0xFF,  // jump, black (PEC 20): origin -> P0
        0x03, 0x80,
        0, 0, 20, 0, 4, 0, 0, 0, 0xD8, 0xFF, 10, 0, 0xD8, 0xFF, 10, 0, 0xEC, 0xFF, 140, 0, 0xEC, 0xFF,
        0x03, 0x80,
        1, 0, 29, 0, 2, 0, 140, 0, 0xEC, 0xFF, 0, 0, 0, 0,  // jump, white (PEC 29): P3 -> P6
        0x03, 0x80,
        0, 0, 29, 0, 2, 0, 0, 0, 0, 0, 1, 0, 0, 0,
        2, 0, 0, 0, 20, 0, 2, 0, 29, 0,  // colours start at segments 0 and 2
        0, 0, 0, 0,
    });
    ASSERT_EQ(pes.size(), 188u);

    std::string pec = "LA:GoldenTe        \r" + std::string(12, ' ') + bytes({0xFF, 0x00, 6, 38}) +
                      std::string(12, ' ') + bytes({1, 20, 29});
    pec.resize(512, ' ');
    pec += bytes({
        0x00, 0x00, 46, 0, 0,      // stitch block of 46 bytes
        0x31, 0xFF, 0xF0,
        140, 0, 40, 0,             // width, height
        0xE0, 0x01, 0xB0, 0x01,
        0x90, 0x46, 0x90, 0x14,    // leading jump (70, 20): from the top-left corner to the origin
        0x9F, 0xBA, 0x9F, 0xEC,    // jump (-70, -20): 12 bits, -70 = FBA, -20 = FEC, | 0x9000
        0x0A, 0x00,                // stitch (10, 0), short form
        0x00, 0x14,                // stitch (0, 20)
        0x80, 0x82, 0x80, 0x00,    // stitch (130, 0): long form
        0xA0, 0x00, 0xA0, 0x00,    // trim: a trim-flagged jump of (0, 0)
        0xFE, 0xB0, 0x02,          // colour change, first code 2
        0x9F, 0x74, 0x90, 0x14,    // jump (-140, 20): -140 = F74
        0x01, 0x00,                // stitch (1, 0)
        0xFF,
    });
    // Thumbnails: the whole design, black's stitches (all but P6-P7),
    // white's (P6-P7 only).
    std::vector<std::string> black = golden_thumbnail, white = golden_thumbnail;
    black[25][4] = '.';
    for (int x = 4; x <= 7; ++x) white[13][size_t(x)] = '.';
    for (int y = 13; y <= 19; ++y) white[size_t(y)][7] = '.';
    for (int x = 7; x <= 44; ++x) white[19][size_t(x)] = '.';
    pec += thumbnail_bytes(golden_thumbnail) + thumbnail_bytes(black) + thumbnail_bytes(white);

    const std::string got = pes_bytes(golden_plan(), golden_label);
    ASSERT_EQ(got.size(), pes.size() + pec.size());
    EXPECT_EQ(hex(got.substr(0, pes.size())), hex(pes));
    EXPECT_EQ(hex(got.substr(pes.size(), 512)), hex(pec.substr(0, 512)));
    EXPECT_EQ(hex(got.substr(pes.size() + 512, 46)), hex(pec.substr(512, 46)));
    for (size_t i = 0; i < 3; ++i) {
        const size_t off = pes.size() + 512 + 46 + 228 * i;
        EXPECT_EQ(hex(got.substr(off, 228)), hex(pec.substr(off - pes.size(), 228))) << "thumbnail " << i;
    }
}

TEST(MachineFileGolden, Csv) {
    const std::string expected =
        "index,command,role,x_mm,y_mm\n"
        "0,jump,jump,10,10\n"
        "1,stitch,satin,11,10\n"
        "2,stitch,satin,11,12.04\n"
        "3,stitch,satin,24,12\n"
        "4,trim,jump,0,0\n"
        "5,color_change,jump,0,0\n"
        "6,jump,jump,10,14\n"
        "7,stitch,satin,10.06,14\n";
    EXPECT_EQ(stitch_csv(golden_plan()), expected);
}

// ---------------------------------------------------------------------------
// The expectation: what each format must hold for a plan, computed from the
// rules alone.

enum class Format { dst, exp, jef, pec };

struct Expected {
    std::vector<Record> records;
    int min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // of the stitch and jump positions
    int end_x = 0, end_y = 0;
    size_t blocks = 1;
    std::vector<std::array<int, 4>> lines;  // sewn lines (from, to), y down, unsplit
    std::vector<size_t> line_block;
    std::vector<std::array<int, 4>> jump_runs;  // consecutive jumps as (from, to)
};

Expected expect(const StitchPlan& plan, Format f) {
    const int limit = f == Format::dst ? 121 : f == Format::pec ? 2047 : 127;
    const bool up = f != Format::pec;
    Expected e;
    double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
    for (const Stitch& s : plan.stitches)
        if (s.command == StitchCommand::stitch || s.command == StitchCommand::jump) {
            lx = std::min(lx, s.at.x), hx = std::max(hx, s.at.x);
            ly = std::min(ly, s.at.y), hy = std::max(hy, s.at.y);
        }
    const double cx = lx <= hx ? (lx + hx) / 2 : 0, cy = ly <= hy ? (ly + hy) / 2 : 0;
    std::vector<std::array<int, 2>> pos(plan.stitches.size());
    bool first = true;
    for (size_t i = 0; i < plan.stitches.size(); ++i) {
        const Stitch& s = plan.stitches[i];
        if (s.command != StitchCommand::stitch && s.command != StitchCommand::jump) continue;
        const int x = int(std::llround((s.at.x - cx) * 10));
        const int y = int(std::llround((s.at.y - cy) * 10)) * (up ? -1 : 1);
        pos[i] = {x, y};
        if (first) e.min_x = e.max_x = x, e.min_y = e.max_y = y;
        first = false;
        e.min_x = std::min(e.min_x, x), e.max_x = std::max(e.max_x, x);
        e.min_y = std::min(e.min_y, y), e.max_y = std::max(e.max_y, y);
    }
    int px = 0, py = 0;
    auto move = [&](Rec kind, int tx, int ty) {
        const double dx = tx - px, dy = ty - py;
        const int n = std::max(1, int(std::ceil(std::max(std::fabs(dx), std::fabs(dy)) / limit)));
        for (int k = 1; k <= n; ++k)
            e.records.push_back({kind, px + int(std::llround(dx * k / n)), py + int(std::llround(dy * k / n))});
        px = tx, py = ty;
    };
    if (f == Format::pec) {
        px = e.min_x, py = e.min_y;
        move(Rec::jump, 0, 0);
    }
    bool in_jump_run = false;
    for (size_t i = 0; i < plan.stitches.size(); ++i) {
        switch (plan.stitches[i].command) {
            case StitchCommand::stitch:
                if (pos[i][0] != px || pos[i][1] != py) {
                    e.lines.push_back({px, py, pos[i][0], pos[i][1]});
                    e.line_block.push_back(e.blocks - 1);
                }
                in_jump_run = false;
                move(Rec::stitch, pos[i][0], pos[i][1]);
                break;
            case StitchCommand::jump:
                if (in_jump_run) e.jump_runs.back()[2] = pos[i][0], e.jump_runs.back()[3] = pos[i][1];
                else e.jump_runs.push_back({px, py, pos[i][0], pos[i][1]});
                in_jump_run = true;
                move(Rec::jump, pos[i][0], pos[i][1]);
                break;
            case StitchCommand::trim:
                if (f == Format::dst) {
                    e.records.push_back({Rec::jump, px + 2, py + 2});
                    e.records.push_back({Rec::jump, px - 2, py - 2});
                    e.records.push_back({Rec::jump, px, py});
                } else if (f == Format::jef) {
                    for (int k = 0; k < 3; ++k) e.records.push_back({Rec::jump, px, py});
                } else {
                    e.records.push_back({Rec::trim, px, py});
                }
                break;
            case StitchCommand::color_change:
                e.records.push_back({Rec::color_change, px, py});
                ++e.blocks;
                in_jump_run = false;
                break;
        }
    }
    if (f != Format::exp) e.records.push_back({Rec::end, px, py});
    e.end_x = px, e.end_y = py;
    return e;
}

// Shifts records by (dx, dy) (PEC counts from the top-left corner).
std::vector<Record> shifted(std::vector<Record> r, int dx, int dy) {
    for (Record& x : r) x.x += dx, x.y += dy;
    return r;
}

void expect_same_records(const std::vector<Record>& got, const std::vector<Record>& want, const char* what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(got[i], want[i]) << what << " record " << i << ": " << test::to_string(got[i]) << " != "
                                   << test::to_string(want[i]);
}

// Random plans: a few thousand commands, mostly short stitches, with long
// stitches, long jumps, zero-length stitches, trims and colour changes.
StitchPlan random_plan(uint32_t seed, size_t n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> anywhere(-80, 280), step(-4, 4), unit(0, 1);
    std::uniform_int_distribution<int> kind(0, 99), byte(0, 255), role(0, 6);
    StitchPlan p;
    Vec2 pen{anywhere(rng), anywhere(rng)};
    p.stitches.push_back({pen, StitchCommand::jump, StitchRole::jump});
    int changes = 0;
    for (size_t i = 1; i < n; ++i) {
        const int k = kind(rng);
        Stitch s{pen, StitchCommand::stitch, StitchRole(role(rng))};
        if (k < 70) {
            pen = {std::clamp(pen.x + step(rng), -80.0, 280.0), std::clamp(pen.y + step(rng), -80.0, 280.0)};
        } else if (k < 78) {
            pen = {anywhere(rng), anywhere(rng)};  // a long stitch
        } else if (k < 88) {
            pen = {anywhere(rng), anywhere(rng)};
            s.command = StitchCommand::jump;
        } else if (k < 93) {
            s.command = StitchCommand::trim;
        } else if (k < 96 && changes < 60) {
            s.command = StitchCommand::color_change;
            ++changes;
        }  // else a stitch where the needle is
        s.at = pen;
        if (s.command == StitchCommand::trim || s.command == StitchCommand::color_change)
            s.at = unit(rng) < 0.5 ? pen : Vec2{1e9, -1e9};  // ignored by the writers
        p.stitches.push_back(s);
    }
    // Sometimes fewer threads than colour blocks: the rest are black.
    const int threads = seed % 3 == 0 ? changes / 2 : changes + 1;
    for (int i = 0; i < threads; ++i) {
        const uint8_t r = uint8_t(byte(rng)), g = uint8_t(byte(rng)), b = uint8_t(byte(rng));
        p.threads.push_back({r, g, b, ""});
    }
    return p;
}

// Janome hoops: code, then the half width and half height in 0.1 mm.
struct JefHoop {
    uint32_t code;
    int half_w, half_h;
};
const JefHoop hoops_by_area[] = {{1, 250, 250}, {0, 550, 550}, {3, 630, 550}, {2, 700, 1000}, {4, 1000, 1000}};
const JefHoop edge_block_hoops[] = {{0, 550, 550}, {1, 250, 250}, {2, 700, 1000}, {3, 630, 550}};

bool hoop_fits(const JefHoop& h, const std::array<int32_t, 4>& ext) {
    return ext[0] <= h.half_w && ext[2] <= h.half_w && ext[1] <= h.half_h && ext[3] <= h.half_h;
}

void check_dst(const StitchPlan& plan, const std::string& label) {
    const Expected e = expect(plan, Format::dst);
    const test::DstFile f = test::decode_dst(dst_bytes(plan, label));
    expect_same_records(f.records, e.records, "DST");
    EXPECT_EQ(f.st, long(f.records.size()) - 1);
    EXPECT_EQ(f.co, long(e.blocks - 1));
    EXPECT_EQ(f.plus_x, e.max_x);
    EXPECT_EQ(f.minus_x, -e.min_x);
    EXPECT_EQ(f.plus_y, e.max_y);  // y is up: +Y is the upward extent
    EXPECT_EQ(f.minus_y, -e.min_y);
    EXPECT_EQ(f.ax, f.records.back().x);
    EXPECT_EQ(f.ay, f.records.back().y);
    EXPECT_EQ(f.mx, "+    0");
    EXPECT_EQ(f.my, "+    0");
    EXPECT_EQ(f.pd, "******");
    EXPECT_EQ(std::count_if(f.records.begin(), f.records.end(), [](const Record& r) { return r.kind == Rec::end; }), 1);
}

void check_jef(const StitchPlan& plan) {
    const Expected e = expect(plan, Format::jef);
    const test::JefFile f = test::decode_jef(jef_bytes(plan));
    expect_same_records(f.records, e.records, "JEF");
    EXPECT_EQ(f.colours, e.blocks);
    EXPECT_EQ(f.stitch_offset, 0x74 + 8 * f.colours);
    EXPECT_EQ(f.flags, 0x14u);
    EXPECT_EQ(f.date, "20000101000000");
    EXPECT_EQ(size_t(f.points) * 2, f.data_bytes);
    const std::array<int32_t, 4> ext = {-e.min_x, e.max_y, e.max_x, -e.min_y};
    EXPECT_EQ(f.extents, ext);
    uint32_t hoop = 4;
    for (const JefHoop& h : hoops_by_area)
        if (hoop_fits(h, ext)) {
            hoop = h.code;
            break;
        }
    EXPECT_EQ(f.hoop, hoop);
    for (size_t i = 0; i < 4; ++i) {
        const JefHoop& h = edge_block_hoops[i];
        std::array<int32_t, 4> want = {-1, -1, -1, -1};
        if (hoop_fits(h, ext)) want = {h.half_w - ext[0], h.half_h - ext[1], h.half_w - ext[2], h.half_h - ext[3]};
        EXPECT_EQ(f.edges[i], want) << "hoop block " << i;
    }
    ASSERT_EQ(f.palette.size(), e.blocks);
    for (size_t i = 0; i < f.palette.size(); ++i) {
        EXPECT_GE(f.palette[i], 1u);
        EXPECT_LE(f.palette[i], 78u);
        if (i > 0) { EXPECT_NE(f.palette[i], f.palette[i - 1]) << "colour blocks " << i - 1 << " and " << i; }
        EXPECT_EQ(f.block_kinds[i], 0x0Du);
    }
}

void check_pes(const StitchPlan& plan, const std::string& label) {
    const Expected e = expect(plan, Format::pec);
    const test::PesFile f = test::decode_pes(pes_bytes(plan, label));
    const test::PecBlock& pec = f.pec;
    // Records count from the top-left corner, where the leading jump starts.
    expect_same_records(pec.records, shifted(e.records, -e.min_x, -e.min_y), "PEC");
    const int w = e.max_x - e.min_x, h = e.max_y - e.min_y;
    EXPECT_EQ(pec.width, w);
    EXPECT_EQ(pec.height, h);
    EXPECT_EQ(pec.stride, 6);
    EXPECT_EQ(pec.icon_height, 38);
    ASSERT_EQ(pec.palette.size(), e.blocks);
    for (int c : pec.palette) {
        EXPECT_GE(c, 1);
        EXPECT_LE(c, 64);
    }

    // The PES object: on the page around the hoop's centre (1000, 1000).
    EXPECT_EQ(f.hoop, 1);
    EXPECT_EQ(f.objects, f.segments.empty() ? 0 : 1);
    if (!f.segments.empty()) {
        EXPECT_EQ(f.extents[2] - f.extents[0], w);
        EXPECT_EQ(f.extents[3] - f.extents[1], h);
        EXPECT_LE(std::abs(f.extents[0] + f.extents[2] - 2000), 1);
        EXPECT_LE(std::abs(f.extents[1] + f.extents[3] - 2000), 1);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(f.extents[size_t(i)], f.extents[size_t(i) + 4]);
        const std::array<float, 6> transform = {1, 0, 0, 1, float(f.extents[0]), float(f.extents[3])};
        EXPECT_EQ(f.transform, transform);
        EXPECT_EQ(f.object_x, 0);
        EXPECT_EQ(f.object_y, 0);
        EXPECT_EQ(f.object_width, w);
        EXPECT_EQ(f.object_height, h);
    }
    EXPECT_EQ(size_t(f.sections), f.segments.size());

    // Segments, back to the centred frame: the stitch lines and jump runs,
    // each segment in its block's colour.
    std::vector<std::array<int, 4>> lines, jumps;
    std::vector<int> line_colour;
    for (const test::PesSegment& s : f.segments) {
        ASSERT_LE(s.points.size(), 1000u);
        if (s.type == 1) {
            ASSERT_EQ(s.points.size(), 2u);
            jumps.push_back({s.points[0][0] + e.min_x, s.points[0][1] + e.max_y, s.points[1][0] + e.min_x,
                             s.points[1][1] + e.max_y});
            continue;
        }
        ASSERT_EQ(s.type, 0);
        for (size_t k = 1; k < s.points.size(); ++k) {
            const std::array<int, 4> l = {s.points[k - 1][0] + e.min_x, s.points[k - 1][1] + e.max_y,
                                          s.points[k][0] + e.min_x, s.points[k][1] + e.max_y};
            if (l[0] == l[2] && l[1] == l[3]) continue;
            lines.push_back(l);
            line_colour.push_back(s.colour);
        }
    }
    EXPECT_EQ(lines, e.lines);
    EXPECT_EQ(jumps, e.jump_runs);
    for (size_t i = 0; i < lines.size() && i < e.line_block.size(); ++i)
        ASSERT_EQ(line_colour[i], pec.palette[e.line_block[i]]) << "line " << i;
    for (size_t i = 0; i < f.segments.size(); ++i) {
        const bool starts = i == 0 || f.segments[i].colour != f.segments[i - 1].colour;
        const auto it = std::find_if(f.colour_starts.begin(), f.colour_starts.end(),
                                     [&](const std::array<int, 2>& c) { return c[0] == int(i); });
        EXPECT_EQ(it != f.colour_starts.end(), starts) << "segment " << i;
        if (it != f.colour_starts.end()) { EXPECT_EQ((*it)[1], f.segments[i].colour); }
    }

    // Thumbnails: one for the design and one per colour block, rows 0 and 37
    // and columns 0 and 47 clear, the blocks' pictures adding up to the
    // whole, a block's picture showing stitches exactly when it has some.
    ASSERT_EQ(pec.thumbnails.size(), e.blocks + 1);
    std::vector<bool> block_has_stitches(e.blocks, false);
    size_t block = 0;
    for (const Stitch& s : plan.stitches) {
        if (s.command == StitchCommand::color_change) ++block;
        if (s.command == StitchCommand::stitch) block_has_stitches[block] = true;
    }
    const test::Thumbnail& whole = pec.thumbnails[0];
    for (size_t i = 0; i < pec.thumbnails.size(); ++i) {
        const test::Thumbnail& t = pec.thumbnails[i];
        bool inside = false;
        for (int y = 0; y < 38; ++y)
            for (int x = 0; x < 48; ++x) {
                if (y == 0 || y == 37 || x == 0 || x == 47) { EXPECT_FALSE(test::pixel(t, x, y)); }
                if (x >= 4 && x <= 44 && y >= 4 && y <= 34 && test::pixel(t, x, y)) inside = true;
                if (i > 0 && test::pixel(t, x, y)) { EXPECT_TRUE(test::pixel(whole, x, y)) << "block " << i - 1; }
            }
        if (i > 0) { EXPECT_EQ(inside, bool(block_has_stitches[i - 1])) << "block " << i - 1; }
    }
    for (int y = 0; y < 38; ++y)
        for (int x = 0; x < 48; ++x) {
            bool any = false;
            for (size_t i = 1; i < pec.thumbnails.size(); ++i) any = any || test::pixel(pec.thumbnails[i], x, y);
            if (pec.thumbnails.size() > 1) { EXPECT_EQ(test::pixel(whole, x, y), any) << x << "," << y; }
        }
}

TEST(MachineFileRoundTrip, RandomPlans) {
    for (uint32_t seed = 1; seed <= 12; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const StitchPlan plan = random_plan(seed, 1500 + 300 * seed);
        check_dst(plan, "random");
        expect_same_records(test::decode_exp(exp_bytes(plan)), expect(plan, Format::exp).records, "EXP");
        check_jef(plan);
        check_pes(plan, "random");
        if (HasFatalFailure()) return;
    }
}

TEST(MachineFileRoundTrip, GoldenPlanDecodes) {
    // The decoders and the expectation agree with the hand-computed bytes too.
    const StitchPlan plan = golden_plan();
    check_dst(plan, golden_label);
    expect_same_records(test::decode_exp(exp_bytes(plan)), expect(plan, Format::exp).records, "EXP");
    check_jef(plan);
    check_pes(plan, golden_label);
}

TEST(MachineFileRoundTrip, SmallDesignsPickTheirHoop) {
    // Square designs of these half sizes (0.1 mm) need these JEF hoops.
    const std::pair<double, uint32_t> cases[] = {{250, 1}, {251, 0}, {550, 0}, {600, 3}, {640, 2},
                                                 {1000, 4}, {1001, 4}};
    for (const auto& [half, hoop] : cases) {
        StitchPlan p;
        // Twice as wide as high: at half 600 (600 x 300) it fits 126 x 110, not 110 x 110.
        p.stitches = {jump(0, 0), at(2 * half / 10, 0), at(2 * half / 10, half / 10)};
        check_jef(p);
        const test::JefFile f = test::decode_jef(jef_bytes(p));
        EXPECT_EQ(f.hoop, hoop) << "half size " << half;
    }
    StitchPlan p;
    p.stitches = {jump(0, 0), at(250, 250)};  // fits no hoop
    const test::JefFile f = test::decode_jef(jef_bytes(p));
    EXPECT_EQ(f.hoop, 4u);
    for (const auto& block : f.edges) EXPECT_EQ(block, (std::array<int32_t, 4>{-1, -1, -1, -1}));
}

TEST(MachineFileRoundTrip, LongRunsContinueInTheNextSegment) {
    StitchPlan p;
    p.stitches.push_back(jump(0, 0));
    for (int i = 1; i <= 2500; ++i) p.stitches.push_back(at(i * 0.05, (i % 2) * 1.0));
    check_pes(p, "long");
    const test::PesFile f = test::decode_pes(pes_bytes(p, "long"));
    ASSERT_EQ(f.segments.size(), 4u);  // the jump, then 2501 points as 1000 + 1000 + 503
    EXPECT_EQ(f.segments[1].points.size(), 1000u);
    EXPECT_EQ(f.segments[2].points.front(), f.segments[1].points.back());
}

// ---------------------------------------------------------------------------

TEST(MachineFileDeterminism, SameBytesTwice) {
    for (uint32_t seed : {3u, 7u}) {
        const StitchPlan a = random_plan(seed, 3000), b = random_plan(seed, 3000);
        EXPECT_EQ(dst_bytes(a, "x"), dst_bytes(b, "x"));
        EXPECT_EQ(exp_bytes(a), exp_bytes(b));
        EXPECT_EQ(jef_bytes(a), jef_bytes(b));
        EXPECT_EQ(pes_bytes(a, "x"), pes_bytes(b, "x"));
        EXPECT_EQ(stitch_csv(a), stitch_csv(b));
        // And a plan that differs in one stitch gives different bytes.
        StitchPlan c = a;
        c.stitches[1].at.x += 1;
        c.stitches[1].command = StitchCommand::stitch;
        EXPECT_NE(dst_bytes(a, "x"), dst_bytes(c, "x"));
        EXPECT_NE(pes_bytes(a, "x"), pes_bytes(c, "x"));
    }
}

// A locale whose decimal separator is a comma, for C++ streams.
struct CommaDecimal : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
    char do_thousands_sep() const override { return '.'; }
    std::string do_grouping() const override { return "\3"; }
};

TEST(MachineFileCsv, ParsesBack) {
    const StitchPlan plan = random_plan(5, 2000);
    const std::locale old = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
    const std::string csv = stitch_csv(plan);
    std::locale::global(old);

    std::istringstream in(csv);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "index,command,role,x_mm,y_mm");
    const char* commands[] = {"stitch", "jump", "trim", "color_change"};
    const char* roles[] = {"satin", "underlay", "fill", "running", "travel", "lock", "jump"};
    size_t i = 0;
    while (std::getline(in, line)) {
        ASSERT_LT(i, plan.stitches.size());
        std::vector<std::string> cells;
        std::stringstream cs(line);
        for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
        ASSERT_EQ(cells.size(), 5u) << line;
        const Stitch& s = plan.stitches[i];
        EXPECT_EQ(cells[0], std::to_string(i));
        EXPECT_EQ(cells[1], commands[int(s.command)]);
        EXPECT_EQ(cells[2], roles[int(s.role)]);
        for (int k = 0; k < 2; ++k) {
            const std::string& c = cells[3 + size_t(k)];
            double v = 0;
            const auto r = std::from_chars(c.data(), c.data() + c.size(), v);
            ASSERT_TRUE(r.ec == std::errc() && r.ptr == c.data() + c.size()) << c;
            EXPECT_EQ(v, k == 0 ? s.at.x : s.at.y) << line;
            EXPECT_EQ(c.find('e'), std::string::npos) << c;  // plain decimals
        }
        ++i;
    }
    EXPECT_EQ(i, plan.stitches.size());
}

TEST(MachineFileEmpty, MinimalFiles) {
    const StitchPlan empty;
    const test::DstFile d = test::decode_dst(dst_bytes(empty, ""));
    EXPECT_EQ(d.label, std::string(16, ' '));
    EXPECT_EQ(d.st, 0);
    EXPECT_EQ(d.co, 0);
    EXPECT_EQ(d.plus_x + d.minus_x + d.plus_y + d.minus_y + d.ax + d.ay, 0);
    ASSERT_EQ(d.records.size(), 1u);
    EXPECT_EQ(d.records[0].kind, Rec::end);
    EXPECT_EQ(dst_bytes(empty, "").size(), 515u);

    EXPECT_EQ(exp_bytes(empty), "");

    const test::JefFile j = test::decode_jef(jef_bytes(empty));
    EXPECT_EQ(j.colours, 1u);
    EXPECT_EQ(j.points, 1u);  // the end, 80 10
    EXPECT_EQ(j.hoop, 1u);
    EXPECT_EQ(j.palette, std::vector<uint32_t>{1});  // black
    ASSERT_EQ(j.records.size(), 1u);

    const test::PesFile p = test::decode_pes(pes_bytes(empty, ""));
    EXPECT_EQ(p.objects, 0);
    EXPECT_EQ(p.pec_offset, 22u);
    EXPECT_EQ(p.pec.palette, std::vector<int>{20});  // black
    EXPECT_EQ(p.pec.width, 0);
    ASSERT_EQ(p.pec.records.size(), 2u);  // the leading jump (0, 0), the end
    EXPECT_EQ(p.pec.records[0], (Record{Rec::jump, 0, 0}));
    EXPECT_EQ(p.pec.thumbnails.size(), 2u);

    EXPECT_EQ(stitch_csv(empty), "index,command,role,x_mm,y_mm\n");

    // Commands without any position: no movement, still valid files.
    StitchPlan only_commands;
    only_commands.stitches = {trim(), color_change()};
    check_dst(only_commands, "c");
    check_jef(only_commands);
    check_pes(only_commands, "c");
    expect_same_records(test::decode_exp(exp_bytes(only_commands)), expect(only_commands, Format::exp).records,
                        "EXP");
}

TEST(MachineFileLimits, ColourChangesAndBadPositions) {
    StitchPlan p;
    p.stitches.push_back(at(0, 0));
    for (int i = 0; i < 255; ++i) {
        p.stitches.push_back(color_change());
        p.stitches.push_back(at(i * 0.1, 1));
    }
    check_pes(p, "many");  // 255 are allowed
    check_dst(p, "many");
    p.stitches.push_back(color_change());
    EXPECT_THROW(dst_bytes(p, "x"), InputError);
    EXPECT_THROW(exp_bytes(p), InputError);
    EXPECT_THROW(jef_bytes(p), InputError);
    EXPECT_THROW(pes_bytes(p, "x"), InputError);
    EXPECT_NO_THROW(stitch_csv(p));

    StitchPlan nan;
    nan.stitches = {at(0, 0), at(std::nan(""), 1)};
    EXPECT_THROW(dst_bytes(nan, "x"), InputError);
    StitchPlan huge;
    huge.stitches = {at(0, 0), at(3300, 0)};  // 1650 mm from the centre
    EXPECT_THROW(pes_bytes(huge, "x"), InputError);
    huge.stitches[1].at.x = 3100;
    EXPECT_NO_THROW(pes_bytes(huge, "x"));
    check_dst(huge, "huge");
    check_pes(huge, "huge");  // the leading jump of 15500 takes 8 long jumps
}

TEST(MachineFilePalette, NearestColours) {
    StitchPlan p;
    p.stitches = {at(0, 0), color_change(), at(1, 0), color_change(), at(2, 0), color_change(), at(3, 0),
                  color_change(), at(4, 0)};
    p.threads = {{0, 0, 0, ""}, {0, 0, 0, ""}, {255, 0, 0, ""}, {237, 23, 31, ""}, {255, 255, 255, ""}};
    // JEF: black 1; black again takes the next nearest, 58 dark sepia; red 10
    // exactly; PEC red (237, 23, 31) is JEF vermilion 74; white 2.
    EXPECT_EQ(test::decode_jef(jef_bytes(p)).palette, (std::vector<uint32_t>{1, 58, 10, 74, 2}));
    // PEC: black 20, black 20, pure red nearest vermilion 28, PEC red 5, white nearest 29.
    EXPECT_EQ(test::decode_pes(pes_bytes(p, "")).pec.palette, (std::vector<int>{20, 20, 28, 5, 29}));

    p.threads.resize(2);  // the last three blocks get black
    EXPECT_EQ(test::decode_jef(jef_bytes(p)).palette, (std::vector<uint32_t>{1, 58, 1, 58, 1}));
}

TEST(MachineFileLabel, Sanitized) {
    StitchPlan p;
    p.stitches = {at(0, 0)};
    const std::string label = "My d\xc3\xa9sign #1 (v2)\r\nLA:and much more text";
    EXPECT_EQ(test::decode_dst(dst_bytes(p, label)).label, "Mydsign1v2LAandm");
    EXPECT_EQ(test::decode_pes(pes_bytes(p, label)).pec.label, "Mydsign1        ");
}

TEST(MachineFileWrite, WritesTheNamedFormats) {
    const auto dir = std::filesystem::temp_directory_path() / ("satinflow-mf-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const StitchPlan plan = golden_plan();
    write_machine_files((dir / "sub").string(), "design", plan, {"dst", "pes", "jef", "exp", "csv"});
    auto read = [](const std::filesystem::path& f) {
        std::ifstream in(f, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(read(dir / "sub" / "design.dst"), dst_bytes(plan, "design"));
    EXPECT_EQ(read(dir / "sub" / "design.pes"), pes_bytes(plan, "design"));
    EXPECT_EQ(read(dir / "sub" / "design.jef"), jef_bytes(plan));
    EXPECT_EQ(read(dir / "sub" / "design.exp"), exp_bytes(plan));
    EXPECT_EQ(read(dir / "sub" / "design.csv"), stitch_csv(plan));

    // An unknown name fails before anything is written.
    EXPECT_THROW(write_machine_files((dir / "other").string(), "d", plan, {"dst", "vp3"}), InputError);
    EXPECT_FALSE(std::filesystem::exists(dir / "other"));
    write_machine_files(dir.string(), "only", plan, {"exp"});
    EXPECT_TRUE(std::filesystem::exists(dir / "only.exp"));
    EXPECT_FALSE(std::filesystem::exists(dir / "only.dst"));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace satinflow
