// Exact nearest neighbours in a real vector space (Euclidean distance) for
// OMPL's tree planners: a bucket k-d tree that splits a full leaf at its
// median along its widest axis, searched with incremental distances (Arya
// and Mount: the bound to a cell sums the squared offsets along every axis
// cut on the way, not only the last one's).
//
// Why not OMPL's default (GNAT): with the sphere model a check costs about a
// microsecond, and GNAT's distance calls (a std::function, a virtual call
// and a pointer chase to each state's values) became half of a planner's
// time on MotionBenchMaker's Fetch problems. Here each leaf keeps its points'
// coordinates axis by axis in a fixed-size block, so a leaf's distances are
// computed in one vectorized pass over contiguous memory.
//
// The answers are the same as GNAT's (both are exact); only exact distance
// ties may be broken differently.
//
// nearest() first scans a leaf in single precision (a copy of the coordinates,
// twice the lanes per AVX2 step) and skips it when even its nearest slot there
// is farther than the best so far by more than float rounding could make up;
// the leaves it does not skip are scanned in double precision as before, so
// the answer is the same.
//
// nearest() remembers its last query: RRTConnect's connect step asks for the
// nearest of the same state again after each motion it adds, and the answer
// is then the remembered one or a point added since, which add() compares
// as it goes. A removal forgets it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "simd.hpp"

namespace hp {

// Coords(const T&) -> const double*: the point's dim coordinates (the state's values)
template <typename T, typename Coords>
class KdNearest : public ompl::NearestNeighbors<T> {
public:
    explicit KdNearest(unsigned int dim, Coords coords = Coords()) : dim_(dim), coords_(coords) {
        // the search computes distances itself; this is for those who ask the structure for its
        // distance (LazyPRM's connection strategy bounds its neighbours with it)
        this->setDistanceFunction(
            [dim, coords](const T& a, const T& b) { return std::sqrt(squaredDistance(coords(a), coords(b), dim)); });
        clear();
    }

    bool reportsSortedResults() const override { return true; }

    void clear() override {
        last_.valid = false;
        nodes_.assign(1, Node{});
        pts_.clear();
        ptsf_.clear();
        reach_ = 0.0;
        newLeaf(0);
        size_ = 0;
    }

    std::size_t size() const override { return size_; }

    void add(const T& data) override {
        const double* p = coords_(data);
        int leaf = leafOf(p);
        if (full(leaf) && split(leaf)) leaf = leafOf(p);
        if (full(leaf)) grow(leaf);  // a leaf of one repeated point (or a split's crowded side)
        Node& n = nodes_[leaf];
        put(n, p, n.items.size());
        sync(n);
        n.items.push_back(data);
        for (unsigned int d = 0; d < dim_; ++d) reach_ = std::max(reach_, std::fabs(p[d]));
        ++size_;
        if (last_.valid) {
            const double d2 = squaredDistance(p, last_.q.data(), dim_);
            if (d2 < last_.d2) {
                last_.d2 = d2;
                last_.found = data;
            }
        }
    }

    bool remove(const T& data) override {
        last_.valid = false;
        Node& n = nodes_[leafOf(coords_(data))];
        for (std::size_t i = 0; i < n.items.size(); ++i) {
            if (!(n.items[i] == data)) continue;
            const std::size_t last = n.items.size() - 1;
            for (unsigned int d = 0; d < dim_; ++d) {
                column(n, d)[i] = column(n, d)[last];
                column(n, d)[last] = kFar;
            }
            n.items[i] = n.items[last];
            n.items.pop_back();
            --size_;
            sync(n);
            return true;
        }
        return false;
    }

