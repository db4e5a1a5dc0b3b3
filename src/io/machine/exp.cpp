// Melco EXP: no header, no end record; 2-byte stitches (dx, dy up, signed)
// and 4-byte commands escaped by 0x80.
#include <string>

#include "io/machine/encoding.hpp"
#include "io/machine/machine_files.hpp"

namespace satinflow {

namespace {

// +-127, so a stitch byte is never 0x80 (-128), the escape.
constexpr int32_t exp_limit = 127;

}  // namespace

std::string exp_bytes(const StitchPlan& plan) {
    const machine::EncodedPlan enc = machine::encode_plan(plan, machine::YAxis::up);
    std::string out;
    machine::Point pen;
    for (const machine::Step& s : machine::split_moves(enc.steps, exp_limit)) {
        const char dx = char(s.at.x - pen.x), dy = char(s.at.y - pen.y);
        switch (s.op) {
            case machine::Op::stitch: out += {dx, dy}; break;
            case machine::Op::jump: out += {'\x80', '\x04', dx, dy}; break;
            case machine::Op::trim: out += std::string("\x80\x80\x07\x00", 4); break;
            case machine::Op::color_change: out += std::string("\x80\x01\x00\x00", 4); break;
        }
        pen = s.at;
    }
    return out;
}

}  // namespace satinflow
