// Certifying stretches of a motion free from one state's clearance.
//
// Along the straight motion q(t) = a + t (b - a), a point fixed to link g moves
// no faster than sum_j |b_j - a_j| * R_jg, summed over the joints j on the
// link's chain: a revolute joint turns the point about an axis through its
// origin, at most R_jg = the distance from that origin to the point away, and a
// prismatic joint slides it at its own speed. R_jg is bounded without knowing
// the state: the offsets between the chain's joint origins are fixed (a
// prismatic joint's grows at most to the motion's larger end value), and the
// link's spheres lie within link_extent_ of its anchor's origin. Two links of a
// self pair move relative to each other only by the joints they do not share
// (the shared ones move both rigidly). So a state whose spheres are d away from
// everything keeps every sphere clear for |t - t_q| < d / reach: those states
// need no check at all, and the verdicts stay exactly those of checking each.
#include <cmath>
#include <limits>
#include <vector>

#include "sphere_kernels.hpp"
#include "spheres.hpp"

namespace hp {
namespace {

using namespace spheres_detail;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Distances are shrunk by this much before they certify anything, far more than
// the rounding of a few dozen products of numbers near 1.
constexpr double kMargin = 1e-6;

// Does any of n spheres, grown by pad, touch the obstacle? As touches(), and a mesh stands for
// its bounding box (centre c, half extents h, in its frame).
HP_SIMD int anyWithin(int kind, const double* size, const double* c, const double* h, const double* inv,
                      const double* x, const double* y, const double* z, const double* r, int n, double pad) {
    if (kind != kMesh) return touches(kind, size, inv, x, y, z, r, n, pad);
    int hit = 0;
    for (int i = 0; i < n; ++i) {
        const double p[3] = {inv[0] * x[i] + inv[1] * y[i] + inv[2] * z[i] + inv[3],
                             inv[4] * x[i] + inv[5] * y[i] + inv[6] * z[i] + inv[7],
                             inv[8] * x[i] + inv[9] * y[i] + inv[10] * z[i] + inv[11]};
        const double rr = r[i] + pad;
        hit |= boxDist2(p[0], p[1], p[2], c, h) <= rr * rr;
    }
    return hit;
}

// far[k] = 1 where bounding sphere k (centre x, y, z; radius r) is more than tau[k] from the
// world box [lo, hi], for every moving link at once
HP_SIMD void boundsFar(const double* lo, const double* hi, const double* __restrict x, const double* __restrict y,
                       const double* __restrict z, const double* __restrict r, const double* __restrict tau, int n,
                       char* __restrict far) {
    const double l0 = lo[0], l1 = lo[1], l2 = lo[2], h0 = hi[0], h1 = hi[1], h2 = hi[2];
    for (int k = 0; k < n; ++k) {
        const double ex = std::max(std::max(l0 - x[k], x[k] - h0), 0.0);
        const double ey = std::max(std::max(l1 - y[k], y[k] - h1), 0.0);
        const double ez = std::max(std::max(l2 - z[k], z[k] - h2), 0.0);
        const double need = r[k] + tau[k];
        far[k] = ex * ex + ey * ey + ez * ez > need * need;
    }
}

// do any of na and nb spheres, grown by pad between them, touch?
HP_SIMD int anyPairWithin(const double* ax, const double* ay, const double* az, const double* ar, int na,
                          const double* bx, const double* by, const double* bz, const double* br, int nb, double pad) {
    int hit = 0;
    for (int i = 0; i < na; ++i)
        for (int j = 0; j < nb; ++j) {
            const double dx = ax[i] - bx[j], dy = ay[i] - by[j], dz = az[i] - bz[j];
            const double rr = ar[i] + br[j] + pad;
            hit |= dx * dx + dy * dy + dz * dz <= rr * rr;
        }
    return hit;
}

// do two spheres, grown by pad between them, touch?
inline bool within(double ax, double ay, double az, double ar, double bx, double by, double bz, double br, double pad) {
    const double dx = ax - bx, dy = ay - by, dz = az - bz, rr = ar + br + pad;
    return dx * dx + dy * dy + dz * dz <= rr * rr;
}

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

}  // namespace

double VoxelField::clearance(const double* c, double r) const {
    if (empty()) return kInf;
    int v[3];
    double off2 = 0.0, out2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double u = (c[a] - lo_[a]) / res_;
        v[a] = std::min(n_[a] - 1, std::max(0, static_cast<int>(std::floor(u))));
        const double e = c[a] - (lo_[a] + (v[a] + 0.5) * res_);
        off2 += e * e;
        const double o = std::max({lo_[a] - c[a], c[a] - (lo_[a] + n_[a] * res_), 0.0});
        out2 += o * o;
    }
    // the occupied cells lie in the grid's box, and none is nearer to the centre than the nearest
    // occupied cell centre to its own cell's centre, less their offset and half a cell diagonal
    const double field = dist_[index(v[0], v[1], v[2])] - std::sqrt(off2) - 0.8660254037844387 * res_;
    return std::max(std::sqrt(out2), field) - r;
}

