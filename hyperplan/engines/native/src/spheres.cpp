#include "spheres.hpp"

#include "simd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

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

// Does any of na spheres touch any of nb others, with pad of slack between them? Every pair,
// branch-free (most pairs tested miss, so an early exit would save little and mispredict often);
// vectorized over the second set.
HP_SIMD int anyPairTouches(const double* ax, const double* ay, const double* az, const double* ar, int na,
                           const double* __restrict bx, const double* __restrict by, const double* __restrict bz,
                           const double* __restrict br, int nb, double pad) {
    int hit = 0;
    for (int i = 0; i < na; ++i) {
        const double x = ax[i], y = ay[i], z = az[i], r = ar[i];
        for (int j = 0; j < nb; ++j) {
            const double ex = x - bx[j], ey = y - by[j], ez = z - bz[j];
            const double er = r + br[j] + pad;
            hit |= ex * ex + ey * ey + ez * ez <= er * er;
        }
    }
    return hit;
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

// gap[k] = squared distance from bounding sphere centre k to the box [lo, hi] minus its squared
// radius (with slack): <= 0 where they meet. Arithmetic only, so the loop vectorizes.
HP_SIMD void boundGaps(const double* lo, const double* hi, const double* __restrict x, const double* __restrict y,
                       const double* __restrict z, const double* __restrict r, int n, double* __restrict gap) {
    const double l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
    for (int k = 0; k < n; ++k) {
        const double ex = std::max(std::max(l0 - x[k], x[k] - h0), 0.0);
        const double ey = std::max(std::max(l1 - y[k], y[k] - h1), 0.0);
        const double ez = std::max(std::max(l2 - z[k], z[k] - h2), 0.0);
        const double rr = r[k] + kSlack;
        gap[k] = ex * ex + ey * ey + ez * ez - rr * rr;
    }
}

// Per-thread scratch space, looked up once per check (thread_local access in a
// shared library is a function call).
struct Scratch {
    std::vector<Affine> anchors, frames;
    std::vector<double> bounds, buf;
    std::vector<char> placed;
    std::vector<int> na, nb;
    std::vector<int> pairs;    // (obstacle, link) pairs whose bounds meet, as obstacle * links + link
    std::vector<SphereHit> pending;  // sphere hits waiting for their mesh confirmation
    fcl::CollisionResultd result;
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

// Does the ball (centre p in the world, radius r) touch the mesh obstacle? Its bounding box
// (obstacle frame: inv maps the world there; centre aabb_c, half extents aabb_h) first, then FCL.
bool ballTouchesMesh(const double* p, double r, const Affine& inv, const double* aabb_c, const double* aabb_h,
                     const fcl::CollisionGeometryd* geom, const fcl::Transform3d& tf) {
    double local[3];
    inv.apply(p, local);
    if (boxDist2(local[0], local[1], local[2], aabb_c, aabb_h) > r * r) return false;
    static const fcl::CollisionRequestd request;
    fcl::CollisionResultd& result = scratch().result;
    fcl::Sphered ball(r);
    fcl::Transform3d at = fcl::Transform3d::Identity();
    at.translation() = fcl::Vector3d(p[0], p[1], p[2]);
    result.clear();
    return fcl::collide(&ball, at, geom, tf, request, result) > 0;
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


// A link's spheres are grouped into clusters of at most kLeaf nearby spheres,
// each with a bounding sphere: a check places and tests a cluster's spheres
// only when its bound meets something. 8 spheres are two AVX2 steps.
constexpr int kLeaf = 8;

// Splits the spheres order[lo, hi) (indices into centres, 3 per sphere) into
// leaves of at most kLeaf, halving at the median of the widest axis of their
// centres; appends the leaves' ranges of order (which it permutes) to leaves.
void splitLeaves(const std::vector<double>& centres, std::vector<int>& order, int lo, int hi,
                 std::vector<std::pair<int, int>>& leaves) {
    if (hi - lo <= kLeaf) {
        leaves.emplace_back(lo, hi);
        return;
    }
    double mn[3], mx[3];
    for (int a = 0; a < 3; ++a) mn[a] = mx[a] = centres[3 * order[lo] + a];
    for (int i = lo + 1; i < hi; ++i)
        for (int a = 0; a < 3; ++a) {
            mn[a] = std::min(mn[a], centres[3 * order[i] + a]);
            mx[a] = std::max(mx[a], centres[3 * order[i] + a]);
        }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (mx[a] - mn[a] > mx[axis] - mn[axis]) axis = a;
    const int mid = lo + (hi - lo) / 2;
    std::nth_element(order.begin() + lo, order.begin() + mid, order.begin() + hi,
                     [&](int u, int v) { return centres[3 * u + axis] < centres[3 * v + axis]; });
    splitLeaves(centres, order, lo, mid, leaves);
    splitLeaves(centres, order, mid, hi, leaves);
}

// A sphere around the spheres `members`: centred in their box, radius over every sphere.
void bound(const std::vector<double>& centres, const std::vector<double>& radii, const std::vector<int>& members,
           double* c, double& radius) {
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = centres[3 * members[0] + a];
    for (int s : members)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], centres[3 * s + a] - radii[s]);
            hi[a] = std::max(hi[a], centres[3 * s + a] + radii[s]);
        }
    for (int a = 0; a < 3; ++a) c[a] = 0.5 * (lo[a] + hi[a]);
    radius = 0.0;
    for (int s : members) {
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a) d2 += (centres[3 * s + a] - c[a]) * (centres[3 * s + a] - c[a]);
        radius = std::max(radius, std::sqrt(d2) + radii[s]);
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
void SphereChecker::SphereSet::add(int anchor, const std::vector<double>& centres, const std::vector<double>& radii) {
    const int n = static_cast<int>(radii.size());
    cfirst.push_back(static_cast<int>(cr.size()));
    double c[3] = {0, 0, 0}, radius = -1.0;
    if (n > 0) {
        std::vector<int> order(n);
        for (int i = 0; i < n; ++i) order[i] = i;
        std::vector<std::pair<int, int>> leaves;
        splitLeaves(centres, order, 0, n, leaves);
        for (const auto& leaf : leaves) {
            cl_first.push_back(static_cast<int>(r.size()));
            cl_count.push_back(leaf.second - leaf.first);
            cl_anchor.push_back(anchor);
            std::vector<int> members(order.begin() + leaf.first, order.begin() + leaf.second);
            double lc[3], lr;
            bound(centres, radii, members, lc, lr);
            clx.push_back(lc[0]);
            cly.push_back(lc[1]);
            clz.push_back(lc[2]);
            cr.push_back(lr);
            for (int i : members) {
                lx.push_back(centres[3 * i]);
                ly.push_back(centres[3 * i + 1]);
                lz.push_back(centres[3 * i + 2]);
                r.push_back(radii[i]);
                orig.push_back(i);
            }
        }
        bound(centres, radii, order, c, radius);
    }
    ccount.push_back(static_cast<int>(cr.size()) - cfirst.back());
    bc.insert(bc.end(), c, c + 3);
    br.push_back(radius);
}

namespace {

void checkSpheres(const std::string& link, const char* what, const std::vector<double>& centres,
                  const std::vector<double>& radii) {
    if (centres.size() != 3 * radii.size())
        throw std::invalid_argument("sphere group " + link + ": 3 numbers per " + what + " centre");
    for (double r : radii)
        if (!(r >= 0)) throw std::invalid_argument("sphere group " + link + ": negative " + what + " radius");
}

}  // namespace

SphereChecker::SphereChecker(std::shared_ptr<const Robot> robot, const SphereModelSpec& model,
                             const std::vector<ObstacleSpec>& obstacles, const octomap::OcTree* octree,
                             std::shared_ptr<const fcl::CollisionGeometryd> octree_geometry)
    : robot_(std::move(robot)), self_pairs_(model.self_pairs), confirm_(model.confirm),
      octree_geom_(std::move(octree_geometry)) {
    addGroups(model);
    for (const auto& p : self_pairs_)
        if (p.first < 0 || p.second < 0 || p.first >= static_cast<int>(groups_.size()) ||
            p.second >= static_cast<int>(groups_.size()))
            throw std::invalid_argument("sphere self pair out of range");

    addObstacles(obstacles);
    if (octree) {
        voxels_ = std::make_unique<VoxelField>(*octree);
        if (voxels_->empty()) voxels_.reset();
    }

    decideStatic();
}

void SphereChecker::addGroups(const SphereModelSpec& model) {
    const int nj = static_cast<int>(robot_->tree.parent.size());
    for (const auto& g : model.groups) {
        if (g.anchor < -1 || g.anchor >= nj) throw std::invalid_argument("sphere group " + g.link + ": anchor out of range");
        checkSpheres(g.link, "sphere", g.centres, g.radii);
        if (g.radii.empty()) throw std::invalid_argument("sphere group " + g.link + ": no spheres");
        checkSpheres(g.link, "inner", g.inner_centres, g.inner_radii);
        checkSpheres(g.link, "fine", g.fine_centres, g.fine_radii);
        Group G;
        G.link = g.link;
        G.anchor = g.anchor;
        coarse_.add(g.anchor, g.centres, g.radii);
        fine_.add(g.anchor, g.fine_centres, g.fine_radii);
        has_fine_ = has_fine_ || !g.fine_radii.empty();
        G.ifirst = static_cast<int>(inner_r_.size());
        G.icount = static_cast<int>(g.inner_radii.size());
        for (std::size_t s = 0; s < g.inner_radii.size(); ++s) {
            ilx_.push_back(g.inner_centres[3 * s]);
            ily_.push_back(g.inner_centres[3 * s + 1]);
            ilz_.push_back(g.inner_centres[3 * s + 2]);
            inner_r_.push_back(g.inner_radii[s]);
        }
        has_inner_ = has_inner_ || !g.inner_radii.empty();
        // The link's bound covers its inner spheres too. They lie inside the link's solid, so inside
        // the bound of the spheres that cover its meshes; made sure of here, since collides() asks
        // the inner spheres only where that bound touches an obstacle.
        double& bound = coarse_.br.back();
        const double* bc = &coarse_.bc[coarse_.bc.size() - 3];
        for (std::size_t s = 0; s < g.inner_radii.size(); ++s) {
            const double* c = &g.inner_centres[3 * s];
            const double d = std::sqrt((c[0] - bc[0]) * (c[0] - bc[0]) + (c[1] - bc[1]) * (c[1] - bc[1]) +
                                       (c[2] - bc[2]) * (c[2] - bc[2]));
            bound = std::max(bound, d + g.inner_radii[s]);
        }
        for (std::size_t k = 0; k < robot_->names_.size(); ++k)
            if (robot_->names_[k] == g.link) G.meshes.push_back(static_cast<int>(k));
        if (g.anchor >= 0) {
            moving_.push_back(static_cast<int>(groups_.size()));
            moving_r_.push_back(coarse_.br.back());
        }
        groups_.push_back(G);
    }
}

void SphereChecker::addObstacles(const std::vector<ObstacleSpec>& obstacles) {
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
}

void SphereChecker::decideStatic() {
    // spheres on the root's rigid body never move: decide them once
    const std::size_t ng = groups_.size();
    std::vector<double> bx(ng), by(ng), bz(ng);
    std::vector<double> q0(robot_->dof(), 0.0);
    place(q0.data(), bx.data(), by.data(), bz.data());
    Placement pl = placement();
    std::vector<Affine> frames;
    Confirm confirm{q0.data(), frames, false};
    for (std::size_t g = 0; g < ng; ++g) {
        if (groups_[g].anchor >= 0) continue;
        const int gi = static_cast<int>(g);
        int s;
        for (std::size_t oi = 0; oi < obstacles_.size(); ++oi) {
            const Obstacle& o = obstacles_[oi];
            const Verdict v = obstacleVerdict(gi, o, pl, &s);
            if (v == kCollision || (v == kConfirm && meshesConfirm(kObstacleHit, gi, static_cast<int>(oi), confirm)))
                static_collisions_.push_back(describe(kObstacleHit, gi, static_cast<int>(oi), s));
        }
        if (!voxels_) continue;
        const Verdict v = voxelVerdict(gi, pl, &s);
        if (v == kCollision || (v == kConfirm && meshesConfirm(kVoxelHit, gi, 0, confirm)))
            static_collisions_.push_back(describe(kVoxelHit, gi, 0, s));
    }
}

void SphereChecker::place(const double* q, double* bx, double* by, double* bz) const {
    const int nj = static_cast<int>(robot_->tree.parent.size());
    std::vector<Affine>& anc = scratch().anchors;
    anc.resize(nj + 1);
    robot_->anchors(q, anc.data());
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        const double* m = anc[groups_[g].anchor < 0 ? nj : groups_[g].anchor].m;
        const double* c = &coarse_.bc[3 * g];
        bx[g] = m[0] * c[0] + m[1] * c[1] + m[2] * c[2] + m[3];
        by[g] = m[4] * c[0] + m[5] * c[1] + m[6] * c[2] + m[7];
        bz[g] = m[8] * c[0] + m[9] * c[1] + m[10] * c[2] + m[11];
    }
}

