#include "spheres.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

// The inner loops below are branch-free over structure-of-arrays data, so the
// compiler vectorizes them; on x86-64 GCC also emits an AVX2 version of each
// and picks one at load time (the default clone is the scalar/SSE2 fallback).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define HP_SIMD __attribute__((target_clones("avx2", "default")))
#else
#define HP_SIMD
#endif

namespace hp {
namespace {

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

// Does any of n spheres touch the primitive? Centres in the world; inv maps
// world -> primitive frame. Returns 1 if so (branch-free, vectorized).
inline __attribute__((always_inline)) int touches(int kind, const double* size, const double* inv,
                                                  const double* x, const double* y, const double* z, const double* r,
                                                  int n) {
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
            const double rr = r[i] + kSlack;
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
            const double rr = r[i] + kSlack;
            hit |= (dr * dr + dz * dz <= rr * rr);
        }
    } else {  // sphere: only its centre matters
        const double cx = -(m0 * m3 + m4 * m7 + m8 * m11);
        const double cy = -(m1 * m3 + m5 * m7 + m9 * m11);
        const double cz = -(m2 * m3 + m6 * m7 + m10 * m11);
        for (int i = 0; i < n; ++i) {
            const double dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
            const double rr = r[i] + size[0] + kSlack;
            hit |= (dx * dx + dy * dy + dz * dz <= rr * rr);
        }
    }
    return hit;
}

// touches() over a link's spheres, compiled per instruction set
HP_SIMD int anyTouches(int kind, const double* size, const double* inv, const double* x, const double* y,
                       const double* z, const double* r, int n) {
    return touches(kind, size, inv, x, y, z, r, n);
}

// centres of n spheres placed by the rigid transform m (3x4, row-major)
HP_SIMD void transformPoints(const double* m, const double* lx, const double* ly, const double* lz, double* x,
                             double* y, double* z, int n) {
    for (int i = 0; i < n; ++i) {
        x[i] = m[0] * lx[i] + m[1] * ly[i] + m[2] * lz[i] + m[3];
        y[i] = m[4] * lx[i] + m[5] * ly[i] + m[6] * lz[i] + m[7];
        z[i] = m[8] * lx[i] + m[9] * ly[i] + m[10] * lz[i] + m[11];
    }
}

// Per-thread scratch space, looked up once per check (thread_local access in a
// shared library is a function call).
struct Scratch {
    std::vector<Affine> anchors, frames;
    std::vector<double> buf;
    std::vector<int> na, nb;
    std::vector<char> placed;
    fcl::CollisionResultd result;
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

// Felzenszwalb and Huttenlocher's 1-D squared distance transform of n values
// (stride s) in place. Empty cells hold kFar, which never wins over an
// occupied one (0), so rows without any occupied cell stay about kFar.
constexpr double kFar = 1e30;

void distance1d(float* f, int n, std::size_t s, std::vector<double>& g, std::vector<int>& v,
                std::vector<double>& z) {
    g.resize(n);
    v.resize(n);
    z.resize(n + 1);
    for (int q = 0; q < n; ++q) g[q] = f[q * s];
    const double inf = std::numeric_limits<double>::infinity();
    int k = 0;
    v[0] = 0;
    z[0] = -inf;
    z[1] = inf;
    for (int q = 1; q < n; ++q) {
        double sp;
        while (true) {
            const int p = v[k];
            sp = ((g[q] + double(q) * q) - (g[p] + double(p) * p)) / (2.0 * (q - p));
            if (sp <= z[k]) {
                --k;  // never below 0: z[0] is -inf
                continue;
            }
            break;
        }
        ++k;
        v[k] = q;
        z[k] = sp;
        z[k + 1] = inf;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < q) ++k;
        const int p = v[k];
        f[q * s] = static_cast<float>(double(q - p) * (q - p) + g[p]);
    }
}

}  // namespace

