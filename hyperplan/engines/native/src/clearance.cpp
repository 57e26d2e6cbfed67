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

// The least (distance from a sphere's centre to the primitive) minus its radius over n spheres:
// a lower bound on their clearance, negative where one overlaps it. Centres in the world; inv
// maps the world to the primitive's frame; a mesh stands for its bounding box (centre c, half h).
HP_SIMD double minClearance(int kind, const double* size, const double* c, const double* h, const double* inv,
                            const double* x, const double* y, const double* z, const double* r, int n) {
    double best = kInf;
    const double m0 = inv[0], m1 = inv[1], m2 = inv[2], m3 = inv[3];
    const double m4 = inv[4], m5 = inv[5], m6 = inv[6], m7 = inv[7];
    const double m8 = inv[8], m9 = inv[9], m10 = inv[10], m11 = inv[11];
    if (kind == kSphere) {
        const double cx = -(m0 * m3 + m4 * m7 + m8 * m11);
        const double cy = -(m1 * m3 + m5 * m7 + m9 * m11);
        const double cz = -(m2 * m3 + m6 * m7 + m10 * m11);
        for (int i = 0; i < n; ++i) {
            const double dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
            best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz) - r[i] - size[0]);
        }
        return best;
    }
    double c0 = 0, c1 = 0, c2 = 0, h0, h1, h2;
    if (kind == kBox) {
        h0 = 0.5 * size[0], h1 = 0.5 * size[1], h2 = 0.5 * size[2];
    } else if (kind == kMesh) {
        c0 = c[0], c1 = c[1], c2 = c[2], h0 = h[0], h1 = h[1], h2 = h[2];
    } else {  // cylinder: radius size[0], length size[1]
        const double rad = size[0], hl = 0.5 * size[1];
        for (int i = 0; i < n; ++i) {
            const double px = m0 * x[i] + m1 * y[i] + m2 * z[i] + m3;
            const double py = m4 * x[i] + m5 * y[i] + m6 * z[i] + m7;
            const double pz = m8 * x[i] + m9 * y[i] + m10 * z[i] + m11;
            const double dr = std::max(std::sqrt(px * px + py * py) - rad, 0.0);
            const double dz = std::max(std::fabs(pz) - hl, 0.0);
            best = std::min(best, std::sqrt(dr * dr + dz * dz) - r[i]);
        }
        return best;
    }
    for (int i = 0; i < n; ++i) {
        const double px = m0 * x[i] + m1 * y[i] + m2 * z[i] + m3 - c0;
        const double py = m4 * x[i] + m5 * y[i] + m6 * z[i] + m7 - c1;
        const double pz = m8 * x[i] + m9 * y[i] + m10 * z[i] + m11 - c2;
        const double dx = std::max(std::fabs(px) - h0, 0.0);
        const double dy = std::max(std::fabs(py) - h1, 0.0);
        const double dz = std::max(std::fabs(pz) - h2, 0.0);
        best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz) - r[i]);
    }
    return best;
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

// the least distance between two sets of spheres minus their radii
double minPairClearance(const double* ax, const double* ay, const double* az, const double* ar, int na,
                        const double* bx, const double* by, const double* bz, const double* br, int nb) {
    double best = kInf;
    for (int i = 0; i < na; ++i)
        for (int j = 0; j < nb; ++j) {
            const double dx = ax[i] - bx[j], dy = ay[i] - by[j], dz = az[i] - bz[j];
            best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz) - ar[i] - br[j]);
        }
    return best;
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

double SphereChecker::obstacleClearance(int g, const Obstacle& o, Placed& p, double tau) const {
    placeClusters(coarse_, g, p);
    double best = kInf;
    for (int c = coarse_.cfirst[g]; c < coarse_.cfirst[g] + coarse_.ccount[g]; ++c) {
        const double d = minClearance(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, p.cx + c, p.cy + c, p.cz + c,
                                      &coarse_.cr[c], 1);
        if (d >= tau) {
            best = std::min(best, d);
            continue;
        }
        placeSpheres(coarse_, c, p);
        const int a = coarse_.cl_first[c];
        best = std::min(best, minClearance(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, p.x + a, p.y + a, p.z + a,
                                           coarse_.r.data() + a, coarse_.cl_count[c]));
        if (best <= kMargin) return best;
    }
    return best;
}

double SphereChecker::voxelClearance(int g, Placed& p, double tau) const {
    placeClusters(coarse_, g, p);
    double best = kInf;
    for (int c = coarse_.cfirst[g]; c < coarse_.cfirst[g] + coarse_.ccount[g]; ++c) {
        const double cc[3] = {p.cx[c], p.cy[c], p.cz[c]};
        const double d = voxels_->clearance(cc, coarse_.cr[c]);
        if (d >= tau) {
            best = std::min(best, d);
            continue;
        }
        placeSpheres(coarse_, c, p);
        for (int i = coarse_.cl_first[c]; i < coarse_.cl_first[c] + coarse_.cl_count[c]; ++i) {
            const double sc[3] = {p.x[i], p.y[i], p.z[i]};
            best = std::min(best, voxels_->clearance(sc, coarse_.r[i]));
        }
        if (best <= kMargin) return best;
    }
    return best;
}

