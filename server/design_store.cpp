// The least-recently-used store of designs.
#include "design_store.hpp"

#include <algorithm>
#include <cstdint>

namespace satinflow::server {

int design_file_index(std::string_view name) {
    for (size_t i = 0; i < design_file_kinds.size(); ++i)
        if (design_file_kinds[i].name == name) return int(i);
    return -1;
}

size_t StoredDesign::bytes() const {
    size_t n = stem.size();
    for (const auto& f : files) n += f.size();
    return n;
}

DesignStore::DesignStore(size_t max_designs, size_t max_bytes)
    : max_designs_(std::max<size_t>(1, max_designs)), max_bytes_(max_bytes) {}

std::string DesignStore::put(std::shared_ptr<const StoredDesign> design) {
    static constexpr char hex[] = "0123456789abcdef";
    std::lock_guard lock(mutex_);
    std::string id;
    do {
        id.clear();
        for (int k = 0; k < 4; ++k) {
            uint32_t v = random_();
            for (int b = 0; b < 8; ++b, v >>= 4) id += hex[v & 15];
        }
    } while (by_id_.count(id));
    bytes_ += design->bytes();
    order_.push_front({id, std::move(design)});
    by_id_[id] = order_.begin();
    evict();
    return id;
}

std::shared_ptr<const StoredDesign> DesignStore::get(const std::string& id) {
    std::lock_guard lock(mutex_);
    auto it = by_id_.find(id);
    if (it == by_id_.end()) return nullptr;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->design;
}

size_t DesignStore::size() const {
    std::lock_guard lock(mutex_);
    return order_.size();
}

void DesignStore::evict() {
    while (order_.size() > 1 && (order_.size() > max_designs_ || bytes_ > max_bytes_)) {
        bytes_ -= order_.back().design->bytes();
        by_id_.erase(order_.back().id);
        order_.pop_back();
    }
}

}  // namespace satinflow::server
