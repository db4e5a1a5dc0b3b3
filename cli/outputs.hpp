// Everything `satinflow digitize` writes for one design: the design file and
// its picture and, when sewn, the machine files, the Ink/Stitch SVG and the
// preview; with the quality check and stitch report measured on the way, for
// the caller to print or collect.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "check/stitch_report.hpp"
#include "preview/preview.hpp"
#include "satinflow/check.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/sew.hpp"

namespace satinflow {

// Which outputs to write besides the design file and its SVG.
struct Outputs {
    std::vector<std::string> formats{"dst", "pes", "jef", "exp", "csv"};
    bool sew = true;
    PreviewOptions preview;
};

// What writing a design measured.
struct WrittenDesign {
    QualityReport quality;
    std::optional<StitchReport> stitch_report;  // when sewn
    size_t commands = 0;                        // stitch plan commands (0 when not sewn)
    int shapes = 0, regions = 0, direction_lines = 0;
};

// The names of the files write_design_outputs writes for `stem`, in the order
// it writes them.
std::vector<std::string> output_names(const std::string& stem, const Outputs& outs);

// Sews the design (when outs.sew; the plan is kept in r.design.stitches),
// checks it and writes every output named `stem` into `out_dir` (made if
// missing) with atomic writes. InputError for a design that cannot be sewn
// or encoded, OutputError when a file cannot be written.
WrittenDesign write_design_outputs(DigitizeResult& r, const std::string& stem, const StitchOptions& so,
                                   const Outputs& outs, const std::string& out_dir, const CheckOptions& check);

// The quality check and, for a sewn design, the stitch report, as one JSON
// object.
nlohmann::json check_json(const Design& d, const QualityReport& q);
nlohmann::json check_json(const WrittenDesign& w);

// The same for people.
std::string check_text(const Design& d, const QualityReport& q);

}  // namespace satinflow
