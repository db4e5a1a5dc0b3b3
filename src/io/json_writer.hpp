// Pretty-printed JSON written while it is produced, in nlohmann::json's
// dump(indent) layout and number format: the bytes of building the document
// as nlohmann::json values and dumping it, without the values' allocations
// (for the large data files, whose documents cost several times their text).
//
// Object members must be named in ascending byte order, the order
// nlohmann::json keeps them in; that, and the nesting, are checked
// (std::logic_error).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace satinflow {

// The text dump() writes for a double that is a whole number of 10^-4 under
// 10^11 in magnitude (as the data files' rounded numbers are), written into
// buf (40 bytes or more); its end, or nullptr for any other double or where
// it cannot be sure (then nlohmann::detail::to_chars gives it).
char* decimal4(char* buf, double v);

class JsonWriter {
public:
    // Appends to `out` (in pieces, through a buffer of its own: call
    // flush() before reading `out`); `indent` spaces a level (as
    // dump(indent), indent >= 0).
    JsonWriter(std::string& out, int indent);
    // The same, handing `out` to `sink` and emptying it whenever it holds
    // `chunk` bytes or more (so that a large document needs no buffer of its
    // size); what is left after flush() stays in `out`, under `chunk` bytes.
    JsonWriter(std::string& out, int indent, std::function<void(std::string_view)> sink, size_t chunk);

    // Everything written so far into `out` (and on to the sink).
    void flush();

    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    // The next member's name (inside an object, before its value).
    JsonWriter& key(std::string_view name);

    JsonWriter& value(double v);  // a non-finite value is written as null
    JsonWriter& value(int v) { return value((long long)v); }
    JsonWriter& value(long v) { return value((long long)v); }
    JsonWriter& value(long long v);
    JsonWriter& value(unsigned v) { return value((unsigned long long)v); }
    JsonWriter& value(unsigned long v) { return value((unsigned long long)v); }
    JsonWriter& value(unsigned long long v);
    JsonWriter& value(bool v);
    // Escaped as dump() escapes; invalid UTF-8 becomes U+FFFD (dump's
    // error_handler_t::replace).
    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& null();
    // An array of two numbers, [a, b], as begin_array().value(a).value(b)
    // .end_array() writes it, in one step (the data files' points and pixels).
    JsonWriter& pair(int a, int b) { return number_pair(a, b); }
    JsonWriter& pair(double a, double b) { return number_pair(a, b); }

    // Whether every opened object and array has been closed, one value
    // written, and all of it flushed.
    bool complete() const { return depth_ == 0 && top_written_ && pos_ == 0; }

private:
    struct Level {
        bool object = false;
        size_t count = 0;
        std::string last_key;  // an object's last member name
    };
    template <class Integer>
    JsonWriter& integer(Integer v);
    template <class Number>
    JsonWriter& number_pair(Number a, Number b);
    void before_value();
    void next_line(Level& l);
    void line_break(size_t depth, bool comma);
    void open(bool object, char bracket);
    void close(bool object, char bracket);
    void string(std::string_view s);  // quoted and escaped
    void raw(std::string_view s);
    // n bytes of room at the buffer's end (n at most kBuffer / 2), where the
    // caller writes and then moves pos_ on.
    char* room(size_t n) {
        if (pos_ + n > kBuffer) spill();
        return buffer_.get() + pos_;
    }
    void spill();

    static constexpr size_t kBuffer = size_t(1) << 16;
    std::string& out_;
    int indent_;
    std::vector<Level> levels_;  // [0, depth_) in use; kept to reuse their names' storage
    size_t depth_ = 0;
    bool key_pending_ = false;
    bool top_written_ = false;
    std::function<void(std::string_view)> sink_;
    size_t chunk_ = 0;
    std::unique_ptr<char[]> buffer_;
    size_t pos_ = 0;
};

}  // namespace satinflow
