// Shared encoding rules of the machine formats. Integer arithmetic after the
// one rounding of each absolute position, so every format sees the same
// needle points.
#include "io/machine/encoding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "satinflow/error.hpp"

namespace satinflow::machine {

namespace {

bool moves(StitchCommand c) { return c == StitchCommand::stitch || c == StitchCommand::jump; }

Op op_of(StitchCommand c) {
    switch (c) {
        case StitchCommand::stitch: return Op::stitch;
        case StitchCommand::jump: return Op::jump;
        case StitchCommand::trim: return Op::trim;
        case StitchCommand::color_change: return Op::color_change;
    }
    return Op::stitch;
}

// v in 0.1 mm, rounded half away from zero (symmetric, so flipping y before
// or after rounding gives the same integer).
int32_t tenths(double mm, size_t index) {
    const double v = std::round(mm * 10.0);
    if (!std::isfinite(v) || std::fabs(v) > max_coordinate)
        throw InputError("stitch " + std::to_string(index) + " lies more than " +
                         std::to_string(max_coordinate / 10) + " mm from the design's centre");
    return int32_t(v);
}

// round(d * k / n), half away from zero, exactly in integers.
int32_t share(int64_t d, int64_t k, int64_t n) {
    const int64_t q = (2 * std::llabs(d) * k + n) / (2 * n);
    return int32_t(d < 0 ? -q : q);
}

}  // namespace

EncodedPlan encode_plan(const StitchPlan& plan, YAxis axis) {
    int color_changes = 0;
    double lo_x = 0, lo_y = 0, hi_x = 0, hi_y = 0;
    bool any = false;
    for (size_t i = 0; i < plan.stitches.size(); ++i) {
        const Stitch& s = plan.stitches[i];
        if (s.command == StitchCommand::color_change) ++color_changes;
        if (!moves(s.command)) continue;
        if (!std::isfinite(s.at.x) || !std::isfinite(s.at.y))
            throw InputError("stitch " + std::to_string(i) + " has a position that is not a finite number");
        if (!any) {
            lo_x = hi_x = s.at.x;
            lo_y = hi_y = s.at.y;
            any = true;
        }
        lo_x = std::min(lo_x, s.at.x);
        hi_x = std::max(hi_x, s.at.x);
        lo_y = std::min(lo_y, s.at.y);
        hi_y = std::max(hi_y, s.at.y);
    }
    if (color_changes > max_color_changes)
        throw InputError("the stitch plan has " + std::to_string(color_changes) +
                         " colour changes; machine files allow at most " + std::to_string(max_color_changes));

    EncodedPlan out;
    const double cx = (lo_x + hi_x) / 2, cy = (lo_y + hi_y) / 2;
    const int32_t flip = axis == YAxis::up ? -1 : 1;
    out.steps.reserve(plan.stitches.size());
    Point pen;
    bool seen = false;
    for (size_t i = 0; i < plan.stitches.size(); ++i) {
        const Stitch& s = plan.stitches[i];
        if (moves(s.command)) {
            pen = {tenths(s.at.x - cx, i), flip * tenths(s.at.y - cy, i)};
            Bounds& b = out.bounds;
            if (!seen) b = {pen.x, pen.y, pen.x, pen.y};
            b.min_x = std::min(b.min_x, pen.x);
            b.min_y = std::min(b.min_y, pen.y);
            b.max_x = std::max(b.max_x, pen.x);
            b.max_y = std::max(b.max_y, pen.y);
            seen = true;
        }
        out.steps.push_back({op_of(s.command), pen});
    }
    out.end = pen;

    // Missing threads are black rather than an error: the needle still moves
    // right, and black is what the machines show for an unknown colour.
    out.block_threads.resize(size_t(color_changes) + 1);
    for (size_t i = 0; i < out.block_threads.size() && i < plan.threads.size(); ++i)
        out.block_threads[i] = plan.threads[i];
    return out;
}

std::vector<Step> split_moves(const std::vector<Step>& steps, int32_t limit, Point start) {
    std::vector<Step> out;
    out.reserve(steps.size());
    Point pen = start;
    for (const Step& s : steps) {
        if (s.op == Op::stitch || s.op == Op::jump) {
            const int64_t dx = int64_t(s.at.x) - pen.x, dy = int64_t(s.at.y) - pen.y;
            const int64_t m = std::max(std::llabs(dx), std::llabs(dy));
            const int64_t n = m <= limit ? 1 : (m + limit - 1) / limit;
            for (int64_t k = 1; k < n; ++k)
                out.push_back({s.op, {pen.x + share(dx, k, n), pen.y + share(dy, k, n)}});
            pen = s.at;
        }
        out.push_back({s.op, pen});
    }
    return out;
}

std::string sanitize_label(std::string_view label, size_t max_length) {
    std::string out;
    for (char c : label) {
        if (out.size() >= max_length) break;
        if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) out.push_back(c);
    }
    return out;
}

}  // namespace satinflow::machine