// ---------------------------------------------------------------- VoxelField
VoxelField::VoxelField(const octomap::OcTree& tree) {
    res_ = tree.getResolution();
    double lo[3] = {std::numeric_limits<double>::infinity(), 0, 0}, hi[3] = {0, 0, 0};
    lo[1] = lo[2] = lo[0];
    hi[0] = hi[1] = hi[2] = -lo[0];
    struct Leaf {
        double c[3], s;
    };
    std::vector<Leaf> leaves;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
        if (!tree.isNodeOccupied(*it)) continue;
        Leaf l{{it.getX(), it.getY(), it.getZ()}, it.getSize()};
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], l.c[a] - 0.5 * l.s);
            hi[a] = std::max(hi[a], l.c[a] + 0.5 * l.s);
        }
        leaves.push_back(l);
    }
    if (leaves.empty()) return;
    for (int a = 0; a < 3; ++a) {
        lo_[a] = lo[a];
        n_[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / res_)));
    }
    const std::size_t total = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    occ_.assign(total, 0);
    for (const auto& l : leaves) {
        int i0[3], i1[3];
        for (int a = 0; a < 3; ++a) {
            i0[a] = std::max(0, static_cast<int>(std::lround((l.c[a] - 0.5 * l.s - lo_[a]) / res_)));
            i1[a] = std::min(n_[a], i0[a] + std::max(1, static_cast<int>(std::lround(l.s / res_))));
        }
        for (int k = i0[2]; k < i1[2]; ++k)
            for (int j = i0[1]; j < i1[1]; ++j)
                for (int i = i0[0]; i < i1[0]; ++i) occ_[index(i, j, k)] = 1;
    }
    // squared distance (cells) from each cell centre to the nearest occupied cell centre
    dist_.resize(total);
    for (std::size_t i = 0; i < total; ++i) dist_[i] = occ_[i] ? 0.0f : static_cast<float>(kFar);
    std::vector<double> d, z;
    std::vector<int> v;
    for (int k = 0; k < n_[2]; ++k)
        for (int j = 0; j < n_[1]; ++j) distance1d(&dist_[index(0, j, k)], n_[0], 1, d, v, z);
    for (int k = 0; k < n_[2]; ++k)
        for (int i = 0; i < n_[0]; ++i) distance1d(&dist_[index(i, 0, k)], n_[1], n_[0], d, v, z);
    for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i)
            distance1d(&dist_[index(i, j, 0)], n_[2], static_cast<std::size_t>(n_[0]) * n_[1], d, v, z);
    for (auto& x : dist_) x = static_cast<float>(std::sqrt(x) * res_);
}

bool VoxelField::touches(const double* c, double r) const {
    if (empty()) return false;
    int v[3];
    double off2 = 0.0, out2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double u = (c[a] - lo_[a]) / res_;
        v[a] = std::min(n_[a] - 1, std::max(0, static_cast<int>(std::floor(u))));
        const double e = c[a] - (lo_[a] + (v[a] + 0.5) * res_);
        off2 += e * e;
        // distance to the grid's box
        const double o = std::max({lo_[a] - c[a], c[a] - (lo_[a] + n_[a] * res_), 0.0});
        out2 += o * o;
    }
    const double rr = r + kSlack;
    if (out2 > rr * rr) return false;
    // cell centre cv, nearest occupied cell centre at distance d: the nearest
    // occupied cell is within |c - cv| + d of c and no nearer than
    // d - |c - cv| - (half the cell diagonal)
    const double off = std::sqrt(off2);
    const double d = dist_[index(v[0], v[1], v[2])];
    if (d - off - 0.8660254037844387 * res_ > rr) return false;
    if (off + d <= r) return true;
    // in between: look at every cell the sphere's bounding box meets
    int i0[3], i1[3];
    for (int a = 0; a < 3; ++a) {
        i0[a] = std::max(0, static_cast<int>(std::floor((c[a] - rr - lo_[a]) / res_)));
        i1[a] = std::min(n_[a] - 1, static_cast<int>(std::floor((c[a] + rr - lo_[a]) / res_)));
    }
    const double h[3] = {0.5 * res_, 0.5 * res_, 0.5 * res_};
    for (int k = i0[2]; k <= i1[2]; ++k)
        for (int j = i0[1]; j <= i1[1]; ++j)
            for (int i = i0[0]; i <= i1[0]; ++i) {
                if (!occupied(i, j, k)) continue;
                const double cc[3] = {lo_[0] + (i + 0.5) * res_, lo_[1] + (j + 0.5) * res_,
                                      lo_[2] + (k + 0.5) * res_};
                if (boxDist2(c[0], c[1], c[2], cc, h) <= rr * rr) return true;
            }
    return false;
}

