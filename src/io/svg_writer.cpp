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

// Text for XML character data and attributes: markup characters escaped,
// control characters and invalid UTF-8 replaced by '?'.
std::string xml_text(std::string_view s) {
    std::string out;
    size_t k = 0;
    while (k < s.size()) {
        const auto c = static_cast<unsigned char>(s[k]);
        if (c < 0x80) {
            switch (c) {
                case '&': out += "&amp;"; break;
                case '<': out += "&lt;"; break;
                case '>': out += "&gt;"; break;
                case '"': out += "&quot;"; break;
                default: out += (c < 0x20 && c != '\t') || c == 0x7f ? '?' : char(c);
            }
            ++k;
            continue;
        }
        // Length of a well-formed UTF-8 sequence starting here (RFC 3629:
        // no overlong forms, no surrogates, nothing above U+10FFFF), else 0.
        size_t len = 0;
        unsigned char lo = 0x80, hi = 0xbf;
        if (c >= 0xc2 && c <= 0xdf) len = 2;
        else if (c >= 0xe0 && c <= 0xef) {
            len = 3;
            if (c == 0xe0) lo = 0xa0;
            if (c == 0xed) hi = 0x9f;
        } else if (c >= 0xf0 && c <= 0xf4) {
            len = 4;
            if (c == 0xf0) lo = 0x90;
            if (c == 0xf4) hi = 0x8f;
        }
        bool ok = len > 0 && k + len <= s.size();
        for (size_t i = 1; ok && i < len; ++i) {
            const auto b = static_cast<unsigned char>(s[k + i]);
            ok = i == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xbf);
        }
        if (ok) {
            out.append(s.substr(k, len));
            k += len;
        } else {
            out += '?';
            ++k;
        }
    }
    return out;
}

}  // namespace satinflow
