// Exits 0 when this processor (and its operating system) runs x86-64-v4 code:
// x86-64-v3 (cpu_has_x86_64_v3.cpp checks it first) plus AVX512F, AVX512BW,
// AVX512CD, AVX512DQ, AVX512VL and the opmask and ZMM state saved.
// Built and run by CMakeLists.txt with the compiler's default target.
#include <cpuid.h>

int main() {
    unsigned a, b, c, d;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return 1;
    const bool osxsave = c >> 27 & 1;
    if (!osxsave) return 1;
    unsigned xcr0_lo, xcr0_hi;
    __asm__("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
    if ((xcr0_lo & 0xe6) != 0xe6) return 1;  // SSE, AVX, opmask, ZMM_Hi256 and Hi16_ZMM state
    if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return 1;
    const bool f = b >> 16 & 1, dq = b >> 17 & 1, cd = b >> 28 & 1, bw = b >> 30 & 1, vl = b >> 31 & 1;
    return f && dq && cd && bw && vl ? 0 : 1;
}
