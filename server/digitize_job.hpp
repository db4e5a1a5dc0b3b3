// One digitize request from its input to its answer: an uploaded image or
// a text, digitized, sewn, checked and encoded into every file, within the
// server's limits. No HTTP here: the caller turns the result into the
// answer, and an ApiError into an error answer.
//
// Statuses: 400 the input or an option is bad (not an image, truncated,
// empty text, unknown font); 413 over a size limit (image, working image,
// rendered text or preview pixels, design size); 422 the input is fine but
// yields nothing to sew (no shape, every shape too small) or a design the
// machine files cannot hold; 503 the wall-clock limit ran out (checked
// between stages).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "design_store.hpp"
#include "request_options.hpp"

namespace satinflow::server {

struct JobLimits {
    uint64_t max_pixels = 16'000'000;  // input, working image, rendered text and preview
    size_t max_text_chars = 500;
    double max_design_mm = 1000;  // largest side of the design's frame
    int timeout_s = 30;           // wall-clock limit, checked between stages
    int threads = 1;              // pipeline threads of one request
};

struct JobResult {
    nlohmann::json design;   // the design file's JSON
    nlohmann::json quality;  // the check with the stitch report (satinflow check --json)
    std::shared_ptr<StoredDesign> kept;  // the design and its files, for the store
    std::vector<std::string> warnings;
};

using Clock = std::chrono::steady_clock;

// An uploaded PNG or PNM; `filename` as the client named it (only its
// letters and digits are kept, for the design's source and download names).
JobResult digitize_upload(const std::string& bytes, const std::string& filename, RequestOptions options,
                          const JobLimits& limits, Clock::time_point start);

// Lettering, as `satinflow text` digitizes it: 10 mm tall unless a size is
// given, checked as lettering.
JobResult digitize_text(const std::string& text, RequestOptions options, const JobLimits& limits,
                        Clock::time_point start);

// A kept design re-sewn: `request` is the JSON object of POST
// /api/designs/<id>/sew, its "edits" (edit.hpp's edits in JSON: {"op":
// "set"|"add"|"delete", "shape", "line", "center": [x, y], "angle_deg"})
// applied to the direction lines, its other members stitch and preview
// options (the kept design's own where not given). 400 for a bad edit or
// option, 422 when nothing is left to sew.
JobResult resew(const StoredDesign& from, const nlohmann::json& request, const JobLimits& limits,
                Clock::time_point start);

}  // namespace satinflow::server