// ---------------------------------------------------------------- SphereChecker
SphereChecker::SphereChecker(std::shared_ptr<const Robot> robot, const SphereModelSpec& model,
                             const std::vector<ObstacleSpec>& obstacles, const octomap::OcTree* octree,
                             std::shared_ptr<const fcl::CollisionGeometryd> octree_geometry)
    : robot_(std::move(robot)), self_pairs_(model.self_pairs), confirm_(model.confirm),
      octree_geom_(std::move(octree_geometry)) {
    const int nj = static_cast<int>(robot_->tree.parent.size());
    for (const auto& g : model.groups) {
        if (g.anchor < -1 || g.anchor >= nj) throw std::invalid_argument("sphere group " + g.link + ": anchor out of range");
        if (g.centres.size() != 3 * g.radii.size()) throw std::invalid_argument("sphere group " + g.link + ": 3 numbers per centre");
        if (g.radii.empty()) throw std::invalid_argument("sphere group " + g.link + ": no spheres");
        Group G;
        G.link = g.link;
        G.anchor = g.anchor;
        G.first = static_cast<int>(r_.size());
        G.count = static_cast<int>(g.radii.size());
        // bounding sphere: centre of the spheres' box, radius over every sphere
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a) lo[a] = hi[a] = g.centres[a];
        for (std::size_t s = 0; s < g.radii.size(); ++s) {
            if (!(g.radii[s] >= 0)) throw std::invalid_argument("sphere group " + g.link + ": negative radius");
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], g.centres[3 * s + a] - g.radii[s]);
                hi[a] = std::max(hi[a], g.centres[3 * s + a] + g.radii[s]);
            }
            lx_.push_back(g.centres[3 * s]);
            ly_.push_back(g.centres[3 * s + 1]);
            lz_.push_back(g.centres[3 * s + 2]);
            r_.push_back(g.radii[s]);
            sphere_anchor_.push_back(g.anchor);
        }
        for (int a = 0; a < 3; ++a) G.centre[a] = 0.5 * (lo[a] + hi[a]);
        G.radius = 0.0;
        for (std::size_t s = 0; s < g.radii.size(); ++s) {
            double d2 = 0.0;
            for (int a = 0; a < 3; ++a) d2 += std::pow(g.centres[3 * s + a] - G.centre[a], 2);
            G.radius = std::max(G.radius, std::sqrt(d2) + g.radii[s]);
        }
        for (std::size_t k = 0; k < robot_->names_.size(); ++k)
            if (robot_->names_[k] == g.link) G.meshes.push_back(static_cast<int>(k));
        if (g.anchor >= 0) moving_.push_back(static_cast<int>(groups_.size()));
        groups_.push_back(G);
    }
    for (const auto& p : self_pairs_)
        if (p.first < 0 || p.second < 0 || p.first >= static_cast<int>(groups_.size()) ||
            p.second >= static_cast<int>(groups_.size()))
            throw std::invalid_argument("sphere self pair out of range");

    for (const auto& o : obstacles) {
        Obstacle ob;
        ob.name = o.name;
        ob.pose = o.pose;
        const double* m = o.pose.m;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) ob.inv.m[4 * i + j] = m[4 * j + i];
            ob.inv.m[4 * i + 3] = -(m[i] * m[3] + m[4 + i] * m[7] + m[8 + i] * m[11]);
        }
        ob.size[0] = ob.size[1] = ob.size[2] = 0.0;
        for (std::size_t i = 0; i < o.shape.size.size() && i < 3; ++i) ob.size[i] = o.shape.size[i];
        for (int a = 0; a < 3; ++a) {
            ob.aabb_c[a] = o.shape.aabb_centre[a];
            ob.aabb_h[a] = o.shape.aabb_half[a];
        }
        {
            double h[3], centre[3], lc[3] = {0, 0, 0};
            for (int a = 0; a < 3; ++a) h[a] = o.shape.aabb_half[a];
            if (o.shape.kind == "mesh")
                for (int a = 0; a < 3; ++a) lc[a] = o.shape.aabb_centre[a];
            o.pose.apply(lc, centre);
            for (int i = 0; i < 3; ++i) {
                const double w = std::fabs(m[4 * i]) * h[0] + std::fabs(m[4 * i + 1]) * h[1] + std::fabs(m[4 * i + 2]) * h[2];
                ob.lo[i] = centre[i] - w - 1e-9;
                ob.hi[i] = centre[i] + w + 1e-9;
            }
        }
        if (o.shape.kind == "box") {
            ob.kind = kBox;
        } else if (o.shape.kind == "cylinder") {
            ob.kind = kCylinder;
        } else if (o.shape.kind == "sphere") {
            ob.kind = kSphere;
        } else {
            ob.kind = kMesh;
        }
        ob.geom = makeGeometry(o.shape);
        ob.tf = o.pose.toFcl();
        obstacles_.push_back(std::move(ob));
    }
    if (octree) {
        voxels_ = std::make_unique<VoxelField>(*octree);
        if (voxels_->empty()) voxels_.reset();
    }

    // spheres on the root's rigid body never move: decide them once
    const std::size_t ns = r_.size(), ng = groups_.size();
    std::vector<double> x(ns), y(ns), z(ns), bx(ng), by(ng), bz(ng);
    std::vector<double> q0(robot_->dof(), 0.0);
    place(q0.data(), bx.data(), by.data(), bz.data());
    for (std::size_t g = 0; g < ng; ++g) placeGroup(static_cast<int>(g), x.data(), y.data(), z.data());
    for (std::size_t g = 0; g < ng; ++g) {
        if (groups_[g].anchor >= 0) continue;
        int s;
        std::vector<Affine> frames;
        bool placed = false;
        for (const auto& o : obstacles_)
            if (groupHitsObstacle(static_cast<int>(g), o, x.data(), y.data(), z.data(), &s) &&
                (!confirm_ || meshTouches(groups_[g], o.geom.get(), o.tf, q0.data(), frames, placed)))
                static_collisions_.push_back(groups_[g].link + " (sphere " + std::to_string(s - groups_[g].first) +
                                             ") touches " + o.name);
        if (voxels_)
            for (int i = groups_[g].first; i < groups_[g].first + groups_[g].count; ++i) {
                const double c[3] = {x[i], y[i], z[i]};
                if (voxels_->touches(c, r_[i])) {
                    if (confirm_ && !meshTouches(groups_[g], octree_geom_.get(), fcl::Transform3d::Identity(),
                                                 q0.data(), frames, placed))
                        break;
                    static_collisions_.push_back(groups_[g].link + " (sphere " + std::to_string(i - groups_[g].first) +
                                                 ") touches the octomap");
                    break;
                }
            }
    }
}