SphereChecker::Placement SphereChecker::placement() const {
    Scratch& scr = scratch();
    const std::size_t ng = groups_.size(), ni = inner_r_.size();
    const std::size_t ns = coarse_.r.size(), nc = coarse_.cr.size(), fs = fine_.r.size(), fc = fine_.cr.size();
    scr.buf.resize(3 * (ns + nc + fs + fc + ni));
    scr.placed.assign(3 * ng + nc + fc, 0);
    double* x = scr.buf.data();
    char* flags = scr.placed.data();
    auto take = [&](std::size_t n) {
        double* at = x;
        x += 3 * n;
        return at;
    };
    Placement p;
    const Affine* anchors = scr.anchors.data();
    double* a = take(ns);
    double* b = take(nc);
    p.coarse = Placed{a, a + ns, a + 2 * ns, b, b + nc, b + 2 * nc, flags, flags + ng, anchors};
    flags += ng + nc;
    a = take(fs);
    b = take(fc);
    p.fine = Placed{a, a + fs, a + 2 * fs, b, b + fc, b + 2 * fc, flags, flags + ng, anchors};
    flags += ng + fc;
    a = take(ni);
    p.ix = a;
    p.iy = a + ni;
    p.iz = a + 2 * ni;
    p.inner_placed = flags;
    return p;
}

