#include "io/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace satinflow {

JsonWriter::JsonWriter(std::string& out, int indent) : out_(out), indent_(indent < 0 ? 0 : indent) {}

JsonWriter::JsonWriter(std::string& out, int indent, std::function<void(std::string_view)> sink, size_t chunk)
    : out_(out), indent_(indent < 0 ? 0 : indent), sink_(std::move(sink)), chunk_(chunk) {}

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

void JsonWriter::next_line(Level& l) {
    raw(l.count ? ",\n" : "\n");
    out_.append(depth_ * size_t(indent_), ' ');
    ++l.count;
}

void JsonWriter::open(bool object, char bracket) {
    before_value();
    out_.push_back(bracket);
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
    if (!empty) {
        out_.push_back('\n');
        out_.append(depth_ * size_t(indent_), ' ');
    }
    out_.push_back(bracket);
}

JsonWriter& JsonWriter::begin_object() {
    open(true, '{');
    return *this;
}
JsonWriter& JsonWriter::end_object() {
    close(true, '}');
    return done();
}
JsonWriter& JsonWriter::begin_array() {
    open(false, '[');
    return *this;
}
JsonWriter& JsonWriter::end_array() {
    close(false, ']');
    return done();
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

JsonWriter& JsonWriter::value(double v) {
    before_value();
    if (!std::isfinite(v)) {
        raw("null");
        return done();
    }
    // dump()'s own conversion: the shortest digits that read back as v
    // (Grisu2), "x.0" for integral values, an exponent below 1e-4 and from
    // 1e15 on.
    char buf[64];
    char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, size_t(end - buf));
    return done();
}

JsonWriter& JsonWriter::value(long long v) {
    before_value();
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, size_t(r.ptr - buf));
    return done();
}

JsonWriter& JsonWriter::value(unsigned long long v) {
    before_value();
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, size_t(r.ptr - buf));
    return done();
}

JsonWriter& JsonWriter::value(bool v) {
    before_value();
    raw(v ? "true" : "false");
    return done();
}

JsonWriter& JsonWriter::null() {
    before_value();
    raw("null");
    return done();
}

JsonWriter& JsonWriter::value(std::string_view s) {
    before_value();
    string(s);
    return done();
}

void JsonWriter::string(std::string_view s) {
    // Printable ASCII without quote or backslash needs no escape; anything
    // else goes through dump() itself.
    bool plain = true;
    for (const char c : s) plain = plain && c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
    if (plain) {
        out_.push_back('"');
        out_.append(s);
        out_.push_back('"');
    } else {
        out_.append(nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
}

}  // namespace satinflow
