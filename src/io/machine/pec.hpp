// The PEC block, the part of a PES file that Brother machines sew from.
#pragma once

#include <string>
#include <vector>

#include "io/machine/encoding.hpp"

namespace satinflow::machine {

inline constexpr size_t pec_header_size = 512;

// From "LA:" to the last thumbnail. `enc` is y down; `palette` holds one PEC
// index (1..64) per colour block.
std::string pec_block(const EncodedPlan& enc, const std::vector<int>& palette, const std::string& label);

}  // namespace satinflow::machine