const Affine& SphereChecker::anchor(const Placed& p, int a) const {
    return p.anchors[a < 0 ? robot_->tree.parent.size() : a];
}

void SphereChecker::placeClusters(const SphereSet& s, int g, Placed& p) const {
    if (p.group_placed[g]) return;
    p.group_placed[g] = 1;
    const double* m = anchor(p, groups_[g].anchor).m;
    const int a = s.cfirst[g];
    transformPoints(m, s.clx.data() + a, s.cly.data() + a, s.clz.data() + a, p.cx + a, p.cy + a, p.cz + a,
                    s.ccount[g]);
}

void SphereChecker::placeSpheres(const SphereSet& s, int c, Placed& p) const {
    if (p.cluster_placed[c]) return;
    p.cluster_placed[c] = 1;
    const int a = s.cl_first[c];
    transformPoints(anchor(p, s.cl_anchor[c]).m, s.lx.data() + a, s.ly.data() + a, s.lz.data() + a, p.x + a, p.y + a,
                    p.z + a, s.cl_count[c]);
}

void SphereChecker::placeInner(int g, Placement& p) const {
    if (p.inner_placed[g]) return;
    p.inner_placed[g] = 1;
    const Group& G = groups_[g];
    const int a = G.ifirst;
    transformPoints(anchor(p.coarse, G.anchor).m, ilx_.data() + a, ily_.data() + a, ilz_.data() + a, p.ix + a, p.iy + a,
                    p.iz + a, G.icount);
}

