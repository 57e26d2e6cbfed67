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

// Does any of n spheres, grown by pad, touch the primitive (box, cylinder or
// sphere)? Centres in the world; inv maps world -> primitive frame. Returns 1
// if so (branch-free, vectorized).
inline __attribute__((always_inline)) int touches(int kind, const double* size, const double* inv,
                                                  const double* x, const double* y, const double* z, const double* r,
                                                  int n, double pad = kSlack) {
    int hit = 0;
    const double m0 = inv[0], m1 = inv[1], m2 = inv[2], m3 = inv[3];
    const double m4 = inv[4], m5 = inv[5], m6 = inv[6], m7 = inv[7];
    const double m8 = inv[8], m9 = inv[9], m10 = inv[10], m11 = inv[11];
    if (kind == kBox) {
        const double hx = 0.5 * size[0], hy = 0.5 * size[1], hz = 0.5 * size[2];
        for (int i = 0; i < n; ++i) {
            const double px = m0 * x[i] + m1 * y[i] + m2 * z[i] + m3;
            const double py = m4 * x[i] + m5 * y[i] + m6 * z[i] + m7;
            const double pz = m8 * x[i] + m9 * y[i] + m10 * z[i] + m11;
            const double dx = std::max(std::fabs(px) - hx, 0.0);
            const double dy = std::max(std::fabs(py) - hy, 0.0);
            const double dz = std::max(std::fabs(pz) - hz, 0.0);
            const double rr = r[i] + pad;
            hit |= (dx * dx + dy * dy + dz * dz <= rr * rr);
        }
    } else if (kind == kCylinder) {
        const double rad = size[0], hl = 0.5 * size[1];
        for (int i = 0; i < n; ++i) {
            const double px = m0 * x[i] + m1 * y[i] + m2 * z[i] + m3;
            const double py = m4 * x[i] + m5 * y[i] + m6 * z[i] + m7;
            const double pz = m8 * x[i] + m9 * y[i] + m10 * z[i] + m11;
            const double dr = std::max(std::sqrt(px * px + py * py) - rad, 0.0);
            const double dz = std::max(std::fabs(pz) - hl, 0.0);
            const double rr = r[i] + pad;
            hit |= (dr * dr + dz * dz <= rr * rr);
        }
    } else {  // sphere: only its centre matters
        const double cx = -(m0 * m3 + m4 * m7 + m8 * m11);
        const double cy = -(m1 * m3 + m5 * m7 + m9 * m11);
        const double cz = -(m2 * m3 + m6 * m7 + m10 * m11);
        for (int i = 0; i < n; ++i) {
            const double dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
            const double rr = r[i] + size[0] + pad;
            hit |= (dx * dx + dy * dy + dz * dz <= rr * rr);
        }
    }
    return hit;
}

}  // namespace spheres_detail
}  // namespace hp
