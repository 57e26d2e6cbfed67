#include "motion.hpp"

#include <utility>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "check_timer.hpp"
#include "spheres.hpp"
#include "vamp.hpp"

namespace ob = ompl::base;

namespace hp {
namespace {

const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// interior indices 1..n-1 of an edge of n segments, coarse to fine (midpoints of ever smaller intervals)
const std::vector<int>& bisectionOrder(int n) {
    thread_local std::vector<int> order;
    thread_local int cached = -1;
    if (cached == n) return order;
    order.clear();
    std::vector<std::pair<int, int>> level{{0, n}}, next;
    while (!level.empty()) {
        next.clear();
        for (auto [a, b] : level) {
            if (b - a < 2) continue;
            const int m = (a + b) / 2;
            order.push_back(m);
            next.emplace_back(a, m);
            next.emplace_back(m, b);
        }
        level.swap(next);
    }
    cached = n;
    return order;
}

}  // namespace

BatchMotionValidator::BatchMotionValidator(const ob::SpaceInformationPtr& si, std::shared_ptr<const World> world,
                                           std::shared_ptr<std::atomic<std::uint64_t>> checks)
    : ob::MotionValidator(si), world_(std::move(world)), checks_(std::move(checks)),
      dof_(si->getStateDimension()) {}

bool BatchMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const CheckTimer timer;
    const SphereChecker* sc = world_->spheres();
    if (!si_->isValid(s2)) {  // counted by the state validity checker
        invalid_++;
        return false;
    }
    const int n = static_cast<int>(si_->getStateSpace()->validSegmentCount(s1, s2));
    const auto& order = bisectionOrder(n);
    const double* a = values(s1);
    const double* b = values(s2);
    thread_local std::vector<double> buf;
    buf.resize(static_cast<std::size_t>(kBatch) * dof_);
    int checked = 0;
    bool ok = true;
    for (std::size_t start = 0; ok && start < order.size(); start += kBatch) {
        const int k = static_cast<int>(std::min<std::size_t>(kBatch, order.size() - start));
        for (int i = 0; i < k; ++i) {
            const double t = static_cast<double>(order[start + i]) / n;
            for (unsigned int d = 0; d < dof_; ++d) buf[i * dof_ + d] = a[d] + t * (b[d] - a[d]);
        }
        if (sc) {
            ok = sc->firstInvalid(buf.data(), k, &checked) == k;
        } else {
            for (int i = 0; ok && i < k; ++i, ++checked) ok = world_->isValid(&buf[i * dof_]);
        }
    }
    checks_->fetch_add(static_cast<std::uint64_t>(checked), std::memory_order_relaxed);
    if (ok)
        valid_++;
    else
        invalid_++;
    return ok;
}

bool BatchMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
    const CheckTimer timer;
    const SphereChecker* sc = world_->spheres();
    const int n = static_cast<int>(si_->getStateSpace()->validSegmentCount(s1, s2));
    const double* a = values(s1);
    const double* b = values(s2);
    thread_local std::vector<double> buf;
    buf.resize(static_cast<std::size_t>(kBatch) * dof_);
    int checked = 0;
    int bad = -1;  // index (1..n) of the first invalid state along the edge
    for (int start = 1; bad < 0 && start <= n; start += kBatch) {
        const int k = std::min(kBatch, n - start + 1);
        for (int i = 0; i < k; ++i) {
            const double t = static_cast<double>(start + i) / n;
            for (unsigned int d = 0; d < dof_; ++d) buf[i * dof_ + d] = a[d] + t * (b[d] - a[d]);
        }
        int first = k;
        if (sc) {
            first = sc->firstInvalid(buf.data(), k, &checked);
        } else {
            for (first = 0; first < k; ++first, ++checked)
                if (!world_->isValid(&buf[first * dof_])) break;
            if (first < k) ++checked;
        }
        if (first < k) bad = start + first;
    }
    checks_->fetch_add(static_cast<std::uint64_t>(checked), std::memory_order_relaxed);
    if (bad < 0) {
        valid_++;
        return true;
    }
    const double t = static_cast<double>(bad - 1) / n;
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
    lastValid.second = t;
    invalid_++;
    return false;
}

