// Two doubles side by side (GCC's vector extension; SSE2 on x86-64): the
// hot per-point loops of the curve fits run two points at once, each lane
// doing the same operations in the same order as the scalar code, so the
// results are the same bits.
#pragma once

#include "satinflow/geometry.hpp"

namespace satinflow {

typedef double Pair __attribute__((vector_size(16)));
// Four doubles (one AVX register; two SSE2 ones where there is no AVX), and
// the lane masks their comparisons give.
typedef double Quad __attribute__((vector_size(32)));
typedef long long QuadMask __attribute__((vector_size(32)));

// The x and the y coordinates of two points.
inline Pair xs(Vec2 a, Vec2 b) { return Pair{a.x, b.x}; }
inline Pair ys(Vec2 a, Vec2 b) { return Pair{a.y, b.y}; }

// The x and the y coordinates of four consecutive points.
inline Quad xs4(const Vec2* p) { return Quad{p[0].x, p[1].x, p[2].x, p[3].x}; }
inline Quad ys4(const Vec2* p) { return Quad{p[0].y, p[1].y, p[2].y, p[3].y}; }

}  // namespace satinflow
