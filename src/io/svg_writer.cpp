#include "io/svg_writer.hpp"

#include <charconv>
#include <cmath>

namespace satinflow {

std::string svg_number(double v) {
    if (!std::isfinite(v)) return "0";
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    if (ec != std::errc()) return "0";  // cannot happen below 1e60
    std::string s(buf, end);
    // Trim trailing zeros of the fraction, then a bare point.
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

}  // namespace satinflow
