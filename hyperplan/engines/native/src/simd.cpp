#include "simd.hpp"

#include <cmath>
#include <cstddef>

namespace hp {

HP_SIMD void sinCos(const double* __restrict x, int n, double* __restrict s, double* __restrict c) {
    constexpr double kTwoOverPi = 0.63661977236758134308;
    // pi/2 as a head of 33 significant bits and the rest (Cody and Waite): k * head is exact for
    // |k| < 2^20, and x - k * head then too, so r is off only by the rounding of k * tail
    constexpr double kHead = 1.57079632673412561417e+00;
    constexpr double kTail = 6.07710050650619224932e-11;
    for (int i = 0; i < n; ++i) {
        const double k = std::nearbyint(x[i] * kTwoOverPi);
        const double r = (x[i] - k * kHead) - k * kTail;  // |r| <= pi/4 (and a rounding)
        const double r2 = r * r;
        // Taylor series to r^17 and r^18: on |r| <= pi/4 the terms left out are below 1e-19
        double ps = 1.0 / 355687428096000.0;  // 1/17!
        ps = ps * r2 - 1.0 / 1307674368000.0;
        ps = ps * r2 + 1.0 / 6227020800.0;
        ps = ps * r2 - 1.0 / 39916800.0;
        ps = ps * r2 + 1.0 / 362880.0;
        ps = ps * r2 - 1.0 / 5040.0;
        ps = ps * r2 + 1.0 / 120.0;
        ps = ps * r2 - 1.0 / 6.0;
        const double sr = r + r * r2 * ps;
        double pc = -1.0 / 6402373705728000.0;  // -1/18!
        pc = pc * r2 + 1.0 / 20922789888000.0;
        pc = pc * r2 - 1.0 / 87178291200.0;
        pc = pc * r2 + 1.0 / 479001600.0;
        pc = pc * r2 - 1.0 / 3628800.0;
        pc = pc * r2 + 1.0 / 40320.0;
        pc = pc * r2 - 1.0 / 720.0;
        pc = pc * r2 + 1.0 / 24.0;
        const double cr = 1.0 - 0.5 * r2 + r2 * r2 * pc;
        // the quadrant k mod 4 in floating point: before AVX-512 x86 has no vector conversion
        // from double to a 64-bit integer, and one would stop the loop from vectorizing
        const double m = k - 4.0 * std::floor(0.25 * k);
        const bool swap = (m == 1.0) | (m == 3.0);
        const double ss = swap ? cr : sr, cc = swap ? sr : cr;
        s[i] = m >= 2.0 ? -ss : ss;
        c[i] = (m == 1.0) | (m == 2.0) ? -cc : cc;
    }
}

HP_SIMD void leafDistances16(const double* __restrict cols, const double* __restrict q, unsigned int dim,
                             double* __restrict out) {
    // four vectors of four sums, written out: left to itself GCC unrolls the 16 lanes and
    // shuffles them through the registers
    typedef double V4 __attribute__((vector_size(32)));
    V4 acc[4] = {};
    for (unsigned int d = 0; d < dim; ++d) {
        const double* c = cols + 16 * static_cast<std::size_t>(d);
        const double qd = q[d];
        for (int j = 0; j < 4; ++j) {
            V4 v;
            __builtin_memcpy(&v, c + 4 * j, sizeof v);
            const V4 e = v - qd;
            acc[j] += e * e;
        }
    }
    __builtin_memcpy(out, acc, sizeof acc);
}

HP_SIMD void leafDistances16f(const float* __restrict cols, const float* __restrict q, unsigned int dim,
                              float* __restrict out) {
    typedef float V8 __attribute__((vector_size(32)));
    V8 acc[2] = {};
    for (unsigned int d = 0; d < dim; ++d) {
        const float* c = cols + 16 * static_cast<std::size_t>(d);
        const float qd = q[d];
        for (int j = 0; j < 2; ++j) {
            V8 v;
            __builtin_memcpy(&v, c + 8 * j, sizeof v);
            const V8 e = v - qd;
            acc[j] += e * e;
        }
    }
    __builtin_memcpy(out, acc, sizeof acc);
}

}  // namespace hp