bool SphereChecker::boundsMeet(int a, int b, const double* bx, const double* by, const double* bz) const {
    const double dx = bx[a] - bx[b], dy = by[a] - by[b], dz = bz[a] - bz[b];
    const double rr = coarse_.br[a] + coarse_.br[b] + kSlack;
    return dx * dx + dy * dy + dz * dz <= rr * rr;
}

bool SphereChecker::setHitsObstacle(const SphereSet& s, int g, const Obstacle& o, Placed& p, int* sphere) const {
    placeClusters(s, g, p);
    for (int c = s.cfirst[g]; c < s.cfirst[g] + s.ccount[g]; ++c) {
        const double cc[3] = {p.cx[c], p.cy[c], p.cz[c]};
        if (o.kind != kMesh) {
            if (!touches(o.kind, o.size, o.inv.m, cc, cc + 1, cc + 2, &s.cr[c], 1)) continue;
        } else {
            double local[3];
            o.inv.apply(cc, local);
            const double rr = s.cr[c] + kSlack;
            if (boxDist2(local[0], local[1], local[2], o.aabb_c, o.aabb_h) > rr * rr) continue;
        }
        placeSpheres(s, c, p);
        const int a = s.cl_first[c], n = s.cl_count[c];
        if (o.kind != kMesh) {
            if (!anyTouches(o.kind, o.size, o.inv.m, p.x + a, p.y + a, p.z + a, s.r.data() + a, n)) continue;
            for (int i = a; i < a + n; ++i)  // which one (rare: only on a hit)
                if (touches(o.kind, o.size, o.inv.m, p.x + i, p.y + i, p.z + i, s.r.data() + i, 1)) {
                    *sphere = i;
                    return true;
                }
            continue;
        }
        for (int i = a; i < a + n; ++i) {
            const double q[3] = {p.x[i], p.y[i], p.z[i]};
            if (ballTouchesMesh(q, s.r[i] + kSlack, o.inv, o.aabb_c, o.aabb_h, o.geom.get(), o.tf)) {
                *sphere = i;
                return true;
            }
        }
    }
    return false;
}

