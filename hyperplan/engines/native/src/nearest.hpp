// Exact nearest neighbours in a real vector space (Euclidean distance) for
// OMPL's tree planners: a bucket k-d tree that splits a leaf at its median
// along its widest axis once it holds more than kBucket points.
//
// Why not OMPL's default (GNAT): with the sphere model a check costs about a
// microsecond, and GNAT's distance calls (a std::function, a virtual call
// and a pointer chase to each state's values) became half of a planner's
// time on MotionBenchMaker's Fetch problems. Here each leaf keeps its points'
// coordinates side by side, so a query scans contiguous memory.
//
// The answers are the same as GNAT's (both are exact); only exact distance
// ties may be broken differently.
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

namespace hp {

// Coords(const T&) -> const double*: the point's dim coordinates (the state's values)
template <typename T, typename Coords>
class KdNearest : public ompl::NearestNeighbors<T> {
public:
    explicit KdNearest(unsigned int dim, Coords coords = Coords()) : dim_(dim), coords_(coords) { clear(); }

    bool reportsSortedResults() const override { return true; }

    void clear() override {
        nodes_.assign(1, Node{});
        size_ = 0;
    }

    std::size_t size() const override { return size_; }

    void add(const T& data) override {
        const double* p = coords_(data);
        const int leaf = leafOf(p);
        Node& n = nodes_[leaf];
        n.items.push_back(data);
        n.pts.insert(n.pts.end(), p, p + dim_);
        ++size_;
        if (n.items.size() > kBucket) split(leaf);
    }

    bool remove(const T& data) override {
        Node& n = nodes_[leafOf(coords_(data))];
        for (std::size_t i = 0; i < n.items.size(); ++i) {
            if (!(n.items[i] == data)) continue;
            n.items.erase(n.items.begin() + i);
            n.pts.erase(n.pts.begin() + i * dim_, n.pts.begin() + (i + 1) * dim_);
            --size_;
            return true;
        }
        return false;
    }

    T nearest(const T& data) const override {
        if (size_ == 0) throw ompl::Exception("No elements found in nearest neighbors data structure");
        const double* q = coords_(data);
        double best = std::numeric_limits<double>::infinity();
        const T* found = nullptr;
        nearestIn(0, q, best, found);
        return *found;
    }

    void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
        nbh.clear();
        if (k == 0 || size_ == 0) return;
        Heap heap;
        nearestKIn(0, coords_(data), k, heap);
        drain(heap, nbh);
    }

    void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
        nbh.clear();
        std::vector<std::pair<double, T>> hits;
        withinIn(0, coords_(data), radius * radius, hits);
        std::stable_sort(hits.begin(), hits.end(),
                         [](const std::pair<double, T>& a, const std::pair<double, T>& b) { return a.first < b.first; });
        for (auto& h : hits) nbh.push_back(h.second);
    }

    void list(std::vector<T>& data) const override {
        data.clear();
        for (const Node& n : nodes_)
            if (n.leaf()) data.insert(data.end(), n.items.begin(), n.items.end());
    }

