// Doubles side by side (GCC's vector extension: SSE2, AVX or AVX-512 on
// x86-64): the hot per-point loops of the curve fits, the nearest-point
// searches and the mapping run several points at once, each lane doing the
// same operations in the same order as one point alone.
#pragma once

#include "satinflow/geometry.hpp"

namespace satinflow {

// Four doubles (one AVX register; two SSE2 ones where there is no AVX), and
// the lane masks their comparisons give.
typedef double Quad __attribute__((vector_size(32)));
typedef long long QuadMask __attribute__((vector_size(32)));

// Eight doubles (one AVX-512 register, or two AVX ones side by side: the
// two halves are independent, which hides latency), and their lane masks.
typedef double Oct __attribute__((vector_size(64)));
typedef long long OctMask __attribute__((vector_size(64)));

}  // namespace satinflow
