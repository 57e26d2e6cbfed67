#include "planning.hpp"

#include "check_timer.hpp"
#include "motion.hpp"
#include "spheres.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <limits>
#include <stdexcept>
#include <thread>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace hp {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

class Checker : public ob::StateValidityChecker {
public:
    // self_on (when given): whether collision: vamp's self check is on now (the lazy self check
    // turns it off for its first attempt)
    Checker(const ob::SpaceInformationPtr& si, std::shared_ptr<const World> world,
            std::shared_ptr<std::atomic<std::uint64_t>> count, std::shared_ptr<const std::atomic<bool>> self_on = nullptr)
        : ob::StateValidityChecker(si), world_(std::move(world)), count_(std::move(count)), self_on_(std::move(self_on)) {}

    bool isValid(const ob::State* state) const override {
        const CheckTimer timer;
        count_->fetch_add(1, std::memory_order_relaxed);
        return world_->isValid(state->as<ob::RealVectorStateSpace::StateType>()->values,
                               !self_on_ || self_on_->load(std::memory_order_relaxed));
    }

private:
    std::shared_ptr<const World> world_;
    std::shared_ptr<std::atomic<std::uint64_t>> count_;
    std::shared_ptr<const std::atomic<bool>> self_on_;
};

// The end effector's position by forward kinematics (OMPL infers the cell sizes).
class EndEffectorProjection : public ob::ProjectionEvaluator {
public:
    EndEffectorProjection(const ob::StateSpacePtr& space, std::shared_ptr<const Robot> robot)
        : ob::ProjectionEvaluator(space), robot_(std::move(robot)) {}

    unsigned int getDimension() const override { return 3; }

    void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> out) const override {
        const Affine t = robot_->endEffector(state->as<ob::RealVectorStateSpace::StateType>()->values);
        out[0] = t.m[3];
        out[1] = t.m[7];
        out[2] = t.m[11];
    }

private:
    std::shared_ptr<const Robot> robot_;
};

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? "none" : s;
}

double pathDuration(og::PathGeometric& path, const std::vector<double>& velocity) {
    const auto& states = path.getStates();
    double total = 0.0;
    for (std::size_t k = 1; k < states.size(); ++k) {
        const double* a = states[k - 1]->as<ob::RealVectorStateSpace::StateType>()->values;
        const double* b = states[k]->as<ob::RealVectorStateSpace::StateType>()->values;
        double slowest = 0.0;
        for (std::size_t i = 0; i < velocity.size(); ++i)
            slowest = std::max(slowest, std::fabs(b[i] - a[i]) / velocity[i]);
        total += slowest;
    }
    return total;
}

std::vector<std::vector<double>> waypoints(og::PathGeometric& path, std::size_t dof) {
    std::vector<std::vector<double>> out;
    for (const ob::State* s : path.getStates()) {
        const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        out.emplace_back(v, v + dof);
    }
    return out;
}

// OMPL's benchmark tool reads the "best cost" progress property while the planner runs;
// planners that do not call the intermediate-solution callback report this way. Empty if it has none.
std::function<std::string()> bestCostProperty(const ob::Planner& planner) {
    for (const auto& kv : planner.getPlannerProgressProperties())
        if (kv.first.rfind("best cost", 0) == 0) return kv.second;
    return nullptr;
}

// Reads a progress property every 5 ms on a thread of its own, from construction until stop()
// (or destruction); found() gets each value that parses as a number.
class CostPoller {
public:
    CostPoller(std::function<std::string()> best_cost, std::function<void(double)> found) {
        if (!best_cost) return;
        thread_ = std::thread([this, best_cost = std::move(best_cost), found = std::move(found)] {
            std::unique_lock<std::mutex> lock(mutex_);
            while (!cv_.wait_for(lock, std::chrono::milliseconds(5), [this] { return done_; })) {
                const std::string v = best_cost();
                char* end = nullptr;
                const double c = std::strtod(v.c_str(), &end);
                if (end != v.c_str()) found(c);
            }
        });
    }
    CostPoller(const CostPoller&) = delete;
    CostPoller& operator=(const CostPoller&) = delete;
    ~CostPoller() { stop(); }