double SphereChecker::pairClearance(int a, int b, const double* cb, Placed& p, double tau) const {
    placeClusters(coarse_, a, p);
    placeClusters(coarse_, b, p);
    const SphereSet& s = coarse_;
    double best = kInf;
    for (int u = s.cfirst[a]; u < s.cfirst[a] + s.ccount[a]; ++u) {
        // this cluster against the other link's bound first
        const double du = norm3(p.cx[u] - cb[0], p.cy[u] - cb[1], p.cz[u] - cb[2]) - s.cr[u] - s.br[b];
        if (du >= tau) {
            best = std::min(best, du);
            continue;
        }
        for (int v = s.cfirst[b]; v < s.cfirst[b] + s.ccount[b]; ++v) {
            const double d = norm3(p.cx[u] - p.cx[v], p.cy[u] - p.cy[v], p.cz[u] - p.cz[v]) - s.cr[u] - s.cr[v];
            if (d >= tau) {
                best = std::min(best, d);
                continue;
            }
            placeSpheres(s, u, p);
            placeSpheres(s, v, p);
            const int i = s.cl_first[u], j = s.cl_first[v];
            best = std::min(best, minPairClearance(p.x + i, p.y + i, p.z + i, s.r.data() + i, s.cl_count[u], p.x + j,
                                                   p.y + j, p.z + j, s.r.data() + j, s.cl_count[v]));
            if (best <= kMargin) return best;
        }
    }
    return best;
}

double SphereChecker::certified(const double* q, const Reach& reach, double want) const {
    if (!static_collisions_.empty() || !reach_sound_ || !(want > 0.0)) return 0.0;
    const std::size_t ng = groups_.size(), no = obstacles_.size();
    const int nm = static_cast<int>(moving_.size());
    thread_local std::vector<double> buf;
    thread_local std::vector<char> far;
    buf.resize(3 * ng + 5 * static_cast<std::size_t>(nm));
    far.resize(static_cast<std::size_t>(nm));
    double* bx = buf.data();
    double* by = bx + ng;
    double* bz = by + ng;
    place(q, bx, by, bz);
    Placement pl = placement();
    double* mx = bz + ng;
    double* my = mx + nm;
    double* mz = my + nm;
    double* tau = mz + nm;    // the clearance that certifies `want` for each moving link
    double* clear = tau + nm; // each moving link's clearance so far (capped at tau)
    for (int k = 0; k < nm; ++k) {
        const int g = moving_[k];
        mx[k] = bx[g];
        my[k] = by[g];
        mz[k] = bz[g];
        tau[k] = want * reach.link[g] + kMargin;
        clear[k] = tau[k];
        if (!(tau[k] < kInf)) return 0.0;
    }
    // A link's clearance from an obstacle, as finely as needed: its bound against the obstacle's
    // world box for all links at once (most are far), then its bound against the obstacle itself,
    // then its clusters and spheres.
    for (std::size_t oi = 0; oi < no; ++oi) {
        const Obstacle& o = obstacles_[oi];
        boundsFar(o.lo, o.hi, mx, my, mz, moving_r_.data(), tau, nm, far.data());
        for (int k = 0; k < nm; ++k) {
            if (far[k]) continue;
            const int g = moving_[k];
            const double c[3] = {bx[g], by[g], bz[g]};
            double d = minClearance(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, c, c + 1, c + 2, &coarse_.br[g], 1);
            if (d < tau[k]) d = obstacleClearance(g, o, pl.coarse, tau[k]);
            const Group& G = groups_[g];
            if (G.icount > 0) {
                // the inner spheres too: touching, they make a collision even where no sphere does
                placeInner(g, pl);
                const int i = G.ifirst;
                d = std::min(d, minClearance(o.kind, o.size, o.aabb_c, o.aabb_h, o.inv.m, pl.ix + i, pl.iy + i,
                                             pl.iz + i, inner_r_.data() + i, G.icount));
            }
            clear[k] = std::min(clear[k], d);
            if (clear[k] <= kMargin) return 0.0;
        }
    }
    if (voxels_)
        for (int k = 0; k < nm; ++k) {
            const int g = moving_[k];
            const double c[3] = {bx[g], by[g], bz[g]};
            double d = voxels_->clearance(c, coarse_.br[g]);
            if (d < tau[k]) d = voxelClearance(g, pl.coarse, tau[k]);
            clear[k] = std::min(clear[k], d);
            if (clear[k] <= kMargin) return 0.0;
        }
    double best = want;
    for (int k = 0; k < nm; ++k) {
        const double L = reach.link[moving_[k]];
        if (L > 0.0) best = std::min(best, (clear[k] - kMargin) / L);
    }
    for (std::size_t pi = 0; pi < self_pairs_.size(); ++pi) {
        const int a = self_pairs_[pi].first, b = self_pairs_[pi].second;
        const double L = reach.pair[pi];
        if (!(L < kInf)) return 0.0;
        const double t = best * L + kMargin;  // no pair needs to certify more than the links already do
        const double ca[3] = {bx[a], by[a], bz[a]}, cb[3] = {bx[b], by[b], bz[b]};
        double d = norm3(ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]) - coarse_.br[a] - coarse_.br[b];
        if (d < t) d = pairClearance(a, b, cb, pl.coarse, t);
        if (d <= kMargin) return 0.0;
        if (L > 0.0) best = std::min(best, (d - kMargin) / L);
    }
    return std::max(best, 0.0);
}

}  // namespace hp