bool SphereChecker::setHitsVoxels(const SphereSet& s, int g, Placed& p, int* sphere) const {
    placeClusters(s, g, p);
    for (int c = s.cfirst[g]; c < s.cfirst[g] + s.ccount[g]; ++c) {
        const double cc[3] = {p.cx[c], p.cy[c], p.cz[c]};
        if (!voxels_->touches(cc, s.cr[c])) continue;
        placeSpheres(s, c, p);
        for (int i = s.cl_first[c]; i < s.cl_first[c] + s.cl_count[c]; ++i) {
            const double sc[3] = {p.x[i], p.y[i], p.z[i]};
            if (voxels_->touches(sc, s.r[i])) {
                *sphere = i;
                return true;
            }
        }
    }
    return false;
}

bool SphereChecker::setsTouch(const SphereSet& sa, int ga, Placed& pa, const double* ca, const SphereSet& sb, int gb,
                              Placed& pb, const double* cb) const {
    placeClusters(sa, ga, pa);
    placeClusters(sb, gb, pb);
    // each link's clusters that reach the other link's bound, then those against each other, then their spheres
    Scratch& scr = scratch();
    std::vector<int>& na = scr.na;
    std::vector<int>& nb = scr.nb;
    // (listed without a branch per cluster, as collides() lists the obstacle pairs)
    auto near = [](const SphereSet& s, int g, const Placed& p, const double* other, double other_r,
                   std::vector<int>& out) {
        out.resize(s.ccount[g]);
        int n = 0;
        for (int u = s.cfirst[g]; u < s.cfirst[g] + s.ccount[g]; ++u) {
            const double dx = p.cx[u] - other[0], dy = p.cy[u] - other[1], dz = p.cz[u] - other[2];
            const double rr = s.cr[u] + other_r + kSlack;
            out[n] = u;
            n += dx * dx + dy * dy + dz * dz <= rr * rr;
        }
        out.resize(n);
    };
    near(sa, ga, pa, cb, sb.br[gb], na);
    if (na.empty()) return false;
    near(sb, gb, pb, ca, sa.br[ga], nb);
    for (int u : na)
        for (int v : nb) {
            const double dx = pa.cx[u] - pb.cx[v], dy = pa.cy[u] - pb.cy[v], dz = pa.cz[u] - pb.cz[v];
            const double rr = sa.cr[u] + sb.cr[v] + kSlack;
            if (dx * dx + dy * dy + dz * dz > rr * rr) continue;
            placeSpheres(sa, u, pa);
            placeSpheres(sb, v, pb);
            const int i = sa.cl_first[u], j = sb.cl_first[v];
            if (anyPairTouches(pa.x + i, pa.y + i, pa.z + i, sa.r.data() + i, sa.cl_count[u], pb.x + j, pb.y + j,
                               pb.z + j, sb.r.data() + j, sb.cl_count[v], kSlack))
                return true;
        }
    return false;
}