int firstInvalidOnEdge(const SphereChecker& sc, const double* a, const double* b, unsigned int dof, int n,
                       double until, int* checked) {
    constexpr int kBatch = BatchMotionValidator::kBatch;
    thread_local std::vector<double> buf;
    buf.resize(static_cast<std::size_t>(kBatch) * dof);
    for (int start = 1; start <= n && static_cast<double>(start) / n <= until; start += kBatch) {
        const int k = std::min(kBatch, n - start + 1);
        for (int i = 0; i < k; ++i) {
            const double t = static_cast<double>(start + i) / n;
            for (unsigned int d = 0; d < dof; ++d) buf[i * dof + d] = a[d] + t * (b[d] - a[d]);
        }
        const int first = sc.firstInvalid(buf.data(), k, checked);
        if (first < k) return start + first;
    }
    return -1;
}

VampMotionValidator::VampMotionValidator(const ob::SpaceInformationPtr& si, std::shared_ptr<const World> world,
                                         std::shared_ptr<std::atomic<std::uint64_t>> checks,
                                         std::shared_ptr<const std::atomic<bool>> self_on)
    : ob::MotionValidator(si), world_(std::move(world)), checks_(std::move(checks)), self_on_(std::move(self_on)),
      dof_(si->getStateDimension()) {}

int VampMotionValidator::firstSelfCollision(const ob::State* s1, const ob::State* s2, double until,
                                            int* n_out, std::uint64_t* checked) const {
    const SphereChecker* sc = world_->spheres();
    // the states the meshes' own validator (and the re-validation at factor 1) would check, so a
    // path planned here has no self-collision there; in order, stopping past `until`
    const int n = static_cast<int>(si_->getStateSpace()->validSegmentCount(s1, s2));
    *n_out = n;
    if (!sc) return -1;
    int count = 0;
    const int bad = firstInvalidOnEdge(*sc, values(s1), values(s2), dof_, n, until, &count);
    *checked += static_cast<std::uint64_t>(count);
    return bad;
}

bool VampMotionValidator::lastValidSelfFree(const ob::State* s1, const ob::State* s2, double t,
                                            std::uint64_t* checked) const {
    // The last valid state is one of VAMP's (VAMP's fraction) or of the self check's; a planner
    // that extends partially keeps it as a waypoint, so the self check must have seen it too, or
    // a path's waypoint may self-collide (measured on MotionBenchMaker's Fetch: BKPIECE1's
    // waypoints "base_link touches wrist_flex_link" on the meshes). If it does, no progress:
    // the edge's start is the last valid state.
    const SphereChecker* sc = world_->spheres();
    if (!sc) return true;
    thread_local std::vector<double> q;
    q.resize(dof_);
    const double* a = values(s1);
    const double* b = values(s2);
    for (unsigned int d = 0; d < dof_; ++d) q[d] = a[d] + t * (b[d] - a[d]);
    ++*checked;
    return sc->isValid(q.data());
}

bool VampMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const CheckTimer timer;
    std::uint64_t checked = 0;
    // as OMPL's discrete validator, no bounds check: the planners keep states inside them
    bool ok = world_->vamp()->checkMotion(values(s1), values(s2), &checked);
    int n = 0;
    if (ok && selfOn()) ok = firstSelfCollision(s1, s2, 1.0, &n, &checked) < 0;
    checks_->fetch_add(checked, std::memory_order_relaxed);
    if (ok)
        valid_++;
    else
        invalid_++;
    return ok;
}

bool VampMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& lastValid) const {
    const CheckTimer timer;
    std::uint64_t checked = 0;
    double t = 1.0;
    bool ok = world_->vamp()->checkMotion(values(s1), values(s2), &t, &checked);
    if (selfOn()) {
        int n = 0;
        const int bad = firstSelfCollision(s1, s2, t, &n, &checked);
        if (bad > 0 && static_cast<double>(bad - 1) / n < t) {
            t = static_cast<double>(bad - 1) / n;
            ok = false;
        }
        if (!ok && t > 0.0 && !lastValidSelfFree(s1, s2, t, &checked)) t = 0.0;
    }
    checks_->fetch_add(checked, std::memory_order_relaxed);
    if (ok) {
        valid_++;
        return true;
    }
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
    lastValid.second = t;
    invalid_++;
    return false;
}

}  // namespace hp
