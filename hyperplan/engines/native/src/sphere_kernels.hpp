// What the sphere checker's two halves share: the boolean tests (spheres.cpp)
// and the clearance that certifies stretches of a motion (clearance.cpp).
#pragma once

#include <algorithm>
#include <cmath>

// The inner loops over the spheres are branch-free over structure-of-arrays
// data, so the compiler vectorizes them; on x86-64 GCC also emits an AVX2
// version of each and picks one at load time (the default clone is the
// scalar/SSE2 fallback).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define HP_SIMD __attribute__((target_clones("avx2", "default")))
#else
#define HP_SIMD
#endif

namespace hp {
namespace spheres_detail {

// Spheres get this much slack, so rounding can never call touching shapes apart.
constexpr double kSlack = 1e-9;

enum Kind { kBox = 0, kCylinder = 1, kSphere = 2, kMesh = 3 };

// Squared distance from p (obstacle frame) to a box of half extents h centred at c.
inline double boxDist2(double px, double py, double pz, const double* c, const double* h) {
    const double dx = std::max(std::fabs(px - c[0]) - h[0], 0.0);
    const double dy = std::max(std::fabs(py - c[1]) - h[1], 0.0);
    const double dz = std::max(std::fabs(pz - c[2]) - h[2], 0.0);
    return dx * dx + dy * dy + dz * dz;
}

}  // namespace spheres_detail
}  // namespace hp
