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

namespace {

template <class T>
size_t vector_bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

}  // namespace

const ShapeQuery& KeptSkeleton::query(size_t shape) const {
    std::lock_guard lock(mutex_);
    if (queries_.empty()) queries_.resize(skeleton_.shapes.size());
    auto& q = queries_.at(shape);
    if (!q) q = std::make_unique<ShapeQuery>(skeleton_.shapes[shape]);
    return *q;
}

size_t KeptSkeleton::bytes() const {
    size_t n = sizeof(*this);
    for (const ShapeSkeleton& s : skeleton_.shapes) {
        n += sizeof(s) + s.mask.data.size() + vector_bytes(s.feature) + vector_bytes(s.medial_axis) +
             vector_bytes(s.skeleton_pixels);
        for (const auto& c : s.contours) n += vector_bytes(c.pixels);
        for (const auto& c : s.chains) n += vector_bytes(c.pixels);
        for (const auto& c : s.curves) n += sizeof(c) + vector_bytes(c.t) + vector_bytes(c.radius);
        for (const auto& m : s.mapping) n += vector_bytes(m);
        for (const auto& m : s.boundary_mapping) n += vector_bytes(m);
        n += vector_bytes(s.boundary_curves) + vector_bytes(s.nodes);
    }
    return n;
}

size_t StoredDesign::bytes() const {
    size_t n = sizeof(*this) + stem.size() + (skeleton ? skeleton->bytes() : 0);
    for (const auto& f : machine_files) n += f.size();
    const Design& d = design;
    n += vector_bytes(d.stitches.stitches);
    for (const ShapeDesign& s : d.shapes) {
        n += sizeof(s) + vector_bytes(s.labels) + vector_bytes(s.boundary_curves) + vector_bytes(s.skeleton_curves) +
             vector_bytes(s.segment_boundaries) + vector_bytes(s.direction_lines) + vector_bytes(s.nodes);
        for (const Region& r : s.regions)
            for (const auto& loop : r.outline) n += vector_bytes(loop);
    }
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
