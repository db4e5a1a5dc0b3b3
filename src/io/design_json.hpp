// The design file: a Design as JSON and back (format in docs/design-json.md,
// JSON Schema in docs/design.schema.json). Writing keeps every bit of every
// double, so a file read back is the same Design. Reading trusts nothing: a
// broken or malicious file gives InputError("design file: <where> <what>"),
// one line, never a crash or an allocation sized by an unchecked field.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "satinflow/design.hpp"

namespace satinflow {

// Version of the design file format ("version" field).
inline constexpr int design_json_version = 2;

// Largest label image a file may declare (width * height), and largest sum
// over all its shapes (crops of nested shapes overlap), checked before
// anything is allocated for them.
inline constexpr int64_t design_max_label_pixels = 100'000'000;
inline constexpr int64_t design_max_total_label_pixels = 4 * design_max_label_pixels;

// Most stitch commands a file may hold.
inline constexpr size_t design_max_stitches = 20'000'000;

// Largest design file read_design_file accepts.
inline constexpr uint64_t design_max_file_bytes = uint64_t(1) << 30;

// The whole design. Deterministic: the same design gives the same dump().
// Doubles are stored as they are (-0.0 stays -0.0); a non-finite double,
// which a design should never hold, is written as null, which the reader
// rejects.
nlohmann::json design_to_json(const Design& design);

// The inverse of design_to_json, with every type, size and id checked.
Design design_from_json(const nlohmann::json& document);

// Reads and checks a design file; InputError also when the file is missing,
// unreadable, over design_max_file_bytes or not JSON.
Design read_design_file(const std::string& path);

// The text of design_to_json(design).dump(1) and a newline, written as it
// is produced (no document built). Invalid UTF-8 in `source` is replaced by
// U+FFFD.
std::string design_file(const Design& design);

// design_file(design) via write_file_atomic (OutputError on failure).
void write_design_file(const std::string& path, const Design& design);

}  // namespace satinflow
