// Building SVG text: numbers with at most 3 decimals independent of the
// locale (svg_number), points and cubic Bezier path data.
#pragma once

#include <string>
#include <string_view>

#include "satinflow/geometry.hpp"

namespace satinflow {

// A number with at most 3 decimals, trailing zeros trimmed, independent of
// the locale ("-0" is printed as "0").
std::string svg_number(double v);
// The same text, appended to out.
void append_svg_number(std::string& out, double v);

// Text for XML character data and attributes: markup characters escaped,
// control characters and invalid UTF-8 replaced by '?'.
std::string xml_text(std::string_view s);

// Appends numbers and text to a document.
class SvgWriter {
public:
    SvgWriter& operator<<(std::string_view s) { out_.append(s); return *this; }
    SvgWriter& operator<<(double v) { append_svg_number(out_, v); return *this; }
    SvgWriter& operator<<(int v);
    // "x y" of a point.
    SvgWriter& point(Vec2 p) { return *this << p.x << " " << p.y; }
    // "M p0 C p1 p2 p3" of a cubic.
    SvgWriter& cubic(const Bezier& b) {
        *this << "M";
        point(b.p[0]) << " C";
        for (int k = 1; k < 4; ++k) {
            if (k > 1) *this << " ";
            point(b.p[k]);
        }
        return *this;
    }
    std::string take() { return std::move(out_); }
    // The length so far, and going back to an earlier one.
    size_t size() const { return out_.size(); }
    void truncate(size_t n) { out_.resize(n); }

private:
    std::string out_;
};

}  // namespace satinflow
