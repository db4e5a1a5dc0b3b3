#include "io/json_writer.hpp"

#include <charconv>
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace satinflow {

char* decimal4(char* buf, double v) {
    // v is k / 10^4 for an integer k under 10^15 (0 excluded: dump() writes
    // its sign), so the decimal D = k / 10^4 is what v was rounded from: v is
    // the double nearest to it. No decimal with fewer digits reads back as v
    // (it would be 10^-4 or more from D, and v's neighbours are nearer), so D
    // is the shortest, and Grisu2 finds it when it lies inside the interval
    // it searches: the numbers that round to v, narrowed by about a
    // thousandth of an ulp. D is taken where it is within 0.9 of the half
    // gap to v's neighbour on its side.
    const double a = std::fabs(v);
    if (!(a < 1e11) || a == 0.0) return nullptr;
    if (a == std::trunc(a)) {  // a whole number (pixel coordinates, mostly): its digits and ".0"
        char* p = buf;
        if (v < 0) *p++ = '-';
        p = std::to_chars(p, buf + 40, static_cast<unsigned long long>(a)).ptr;
        *p++ = '.';
        *p++ = '0';
        return p;
    }
    const double kd = std::nearbyint(a * 1e4);
    if (kd / 1e4 != a || kd == 0.0) return nullptr;
    const double e = std::fma(a, 1e4, -kd);  // (a - D) 10^4, the product exact
    // The gap to the neighbour on D's side: an ulp of a (a is normal, at
    // least 10^-4), half of it below a power of two.
    const uint64_t bits = std::bit_cast<uint64_t>(a);
    const double ulp = std::bit_cast<double>(((bits >> 52) - 52) << 52);
    const double gap = e > 0 && (bits & ((uint64_t(1) << 52) - 1)) == 0 ? ulp / 2 : ulp;
    if (!(std::fabs(e) < 0.45 * gap * 1e4)) return nullptr;
    const auto k = static_cast<unsigned long long>(kd);
    char* p = buf;
    if (v < 0) *p++ = '-';
    p = std::to_chars(p, buf + 40, k / 10000).ptr;
    unsigned frac = unsigned(k % 10000);
    *p++ = '.';
    if (frac == 0) {
        *p++ = '0';
        return p;
    }
    char digits[4] = {char('0' + frac / 1000), char('0' + frac / 100 % 10), char('0' + frac / 10 % 10),
                      char('0' + frac % 10)};
    int n = 4;
    while (digits[n - 1] == '0') --n;
    for (int i = 0; i < n; ++i) *p++ = digits[i];
    return p;
}

JsonWriter::JsonWriter(std::string& out, int indent)
    : out_(out), indent_(indent < 0 ? 0 : indent), buffer_(std::make_unique_for_overwrite<char[]>(kBuffer)) {}

JsonWriter::JsonWriter(std::string& out, int indent, std::function<void(std::string_view)> sink, size_t chunk)
    : out_(out), indent_(indent < 0 ? 0 : indent), sink_(std::move(sink)), chunk_(chunk),
      buffer_(std::make_unique_for_overwrite<char[]>(kBuffer)) {}

void JsonWriter::spill() {
    out_.append(buffer_.get(), pos_);
    pos_ = 0;
    if (sink_ && out_.size() >= chunk_) {
        sink_(out_);
        out_.clear();
    }
}

void JsonWriter::flush() { spill(); }

void JsonWriter::raw(std::string_view s) {
    if (s.size() <= 16) {  // (one fixed-size copy, without a call)
        char* p = room(s.size());
        for (size_t i = 0; i < s.size(); ++i) p[i] = s[i];
        pos_ += s.size();
        return;
    }
    if (s.size() > kBuffer / 2) {
        spill();
        out_.append(s);
        spill();
        return;
    }
    std::memcpy(room(s.size()), s.data(), s.size());
    pos_ += s.size();
}

// A member's value follows its name; an array's element, and the first value
// of all, start a line of their own (after a comma from the second on).
void JsonWriter::before_value() {
    if (depth_ == 0) {
        if (top_written_) throw std::logic_error("JsonWriter: a second value at the top");
        top_written_ = true;
        return;
    }
    Level& l = levels_[depth_ - 1];
    if (l.object) {
        if (!key_pending_) throw std::logic_error("JsonWriter: an object member without a name");
        key_pending_ = false;
        return;
    }
    next_line(l);
}

namespace {

// A line break and `spaces` spaces at p, after a comma or not; the end. It
// writes up to line_room(spaces) bytes from p: 32 spaces at once where they
// are enough, the end then moved past those wanted.
constexpr size_t line_room(size_t spaces) { return std::max<size_t>(spaces, 32) + 2; }
char* new_line(char* p, size_t spaces, bool comma) {
    static constexpr char kSpaces[33] = "                                ";
    if (comma) *p++ = ',';
    *p++ = '\n';
    if (spaces <= 32) std::memcpy(p, kSpaces, 32);
    else std::memset(p, ' ', spaces);
    return p + spaces;
}

}  // namespace

// A line break and the indentation of `depth` levels, after a comma or not.
void JsonWriter::line_break(size_t depth, bool comma) {
    const size_t spaces = depth * size_t(indent_);
    if (spaces + 2 > kBuffer / 2) {
        raw(comma ? ",\n" : "\n");
        for (size_t left = spaces; left > 0;) {
            const size_t n = std::min(left, kBuffer / 4);
            std::memset(room(n), ' ', n);
            pos_ += n;
            left -= n;
        }
        return;
    }
    pos_ = size_t(new_line(room(line_room(spaces)), spaces, comma) - buffer_.get());
}

void JsonWriter::next_line(Level& l) {
    line_break(depth_, l.count > 0);
    ++l.count;
}

void JsonWriter::open(bool object, char bracket) {
    before_value();
    *room(1) = bracket;
    ++pos_;
    if (levels_.size() == depth_) levels_.emplace_back();
    Level& l = levels_[depth_++];
    l.object = object;
    l.count = 0;
    l.last_key.clear();
}

// An empty container closes on its opening line ("{}", "[]"), as dump() writes it.
void JsonWriter::close(bool object, char bracket) {
    if (depth_ == 0 || levels_[depth_ - 1].object != object || key_pending_)
        throw std::logic_error("JsonWriter: unbalanced nesting");
    const bool empty = levels_[--depth_].count == 0;
    if (!empty) line_break(depth_, false);
    *room(1) = bracket;
    ++pos_;
}

JsonWriter& JsonWriter::begin_object() {
    open(true, '{');
    return *this;
}
JsonWriter& JsonWriter::end_object() {
    close(true, '}');
    return *this;
}
JsonWriter& JsonWriter::begin_array() {
    open(false, '[');
    return *this;
}
JsonWriter& JsonWriter::end_array() {
    close(false, ']');
    return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
    if (depth_ == 0 || !levels_[depth_ - 1].object || key_pending_)
        throw std::logic_error("JsonWriter: a name outside an object");
    Level& l = levels_[depth_ - 1];
    if (l.count > 0 && !(std::string_view(l.last_key) < name))
        throw std::logic_error("JsonWriter: member \"" + std::string(name) + "\" not after \"" + l.last_key + "\"");
    l.last_key.assign(name);
    next_line(l);
    string(name);
    raw(": ");
    key_pending_ = true;
    return *this;
}

namespace {

// A number's text at p (64 bytes of room), as dump() writes it; its end.
char* number_text(char* p, double v) {
    if (!std::isfinite(v)) {
        std::memcpy(p, "null", 4);
        return p + 4;
    }
    char* end = decimal4(p, v);
    // Else dump()'s own conversion: the shortest digits that read back as v
    // (Grisu2), "x.0" for integral values, an exponent below 1e-4 and from
    // 1e15 on.
    return end ? end : nlohmann::detail::to_chars(p, p + 64, v);
}
char* number_text(char* p, int v) { return std::to_chars(p, p + 64, v).ptr; }

}  // namespace

JsonWriter& JsonWriter::value(double v) {
    before_value();
    // (Written where it goes: 64 bytes hold any double's text.)
    char* buf = room(64);
    pos_ += size_t(number_text(buf, v) - buf);
    return *this;
}

template <class Number>
JsonWriter& JsonWriter::number_pair(Number a, Number b) {
    const size_t inner = (depth_ + 1) * size_t(indent_);
    const size_t most = 3 * line_room(inner) + 2 * 64 + 2;
    if (most > kBuffer / 2) return begin_array().value(a).value(b).end_array();
    before_value();
    char* p = room(most);
    *p++ = '[';
    p = number_text(new_line(p, inner, false), a);
    p = number_text(new_line(p, inner, true), b);
    p = new_line(p, inner - size_t(indent_), false);
    *p++ = ']';
    pos_ = size_t(p - buffer_.get());
    return *this;
}
template JsonWriter& JsonWriter::number_pair(int, int);
template JsonWriter& JsonWriter::number_pair(double, double);

template <class Integer>
JsonWriter& JsonWriter::integer(Integer v) {
    before_value();
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    raw(std::string_view(buf, size_t(r.ptr - buf)));
    return *this;
}

JsonWriter& JsonWriter::value(long long v) { return integer(v); }
JsonWriter& JsonWriter::value(unsigned long long v) { return integer(v); }

JsonWriter& JsonWriter::value(bool v) {
    before_value();
    raw(v ? "true" : "false");
    return *this;
}

JsonWriter& JsonWriter::null() {
    before_value();
    raw("null");
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
    before_value();
    string(s);
    return *this;
}

void JsonWriter::string(std::string_view s) {
    // Printable ASCII without quote or backslash needs no escape; anything
    // else goes through dump() itself.
    bool plain = true;
    for (const char c : s) plain = plain && c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
    if (plain && s.size() + 2 <= kBuffer / 2) {
        char* p = room(s.size() + 2);
        *p++ = '"';
        std::memcpy(p, s.data(), s.size());
        p[s.size()] = '"';
        pos_ += s.size() + 2;
    } else if (plain) {
        raw("\"");
        raw(s);
        raw("\"");
    } else {
        raw(nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
}

}  // namespace satinflow