void SphereChecker::place(const double* q, double* bx, double* by, double* bz) const {
    const int nj = static_cast<int>(robot_->tree.parent.size());
    std::vector<Affine>& anc = scratch().anchors;
    anc.resize(nj + 1);
    robot_->anchors(q, anc.data());
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        const double* m = anc[groups_[g].anchor < 0 ? nj : groups_[g].anchor].m;
        const double* c = groups_[g].centre;
        bx[g] = m[0] * c[0] + m[1] * c[1] + m[2] * c[2] + m[3];
        by[g] = m[4] * c[0] + m[5] * c[1] + m[6] * c[2] + m[7];
        bz[g] = m[8] * c[0] + m[9] * c[1] + m[10] * c[2] + m[11];
    }
}

void SphereChecker::placeGroup(int g, double* x, double* y, double* z) const {
    const int nj = static_cast<int>(robot_->tree.parent.size());
    const Group& G = groups_[g];
    const double* m = scratch().anchors[G.anchor < 0 ? nj : G.anchor].m;
    const int a = G.first;
    transformPoints(m, lx_.data() + a, ly_.data() + a, lz_.data() + a, x + a, y + a, z + a, G.count);
}

bool SphereChecker::groupHitsObstacle(int g, const Obstacle& o, const double* x, const double* y, const double* z,
                                      int* sphere) const {
    const Group& G = groups_[g];
    const int a = G.first, n = G.count;
    if (o.kind != kMesh) {
        if (!anyTouches(o.kind, o.size, o.inv.m, x + a, y + a, z + a, r_.data() + a, n)) return false;
        for (int i = a; i < a + n; ++i)  // which one (rare: only on a hit)
            if (touches(o.kind, o.size, o.inv.m, x + i, y + i, z + i, r_.data() + i, 1)) {
                *sphere = i;
                return true;
            }
        return false;
    }
    static const fcl::CollisionRequestd request;
    fcl::CollisionResultd& result = scratch().result;
    const fcl::Transform3d otf = o.pose.toFcl();
    for (int i = a; i < a + n; ++i) {
        // the mesh's bounding box first
        const double p[3] = {x[i], y[i], z[i]};
        double local[3];
        o.inv.apply(p, local);
        const double rr = r_[i] + kSlack;
        if (boxDist2(local[0], local[1], local[2], o.aabb_c, o.aabb_h) > rr * rr) continue;
        fcl::Sphered ball(r_[i] + kSlack);
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = fcl::Vector3d(p[0], p[1], p[2]);
        result.clear();
        if (fcl::collide(&ball, tf, o.geom.get(), otf, request, result) > 0) {
            *sphere = i;
            return true;
        }
    }
    return false;
}

