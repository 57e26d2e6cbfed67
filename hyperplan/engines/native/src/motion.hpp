// Motion validation that checks the states of an edge in batches (the sphere
// model): the end state first, then the interior states in bisection order,
// several per call, interpolated into one flat buffer without OMPL states.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "world.hpp"

namespace hp {

class SphereChecker;

// The first of the n states at fractions 1/n, 2/n, ..., 1 of the edge a-b (dof values each) that sc
// calls invalid, checked in order, BatchMotionValidator::kBatch per call, for as long as a call's
// first state lies at or before fraction `until`: its index 1..n, or -1. *checked counts the states.
int firstInvalidOnEdge(const SphereChecker& sc, const double* a, const double* b, unsigned int dof, int n,
                       double until, int* checked);

class BatchMotionValidator : public ompl::base::MotionValidator {
public:
    // how many states of an edge go to the checker per call
    static constexpr int kBatch = 8;

    BatchMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const World> world,
                         std::shared_ptr<std::atomic<std::uint64_t>> checks);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

private:
    std::shared_ptr<const World> world_;
    std::shared_ptr<std::atomic<std::uint64_t>> checks_;
    unsigned int dof_;
};

// collision: vamp: OMPL 2.0's VAMP motion validator (VAMP's rake at the robot's resolution), plus
// the lastValid overload it leaves out, which the KPIECE family, PDST and STRIDE extend with.
// When the world holds a self-collision model (World::spheres()), an edge VAMP passes is also
// checked for self-collisions at the states the meshes' validator checks, unless self_on (when
// given) reads false: the lazy self check plans without it and checks the solution path afterwards.
class VampMotionValidator : public ompl::base::MotionValidator {
public:
    VampMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const World> world,
                        std::shared_ptr<std::atomic<std::uint64_t>> checks,
                        std::shared_ptr<const std::atomic<bool>> self_on = nullptr);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

private:
    bool selfOn() const { return !self_on_ || self_on_->load(std::memory_order_relaxed); }
    // is the state at fraction t of the edge (checkMotion's last valid state) free of self-collisions?
    bool lastValidSelfFree(const ompl::base::State* s1, const ompl::base::State* s2, double t,
                           std::uint64_t* checked) const;
    // index (1..n) of the first self-colliding state of the n (validSegmentCount) along the edge,
    // checking those at fractions up to `until`; -1 when none (or no self-collision model)
    int firstSelfCollision(const ompl::base::State* s1, const ompl::base::State* s2, double until, int* n,
                           std::uint64_t* checked) const;

    std::shared_ptr<const World> world_;
    std::shared_ptr<std::atomic<std::uint64_t>> checks_;
    std::shared_ptr<const std::atomic<bool>> self_on_;
    unsigned int dof_;
};

}  // namespace hp