SphereChecker::Verdict SphereChecker::obstacleVerdict(int g, const Obstacle& o, Placement& p, int* sphere) const {
    if (!setHitsObstacle(coarse_, g, o, p.coarse, sphere)) return kMiss;
    int fine_sphere;
    if (fine_.has(g) && !setHitsObstacle(fine_, g, o, p.fine, &fine_sphere)) return kMiss;
    return confirm_ ? kConfirm : kCollision;
}

SphereChecker::Verdict SphereChecker::voxelVerdict(int g, Placement& p, int* sphere) const {
    if (!setHitsVoxels(coarse_, g, p.coarse, sphere)) return kMiss;
    int fine_sphere;
    if (fine_.has(g) && !setHitsVoxels(fine_, g, p.fine, &fine_sphere)) return kMiss;
    return confirm_ ? kConfirm : kCollision;
}

SphereChecker::Verdict SphereChecker::selfVerdict(int a, int b, const double* bx, const double* by, const double* bz,
                                                  Placement& p) const {
    const double ca[3] = {bx[a], by[a], bz[a]}, cb[3] = {bx[b], by[b], bz[b]};
    if (!setsTouch(coarse_, a, p.coarse, ca, coarse_, b, p.coarse, cb)) return kMiss;
    if (has_inner_ && innersTouch(a, b, p)) return kCollision;
    if (fine_.has(a) || fine_.has(b)) {
        // each side's fine spheres where it has them, else its spheres (both cover the meshes)
        double fa[3], fb[3];
        auto side = [&](int g, const double* coarse_centre, double* centre) -> std::pair<const SphereSet*, Placed*> {
            if (!fine_.has(g)) {
                std::copy(coarse_centre, coarse_centre + 3, centre);
                return {&coarse_, &p.coarse};
            }
            anchor(p.fine, groups_[g].anchor).apply(&fine_.bc[3 * g], centre);
            return {&fine_, &p.fine};
        };
        const auto sa = side(a, ca, fa);
        const auto sb = side(b, cb, fb);
        if (!setsTouch(*sa.first, a, *sa.second, fa, *sb.first, b, *sb.second, fb)) return kMiss;
    }
    return confirm_ ? kConfirm : kCollision;
}

bool SphereChecker::innerHitsObstacle(int g, const Obstacle& o, Placement& p) const {
    const Group& G = groups_[g];
    if (G.icount == 0) return false;
    placeInner(g, p);
    const int a = G.ifirst, n = G.icount;
    const double* r = inner_r_.data() + a;
    if (o.kind != kMesh) return touches(o.kind, o.size, o.inv.m, p.ix + a, p.iy + a, p.iz + a, r, n) != 0;
    for (int i = a; i < a + n; ++i) {
        const double c[3] = {p.ix[i], p.iy[i], p.iz[i]};
        if (ballTouchesMesh(c, inner_r_[i], o.inv, o.aabb_c, o.aabb_h, o.geom.get(), o.tf)) return true;
    }
    return false;
}

bool SphereChecker::innersTouch(int g, int h, Placement& p) const {
    const Group& A = groups_[g];
    const Group& B = groups_[h];
    if (A.icount == 0 || B.icount == 0) return false;
    placeInner(g, p);
    placeInner(h, p);
    const int i = A.ifirst, j = B.ifirst;
    // no slack: inner spheres lie inside the solids, so only a true touch is a sure collision
    return anyPairTouches(p.ix + i, p.iy + i, p.iz + i, inner_r_.data() + i, A.icount, p.ix + j, p.iy + j, p.iz + j,
                          inner_r_.data() + j, B.icount, 0.0) != 0;
}

const std::vector<Affine>& SphereChecker::meshFrames(Confirm& c) const {
    if (!c.placed) {
        c.frames.resize(robot_->nFrames());
        robot_->frames(c.q, c.frames.data());
        c.placed = true;
    }
    return c.frames;
}

