// The results of recent digitize requests, in memory, for
// GET /api/designs/<id>/<file>, the point queries of the mouse tool and
// re-sewing with edits: at most a number of designs and of bytes, the least
// recently used dropped first (the newest is always kept). Ids are 128
// random bits in hex, so one client cannot guess another's. Thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "request_options.hpp"
#include "satinflow/design.hpp"
#include "satinflow/pipeline.hpp"
#include "satinflow/query.hpp"

namespace satinflow::server {

// The files of a design, each with its key in the answer's "files", its
// name in the URL, the ending of its download name and its content type
// (JSON and SVG with a charset, which keeps httplib from compressing them:
// brotli of a large file takes longer than loopback takes to carry it).
struct DesignFileKind {
    std::string_view key;
    std::string_view name;
    std::string_view download_suffix;
    std::string_view content_type;
};

inline constexpr std::array<DesignFileKind, 10> design_file_kinds{{
    {"dst", "design.dst", ".dst", "application/octet-stream"},
    {"pes", "design.pes", ".pes", "application/octet-stream"},
    {"jef", "design.jef", ".jef", "application/octet-stream"},
    {"exp", "design.exp", ".exp", "application/octet-stream"},
    {"csv", "design.csv", ".csv", "text/csv; charset=utf-8"},
    {"inkstitch_svg", "design.inkstitch.svg", ".inkstitch.svg", "image/svg+xml; charset=utf-8"},
    {"design_json", "design.json", ".design.json", "application/json; charset=utf-8"},
    {"design_svg", "design.svg", ".design.svg", "image/svg+xml; charset=utf-8"},
    {"preview_png", "preview.png", ".preview.png", "image/png"},
    {"skeleton_json", "skeleton.json", ".skeleton.json", "application/json; charset=utf-8"},
}};

// The machine files, made when a design is kept (a design they cannot hold
// is refused at once); the other files are made when first asked for.
inline constexpr size_t machine_file_count = 4;

// Index of the file called `name` in design_file_kinds, or -1.
int design_file_index(std::string_view name);

// The skeletons a design was built from, shared by the designs re-sewn
// from it, with the point queries of each shape made when first asked for.
class KeptSkeleton {
public:
    explicit KeptSkeleton(SkeletonResult skeleton) : skeleton_(std::move(skeleton)) {}
    const SkeletonResult& result() const { return skeleton_; }
    const ShapeQuery& query(size_t shape) const;
    size_t bytes() const;  // about how much memory it holds

private:
    SkeletonResult skeleton_;
    mutable std::mutex mutex_;
    mutable std::vector<std::unique_ptr<ShapeQuery>> queries_;
};

struct StoredDesign {
    std::string stem;    // download names are stem + suffix
    Design design;       // sewn
    std::shared_ptr<const KeptSkeleton> skeleton;
    RequestOptions options;  // the stitch and preview options of its files
    bool lettering = false;  // checked as lettering
    std::array<std::string, machine_file_count> machine_files;  // design_file_kinds order

    // The bytes of file `index` (of design_file_kinds), made on first use.
    const std::string& file(size_t index) const;
    // About how much memory it holds (the skeleton shared with the designs
    // re-sewn from it counted in each), without the files made later.
    size_t bytes() const;

private:
    mutable std::mutex mutex_;
    mutable std::array<std::unique_ptr<std::string>, design_file_kinds.size()> made_;
};

class DesignStore {
public:
    DesignStore(size_t max_designs, size_t max_bytes);

    // Keeps the design and returns its new id.
    std::string put(std::shared_ptr<const StoredDesign> design);
    // The design, now the most recently used; nullptr for an unknown id.
    std::shared_ptr<const StoredDesign> get(const std::string& id);
    size_t size() const;

private:
    struct Entry {
        std::string id;
        std::shared_ptr<const StoredDesign> design;
    };
    void evict();

    const size_t max_designs_, max_bytes_;
    mutable std::mutex mutex_;
    std::list<Entry> order_;  // most recently used first
    std::unordered_map<std::string, std::list<Entry>::iterator> by_id_;
    size_t bytes_ = 0;
    std::random_device random_;
};

}  // namespace satinflow::server
