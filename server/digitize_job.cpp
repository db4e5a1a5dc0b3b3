// The stages of a digitize request with the limits between them.
#include "digitize_job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "api_error.hpp"
#include "check/quality_json.hpp"
#include "check/stitch_report.hpp"
#include "io/design_json.hpp"
#include "io/machine/machine_files.hpp"
#include "raster/image_io.hpp"
#include "raster/image_size.hpp"
#include "satinflow/check.hpp"
#include "satinflow/edit.hpp"
#include "satinflow/error.hpp"
#include "satinflow/svg.hpp"

namespace satinflow::server {
namespace {

// Text rendering goes through fontconfig and FreeType one request at a time.
std::mutex text_mutex;

std::string count(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}

std::string mm(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

class Deadline {
public:
    Deadline(Clock::time_point start, int limit_s) : end_(start + std::chrono::seconds(limit_s)), limit_s_(limit_s) {}
    Clock::time_point end() const { return end_; }
    void check(const char* done) const {
        if (Clock::now() > end_)
            throw ApiError(503, "digitizing took longer than the server's limit of " + std::to_string(limit_s_) +
                                    " s (--timeout-s); stopped after " + done);
    }

private:
    Clock::time_point end_;
    int limit_s_;
};

void check_pixels(double pixels, uint64_t max, const std::string& what) {
    if (pixels > double(max))
        throw ApiError(413, what + " is " + count(pixels) + " pixels, over the server's limit of " +
                                std::to_string(max) + " (--max-pixels)");
}

// Letters, digits, '-' and '_' of `s` (others become '_'), at most `max`.
std::string safe_name(std::string_view s, size_t max, bool dots) {
    std::string out;
    for (char c : s) {
        if (out.size() == max) break;
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                        c == '_' || (dots && c == '.');
        out += ok ? c : '_';
    }
    return out;
}

nlohmann::json quality_json(const QualityReport& q, const StitchReport& s) {
    nlohmann::json j = quality_to_json(q);
    const nlohmann::json report = stitch_report_to_json(s);
    for (const auto& [k, v] : report.items()) j[k] = v;
    return j;
}

void check_preview(const Design& d, const PreviewOptions& preview, const JobLimits& limits) {
    const double w_mm = d.working_width / d.px_per_mm, h_mm = d.working_height / d.px_per_mm;
    check_pixels((w_mm * preview.px_per_mm + 1) * (h_mm * preview.px_per_mm + 1), limits.max_pixels,
                 "the preview (preview_px_per_mm)");
}

// Sews the design, checks it and keeps it with its machine files.
JobResult sew_and_keep(Design d, std::shared_ptr<const KeptSkeleton> skeleton, const std::string& stem,
                       RequestOptions o, bool lettering, const Deadline& deadline) {
    JobResult out;
    try {
        d.stitches = sew_design(d, o.stitch);
        size_t stitches = 0;
        for (const Stitch& s : d.stitches.stitches) stitches += s.command == StitchCommand::stitch;
        if (stitches == 0) throw ApiError(422, "nothing to sew: every shape is too small for a stitch");
        deadline.check("sewing");

        CheckOptions check;
        check.lettering = lettering;
        out.quality = quality_json(check_design(d, check), measure_stitches(d.stitches, d));
        deadline.check("the quality check");

        auto kept = std::make_shared<StoredDesign>();
        kept->stem = stem;
        auto& f = kept->machine_files;
        f[size_t(design_file_index("design.dst"))] = dst_bytes(d.stitches, stem);
        f[size_t(design_file_index("design.pes"))] = pes_bytes(d.stitches, stem);
        f[size_t(design_file_index("design.jef"))] = jef_bytes(d.stitches);
        f[size_t(design_file_index("design.exp"))] = exp_bytes(d.stitches);
        deadline.check("the machine files");
        out.design = design_to_json(d);
        kept->design = std::move(d);
        kept->skeleton = std::move(skeleton);
        kept->options = std::move(o);
        kept->lettering = lettering;
        out.kept = std::move(kept);
    } catch (const InputError& e) {
        throw ApiError(422, e.what());
    }
    return out;
}

// From the decoded image on: digitize, then sew and keep.
JobResult finish(const Image& image, const std::string& source, const std::string& stem, RequestOptions o,
                 bool lettering, const JobLimits& limits, const Deadline& deadline) {
    const double scale = o.digitize.pipeline.scale;
    check_pixels(double(image.width) * double(image.height), limits.max_pixels,
                 lettering ? "the rendered text" : "the image");
    check_pixels(double(image.width) * scale * double(image.height) * scale, limits.max_pixels,
                 "the working image (scale)");
    o.digitize.pipeline.threads = limits.threads;
    o.digitize.pipeline.load.max_pixels = limits.max_pixels;
    // The pipeline stops between its shapes once the request's time is out.
    o.digitize.pipeline.deadline = deadline.end();
    o.digitize.pipeline.limit_s = limits.timeout_s;

    DigitizeResult r;
    try {
        r = digitize_image(image, o.digitize);
    } catch (const InputError& e) {
        throw ApiError(422, e.what());
    } catch (const TimeLimitError& e) {
        throw ApiError(503, std::string("digitizing took longer than the server's limit: ") + e.what() +
                                " (--timeout-s)");
    }
    Design& d = r.design;
    d.source = source;
    r.skeleton.source = source;
    if (d.shapes.empty()) throw ApiError(422, "no shape found");
    const double w_mm = d.working_width / d.px_per_mm, h_mm = d.working_height / d.px_per_mm;
    if (!(std::max(w_mm, h_mm) <= limits.max_design_mm))
        throw ApiError(413, "the design would be " + mm(w_mm) + " x " + mm(h_mm) + " mm, over the server's limit of " +
                                mm(limits.max_design_mm) + " mm a side");
    check_preview(d, o.preview, limits);
    deadline.check("the design");
    return sew_and_keep(std::move(d), std::make_shared<const KeptSkeleton>(std::move(r.skeleton)), stem, std::move(o),
                        lettering, deadline);
}

double number_of(const nlohmann::json& j, const char* what, size_t k) {
    if (!j.is_number()) throw ApiError(400, "edit " + std::to_string(k) + ": \"" + what + "\" must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw ApiError(400, "edit " + std::to_string(k) + ": \"" + what + "\" must be finite");
    return v;
}

int index_of(const nlohmann::json& j, const char* what, size_t k) {
    if (!j.is_number_integer() || j.get<int64_t>() < 0 || j.get<int64_t>() > 1'000'000'000)
        throw ApiError(400, "edit " + std::to_string(k) + ": \"" + what + "\" must be a whole number >= 0");
    return int(j.get<int64_t>());
}

constexpr size_t max_edits = 1000;

std::vector<DirectionLineEdit> parse_edits(const nlohmann::json& a) {
    if (!a.is_array()) throw ApiError(400, "\"edits\" must be an array");
    if (a.size() > max_edits) throw ApiError(400, "more than " + std::to_string(max_edits) + " edits");
    std::vector<DirectionLineEdit> edits;
    for (size_t k = 0; k < a.size(); ++k) {
        const nlohmann::json& e = a[k];
        const std::string at = "edit " + std::to_string(k) + ": ";
        if (!e.is_object() || !e.contains("op") || !e["op"].is_string())
            throw ApiError(400, at + "an object with \"op\": \"set\", \"add\" or \"delete\"");
        const std::string op = e["op"].get<std::string>();
        DirectionLineEdit edit;
        std::vector<std::string> keys;
        if (op == "set") {
            edit.op = EditOp::set;
            keys = {"op", "shape", "line", "center", "angle_deg"};
        } else if (op == "add") {
            edit.op = EditOp::add;
            keys = {"op", "shape", "center", "angle_deg"};
        } else if (op == "delete") {
            edit.op = EditOp::remove;
            keys = {"op", "shape", "line"};
        } else {
            throw ApiError(400, at + "unknown op (set, add or delete)");
        }
        for (const auto& [key, value] : e.items())
            if (std::find(keys.begin(), keys.end(), key) == keys.end())
                throw ApiError(400, at + "\"" + key.substr(0, 40) + "\" is not a member of a \"" + op + "\" edit");
        for (const std::string& key : keys)
            if (!e.contains(key)) throw ApiError(400, at + "missing \"" + key + "\"");
        edit.shape = index_of(e["shape"], "shape", k);
        if (edit.op != EditOp::add) edit.line = index_of(e["line"], "line", k);
        if (edit.op != EditOp::remove) {
            const nlohmann::json& c = e["center"];
            if (!c.is_array() || c.size() != 2) throw ApiError(400, at + "\"center\" must be [x, y]");
            edit.center = {number_of(c[0], "center", k), number_of(c[1], "center", k)};
            edit.angle_deg = number_of(e["angle_deg"], "angle_deg", k);
        }
        edits.push_back(edit);
    }
    return edits;
}

}  // namespace

JobResult digitize_upload(const std::string& bytes, const std::string& filename, RequestOptions o,
                          const JobLimits& limits, Clock::time_point start) {
    const Deadline deadline(start, limits.timeout_s);
    if (const auto size = declared_image_size(bytes))
        check_pixels(double(size->width) * double(size->height), limits.max_pixels, "the image");
    Image image;
    try {
        o.digitize.pipeline.load.max_pixels = limits.max_pixels;
        if (is_svg_data(std::string_view(bytes).substr(0, 4096)))
            image = render_svg_document(bytes, o.digitize);  // the raster within max_pixels
        else
            image = decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), o.digitize.pipeline.load);
    } catch (const InputError& e) {
        const std::string why = e.what();
        // A document or raster over a limit is a size problem, not a bad file.
        if (why.find("over the limit") != std::string::npos)
            throw ApiError(413, "file: " + why);
        throw ApiError(400, "file: " + why);
    }
    deadline.check("decoding");
    const std::string base = std::filesystem::path(filename).filename().string();
    const std::string source = base.empty() ? "upload" : safe_name(base, 100, true);
    std::string stem = o.name.empty() ? safe_name(std::filesystem::path(base).stem().string(), 32, false) : o.name;
    if (stem.empty()) stem = "design";
    return finish(image, source, stem, std::move(o), false, limits, deadline);
}

JobResult digitize_text(const std::string& text, RequestOptions o, const JobLimits& limits, Clock::time_point start) {
    const Deadline deadline(start, limits.timeout_s);
    TextOptions to;
    to.font = o.font;
    to.max_chars = limits.max_text_chars;
    // As the text command does: 10 mm unless a size is given, one layer,
    // letters in reading order.
    if (o.digitize.dpi <= 0)
        size_lettering(to, o.digitize.height_mm, o.digitize.width_mm, o.px_per_mm_given ? o.digitize.px_per_mm : text_px_per_mm);
    o.digitize.one_layer = true;
    o.stitch.order = ShapeOrder::reading;
    if (text.size() > 4 * limits.max_text_chars)
        throw ApiError(400, "text: over " + std::to_string(limits.max_text_chars) + " characters");
    RenderedText rendered;
    try {
        std::lock_guard lock(text_mutex);
        rendered = render_text(text, to);
    } catch (const InputError& e) {
        throw ApiError(400, e.what());
    }
    deadline.check("rendering the text");
    const std::string font_name = std::filesystem::path(rendered.font_file).filename().string();
    std::vector<std::string> warnings;
    for (char32_t c : rendered.missing) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "U+%04X", unsigned(c));
        warnings.push_back(font_name + " has no glyph for " + buf + "; it is left out");
    }
    const std::string stem = o.name.empty() ? "text" : o.name;
    JobResult r = finish(rendered.image, "text in " + font_name, stem, std::move(o), true, limits, deadline);
    r.warnings = std::move(warnings);
    return r;
}

JobResult resew(const StoredDesign& from, const nlohmann::json& request, const JobLimits& limits,
                Clock::time_point start) {
    const Deadline deadline(start, limits.timeout_s);
    if (!request.is_object()) throw ApiError(400, "the JSON request is not an object");
    RequestOptions o = from.options;
    std::vector<DirectionLineEdit> edits;
    for (const auto& [key, value] : request.items()) {
        if (key == "edits") edits = parse_edits(value);
        else set_sewing_option(o, key, value);
    }
    Design d = from.design;
    try {
        edit_direction_lines(d, from.skeleton->result(), edits);
    } catch (const InputError& e) {
        throw ApiError(400, e.what());
    }
    check_preview(d, o.preview, limits);
    deadline.check("the edits");
    const std::string stem = o.name.empty() ? from.stem : o.name;
    return sew_and_keep(std::move(d), from.skeleton, stem, std::move(o), from.lettering, deadline);
}

}  // namespace satinflow::server