void SphereChecker::prepareReach() {
    const JointTree& t = robot_->tree;
    const std::size_t nj = t.parent.size();
    joint_offset_.resize(nj);
    joint_speed_.resize(nj);
    for (std::size_t j = 0; j < nj; ++j) {
        const double* p = t.pre[j].m;
        const double* k1 = t.k1[j].m;
        const double* k2 = t.k2[j].m;
        joint_offset_[j] = norm3(p[3], p[7], p[11]);
        double rot1 = 0.0, rot2 = 0.0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                rot1 += k1[4 * r + c] * k1[4 * r + c];
                rot2 += k2[4 * r + c] * k2[4 * r + c];
            }
        const double move1 = norm3(k1[3], k1[7], k1[11]), move2 = norm3(k2[3], k2[7], k2[11]);
        if (t.prismatic[j]) {
            // q * k1 moves the origin along the axis; nothing turns
            joint_speed_[j] = move1;
            if (rot1 > 1e-24 || rot2 > 1e-24 || move2 > 1e-12) reach_sound_ = false;
        } else {
            // sin(q) k1 + (1 - cos q) k2 turns about an axis through the origin: k1's rotation part is
            // the (rotated) cross-product matrix of the axis, whose norm is sqrt(2) |axis|
            joint_speed_[j] = std::sqrt(rot1 / 2.0);
            if (move1 > 1e-12 || move2 > 1e-12) reach_sound_ = false;
        }
    }
    const std::size_t ng = groups_.size();
    chain_.assign(ng, {});
    link_extent_.assign(ng, 0.0);
    for (std::size_t g = 0; g < ng; ++g) {
        for (int j = groups_[g].anchor; j >= 0; j = t.parent[j]) chain_[g].push_back(j);
        double& e = link_extent_[g];
        for (int c = coarse_.cfirst[g]; c < coarse_.cfirst[g] + coarse_.ccount[g]; ++c)
            for (int i = coarse_.cl_first[c]; i < coarse_.cl_first[c] + coarse_.cl_count[c]; ++i)
                e = std::max(e, norm3(coarse_.lx[i], coarse_.ly[i], coarse_.lz[i]));
        // the inner spheres too: the checker asks them against obstacles before the spheres
        for (int i = groups_[g].ifirst; i < groups_[g].ifirst + groups_[g].icount; ++i)
            e = std::max(e, norm3(ilx_[i], ily_[i], ilz_[i]));
    }
    pair_depth_.clear();
    for (const auto& p : self_pairs_) {
        auto unshared = [&](int g, int h) {
            int d = 0;
            for (int j : chain_[g]) {
                if (std::find(chain_[h].begin(), chain_[h].end(), j) != chain_[h].end()) break;
                ++d;
            }
            return d;
        };
        pair_depth_.emplace_back(unshared(p.first, p.second), unshared(p.second, p.first));
    }
}

void SphereChecker::reach(const double* a, const double* b, Reach& out) const {
    const std::size_t ng = groups_.size();
    out.link.assign(ng, kInf);
    out.pair.assign(self_pairs_.size(), kInf);
    if (!reach_sound_) return;
    const JointTree& t = robot_->tree;
    // prefix[g][i]: the speed that the first i joints of link g's chain give its spheres
    thread_local std::vector<std::vector<double>> prefix;
    prefix.resize(ng);
    for (std::size_t g = 0; g < ng; ++g) {
        std::vector<double>& pre = prefix[g];
        pre.assign(1, 0.0);
        double speed = 0.0, extent = link_extent_[g];  // extent: from the current joint's origin
        for (int j : chain_[g]) {
            const int qi = t.qindex[j];
            const double dq = std::fabs(b[qi] - a[qi]);
            if (t.prismatic[j]) {
                speed += dq * joint_speed_[j];
                extent += joint_offset_[j] + std::max(std::fabs(a[qi]), std::fabs(b[qi])) * joint_speed_[j];
            } else {
                speed += dq * joint_speed_[j] * extent;
                extent += joint_offset_[j];
            }
            pre.push_back(speed);
        }
        out.link[g] = speed;
    }
    for (std::size_t p = 0; p < self_pairs_.size(); ++p)
        out.pair[p] = prefix[self_pairs_[p].first][pair_depth_[p].first] +
                      prefix[self_pairs_[p].second][pair_depth_[p].second];
}

bool SphereChecker::obstacleNear(int g, const Obstacle& o, Placed& p, double pad) const {
    placeClusters(coarse_, g, p);
    for (int c = coarse_.cfirst[g]; c < coarse_.cfirst[g] + coarse_.ccount[g]; ++c) {
        if (!anyWithin(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, p.cx + c, p.cy + c, p.cz + c, &coarse_.cr[c], 1,
                       pad))
            continue;
        placeSpheres(coarse_, c, p);
        const int a = coarse_.cl_first[c];
        if (anyWithin(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, p.x + a, p.y + a, p.z + a, coarse_.r.data() + a,
                      coarse_.cl_count[c], pad))
            return true;
    }
    return false;
}

