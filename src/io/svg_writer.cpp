#include "io/svg_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace satinflow {

namespace {

// Appends the decimal digits of n.
void append_integer(std::string& out, int64_t n) {
    char buf[24];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, n);
    out.append(buf, end);
}

}  // namespace

void append_svg_number(std::string& out, double v) {
    if (!std::isfinite(v)) {
        out += '0';
        return;
    }
    // Where v * 1000 comes out an integer m (as for whole and half pixel
    // coordinates), v rounded to three decimals is m / 1000: below 10^15 the
    // product's rounding moved it by at most 1/8, far from the half that
    // would change the third decimal (and a true half is representable
    // there, so it never rounds onto an integer). Then m's digits are the
    // text, without the formatting of a double.
    const double thousandths = v * 1000.0;
    if (std::abs(thousandths) < 1e15 && thousandths == std::floor(thousandths)) {
        const int64_t m = int64_t(thousandths);
        const int64_t whole = m / 1000;
        int64_t fraction = m % 1000;
        if (m < 0) {
            out += '-';
            append_integer(out, -whole);
            fraction = -fraction;
        } else {
            append_integer(out, whole);
        }
        if (fraction == 0) return;
        char digits[4] = {'.', char('0' + fraction / 100), char('0' + fraction / 10 % 10), char('0' + fraction % 10)};
        size_t n = 4;
        while (digits[n - 1] == '0') --n;
        out.append(digits, n);
        return;
    }
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    if (ec != std::errc()) {  // cannot happen below 1e60
        out += '0';
        return;
    }
    // Trim trailing zeros of the fraction, then a bare point.
    if (std::find(buf, end, '.') != end) {
        while (end[-1] == '0') --end;
        if (end[-1] == '.') --end;
    }
    if (end - buf == 2 && buf[0] == '-' && buf[1] == '0') {
        out += '0';
        return;
    }
    out.append(buf, end);
}

std::string svg_number(double v) {
    std::string s;
    append_svg_number(s, v);
    return s;
}

SvgWriter& SvgWriter::operator<<(int v) {
    append_integer(out_, v);
    return *this;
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
