// Machine embroidery files from a stitch plan: Tajima DST, Melco EXP, Janome
// JEF, Brother PES (version 1, with its PEC block) and a plain CSV listing.
// Byte layouts follow ../shared/reference/embroidery.md.
//
// Rules shared by the machine formats:
// - The design is centred on the centre of the bounding box of its stitch
//   and jump positions (trims and colour changes do not move the needle;
//   their `at` is ignored). The needle starts at that centre.
// - Absolute positions are rounded to 0.1 mm (half away from zero), then
//   differences are taken, so rounding never accumulates. DST, EXP and JEF
//   store y up (y is negated), PES/PEC store y down.
// - A move longer than the format's limit per axis (DST 121, EXP and JEF 127,
//   PEC 2047, in 0.1 mm) becomes n = ceil(max(|dx|, |dy|) / limit) moves of
//   the same kind (a long stitch several stitches, a long jump several
//   jumps), in the file's own frame: the k-th ends at start + d*k/n per
//   axis, rounded half away from zero.
// - One colour block per colour change plus one; block i takes threads[i],
//   and black where the plan names fewer threads than blocks.
// - InputError for more than 255 colour changes, for a position that is not
//   finite or more than 1600 mm from the centre.
// - The same plan always gives the same bytes (no clock, no locale).
#pragma once

#include <string>
#include <vector>

#include "satinflow/stitch.hpp"

namespace satinflow {

// Tajima DST: the 512-byte header (label: the ASCII letters and digits of
// `label`, at most 16), then 3-byte records, a trim as three jumps
// (+2,+2)(-4,-4)(+2,+2), a colour change 00 00 C3, END 00 00 F3 once.
std::string dst_bytes(const StitchPlan& plan, const std::string& label);

// Melco EXP: no header; 2-byte stitches, 80 04 jumps, 80 01 00 00 colour
// changes, 80 80 07 00 trims, no end record.
std::string exp_bytes(const StitchPlan& plan);

// Janome JEF: header (date fixed at "20000101000000", so files are
// reproducible), the smallest hoop that fits, edge distances to the hoops,
// one palette index per colour block into the 78-colour JEF set (nearest in
// CIE Lab, the next nearest where that would repeat the block before), then
// stitches, 80 02 jumps, 80 01 colour changes, trims as 3 x 80 02 00 00,
// end 80 10.
std::string jef_bytes(const StitchPlan& plan);

// Brother PES version 1: the PES part (CEmbOne with the bounds and transform,
// CSewSeg with the stitch and jump runs per colour) and the PEC block the
// machines sew from: header (label: at most 8 ASCII letters and digits,
// colours as indices 1..64 into the PEC palette, nearest in CIE Lab), the
// leading jump to the design's origin, the stitch records, the end FF, and
// ncolours + 1 thumbnails of 48 x 38 pixels (the whole design, then each
// colour block).
std::string pes_bytes(const StitchPlan& plan, const std::string& label);

// The plan as CSV, one line per command, in the plan's own coordinates:
// the header line "index,command,role,x_mm,y_mm", then e.g.
// "0,jump,jump,10.5,3". Numbers are the shortest decimal (point, never a
// comma) that reads back to the same double.
std::string stitch_csv(const StitchPlan& plan);

// Writes <dir>/<stem>.<format> for each name in `formats` ("dst", "pes",
// "jef", "exp", "csv") with write_file_atomic, creating `dir` if needed. The
// stem is the DST and PES label. Every file is encoded before any is
// written, so an InputError (an unknown format name included) leaves no
// file behind; OutputError when a file cannot be written.
void write_machine_files(const std::string& dir, const std::string& stem, const StitchPlan& plan,
                         const std::vector<std::string>& formats);

}  // namespace satinflow