    void stop() {
        if (!thread_.joinable()) return;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
        }
        cv_.notify_all();
        thread_.join();
    }

private:
    std::mutex mutex_;
    std::condition_variable cv_;
    bool done_ = false;
    std::thread thread_;
};

}  // namespace

MotionChecks checkMotions(std::shared_ptr<const World> world, const ProblemSpec& problem, const std::vector<double>& a,
                          const std::vector<double>& b, bool last_valid) {
    const std::size_t dof = problem.lower.size();
    if (dof == 0 || a.size() != b.size() || a.size() % dof)
        throw std::invalid_argument("edges: expected two (N, dof) arrays");
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(dof));
    ob::RealVectorBounds bounds(static_cast<unsigned int>(dof));
    for (std::size_t i = 0; i < dof; ++i) {
        bounds.setLow(i, problem.lower[i]);
        bounds.setHigh(i, problem.upper[i]);
    }
    space->setBounds(bounds);
    space->setLongestValidSegmentFraction(problem.segment_fraction);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checks = std::make_shared<std::atomic<std::uint64_t>>(0);
    si->setStateValidityChecker(std::make_shared<Checker>(si, world, checks));
    if (world->vamp())
        si->setMotionValidator(std::make_shared<VampMotionValidator>(si, world, checks));
    else if (world->spheres())
        si->setMotionValidator(std::make_shared<BatchMotionValidator>(si, world, checks));
    si->setup();
    ob::ScopedState<> s1(space), s2(space), last(space);
    MotionChecks out;
    for (std::size_t e = 0; e < a.size() / dof; ++e) {
        for (std::size_t i = 0; i < dof; ++i) {
            s1[i] = a[e * dof + i];
            s2[i] = b[e * dof + i];
        }
        std::pair<ob::State*, double> lv(last.get(), 0.0);
        out.valid.push_back(last_valid ? si->checkMotion(s1.get(), s2.get(), lv) : si->checkMotion(s1.get(), s2.get()));
    }
    out.checks = checks->load();
    return out;
}