bool SphereChecker::meshesTouch(const Group& a, const Group& b, const double* q, std::vector<Affine>& frames,
                                bool& placed) const {
    if (a.meshes.empty() || b.meshes.empty()) return true;  // nothing finer to ask: the spheres decide
    if (!placed) {
        frames.resize(robot_->nFrames());
        robot_->frames(q, frames.data());
        placed = true;
    }
    static const fcl::CollisionRequestd request;
    fcl::CollisionResultd& result = scratch().result;
    for (int i : a.meshes)
        for (int j : b.meshes) {
            result.clear();
            if (fcl::collide(robot_->geoms_[i].get(), frames[i].toFcl(), robot_->geoms_[j].get(), frames[j].toFcl(),
                             request, result) > 0)
                return true;
        }
    return false;
}

bool SphereChecker::meshTouches(const Group& a, const fcl::CollisionGeometryd* geom, const fcl::Transform3d& tf,
                                const double* q, std::vector<Affine>& frames, bool& placed) const {
    if (!placed) {
        frames.resize(robot_->nFrames());
        robot_->frames(q, frames.data());
        placed = true;
    }
    if (a.meshes.empty()) return true;  // nothing finer to ask: the spheres decide
    static const fcl::CollisionRequestd request;
    fcl::CollisionResultd& result = scratch().result;
    for (int i : a.meshes) {
        result.clear();
        if (fcl::collide(robot_->geoms_[i].get(), frames[i].toFcl(), geom, tf, request, result) > 0) return true;
    }
    return false;
}