private:
    static constexpr std::size_t kBucket = 24;

    struct Node {
        int axis = -1;  // -1: a leaf
        double cut = 0.0;
        int lo = -1, hi = -1;  // children: coordinate < cut / >= cut
        std::vector<T> items;
        std::vector<double> pts;  // dim_ per item, in the items' order
        bool leaf() const { return axis < 0; }
    };

    struct ByDistance {
        bool operator()(const std::pair<double, T>& a, const std::pair<double, T>& b) const { return a.first < b.first; }
    };
    using Heap = std::priority_queue<std::pair<double, T>, std::vector<std::pair<double, T>>, ByDistance>;

    int leafOf(const double* p) const {
        int i = 0;
        while (!nodes_[i].leaf()) i = p[nodes_[i].axis] < nodes_[i].cut ? nodes_[i].lo : nodes_[i].hi;
        return i;
    }

    double dist2(const double* a, const double* b) const {
        double s = 0.0;
        for (unsigned int d = 0; d < dim_; ++d) {
            const double e = a[d] - b[d];
            s += e * e;
        }
        return s;
    }

    void split(int leaf) {
        // widest axis of the leaf's points; a leaf of identical points stays a leaf
        const std::size_t n = nodes_[leaf].items.size();
        const std::vector<double>& pts = nodes_[leaf].pts;
        int axis = -1;
        double widest = 0.0;
        for (unsigned int d = 0; d < dim_; ++d) {
            double lo = pts[d], hi = pts[d];
            for (std::size_t i = 1; i < n; ++i) {
                lo = std::min(lo, pts[i * dim_ + d]);
                hi = std::max(hi, pts[i * dim_ + d]);
            }
            if (hi - lo > widest) {
                widest = hi - lo;
                axis = static_cast<int>(d);
            }
        }
        if (axis < 0) return;
        std::vector<double> vals(n);
        for (std::size_t i = 0; i < n; ++i) vals[i] = pts[i * dim_ + axis];
        std::nth_element(vals.begin(), vals.begin() + n / 2, vals.end());
        double cut = vals[n / 2];
        // all points at or above the median may share its value: cut between them and the lower ones
        if (cut == *std::min_element(vals.begin(), vals.end())) {
            double next = std::numeric_limits<double>::infinity();
            for (double v : vals)
                if (v > cut) next = std::min(next, v);
            cut = next;
        }
        Node lo, hi;
        for (std::size_t i = 0; i < n; ++i) {
            Node& side = pts[i * dim_ + axis] < cut ? lo : hi;
            side.items.push_back(nodes_[leaf].items[i]);
            side.pts.insert(side.pts.end(), pts.begin() + i * dim_, pts.begin() + (i + 1) * dim_);
        }
        const int a = static_cast<int>(nodes_.size());
        nodes_.push_back(std::move(lo));
        nodes_.push_back(std::move(hi));
        Node& parent = nodes_[leaf];  // nodes_ may have moved
        parent.axis = axis;
        parent.cut = cut;
        parent.lo = a;
        parent.hi = a + 1;
        parent.items.clear();
        parent.items.shrink_to_fit();
        parent.pts.clear();
        parent.pts.shrink_to_fit();
    }

    void nearestIn(int i, const double* q, double& best, const T*& found) const {
        const Node& n = nodes_[i];
        if (n.leaf()) {
            for (std::size_t k = 0; k < n.items.size(); ++k) {
                const double d = dist2(q, &n.pts[k * dim_]);
                if (d < best) {
                    best = d;
                    found = &n.items[k];
                }
            }
            return;
        }
        const double off = q[n.axis] - n.cut;
        nearestIn(off < 0 ? n.lo : n.hi, q, best, found);
        if (off * off < best) nearestIn(off < 0 ? n.hi : n.lo, q, best, found);
    }

    void nearestKIn(int i, const double* q, std::size_t k, Heap& heap) const {
        const Node& n = nodes_[i];
        if (n.leaf()) {
            for (std::size_t j = 0; j < n.items.size(); ++j) {
                const double d = dist2(q, &n.pts[j * dim_]);
                if (heap.size() < k) {
                    heap.emplace(d, n.items[j]);
                } else if (d < heap.top().first) {
                    heap.pop();
                    heap.emplace(d, n.items[j]);
                }
            }
            return;
        }
        const double off = q[n.axis] - n.cut;
        nearestKIn(off < 0 ? n.lo : n.hi, q, k, heap);
        if (heap.size() < k || off * off < heap.top().first) nearestKIn(off < 0 ? n.hi : n.lo, q, k, heap);
    }

    void withinIn(int i, const double* q, double r2, std::vector<std::pair<double, T>>& hits) const {
        const Node& n = nodes_[i];
        if (n.leaf()) {
            for (std::size_t j = 0; j < n.items.size(); ++j) {
                const double d = dist2(q, &n.pts[j * dim_]);
                if (d <= r2) hits.emplace_back(d, n.items[j]);
            }
            return;
        }
        const double off = q[n.axis] - n.cut;
        withinIn(off < 0 ? n.lo : n.hi, q, r2, hits);
        if (off * off <= r2) withinIn(off < 0 ? n.hi : n.lo, q, r2, hits);
    }

    static void drain(Heap& heap, std::vector<T>& out) {
        out.resize(heap.size());
        for (std::size_t i = heap.size(); i-- > 0; heap.pop()) out[i] = heap.top().second;
    }

    unsigned int dim_;
    Coords coords_;
    // Never drawn from. GNAT makes one RNG per tree, which takes the next seed of OMPL's seed
    // sequence; this one takes it too, so a seeded plan is the same plan as with GNAT (the same
    // samples, so the same path and check count), and runs stay comparable across the change.
    ompl::RNG seed_taker_;
    std::vector<Node> nodes_;
    std::size_t size_ = 0;
};

}  // namespace hp
