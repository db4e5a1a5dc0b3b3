// What every machine format does the same way (see machine_files.hpp):
// centring, rounding to 0.1 mm, the y flip, colour blocks and their threads,
// the checks on the plan, the splitting of long moves, and labels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "satinflow/stitch.hpp"

namespace satinflow::machine {

enum class Op : uint8_t { stitch, jump, trim, color_change };

struct Point {
    int32_t x = 0, y = 0;
    bool operator==(const Point&) const = default;
};

// One command with the needle position after it, in 0.1 mm in the file's
// frame (trims and colour changes stay where the needle is).
struct Step {
    Op op = Op::stitch;
    Point at;
    bool operator==(const Step&) const = default;
};

enum class YAxis { down, up };

struct Bounds {
    int32_t min_x = 0, min_y = 0, max_x = 0, max_y = 0;
    int32_t width() const { return max_x - min_x; }
    int32_t height() const { return max_y - min_y; }
};

struct EncodedPlan {
    std::vector<Step> steps;            // the plan's commands in order, not yet split
    Bounds bounds;                      // of the stitch and jump positions; zeros without any
    std::vector<Thread> block_threads;  // one per colour block
    Point end;                          // the needle's last position
};

inline constexpr int max_color_changes = 255;
inline constexpr int32_t max_coordinate = 16000;  // 1600 mm from the centre

// Centres, rounds and (for YAxis::up) flips the plan. Throws InputError for
// more than max_color_changes colour changes, or a stitch or jump position
// that is not finite or lies more than max_coordinate from the centre.
EncodedPlan encode_plan(const StitchPlan& plan, YAxis axis);

// Replaces each stitch and jump longer than `limit` on an axis by
// ceil(max(|dx|, |dy|) / limit) steps of the same kind ending at
// start + round(d * k / n), half away from zero. The needle starts at `start`.
std::vector<Step> split_moves(const std::vector<Step>& steps, int32_t limit, Point start = {});

// The ASCII letters and digits of `label`, at most `max_length` of them.
std::string sanitize_label(std::string_view label, size_t max_length);

}  // namespace satinflow::machine