template <bool Describe>
bool SphereChecker::collides(const double* q, std::string* what) const {
    const std::size_t ns = r_.size(), ng = groups_.size();
    Scratch& scr = scratch();
    std::vector<double>& buf = scr.buf;
    buf.resize(3 * ns + 3 * ng);
    double* x = buf.data();
    double* y = x + ns;
    double* z = y + ns;
    double* bx = z + ns;
    double* by = bx + ng;
    double* bz = by + ng;
    place(q, bx, by, bz);
    const double* r = r_.data();
    bool frames_placed = false;  // the meshes' frames, for confirming a sphere hit
    // a link's spheres are placed when its bounding sphere first meets something
    std::vector<char>& placed = scr.placed;
    placed.assign(ng, 0);
    auto ensure = [&](int g) {
        if (!placed[g]) {
            placeGroup(g, x, y, z);
            placed[g] = 1;
        }
    };

    for (const auto& o : obstacles_) {
        for (int g : moving_) {
            const Group& G = groups_[g];
            // the link's bounding sphere first: against the obstacle's world box, then its own shape
            {
                const double c[3] = {bx[g], by[g], bz[g]};
                double d2 = 0.0;
                for (int a = 0; a < 3; ++a) {
                    const double e = std::max({o.lo[a] - c[a], c[a] - o.hi[a], 0.0});
                    d2 += e * e;
                }
                if (d2 > (G.radius + kSlack) * (G.radius + kSlack)) continue;
            }
            if (o.kind != kMesh) {
                if (!touches(o.kind, o.size, o.inv.m, bx + g, by + g, bz + g, &G.radius, 1)) continue;
            } else {
                const double p[3] = {bx[g], by[g], bz[g]};
                double local[3];
                o.inv.apply(p, local);
                const double rr = G.radius + kSlack;
                if (boxDist2(local[0], local[1], local[2], o.aabb_c, o.aabb_h) > rr * rr) continue;
            }
            int s;
            ensure(g);
            if (groupHitsObstacle(g, o, x, y, z, &s) &&
                (!confirm_ || meshTouches(G, o.geom.get(), o.tf, q, scr.frames, frames_placed))) {
                if (Describe) *what = G.link + " (sphere " + std::to_string(s - G.first) + ") touches " + o.name;
                return true;
            }
        }
    }
    if (voxels_) {
        for (int g : moving_) {
            const Group& G = groups_[g];
            const double bc[3] = {bx[g], by[g], bz[g]};
            if (!voxels_->touches(bc, G.radius)) continue;
            ensure(g);
            for (int i = G.first; i < G.first + G.count; ++i) {
                const double c[3] = {x[i], y[i], z[i]};
                if (voxels_->touches(c, r[i])) {
                    if (confirm_ && !meshTouches(G, octree_geom_.get(), fcl::Transform3d::Identity(), q, scr.frames,
                                                 frames_placed))
                        break;  // this link's meshes are clear of the octree
                    if (Describe) *what = G.link + " (sphere " + std::to_string(i - G.first) + ") touches the octomap";
                    return true;
                }
            }
        }
    }
    // Self-collision: links of one robot sit closer to each other (adjacent
    // links, a tucked arm) than the spheres' outward slack, so a sphere hit
    // between two links is confirmed on their meshes. A miss needs no
    // confirmation: the spheres cover the meshes.
    std::vector<Affine>& frames = scr.frames;
    for (const auto& p : self_pairs_) {
        const Group& A = groups_[p.first];
        const Group& B = groups_[p.second];
        const double dx = bx[p.first] - bx[p.second], dy = by[p.first] - by[p.second], dz = bz[p.first] - bz[p.second];
        const double rr = A.radius + B.radius + kSlack;
        if (dx * dx + dy * dy + dz * dz > rr * rr) continue;
        ensure(p.first);
        ensure(p.second);
        // each link's spheres that reach the other's bounding sphere, then those against each other
        std::vector<int>& na = scr.na;
        std::vector<int>& nb = scr.nb;
        na.clear();
        nb.clear();
        for (int i = A.first; i < A.first + A.count; ++i) {
            const double ex = x[i] - bx[p.second], ey = y[i] - by[p.second], ez = z[i] - bz[p.second];
            const double er = r[i] + B.radius + kSlack;
            if (ex * ex + ey * ey + ez * ez <= er * er) na.push_back(i);
        }
        if (na.empty()) continue;
        for (int j = B.first; j < B.first + B.count; ++j) {
            const double ex = x[j] - bx[p.first], ey = y[j] - by[p.first], ez = z[j] - bz[p.first];
            const double er = r[j] + A.radius + kSlack;
            if (ex * ex + ey * ey + ez * ez <= er * er) nb.push_back(j);
        }
        bool hit = false;
        for (std::size_t u = 0; !hit && u < na.size(); ++u)
            for (std::size_t v = 0; !hit && v < nb.size(); ++v) {
                const int i = na[u], j = nb[v];
                const double ex = x[i] - x[j], ey = y[i] - y[j], ez = z[i] - z[j];
                const double er = r[i] + r[j] + kSlack;
                hit = ex * ex + ey * ey + ez * ez <= er * er;
            }
        if (!hit || (confirm_ && !meshesTouch(A, B, q, frames, frames_placed))) continue;
        if (Describe) *what = A.link + " touches " + B.link;
        return true;
    }
    return false;
}

bool SphereChecker::isValid(const double* q) const {
    if (!static_collisions_.empty()) return false;
    return !collides<false>(q, nullptr);
}

std::optional<std::string> SphereChecker::contact(const double* q) const {
    if (!static_collisions_.empty()) return static_collisions_.front();
    std::string what;
    if (collides<true>(q, &what)) return what;
    return std::nullopt;
}

int SphereChecker::firstInvalid(const double* qs, int k, int* checked) const {
    const int dof = robot_->dof();
    for (int i = 0; i < k; ++i) {
        ++*checked;
        if (!isValid(qs + static_cast<std::size_t>(i) * dof)) return i;
    }
    return k;
}

}  // namespace hp