Planning::Planning(std::shared_ptr<const World> world, const ProblemSpec& problem, const std::string& name,
                   const std::vector<std::pair<std::string, std::string>>& params, const std::string& projection,
                   bool mode_speed, std::shared_ptr<const World> path_world)
    : world_(std::move(world)), problem_(problem), checks_(std::make_shared<std::atomic<std::uint64_t>>(0)),
      self_on_(std::make_shared<std::atomic<bool>>(true)), path_world_(std::move(path_world)),
      lazy_(path_world_ && path_world_->spheres() && mode_speed && world_->vamp() && world_->spheres()) {
    if (path_world_ && path_world_->robot->dof() != world_->robot->dof())
        throw std::invalid_argument("path_world: its robot's joints do not match the world's");
    const std::size_t dof = problem.lower.size();
    if (dof == 0 || problem.upper.size() != dof || problem.start.size() != dof || problem.goal.size() != dof ||
        problem.velocity.size() != dof)
        throw std::invalid_argument("bounds, start, goal and velocity limits need one value per joint");
    if (static_cast<std::size_t>(world_->robot->dof()) != dof)
        throw std::invalid_argument("the problem's joints do not match the robot's");
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(dof));
    ob::RealVectorBounds bounds(static_cast<unsigned int>(dof));
    for (std::size_t i = 0; i < dof; ++i) {
        bounds.setLow(i, problem.lower[i]);
        bounds.setHigh(i, problem.upper[i]);
    }
    space->setBounds(bounds);
    space->setLongestValidSegmentFraction(problem.segment_fraction);
    ss_ = std::make_shared<og::SimpleSetup>(space);
    auto si = ss_->getSpaceInformation();
    ss_->setStateValidityChecker(std::make_shared<Checker>(si, world_, checks_, self_on_));
    if (world_->vamp())
        si->setMotionValidator(std::make_shared<VampMotionValidator>(si, world_, checks_, self_on_));
    else if (world_->spheres())
        si->setMotionValidator(std::make_shared<BatchMotionValidator>(si, world_, checks_));
    ob::ScopedState<> start(space), goal(space);
    for (std::size_t i = 0; i < dof; ++i) {
        start[i] = problem.start[i];
        goal[i] = problem.goal[i];
    }
    ss_->setStartAndGoalStates(start, goal);
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ob::Cost(mode_speed ? std::numeric_limits<double>::infinity() : 0.0));
    ss_->setOptimizationObjective(objective);

    planner_ = allocatePlanner(name, si);
    std::vector<std::string> names;
    planner_->params().getParamNames(names);
    // in the caller's order (hyperplan.planning.catalog.application_order: range first), now and after setup()
    const auto& ordered = params;
    for (const auto& kv : ordered) {
        if (!planner_->params().hasParam(kv.first))
            throw std::invalid_argument("planner " + name + " has no parameter '" + kv.first + "'; valid: " +
                                        join(names));
        if (!planner_->params().setParam(kv.first, kv.second)) {
            const auto& p = planner_->params().getParam(kv.first);
            throw std::invalid_argument("planner " + name + ": parameter " + kv.first + ": OMPL refused the value '" +
                                        kv.second + "' (suggested range " + p->getRangeSuggestion() +
                                        "); valid parameters: " + join(names));
        }
    }
    // the caller names a projection for exactly the planners that take one (the catalogue's)
    if (!projection.empty()) {
        ob::ProjectionEvaluatorPtr proj;
        if (projection == "shoulder") {
            if (!(problem.projection_cells > 0))
                throw std::invalid_argument("projection_cells: expected a positive number of cells");
            std::vector<double> cells;
            for (unsigned int j : problem.projection_joints) {
                if (j >= dof) throw std::invalid_argument("projection joint out of range");
                cells.push_back((problem.upper[j] - problem.lower[j]) / problem.projection_cells);
            }
            proj = std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space, cells,
                                                                                 problem.projection_joints);
        } else if (projection == "end_effector") {
            proj = std::make_shared<EndEffectorProjection>(space, world_->robot);
        } else {
            throw std::invalid_argument("projection: expected shoulder or end_effector, got '" + projection + "'");
        }
        setProjection(name, planner_, proj);
    }
    ss_->setPlanner(planner_);
    // setup() before any clear(): AITstar::clear() on a planner that was never set up crashes (OMPL 1.5.2)
    ss_->setup();
    for (const auto& kv : ordered) planner_->params().setParam(kv.first, kv.second);
}

std::vector<std::string> Planning::progressProperties() const {
    std::vector<std::string> out;
    for (const auto& kv : planner_->getPlannerProgressProperties()) out.push_back(kv.first);
    return out;
}

std::map<std::string, std::string> Planning::paramValues() const {
    std::map<std::string, std::string> out;
    planner_->params().getParams(out);
    return out;
}

void Planning::startRun() {
    ss_->clear();
    checks_->store(0);
    self_on_->store(!lazy_);  // lazy: VAMP alone until a path self-collides
    cut_goal_distance_.reset();
    std::lock_guard<std::mutex> lock(cost_mutex_);
    costs_.clear();
}

void Planning::recordCost(std::chrono::steady_clock::time_point started, double cost, double tolerance) {
    if (!std::isfinite(cost)) return;
    const double t = seconds(started, Clock::now());
    std::lock_guard<std::mutex> lock(cost_mutex_);
    if (costs_.empty() || cost < costs_.back().second * (1.0 - tolerance)) costs_.emplace_back(t, cost);
}

std::optional<ob::PlannerStatus> Planning::solve(double limit, std::uint64_t check_limit, std::string* message) {
    try {
        if (check_limit > 0) {
            auto checks = checks_;
            return ss_->solve(ob::plannerOrTerminationCondition(
                ob::timedPlannerTerminationCondition(limit),
                ob::PlannerTerminationCondition([checks, check_limit] { return checks->load() >= check_limit; })));
        }
        // Not ss_->solve(limit): for limits of 1 s and more OMPL then evaluates the time in a
        // thread of its own, started and joined inside every run (a millisecond-long VAMP
        // solve paid for that thread, more so on a loaded machine). The planners call the
        // condition every iteration anyway, so reading the clock there is all it takes.
        return ss_->solve(ob::timedPlannerTerminationCondition(limit));
    } catch (const std::exception& e) {
        *message = e.what();
        return std::nullopt;
    }
}

