// The files of a kept design, made from it when first asked for: byte for
// byte what `satinflow digitize` (or `text`) writes for the same input and
// options.
#include <stdexcept>

#include "design_store.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/inkstitch_svg.hpp"
#include "io/machine/machine_files.hpp"
#include "io/skeleton_json.hpp"
#include "preview/preview.hpp"

namespace satinflow::server {
namespace {

std::string make_file(const StoredDesign& s, std::string_view name) {
    const Design& d = s.design;
    if (name == "design.csv") return stitch_csv(d.stitches);
    if (name == "design.inkstitch.svg") return inkstitch_svg(d, s.options.stitch);
    if (name == "design.svg") return design_to_svg(d);
    if (name == "design.json") return design_file(d);
    if (name == "preview.png") return preview_png(d.stitches, s.options.preview);
    if (name == "skeleton.json") return skeleton_data_file(s.skeleton->result());
    throw std::logic_error("no maker for " + std::string(name));
}

}  // namespace

const std::string& StoredDesign::file(size_t index) const {
    if (index < machine_file_count) return machine_files[index];
    std::lock_guard lock(mutex_);
    auto& f = made_.at(index);
    if (!f) f = std::make_unique<std::string>(make_file(*this, design_file_kinds[index].name));
    return *f;
}

}  // namespace satinflow::server
