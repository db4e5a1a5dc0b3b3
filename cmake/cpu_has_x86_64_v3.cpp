// Exits 0 when this processor (and its operating system) runs x86-64-v3 code:
// AVX, AVX2, BMI1, BMI2, F16C, FMA, LZCNT, MOVBE and the YMM state saved.
// Built and run by CMakeLists.txt with the compiler's default target.
#include <cpuid.h>

int main() {
    unsigned a, b, c, d;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return 1;
    const bool fma = c >> 12 & 1, movbe = c >> 22 & 1, osxsave = c >> 27 & 1, avx = c >> 28 & 1,
               f16c = c >> 29 & 1;
    if (!(fma && movbe && osxsave && avx && f16c)) return 1;
    unsigned xcr0_lo, xcr0_hi;
    __asm__("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
    if ((xcr0_lo & 6) != 6) return 1;  // SSE and AVX state
    if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return 1;
    const bool bmi1 = b >> 3 & 1, avx2 = b >> 5 & 1, bmi2 = b >> 8 & 1;
    if (!(bmi1 && avx2 && bmi2)) return 1;
    if (!__get_cpuid(0x80000001, &a, &b, &c, &d)) return 1;
    const bool lzcnt = c >> 5 & 1;
    return lzcnt ? 0 : 1;
}
