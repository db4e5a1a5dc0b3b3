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
#include <string>
#include <string_view>
#include <vector>

namespace satinflow {

class JsonWriter {
public:
    // Appends to `out`; `indent` spaces a level (as dump(indent), indent >= 0).
    JsonWriter(std::string& out, int indent);
    // The same, handing `out` to `sink` and emptying it whenever it holds
    // `chunk` bytes or more after a value (so that a large document needs no
    // buffer of its size); what is left at the end stays in `out`.
    JsonWriter(std::string& out, int indent, std::function<void(std::string_view)> sink, size_t chunk);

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

    // Whether every opened object and array has been closed and one value written.
    bool complete() const { return depth_ == 0 && top_written_; }

private:
    struct Level {
        bool object = false;
        size_t count = 0;
        std::string last_key;  // an object's last member name
    };
    void before_value();
    void next_line(Level& l);
    void open(bool object, char bracket);
    void close(bool object, char bracket);
    void string(std::string_view s);  // quoted and escaped
    void raw(std::string_view s) { out_.append(s); }
    JsonWriter& done() {
        if (sink_ && out_.size() >= chunk_) {
            sink_(out_);
            out_.clear();
        }
        return *this;
    }

    std::string& out_;
    int indent_;
    std::vector<Level> levels_;  // [0, depth_) in use; kept to reuse their names' storage
    size_t depth_ = 0;
    bool key_pending_ = false;
    bool top_written_ = false;
    std::function<void(std::string_view)> sink_;
    size_t chunk_ = 0;
};

}  // namespace satinflow