std::string Planning::outcome(const std::optional<ob::PlannerStatus>& status) const {
    using S = ob::PlannerStatus;
    if (!status) return "crash";
    const auto code = static_cast<S::StatusType>(*status);
    if (code == S::CRASH) return "crash";
    if (code == S::EXACT_SOLUTION && ss_->haveExactSolutionPath()) return "exact";
    if ((code == S::EXACT_SOLUTION || code == S::APPROXIMATE_SOLUTION) && ss_->haveSolutionPath())
        return "approximate";
    if (code == S::INVALID_START) return "invalid_start";
    if (code == S::INVALID_GOAL) return "invalid_goal";
    return "timeout";
}

void Planning::simplifySolution(og::PathGeometric& path, double simplify_time, std::uint64_t check_limit,
                                std::uint64_t simplify_checks) {
    og::PathSimplifier simplifier(ss_->getSpaceInformation());
    if (check_limit == 0) {
        simplifier.simplify(path, simplify_time);
        return;
    }
    auto checks = checks_;
    const std::uint64_t until = checks_->load() + simplify_checks;
    simplifier.simplify(path, ob::plannerOrTerminationCondition(
                                  ob::timedPlannerTerminationCondition(simplify_time),
                                  ob::PlannerTerminationCondition([checks, until] { return checks->load() >= until; })));
}

void Planning::readSolution(RunResult& r, bool simplify, double simplify_time, bool keep_path,
                            std::uint64_t check_limit, std::uint64_t simplify_checks) {
    og::PathGeometric& path = ss_->getSolutionPath();
    r.length = path.length();
    if (r.status == "exact") {
        r.goal_distance = 0.0;
    } else {
        const double d = cut_goal_distance_ ? *cut_goal_distance_ : ss_->getProblemDefinition()->getSolutionDifference();
        if (std::isfinite(d) && d >= 0) r.goal_distance = d;
    }
    if (keep_path) r.raw_path = waypoints(path, problem_.lower.size());
    if (r.status == "exact" && simplify) {
        simplifySolution(path, simplify_time, check_limit, simplify_checks);
        r.simplified_length = path.length();
        if (keep_path) r.simplified_path = waypoints(path, problem_.lower.size());
    }
    r.duration = pathDuration(path, problem_.velocity);
}

void Planning::collectCosts(RunResult& r, bool record_costs) {
    {
        std::lock_guard<std::mutex> lock(cost_mutex_);
        for (const auto& c : costs_)
            if (c.first <= r.time) r.cost_over_time.push_back(c);
    }
    // the solution the planner handed over last is the best one found: the last point is its
    // exact length (a polled, rounded cost of the same path is corrected)
    if (record_costs && r.status == "exact") {
        auto& cot = r.cost_over_time;
        if (!cot.empty() && std::fabs(*r.length - cot.back().second) <= 1e-4 * *r.length &&
            (cot.size() < 2 || *r.length < cot[cot.size() - 2].second))
            cot.back().second = *r.length;
        else if (cot.empty() || *r.length < cot.back().second)
            cot.emplace_back(r.time, *r.length);
    }
}