    T nearest(const T& data) const override {
        if (size_ == 0) throw ompl::Exception("No elements found in nearest neighbors data structure");
        const double* q = coords_(data);
        if (last_.valid && std::equal(q, q + dim_, last_.q.begin())) return last_.found;
        Query query(*this, q);
        double best = std::numeric_limits<double>::infinity();
        const T* found = nullptr;
        // float rounding: each coordinate is off by at most half an ulp of the largest |coordinate|
        // in the tree or the query, so a float distance is short of the exact one by at most
        // sqrt(dim) ulps of that; the sum of squares adds a relative error below dim float epsilons
        double qmax = reach_;
        for (unsigned int d = 0; d < dim_; ++d) qmax = std::max(qmax, std::fabs(q[d]));
        const double slack = std::sqrt(static_cast<double>(dim_)) * 2.0 * qmax * 0x1p-23;
        const double shrink = 1.0 - 4.0 * dim_ * 0x1p-24;
        alignas(32) float qf[kMaxFloatDim];
        const bool prefilter = dim_ <= kMaxFloatDim;
        if (prefilter)
            for (unsigned int d = 0; d < dim_; ++d) qf[d] = static_cast<float>(q[d]);
        auto worth = [&](const Node& n) {
            if (!prefilter || stride(n) != kLeaf || best == std::numeric_limits<double>::infinity()) return true;
            alignas(32) float d2f[kLeaf];
            leafDistances16f(ptsf_.data() + n.base, qf, dim_, d2f);
            const double nearest_f = *std::min_element(d2f, d2f + kLeaf);
            const double reach = std::sqrt(best) + slack;
            return nearest_f * shrink <= reach * reach;
        };
        query.visit(0, 0.0, [&](const Node& n, const double* d2) {
            if (!d2) return best;  // skipped
            for (std::size_t i = 0; i < n.items.size(); ++i)
                if (d2[i] < best) {
                    best = d2[i];
                    found = &n.items[i];
                }
            return best;
        }, worth);
        last_.q.assign(q, q + dim_);
        last_.d2 = best;
        last_.found = *found;
        last_.valid = true;
        return *found;
    }

    void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
        nbh.clear();
        if (k == 0 || size_ == 0) return;
        Query query(*this, coords_(data));
        Heap heap;
        query.visit(0, 0.0, [&](const Node& n, const double* d2) {
            for (std::size_t i = 0; i < n.items.size(); ++i) {
                if (heap.size() < k) {
                    heap.emplace(d2[i], n.items[i]);
                } else if (d2[i] < heap.top().first) {
                    heap.pop();
                    heap.emplace(d2[i], n.items[i]);
                }
            }
            return heap.size() < k ? std::numeric_limits<double>::infinity() : heap.top().first;
        });
        nbh.resize(heap.size());
        for (std::size_t i = heap.size(); i-- > 0; heap.pop()) nbh[i] = heap.top().second;
    }

    void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
        nbh.clear();
        std::vector<std::pair<double, T>> hits;
        const double r2 = radius * radius;
        Query query(*this, coords_(data));
        // the bound passed back is just above r2, so cells at exactly the radius are visited
        const double reach = std::nextafter(r2, std::numeric_limits<double>::infinity());
        query.visit(0, 0.0, [&](const Node& n, const double* d2) {
            for (std::size_t i = 0; i < n.items.size(); ++i)
                if (d2[i] <= r2) hits.emplace_back(d2[i], n.items[i]);
            return reach;
        });
        std::stable_sort(hits.begin(), hits.end(), ByDistance());
        for (auto& h : hits) nbh.push_back(h.second);
    }

    void list(std::vector<T>& data) const override {
        data.clear();
        for (const Node& n : nodes_)
            if (n.leaf()) data.insert(data.end(), n.items.begin(), n.items.end());
    }

