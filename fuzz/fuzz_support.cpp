// The shared checks of the harnesses (fuzz_support.hpp).
#include "fuzz_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "check/quality_json.hpp"
#include "check/stitch_report.hpp"
#include "io/design_json.hpp"
#include "io/design_svg.hpp"
#include "io/inkstitch_svg.hpp"
#include "io/machine/machine_files.hpp"
#include "machine_decoders.hpp"
#include "preview/preview.hpp"
#include "satinflow/check.hpp"

namespace satinflow::fuzz {

void violated(const char* file, int line, const char* what) {
    std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", file, line, what);
    std::abort();
}

uint64_t input_hash(const uint8_t* data, size_t size) {
    uint64_t h = 14695981039346656037ull;
    for (size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 1099511628211ull;
    return h;
}

DigitizeOptions digitize_variant(uint64_t h) {
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.pipeline.load.max_pixels = max_pixels;
    switch (h % 8) {
        case 0: break;  // the defaults
        case 1: o.one_layer = true; break;
        case 2:
            o.pipeline.foreground.threshold = 0.5;
            o.pipeline.foreground.invert = true;
            break;
        case 3: o.colors.colors = 2; break;
        case 4: o.pipeline.scale = 0.5; break;
        case 5: o.pipeline.scale = 1.5; break;
        case 6: o.pipeline.skeleton.linear = true; break;
        case 7:
            o.design.continuity = ContinuityRule::tangent;
            o.colors.min_area_mm2 = 0;
            break;
    }
    // A size in millimetres now and then, as --width-mm gives it.
    if ((h >> 3) % 4 == 0) o.width_mm = 20;
    return o;
}

StitchOptions stitch_variant(uint64_t h) {
    StitchOptions o;
    switch ((h >> 5) % 5) {
        case 0: break;
        case 1: o.underlay = UnderlayChoice::edge_zigzag; break;
        case 2:
            o.wide = WideRegion::tatami_fill;
            o.max_satin_width_mm = 2;
            break;
        case 3: o.order = ShapeOrder::reading; break;
        case 4: o.underlay = UnderlayChoice::none; break;
    }
    return o;
}

namespace {

std::string dump(const nlohmann::json& j) { return j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace); }

// Every machine file of the plan; each must read back with the test
// suite's decoders (they throw std::runtime_error at a malformed byte).
void check_machine_files(const StitchPlan& plan) {
    std::string dst, pes, jef, exp;
    // InputError: more colour changes or a wider design than the formats hold.
    if (!accepted([&] {
            dst = dst_bytes(plan, "fuzz");
            pes = pes_bytes(plan, "fuzz");
            jef = jef_bytes(plan);
            exp = exp_bytes(plan);
        }))
        return;
    const test::DstFile d = test::decode_dst(dst);
    FUZZ_CHECK(!d.records.empty() && d.records.back().kind == test::Rec::end);
    test::decode_exp(exp);
    const test::JefFile j = test::decode_jef(jef);
    FUZZ_CHECK(!j.records.empty() && j.records.back().kind == test::Rec::end);
    const test::PesFile p = test::decode_pes(pes);
    FUZZ_CHECK(!p.pec.records.empty());
    // The record streams of the formats end at the same needle position
    // (DST, EXP and JEF store y up, each split by its own limit).
    const auto last_move = [](const std::vector<test::Record>& records) {
        for (auto it = records.rbegin(); it != records.rend(); ++it)
            if (it->kind != test::Rec::end) return *it;
        return test::Record{};
    };
    const test::Record a = last_move(d.records), b = last_move(j.records);
    FUZZ_CHECK(a.x == b.x && a.y == b.y);
    FUZZ_CHECK(stitch_csv(plan).size() > 0);
}

}  // namespace

void check_design_outputs(const Design& design, const StitchOptions& stitch, bool columns) {
    const QualityReport q = check_design(design);
    quality_to_json(q);
    quality_to_text(q);
    CheckOptions lettering;
    lettering.lettering = true;
    check_design(design, lettering);

    // The design file: what is written reads back as the same design, and
    // writes the same text again.
    const std::string text = dump(design_to_json(design));
    const Design back = design_from_json(nlohmann::json::parse(text));
    FUZZ_CHECK(back == design);
    FUZZ_CHECK(dump(design_to_json(back)) == text);

    design_to_svg(design);
    if (columns) inkstitch_svg(design, stitch);

    const StitchPlan& plan = design.stitches;
    if (plan.stitches.empty()) return;
    // InputError: a design whose scale or labels the report cannot use.
    accepted([&] {
        const StitchReport r = measure_stitches(plan, design);
        stitch_report_to_json(r);
        stitch_report_text(r);
    });
    check_machine_files(plan);
    // A small picture: at most about max_pixels pixels for the frame.
    PreviewOptions po;
    const double area = plan.width_mm * plan.height_mm;
    po.px_per_mm = area > 0 ? std::min(4.0, std::sqrt(double(max_pixels) / area)) : 4.0;
    if (std::isfinite(po.px_per_mm) && po.px_per_mm > 0) accepted([&] { preview_png(plan, po); });
}

void digitize_everything(const Image& image, const DigitizeOptions& options, const StitchOptions& stitch) {
    DigitizeResult r;
    if (!accepted([&] { r = digitize_image(image, options); })) return;
    Design& d = r.design;
    FUZZ_CHECK(!d.shapes.empty());
    for (const ShapeDesign& s : d.shapes) {
        FUZZ_CHECK(s.layer >= 0 && size_t(s.layer) < d.layers.size());
        FUZZ_CHECK(s.labels.size() == size_t(s.width) * size_t(s.height));
    }
    d.stitches = sew_design(d, stitch);
    check_design_outputs(d, stitch);
}

}  // namespace satinflow::fuzz