std::pair<std::size_t, double> Planning::firstPathContact(const og::PathGeometric& path, bool* self) const {
    const std::size_t n = path.getStateCount();
    if (n == 0) return {0, 0.0};
    const SphereChecker& exact = *path_world_->spheres();
    const unsigned int dof = static_cast<unsigned int>(problem_.lower.size());
    auto values = [](const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; };
    auto selfCollides = [&](const double* q) { return !world_->spheres()->isValid(q); };
    int checked = 1;
    std::pair<std::size_t, double> found{n, 0.0};
    if (!exact.isValid(values(path.getState(0)))) {
        *self = selfCollides(values(path.getState(0)));
        found = {0, -1.0};
    }
    // each edge at the states the meshes' motion validator checks (its end included)
    for (std::size_t k = 0; k + 1 < n && found.first == n; ++k) {
        const double* a = values(path.getState(k));
        const double* b = values(path.getState(k + 1));
        const int m = static_cast<int>(ss_->getStateSpace()->validSegmentCount(path.getState(k), path.getState(k + 1)));
        const int bad = firstInvalidOnEdge(exact, a, b, dof, m, 1.0, &checked);
        if (bad < 0) continue;
        std::vector<double> q(dof);
        const double t = static_cast<double>(bad) / m;  // the state firstInvalidOnEdge found
        for (unsigned int d = 0; d < dof; ++d) q[d] = a[d] + t * (b[d] - a[d]);
        *self = selfCollides(q.data());
        found = {k, static_cast<double>(bad - 1) / m};
    }
    checks_->fetch_add(static_cast<std::uint64_t>(checked), std::memory_order_relaxed);
    return found;
}

std::optional<ob::PlannerStatus> Planning::lazySelfCheck(std::optional<ob::PlannerStatus> status,
                                                         Clock::time_point started, double limit,
                                                         std::uint64_t check_limit, RunResult& r) {
    for (;;) {
        const std::string got = outcome(status);
        if (got != "exact" && got != "approximate") return status;
        og::PathGeometric& path = ss_->getSolutionPath();
        bool self = false;
        const auto [k, f] = firstPathContact(path, &self);
        if (k == path.getStateCount()) return status;
        if (got == "approximate") {
            // what the planner reached is not known to be reachable: keep the path's collision-free part
            auto si = ss_->getSpaceInformation();
            og::PathGeometric cut(si);
            for (std::size_t i = 0; i <= k; ++i) cut.append(path.getState(i));  // k = 0: the start collides
            if (f > 0.0) {
                ob::State* s = si->allocState();
                si->getStateSpace()->interpolate(path.getState(k), path.getState(k + 1), f, s);
                cut.append(s);
                si->freeState(s);
            }
            const auto* goal = dynamic_cast<const ob::GoalRegion*>(ss_->getProblemDefinition()->getGoal().get());
            if (goal) cut_goal_distance_ = goal->distanceGoal(cut.getState(cut.getStateCount() - 1));
            path = cut;
            return status;
        }
        ++r.replans;
        if (self) self_on_->store(true);
        ss_->clear();
        const double left = limit - seconds(started, Clock::now());
        if (left <= 0.0) return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        status = solve(left, check_limit, &r.message);
    }
}

RunResult Planning::run(double limit, bool simplify, double simplify_time, bool record_costs, bool keep_path,
                        std::uint64_t check_limit, std::uint64_t simplify_checks) {
    startRun();
    const auto started = Clock::now();
    auto pdef = ss_->getProblemDefinition();
    // The callback hands over the cost itself; the progress property prints it with a few
    // digits only, so a polled value counts as better only when clearly lower (the same
    // solution reported both ways must not look like an improvement).
    if (record_costs)
        pdef->setIntermediateSolutionCallback(
            [this, started](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
                recordCost(started, cost.value(), 1e-9);
            });
    else
        pdef->setIntermediateSolutionCallback(ob::ReportIntermediateSolutionFn());
    RunResult r;
    std::optional<ob::PlannerStatus> status;
    Clock::time_point finished;
    {
        CostPoller poller(record_costs ? bestCostProperty(*planner_) : nullptr,
                          [this, started](double cost) { recordCost(started, cost, 1e-4); });
        status = solve(limit, check_limit, &r.message);
        if (lazy_) status = lazySelfCheck(status, started, limit, check_limit, r);
        finished = Clock::now();
    }
    r.time = seconds(started, finished);
    r.checks = checks_->load();
    r.status = outcome(status);
    if (r.status == "exact" || r.status == "approximate")
        readSolution(r, simplify, simplify_time, keep_path, check_limit, simplify_checks);
    collectCosts(r, record_costs);
    pdef->setIntermediateSolutionCallback(ob::ReportIntermediateSolutionFn());
    return r;
}

}  // namespace hp
