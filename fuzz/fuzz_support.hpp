// What the harnesses share: the rule for failures, option variants picked
// from the input, and the run of a design through everything satinflow
// makes of it (check, design file, SVGs, stitches, machine files, preview).
//
// The rule for failures: InputError is the one way satinflow may refuse an
// input (the user is told what is wrong with it). Every other exception is
// a defect: it is not caught here, so it ends the run and libFuzzer reports
// it as a crash with the input that caused it. So does a broken invariant
// (FUZZ_CHECK), a sanitizer report, a run over -timeout or over
// -rss_limit_mb / -malloc_limit_mb (std::bad_alloc included: the limits
// keep every input small, so running out of memory is a finding too).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "satinflow/design.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"
#include "satinflow/image.hpp"
#include "satinflow/sew.hpp"

namespace satinflow::fuzz {

// Pixels an input image (or a rendering) may have: small, so that every
// run of the whole pipeline stays in milliseconds.
inline constexpr uint64_t max_pixels = uint64_t(1) << 16;

// Calls f(); true when it returned, false when it threw InputError.
template <class F>
bool accepted(F&& f) {
    try {
        f();
        return true;
    } catch (const InputError&) {
        return false;
    }
}

// Prints where and what, then aborts (libFuzzer keeps the input).
[[noreturn]] void violated(const char* file, int line, const char* what);

#define FUZZ_CHECK(condition) \
    ((condition) ? void(0) : ::satinflow::fuzz::violated(__FILE__, __LINE__, #condition))

// FNV-1a of the input: option variants depend on the input alone, so every
// finding replays with the options it was found with.
uint64_t input_hash(const uint8_t* data, size_t size);

// One of a few option sets of the command line (defaults, one layer, a
// threshold with invert, a colour count, another scale, the linear
// skeleton, the tangent rule), chosen by `h`; threads = 1, the load limit
// max_pixels.
DigitizeOptions digitize_variant(uint64_t h);
// Defaults, or a variant of the underlay, wide regions as fills, the
// reading order, chosen by `h`.
StitchOptions stitch_variant(uint64_t h);

// What `satinflow check` does with a design, the design file round trip
// (written, read back: the same design and the same text), the design SVG,
// and, when it is sewn, the stitch report and every machine file (each
// decoded again by the test suite's readers) and the preview. With
// `columns`, the Ink/Stitch SVG too, which lays the satin columns out as
// sewing does: only for designs of the sizes the pipeline makes (work in
// proportion to the outlines' lengths, as sewing is).
void check_design_outputs(const Design& design, const StitchOptions& stitch, bool columns = true);

// From a decoded image on, as `satinflow digitize` does it: digitize, sew,
// then check_design_outputs. InputError from digitizing (no shape, over the
// limit) ends it quietly.
void digitize_everything(const Image& image, const DigitizeOptions& options, const StitchOptions& stitch);

}  // namespace satinflow::fuzz