bool SphereChecker::meshesTouch(const Group& a, const Group& b, Confirm& c) const {
    if (a.meshes.empty() || b.meshes.empty()) return true;  // nothing finer to ask: the spheres decide
    const std::vector<Affine>& frames = meshFrames(c);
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
                                Confirm& c) const {
    if (a.meshes.empty()) return true;  // nothing finer to ask: the spheres decide
    const std::vector<Affine>& frames = meshFrames(c);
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
    const std::size_t ng = groups_.size();
    Scratch& scr = scratch();
    // link bounds first: they are placed before the placement takes the buffer
    std::vector<double>& lb = scr.bounds;
    lb.resize(3 * ng + (3 + obstacles_.size()) * moving_.size());
    double* bx = lb.data();
    double* by = bx + ng;
    double* bz = by + ng;
    place(q, bx, by, bz);
    Placement pl = placement();
    Confirm confirm{q, scr.frames, false};  // the meshes' frames, for confirming a sphere hit
    // Each pair through its verdict (obstacleVerdict and the others). A hit waiting for the meshes
    // waits until every pair has had its verdict, since a later pair's inner spheres may settle
    // the state without any mesh test. A free state, the common case in planning, asks no mesh
    // and no self pair's inner spheres (before, each check tested the inner spheres of every self
    // pair whose bounds met: benchmarks/native_ab.py plan measured the change at 1.08x summed
    // solve time on MotionBenchMaker's Fetch problems, and 0.88x on collision.py's states, half
    // of which collide).
    std::vector<SphereHit>& pending = scr.pending;
    pending.clear();
    SphereHit h{};
    const bool hit = obstacleHits(bx, by, bz, pl, pending, &h) || voxelHits(bx, by, bz, pl, pending, &h) ||
                     selfHits(bx, by, bz, pl, pending, &h) || confirmed(pending, confirm, &h);
    if (Describe && hit) *what = describe(h.kind, h.a, h.b, h.sphere);
    return hit;
}

int SphereChecker::obstaclePairs(const double* bx, const double* by, const double* bz) const {
    const std::size_t ng = groups_.size(), no = obstacles_.size();
    Scratch& scr = scratch();
    // the links' bounding spheres against each obstacle's world box, all links at once
    const int nm = static_cast<int>(moving_.size());
    double* mx = scr.bounds.data() + 3 * ng;
    double* my = mx + nm;
    double* mz = my + nm;
    for (int k = 0; k < nm; ++k) {
        mx[k] = bx[moving_[k]];
        my[k] = by[moving_[k]];
        mz[k] = bz[moving_[k]];
    }
    // gaps[o * nm + k]: link k's bound against obstacle o's world box (<= 0: they meet)
    double* gaps = mz + nm;
    for (std::size_t oi = 0; oi < no; ++oi)
        boundGaps(obstacles_[oi].lo, obstacles_[oi].hi, mx, my, mz, moving_r_.data(), nm, gaps + oi * nm);
    // the pairs that meet, in one branch-free pass (most do not, and a branch per pair mispredicts)
    std::vector<int>& pairs = scr.pairs;
    pairs.resize(no * nm);
    int np = 0;
    for (int i = 0; i < static_cast<int>(no) * nm; ++i) {
        pairs[np] = i;
        np += gaps[i] <= 0.0;
    }
    // Of those, the pairs where the link's bound touches the obstacle itself (a mesh: its box), in
    // the same order: only there can the link's inner spheres or spheres touch it, and on
    // MotionBenchMaker's shelves two thirds of the pairs whose bound meets the world box do not.
    int nt = 0;
    for (int j = 0; j < np; ++j) {
        const int oi = pairs[j] / nm, g = moving_[pairs[j] % nm];
        const Obstacle& o = obstacles_[oi];
        const double radius = coarse_.br[g];
        bool touching;
        if (o.kind != kMesh) {
            touching = touches(o.kind, o.size, o.inv.m, bx + g, by + g, bz + g, &radius, 1) != 0;
        } else {
            const double p[3] = {bx[g], by[g], bz[g]};
            double local[3];
            o.inv.apply(p, local);
            const double rr = radius + kSlack;
            touching = boxDist2(local[0], local[1], local[2], o.aabb_c, o.aabb_h) <= rr * rr;
        }
        if (touching) pairs[nt++] = pairs[j];
    }
    return nt;
}

