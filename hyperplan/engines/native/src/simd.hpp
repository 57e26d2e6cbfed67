// What the native engine's vectorized loops share: the instruction-set
// dispatch and the sines and cosines of many angles at once.
#pragma once

// The inner loops marked HP_SIMD are branch-free over contiguous data, so the
// compiler vectorizes them; on x86-64 GCC also emits an AVX2 version of each
// and picks one at load time (the default clone is the scalar/SSE2 fallback).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define HP_SIMD __attribute__((target_clones("avx2", "default")))
#else
#define HP_SIMD
#endif

namespace hp {

// s[i] = sin(x[i]), c[i] = cos(x[i]) for n angles, within 2.3e-16 of libm's
// for |x| < 1e5 (a joint angle is at most a few turns). One vectorized pass:
// forward kinematics takes a sine and a cosine per revolute joint per check,
// and libm's sincos, one angle per call, was 5 % of a plan's time.
void sinCos(const double* x, int n, double* s, double* c);

// out[i] = sum over d < dim, in that order, of (cols[d * 16 + i] - q[d])^2 for the 16 points of a
// k-d tree leaf stored axis by axis: the sums stay in registers across the axes.
void leafDistances16(const double* cols, const double* q, unsigned int dim, double* out);
// the same in single precision
void leafDistances16f(const float* cols, const float* q, unsigned int dim, float* out);

}  // namespace hp