bool SphereChecker::voxelsNear(int g, Placed& p, double pad) const {
    placeClusters(coarse_, g, p);
    for (int c = coarse_.cfirst[g]; c < coarse_.cfirst[g] + coarse_.ccount[g]; ++c) {
        const double cc[3] = {p.cx[c], p.cy[c], p.cz[c]};
        if (voxels_->clearance(cc, coarse_.cr[c]) > pad) continue;
        placeSpheres(coarse_, c, p);
        for (int i = coarse_.cl_first[c]; i < coarse_.cl_first[c] + coarse_.cl_count[c]; ++i) {
            const double sc[3] = {p.x[i], p.y[i], p.z[i]};
            if (voxels_->clearance(sc, coarse_.r[i]) <= pad) return true;
        }
    }
    return false;
}

bool SphereChecker::pairNear(int a, int b, const double* cb, Placed& p, double pad) const {
    placeClusters(coarse_, a, p);
    placeClusters(coarse_, b, p);
    const SphereSet& s = coarse_;
    for (int u = s.cfirst[a]; u < s.cfirst[a] + s.ccount[a]; ++u) {
        // this cluster against the other link's bound first
        if (!within(p.cx[u], p.cy[u], p.cz[u], s.cr[u], cb[0], cb[1], cb[2], s.br[b], pad)) continue;
        for (int v = s.cfirst[b]; v < s.cfirst[b] + s.ccount[b]; ++v) {
            if (!within(p.cx[u], p.cy[u], p.cz[u], s.cr[u], p.cx[v], p.cy[v], p.cz[v], s.cr[v], pad)) continue;
            placeSpheres(s, u, p);
            placeSpheres(s, v, p);
            const int i = s.cl_first[u], j = s.cl_first[v];
            if (anyPairWithin(p.x + i, p.y + i, p.z + i, s.r.data() + i, s.cl_count[u], p.x + j, p.y + j, p.z + j,
                              s.r.data() + j, s.cl_count[v], pad))
                return true;
        }
    }
    return false;
}

double SphereChecker::certified(const double* q, const Reach& reach, double want) const {
    if (!static_collisions_.empty() || !reach_sound_ || !(want > 0.0)) return 0.0;
    const std::size_t ng = groups_.size(), no = obstacles_.size();
    const int nm = static_cast<int>(moving_.size());
    thread_local std::vector<double> buf;
    thread_local std::vector<char> far;
    buf.resize(3 * ng + 4 * static_cast<std::size_t>(nm));
    far.resize(static_cast<std::size_t>(nm));
    double* bx = buf.data();
    double* by = bx + ng;
    double* bz = by + ng;
    place(q, bx, by, bz);
    Placement pl = placement();
    double* mx = bz + ng;
    double* my = mx + nm;
    double* mz = my + nm;
    // how far each moving link's spheres can move within `want` of q (and the margin)
    double* pad = mz + nm;
    for (int k = 0; k < nm; ++k) {
        const int g = moving_[k];
        mx[k] = bx[g];
        my[k] = by[g];
        mz[k] = bz[g];
        pad[k] = want * reach.link[g] + kMargin;
        if (!(pad[k] < kInf)) return 0.0;
    }
    // Every sphere grown by how far it can move must be clear of everything: the checker's tests
    // with grown spheres, from the links' bounds down to the spheres. The inner spheres too, which
    // the checker asks against the obstacles before the spheres.
    for (std::size_t oi = 0; oi < no; ++oi) {
        const Obstacle& o = obstacles_[oi];
        boundsFar(o.lo, o.hi, mx, my, mz, moving_r_.data(), pad, nm, far.data());
        for (int k = 0; k < nm; ++k) {
            if (far[k]) continue;
            const int g = moving_[k];
            const Group& G = groups_[g];
            if (G.icount > 0) {
                placeInner(g, pl);
                const int i = G.ifirst;
                if (anyWithin(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, pl.ix + i, pl.iy + i, pl.iz + i,
                              inner_r_.data() + i, G.icount, pad[k]))
                    return 0.0;
            }
            const double c[3] = {bx[g], by[g], bz[g]};
            if (anyWithin(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, c, c + 1, c + 2, &coarse_.br[g], 1, pad[k]) &&
                obstacleNear(g, o, pl.coarse, pad[k]))
                return 0.0;
        }
    }
    if (voxels_)
        for (int k = 0; k < nm; ++k) {
            const int g = moving_[k];
            const double c[3] = {bx[g], by[g], bz[g]};
            if (voxels_->clearance(c, coarse_.br[g]) <= pad[k] && voxelsNear(g, pl.coarse, pad[k])) return 0.0;
        }
    for (std::size_t pi = 0; pi < self_pairs_.size(); ++pi) {
        const int a = self_pairs_[pi].first, b = self_pairs_[pi].second;
        const double t = want * reach.pair[pi] + kMargin;
        if (!(t < kInf)) return 0.0;
        if (!within(bx[a], by[a], bz[a], coarse_.br[a], bx[b], by[b], bz[b], coarse_.br[b], t)) continue;
        const double cb[3] = {bx[b], by[b], bz[b]};
        if (pairNear(a, b, cb, pl.coarse, t)) return 0.0;
    }
    return want;
}

}  // namespace hp