bool SphereChecker::obstacleHits(const double* bx, const double* by, const double* bz, Placement& pl,
                                 std::vector<SphereHit>& pending, SphereHit* h) const {
    if (obstacles_.empty()) return false;
    const int nt = obstaclePairs(bx, by, bz);
    const std::vector<int>& pairs = scratch().pairs;
    const int nm = static_cast<int>(moving_.size());
    // The inner spheres against the obstacles first: a few balls per link, and a touch settles a
    // colliding state before any of its spheres are placed. (Also without confirmation: a sure
    // collision.)
    if (has_inner_)
        for (int j = 0; j < nt; ++j) {
            const int oi = pairs[j] / nm, g = moving_[pairs[j] % nm];
            if (innerHitsObstacle(g, obstacles_[oi], pl)) {
                *h = {kObstacleHit, g, oi, -1};
                return true;
            }
        }
    for (int j = 0; j < nt; ++j) {
        const int oi = pairs[j] / nm, g = moving_[pairs[j] % nm];
        int s;
        const Verdict v = obstacleVerdict(g, obstacles_[oi], pl, &s);
        if (settle(v, {kObstacleHit, g, oi, s}, pending, h)) return true;
    }
    return false;
}

bool SphereChecker::voxelHits(const double* bx, const double* by, const double* bz, Placement& pl,
                              std::vector<SphereHit>& pending, SphereHit* h) const {
    if (!voxels_) return false;
    // (no inner spheres against an octree: its cells are small enough to lie wholly inside a
    // link, where FCL's surface test calls them free; the verdicts are to stay the meshes')
    for (int g : moving_) {
        const double bc[3] = {bx[g], by[g], bz[g]};
        if (!voxels_->touches(bc, coarse_.br[g])) continue;
        int s;
        const Verdict v = voxelVerdict(g, pl, &s);
        if (settle(v, {kVoxelHit, g, 0, s}, pending, h)) return true;
    }
    return false;
}

bool SphereChecker::selfHits(const double* bx, const double* by, const double* bz, Placement& pl,
                             std::vector<SphereHit>& pending, SphereHit* h) const {
    // Self-collision: links of one robot sit closer to each other (adjacent links, a tucked arm)
    // than the spheres' outward slack, so a hit between two links is confirmed the same way.
    for (const auto& p : self_pairs_) {
        if (!boundsMeet(p.first, p.second, bx, by, bz)) continue;
        const Verdict v = selfVerdict(p.first, p.second, bx, by, bz, pl);
        if (settle(v, {kSelfHit, p.first, p.second, 0}, pending, h)) return true;
    }
    return false;
}

bool SphereChecker::settle(Verdict v, const SphereHit& hit, std::vector<SphereHit>& pending, SphereHit* h) {
    if (v == kCollision) {
        *h = hit;
        return true;
    }
    if (v == kConfirm) pending.push_back(hit);
    return false;
}

bool SphereChecker::confirmed(const std::vector<SphereHit>& pending, Confirm& c, SphereHit* h) const {
    for (const SphereHit& p : pending)
        if (meshesConfirm(p.kind, p.a, p.b, c)) {
            *h = p;
            return true;
        }
    return false;
}

bool SphereChecker::meshesConfirm(int kind, int a, int b, Confirm& c) const {
    if (kind == kObstacleHit) return meshTouches(groups_[a], obstacles_[b].geom.get(), obstacles_[b].tf, c);
    if (kind == kVoxelHit) return meshTouches(groups_[a], octree_geom_.get(), fcl::Transform3d::Identity(), c);
    return meshesTouch(groups_[a], groups_[b], c);
}

std::string SphereChecker::describe(int kind, int a, int b, int sphere) const {
    if (kind == kSelfHit) return groups_[a].link + " touches " + groups_[b].link;
    const std::string which = sphere < 0 ? "" : " (sphere " + std::to_string(coarse_.orig[sphere]) + ")";
    return groups_[a].link + which + " touches " + (kind == kObstacleHit ? obstacles_[b].name : std::string("the octomap"));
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
