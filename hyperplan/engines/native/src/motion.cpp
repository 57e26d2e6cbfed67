#include "motion.hpp"

#include <cmath>
#include <deque>
#include <stdexcept>
#include <utility>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "spheres.hpp"

namespace ob = ompl::base;

namespace hp {
namespace {

const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// One motion's states, checked or certified.
class MotionCheck {
public:
    MotionCheck(const SphereChecker& sc, const double* a, const double* b, int dof, int n)
        : sc_(sc), a_(a), b_(b), dof_(dof), n_(n) {
        thread_local SphereChecker::Reach reach;
        thread_local std::vector<double> q;
        sc_.reach(a, b, reach);
        reach_ = &reach;
        q.resize(dof);
        q_ = q.data();
    }

    // Checks state i. Returns -1 if it is invalid, else how many states on each side of it are
    // certified valid with it (0: only itself), as far as `want` states.
    int evaluate(int i, int want) {
        ++evaluated;
        const double t = static_cast<double>(i) / n_;
        for (int d = 0; d < dof_; ++d) q_[d] = a_[d] + t * (b_[d] - a_[d]);
        const double c = want > 0 ? sc_.certified(q_, *reach_, static_cast<double>(want) / n_) : 0.0;
        if (c > 0.0) return std::min(want, static_cast<int>(std::floor(c * n_ + 1e-9)));
        return sc_.isValid(q_) ? 0 : -1;
    }

    int evaluated = 0;

private:
    const SphereChecker& sc_;
    const double *a_, *b_;
    const int dof_, n_;
    const SphereChecker::Reach* reach_;
    double* q_;
};

}  // namespace

int invalidOnMotion(const SphereChecker& sc, const double* a, const double* b, int dof, int n, bool first,
                    int* evaluated) {
    if (n < 1) throw std::invalid_argument("a motion needs at least one segment");
    MotionCheck m(sc, a, b, dof, n);
    int bad = 0;
    if (first) {
        for (int i = 1; i <= n;) {
            const int r = m.evaluate(i, n - i);
            if (r < 0) {
                bad = i;
                break;
            }
            i += r + 1;
        }
    } else {
        // the end state first, then stretches (lo, hi) whose ends are known valid and whose inside
        // is not, at their midpoints, widest first
        const int r = m.evaluate(n, n - 1);
        if (r < 0) {
            bad = n;
        } else {
            thread_local std::deque<std::pair<int, int>> open;
            open.clear();
            if (n - r > 1) open.emplace_back(0, n - r);
            while (!open.empty()) {
                const auto [lo, hi] = open.front();
                open.pop_front();
                const int mid = (lo + hi) / 2;
                const int rm = m.evaluate(mid, std::max(mid - lo, hi - mid) - 1);
                if (rm < 0) {
                    bad = mid;
                    break;
                }
                if (mid - rm - lo > 1) open.emplace_back(lo, mid - rm);
                if (hi - (mid + rm) > 1) open.emplace_back(mid + rm, hi);
            }
        }
    }
    *evaluated += m.evaluated;
    return bad;
}

SphereMotionValidator::SphereMotionValidator(const ob::SpaceInformationPtr& si, std::shared_ptr<const World> world,
                                             std::shared_ptr<std::atomic<std::uint64_t>> checks)
    : ob::MotionValidator(si), world_(std::move(world)), spheres_(*world_->spheres()), checks_(std::move(checks)),
      dof_(static_cast<int>(si->getStateDimension())) {}

bool SphereMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const int n = static_cast<int>(si_->getStateSpace()->validSegmentCount(s1, s2));
    int evaluated = 0;
    const bool ok = invalidOnMotion(spheres_, values(s1), values(s2), dof_, n, false, &evaluated) == 0;
    checks_->fetch_add(static_cast<std::uint64_t>(evaluated), std::memory_order_relaxed);
    if (ok)
        valid_++;
    else
        invalid_++;
    return ok;
}

bool SphereMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>& lastValid) const {
    const int n = static_cast<int>(si_->getStateSpace()->validSegmentCount(s1, s2));
    int evaluated = 0;
    const int bad = invalidOnMotion(spheres_, values(s1), values(s2), dof_, n, true, &evaluated);
    checks_->fetch_add(static_cast<std::uint64_t>(evaluated), std::memory_order_relaxed);
    if (bad == 0) {
        valid_++;
        return true;
    }
    const double t = static_cast<double>(bad - 1) / n;
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
    lastValid.second = t;
    invalid_++;
    return false;
}

}  // namespace hp
