// Doubles side by side (GCC's vector extension: SSE2 or AVX on x86-64): the
// hot per-point loops of the curve fits and nearest-point searches run
// several points (or a point's x and y) at once, each lane doing the same
// operations in the same order as the scalar code, so the results are the
// same bits.
#pragma once

#include "satinflow/geometry.hpp"

namespace satinflow {

typedef double Pair __attribute__((vector_size(16)));
// Four doubles (one AVX register; two SSE2 ones where there is no AVX), and
// the lane masks their comparisons give.
typedef double Quad __attribute__((vector_size(32)));
typedef long long QuadMask __attribute__((vector_size(32)));

// The x and the y coordinates of four consecutive points.
inline Quad xs4(const Vec2* p) { return Quad{p[0].x, p[1].x, p[2].x, p[3].x}; }
inline Quad ys4(const Vec2* p) { return Quad{p[0].y, p[1].y, p[2].y, p[3].y}; }

// Eight doubles (one AVX-512 register, or two AVX ones side by side: the
// two halves are independent, which hides latency), and their lane masks.
typedef double Oct __attribute__((vector_size(64)));
typedef long long OctMask __attribute__((vector_size(64)));

// C'(t) and C''(t) at several parameters (a Quad or an Oct of them), lane by
// lane what Bezier::derivative and Bezier::second_derivative compute (the
// same operations in the same order).
template <class V>
struct DerivativesOf {
    V d1x, d1y, d2x, d2y;
};
template <class V>
inline DerivativesOf<V> derivatives_of(const Bezier& c, V t) {
    const Vec2 a0 = c.p[1] - c.p[0], a1 = c.p[2] - c.p[1], a2 = c.p[3] - c.p[2];
    const Vec2 s0 = c.p[2] - c.p[1] * 2.0 + c.p[0], s1 = c.p[3] - c.p[2] * 2.0 + c.p[1];
    const V u = 1.0 - t;
    const V w0 = 3.0 * u * u, w1 = 6.0 * u * t, w2 = 3.0 * t * t;
    const V v0 = 6.0 * (1.0 - t), v1 = 6.0 * t;
    return {a0.x * w0 + a1.x * w1 + a2.x * w2, a0.y * w0 + a1.y * w1 + a2.y * w2, s0.x * v0 + s1.x * v1,
            s0.y * v0 + s1.y * v1};
}

}  // namespace satinflow
