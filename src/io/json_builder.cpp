#include "io/json_builder.hpp"

namespace satinflow {

JsonBuilder& JsonBuilder::key(std::string_view name) {
    if (open_.empty() || !open_.back()->is_object() || key_)
        throw std::logic_error("JsonBuilder: a name outside an object");
    name_ = std::string(name);
    key_ = true;
    return *this;
}

}  // namespace satinflow
