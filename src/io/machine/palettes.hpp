// The fixed thread palettes of the JEF and PEC formats, and the choice of
// palette entry for a thread colour (nearest in CIE Lab, Delta E 1976).
#pragma once

#include <vector>

#include "satinflow/stitch.hpp"

namespace satinflow::machine {

// Index 1..64 of the PEC palette entry nearest to the thread's colour.
int pec_palette_index(const Thread& thread);

// One JEF palette index (1..78) per colour block: the nearest entry, or the
// next nearest where the nearest equals the previous block's index, so that
// no two consecutive blocks share an index (the machine would not stop).
std::vector<int> jef_palette_indices(const std::vector<Thread>& block_threads);

}  // namespace satinflow::machine
