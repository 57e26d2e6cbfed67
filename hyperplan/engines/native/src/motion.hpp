// Motion validation on the sphere model: the states of an edge that a checked
// state's clearance certifies free are skipped (clearance.cpp), so the edge's
// verdict is that of checking each state at the space's resolution, for fewer
// checks.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "world.hpp"

namespace hp {

class SphereChecker;

// The states a + (i / n) (b - a), i = 1..n, of a straight motion (dof values per state): the
// index of an invalid one, or 0 when all are valid (a itself is taken as valid). first: the first
// invalid state, looking in order; otherwise any, looking coarse to fine (midpoints of ever
// smaller stretches), which finds a collision sooner. *evaluated counts the states it checked.
int invalidOnMotion(const SphereChecker& sc, const double* a, const double* b, int dof, int n, bool first,
                    int* evaluated);

class SphereMotionValidator : public ompl::base::MotionValidator {
public:
    SphereMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const World> world,
                          std::shared_ptr<std::atomic<std::uint64_t>> checks);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

private:
    std::shared_ptr<const World> world_;
    const SphereChecker& spheres_;
    std::shared_ptr<std::atomic<std::uint64_t>> checks_;
    int dof_;
};

}  // namespace hp