private:
    // points per leaf block: four AVX2 steps per axis
    static constexpr std::size_t kLeaf = 16;
    static_assert(kLeaf == 16, "a full leaf's distances are leafDistances16's");
    // the coordinate of an empty slot: its distance is +inf, never a neighbour
    static constexpr double kFar = std::numeric_limits<double>::infinity();

    struct Node {
        int axis = -1;  // -1: a leaf
        double cut = 0.0;
        int lo = -1, hi = -1;  // children: coordinate < cut / >= cut
        std::size_t base = 0;  // a leaf's block in pts_: axis d of slot i at base + d * kLeaf * blocks + i
        int blocks = 1;
        std::vector<T> items;
        bool leaf() const { return axis < 0; }
    };

    // the same sum in the same order as distances(), so ties compare as in a search
    static double squaredDistance(const double* p, const double* q, unsigned int dim) {
        double d2 = 0.0;
        for (unsigned int d = 0; d < dim; ++d) {
            const double e = p[d] - q[d];
            d2 += e * e;
        }
        return d2;
    }

    struct ByDistance {
        bool operator()(const std::pair<double, T>& a, const std::pair<double, T>& b) const { return a.first < b.first; }
    };
    using Heap = std::priority_queue<std::pair<double, T>, std::vector<std::pair<double, T>>, ByDistance>;

    // A search from q: visit(cell, bound, scan) descends to q's leaf first, then to each other cell
    // whose squared distance from q (the sum over the axes of the offsets to the cuts crossed) is
    // below the bound scan returns; scan(leaf, squared distances of its slots) sees each leaf visited.
    struct Query {
        const KdNearest& tree;
        const double* q;
        std::vector<double>& offset;  // per axis: q's offset to the current cell
        std::vector<double>& d2;
        Query(const KdNearest& t, const double* point)
            : tree(t), q(point), offset(scratch(0)), d2(scratch(1)) {
            offset.assign(t.dim_, 0.0);
        }
        // (one query at a time per thread: buffers kept between queries, not allocated for each)
        static std::vector<double>& scratch(int which) {
            thread_local std::vector<double> buffers[2];
            return buffers[which];
        }

        // worth(leaf): false to skip the leaf (its slots cannot beat the bound)
        template <class Scan, class Worth = bool (*)(const Node&)>
        double visit(int i, double cell2, const Scan& scan, const Worth& worth = always) {
            const Node& n = tree.nodes_[i];
            if (n.leaf()) {
                if (!worth(n)) return scan(n, nullptr);
                tree.distances(n, q, d2);
                return scan(n, d2.data());
            }
            const double off = q[n.axis] - n.cut;
            double bound = visit(off < 0 ? n.lo : n.hi, cell2, scan, worth);
            const double old = offset[n.axis];
            const double far2 = cell2 - old * old + off * off;
            if (far2 < bound) {
                offset[n.axis] = off;
                bound = visit(off < 0 ? n.hi : n.lo, far2, scan, worth);
                offset[n.axis] = old;
            }
            return bound;
        }
        static bool always(const Node&) { return true; }
    };

    std::size_t stride(const Node& n) const { return kLeaf * static_cast<std::size_t>(n.blocks); }
    double* column(Node& n, unsigned int d) { return pts_.data() + n.base + d * stride(n); }
    const double* column(const Node& n, unsigned int d) const { return pts_.data() + n.base + d * stride(n); }

    // the float copy of leaf n's block, after a change to its coordinates
    void sync(const Node& n) {
        if (ptsf_.size() < pts_.size()) ptsf_.resize(pts_.size(), std::numeric_limits<float>::infinity());
        const std::size_t m = dim_ * stride(n);
        for (std::size_t i = 0; i < m; ++i) ptsf_[n.base + i] = static_cast<float>(pts_[n.base + i]);
    }

    void put(Node& n, const double* p, std::size_t slot) {
        for (unsigned int d = 0; d < dim_; ++d) column(n, d)[slot] = p[d];
    }

    // squared distances from q to every slot of leaf n (+inf for the empty ones)
    void distances(const Node& n, const double* q, std::vector<double>& out) const {
        const std::size_t m = stride(n);
        if (out.size() < m) out.resize(m);
        double* o = out.data();
        if (m == kLeaf) {  // every leaf but those of repeated points
            leafDistances16(column(n, 0), q, dim_, o);
            return;
        }
        std::fill(o, o + m, 0.0);
        for (unsigned int d = 0; d < dim_; ++d) {
            const double* c = column(n, d);
            const double qd = q[d];
            for (std::size_t i = 0; i < m; ++i) {
                const double e = c[i] - qd;
                o[i] += e * e;
            }
        }
    }

    void newLeaf(int i) {
        nodes_[i].base = pts_.size();
        nodes_[i].blocks = 1;
        pts_.resize(pts_.size() + std::size_t(dim_) * kLeaf, kFar);
    }

    bool full(int i) const { return nodes_[i].items.size() == stride(nodes_[i]); }

    // gives leaf i one more block's room: a new, larger area at the end of pts_ (the old one is
    // left unused; this happens only to leaves of repeated points)
    void grow(int i) {
        Node& n = nodes_[i];
        const std::size_t old_base = n.base, old_stride = stride(n);
        ++n.blocks;
        n.base = pts_.size();
        pts_.resize(pts_.size() + std::size_t(dim_) * stride(n), kFar);
        for (unsigned int d = 0; d < dim_; ++d)
            for (std::size_t s = 0; s < n.items.size(); ++s) column(n, d)[s] = pts_[old_base + d * old_stride + s];
    }

    int leafOf(const double* p) const {
        int i = 0;
        while (!nodes_[i].leaf()) i = p[nodes_[i].axis] < nodes_[i].cut ? nodes_[i].lo : nodes_[i].hi;
        return i;
    }

    // splits a full leaf at the median of its widest axis; false if all its points are one point
    bool split(int leaf) {
        const std::size_t n = nodes_[leaf].items.size();
        int axis = -1;
        double widest = 0.0;
        for (unsigned int d = 0; d < dim_; ++d) {
            const double* c = column(nodes_[leaf], d);
            const auto mm = std::minmax_element(c, c + n);
            if (*mm.second - *mm.first > widest) {
                widest = *mm.second - *mm.first;
                axis = static_cast<int>(d);
            }
        }
        if (axis < 0) return false;
        std::vector<double> vals(column(nodes_[leaf], axis), column(nodes_[leaf], axis) + n);
        std::nth_element(vals.begin(), vals.begin() + n / 2, vals.end());
        double cut = vals[n / 2];
        // the median may be the smallest value (repeats): cut above it so that neither side is empty
        if (cut == *std::min_element(vals.begin(), vals.end())) {
            double next = std::numeric_limits<double>::infinity();
            for (double v : vals)
                if (v > cut) next = std::min(next, v);
            cut = next;
        }
        // the parent's block is reused by the lower child, the upper child gets a new one: the
        // points are taken out first
        const std::size_t old_stride = stride(nodes_[leaf]);
        const std::vector<double> block(pts_.begin() + nodes_[leaf].base,
                                        pts_.begin() + nodes_[leaf].base + dim_ * old_stride);
        const std::vector<T> items = std::move(nodes_[leaf].items);
        const int a = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        nodes_.emplace_back();
        nodes_[a].base = nodes_[leaf].base;
        nodes_[a].blocks = nodes_[leaf].blocks;
        std::fill(pts_.begin() + nodes_[a].base, pts_.begin() + nodes_[a].base + dim_ * old_stride, kFar);
        newLeaf(a + 1);
        std::vector<double> p(dim_);
        for (std::size_t s = 0; s < n; ++s) {
            for (unsigned int d = 0; d < dim_; ++d) p[d] = block[d * old_stride + s];
            const int side = p[axis] < cut ? a : a + 1;
            if (full(side)) grow(side);
            put(nodes_[side], p.data(), nodes_[side].items.size());
            nodes_[side].items.push_back(items[s]);
        }
        Node& node = nodes_[leaf];
        node.axis = axis;
        node.cut = cut;
        node.lo = a;
        node.hi = a + 1;
        sync(nodes_[a]);
        sync(nodes_[a + 1]);
        node.items.clear();  // (moved out above: a moved-from vector is only "valid")
        node.items.shrink_to_fit();
        return true;
    }

    unsigned int dim_;
    Coords coords_;
    std::vector<Node> nodes_;
    std::vector<double> pts_;  // the leaves' coordinate blocks
    std::vector<float> ptsf_;  // the same in single precision (nearest()'s first look at a leaf)
    double reach_ = 0.0;       // the largest |coordinate| added
    static constexpr unsigned int kMaxFloatDim = 32;
    std::size_t size_ = 0;
    // nearest()'s last query and its answer, kept up to date by add() (so a query is not thread-safe; nor is GNAT's)
    struct Last {
        bool valid = false;
        std::vector<double> q;
        double d2 = 0.0;
        T found{};
    };
    mutable Last last_;
    // Never drawn from. GNAT makes one RNG per tree, which takes the next seed of OMPL's seed
    // sequence; this one takes it too, so a seeded plan is the same plan as with GNAT (the same
    // samples, so the same path and check count), and runs stay comparable across the change.
    ompl::RNG seed_taker_;
};

}  // namespace hp
