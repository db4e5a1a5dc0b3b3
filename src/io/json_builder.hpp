// The calls of JsonWriter (json_writer.hpp), building nlohmann::json values
// instead of text: one description of a document, written against either,
// gives the file's text (JsonWriter, fast) and the same document as values
// (JsonBuilder, for callers that take it apart or embed it).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace satinflow {

class JsonBuilder {
public:
    JsonBuilder& begin_object() { return open(nlohmann::json::object()); }
    JsonBuilder& end_object() { return close(true); }
    JsonBuilder& begin_array() { return open(nlohmann::json::array()); }
    JsonBuilder& end_array() { return close(false); }
    JsonBuilder& key(std::string_view name);
    template <class T>
    JsonBuilder& value(const T& v) {
        place(nlohmann::json(v));
        return *this;
    }
    JsonBuilder& value(double v) {
        place(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));  // as JsonWriter writes it
        return *this;
    }
    JsonBuilder& null() {
        place(nullptr);
        return *this;
    }
    // [a, b], as JsonWriter::pair.
    JsonBuilder& pair(double a, double b) { return begin_array().value(a).value(b).end_array(); }

    // The document (once complete).
    nlohmann::json take() {
        if (!open_.empty() || !done_) throw std::logic_error("JsonBuilder: the document is not complete");
        return std::move(root_);
    }

private:
    nlohmann::json* place(nlohmann::json v) {
        if (open_.empty()) {
            if (done_) throw std::logic_error("JsonBuilder: a second value at the top");
            done_ = true;
            root_ = std::move(v);
            return &root_;
        }
        nlohmann::json& parent = *open_.back();
        if (parent.is_object()) {
            if (!key_) throw std::logic_error("JsonBuilder: an object member without a name");
            key_ = false;
            return &(parent[name_] = std::move(v));
        }
        parent.push_back(std::move(v));
        return &parent.back();
    }
    JsonBuilder& open(nlohmann::json v) {
        open_.push_back(place(std::move(v)));
        return *this;
    }
    JsonBuilder& close(bool object) {
        if (open_.empty() || open_.back()->is_object() != object || key_)
            throw std::logic_error("JsonBuilder: unbalanced nesting");
        open_.pop_back();
        return *this;
    }

    nlohmann::json root_;
    std::vector<nlohmann::json*> open_;  // the containers being filled, innermost last
    std::string name_;
    bool key_ = false;
    bool done_ = false;
};

}  // namespace satinflow
