// JSON output of the `satinflow skeleton` command: the full data file (every
// stage's result, deterministic: no timings) and a short summary (counts and
// timings). The format is described in docs/skeleton-json.md and, for the
// data file, docs/skeleton.schema.json.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "satinflow/pipeline.hpp"

namespace satinflow {

// Version of the data file format ("version" field).
inline constexpr int skeleton_json_version = 1;

// The full data file's bytes (pretty-printed, one space a level, and a final
// newline). Doubles are rounded to 4 decimals; the same result always gives
// the same bytes.
std::string skeleton_data_file(const SkeletonResult& result);
// The same bytes written to `path` as they are produced, replacing it
// atomically (write_file_atomic's rules and OutputError).
void write_skeleton_data_file(const std::filesystem::path& path, const SkeletonResult& result);

// The short summary: per-shape counts and the timings of the run.
nlohmann::json skeleton_summary_json(const SkeletonResult& result);

// A double rounded to 4 decimals for output; -0 becomes 0 and non-finite
// values become null (NaN from rounded4).
nlohmann::json json_number(double v);
double rounded4(double v);

}  // namespace satinflow
