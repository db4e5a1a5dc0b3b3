// Sewing and writing the outputs of one design, and its check as JSON and
// text.
#include "outputs.hpp"

#include <filesystem>

#include "check/quality_json.hpp"
#include "io/atomic_file.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/inkstitch_svg.hpp"
#include "io/machine/machine_files.hpp"

namespace fs = std::filesystem;

namespace satinflow {

std::vector<std::string> output_names(const std::string& stem, const Outputs& outs) {
    std::vector<std::string> names{stem + ".design.json", stem + ".design.svg"};
    if (outs.sew) {
        for (const auto& f : outs.formats) names.push_back(stem + "." + f);
        names.push_back(stem + ".inkstitch.svg");
        names.push_back(stem + ".preview.png");
    }
    return names;
}

WrittenDesign write_design_outputs(DigitizeResult& r, const std::string& stem, const StitchOptions& so,
                                   const Outputs& outs, const std::string& out_dir, const CheckOptions& check) {
    if (outs.sew) r.design.stitches = sew_design(r.design, so);
    WrittenDesign w;
    w.quality = check_design(r.design, check);
    ensure_directory(out_dir);
    write_design_file((fs::path(out_dir) / (stem + ".design.json")).string(), r.design);
    write_file_atomic(fs::path(out_dir) / (stem + ".design.svg"), design_to_svg(r.design));
    if (outs.sew) {
        write_machine_files(out_dir, stem, r.design.stitches, outs.formats);
        write_file_atomic(fs::path(out_dir) / (stem + ".inkstitch.svg"), inkstitch_svg(r.design, so));
        write_preview((fs::path(out_dir) / (stem + ".preview.png")).string(), r.design.stitches, outs.preview);
        w.stitch_report = measure_stitches(r.design.stitches, r.design);
        w.commands = r.design.stitches.stitches.size();
    }
    w.shapes = w.quality.shapes;
    w.regions = w.quality.regions;
    w.direction_lines = w.quality.direction_lines;
    return w;
}

namespace {

nlohmann::json merged(const QualityReport& q, const StitchReport* s) {
    nlohmann::json j = quality_to_json(q);
    if (s) {
        const nlohmann::json report = stitch_report_to_json(*s);
        for (const auto& [k, v] : report.items()) j[k] = v;
    }
    return j;
}

}  // namespace

nlohmann::json check_json(const Design& d, const QualityReport& q) {
    if (d.stitches.stitches.empty()) return merged(q, nullptr);
    const StitchReport s = measure_stitches(d.stitches, d);
    return merged(q, &s);
}

nlohmann::json check_json(const WrittenDesign& w) {
    return merged(w.quality, w.stitch_report && w.commands > 0 ? &*w.stitch_report : nullptr);
}

std::string check_text(const Design& d, const QualityReport& q) {
    std::string t = quality_to_text(q);
    if (!d.stitches.stitches.empty()) t += stitch_report_text(measure_stitches(d.stitches, d));
    return t;
}

}  // namespace satinflow
