// The stitch plan as CSV. Numbers go through std::to_chars, which ignores the
// locale and gives the shortest text that reads back to the same double.
#include <charconv>
#include <string>

#include "io/machine/machine_files.hpp"

namespace satinflow {

namespace {

const char* command_name(StitchCommand c) {
    switch (c) {
        case StitchCommand::stitch: return "stitch";
        case StitchCommand::jump: return "jump";
        case StitchCommand::trim: return "trim";
        case StitchCommand::color_change: return "color_change";
    }
    return "?";
}

const char* role_name(StitchRole r) {
    switch (r) {
        case StitchRole::satin: return "satin";
        case StitchRole::underlay: return "underlay";
        case StitchRole::fill: return "fill";
        case StitchRole::running: return "running";
        case StitchRole::travel: return "travel";
        case StitchRole::lock: return "lock";
        case StitchRole::jump: return "jump";
    }
    return "?";
}

void put_number(std::string& out, double v) {
    if (v == 0) v = 0;  // no "-0"
    char buf[400];     // room for any double in fixed notation
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    out.append(buf, r.ptr);
}

}  // namespace

std::string stitch_csv(const StitchPlan& plan) {
    std::string out = "index,command,role,x_mm,y_mm\n";
    for (size_t i = 0; i < plan.stitches.size(); ++i) {
        const Stitch& s = plan.stitches[i];
        out += std::to_string(i);
        out += ',';
        out += command_name(s.command);
        out += ',';
        out += role_name(s.role);
        out += ',';
        put_number(out, s.at.x);
        out += ',';
        put_number(out, s.at.y);
        out += '\n';
    }
    return out;
}

}  // namespace satinflow
