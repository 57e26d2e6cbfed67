// Planning with OMPL on a World: planners by name, ParamSet parameters,
// projections, one run at a time (the Python side loops over runs, as the
// Python engine does, so finished runs reach the caller at once).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>

#include "world.hpp"

namespace hp {

struct ParamInfo {
    std::string name;
    std::string type;   // bool, int, uint, float, string
    std::string range;  // OMPL's range suggestion
    std::string value;  // OMPL's default
};

struct PlannerInfo {
    std::string name;
    std::vector<ParamInfo> params;
    bool projection = false;  // takes a projection evaluator
    bool optimizing = false;  // OMPL's PlannerSpecs::optimizingPaths
    bool multithreaded = false;
};

std::vector<std::string> plannerNames();
PlannerInfo plannerInfo(const std::string& name);
// tree planners (the RRT family, SST, the PRMs) made from now on search a k-d tree (true, the default) or OMPL's GNAT
// (false: to measure one against the other, benchmarks/nearest.py)
void useKdTrees(bool on);
ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);
// throws std::invalid_argument for a planner that takes no projection
void setProjection(const std::string& name, const ompl::base::PlannerPtr& planner,
                   const ompl::base::ProjectionEvaluatorPtr& projection);

struct RunResult {
    std::string status;  // exact, approximate, timeout, crash, invalid_start, invalid_goal
    double time = 0.0;
    std::optional<double> length, simplified_length, duration, goal_distance;
    std::vector<std::pair<double, double>> cost_over_time;
    std::uint64_t checks = 0;
    std::string message;  // what a crash said
    // how often collision: vamp's lazy self check threw a solution away and planned again
    int replans = 0;
    // waypoints (one row of dof values each), only when run(keep_path=true):
    // the planner's path, and the simplified one when it was simplified
    std::vector<std::vector<double>> raw_path, simplified_path;
};

struct ProblemSpec {
    std::vector<double> lower, upper, start, goal, velocity;
    // Always set from the job (hyperplan.constants.SEGMENT_FRACTION unless the run config says
    // otherwise): both bindings take it as a required argument. 0 makes OMPL throw if one forgets.
    double segment_fraction = 0.0;
    std::vector<unsigned int> projection_joints;
    // cells per joint range along each axis of the shoulder projection: set from the job as the
    // segment fraction is (hyperplan.constants.PROJECTION_CELLS); 0 makes the shoulder projection throw
    double projection_cells = 0.0;
};

// The motion checks a planner on this world makes (same state validity checker and motion validator,
// same resolution), for each edge a[i] -> b[i] (rows of dof values): the verdicts and the states
// checked. last_valid: through the overload that reports the last valid state (the KPIECE family's).
// For benchmarks/collision_vamp.py.
struct MotionChecks {
    std::vector<bool> valid;
    std::uint64_t checks = 0;
};
MotionChecks checkMotions(std::shared_ptr<const World> world, const ProblemSpec& problem, const std::vector<double>& a,
                          const std::vector<double>& b, bool last_valid);

class Planning {
public:
    // mode_speed: the first solution ends a run (cost threshold +inf);
    // otherwise the run goes on until its time is up (threshold 0).
    // path_world (collision: vamp's lazy self check): a world with the meshes' verdicts (our sphere
    // model and the scene, confirmed on the meshes). Given, with collision: vamp and a self-collision
    // model, in mode_speed only: each run plans with VAMP alone first, then checks the solution path on path_world, at
    // the states the meshes' motion validator checks, inside the run's time; a path that collides
    // there is thrown away and the planner starts again for the time left, with the self check on
    // every state once a path has self-collided (see lazySelfCheck).
    Planning(std::shared_ptr<const World> world, const ProblemSpec& problem, const std::string& planner,
             const std::vector<std::pair<std::string, std::string>>& params, const std::string& projection,
             bool mode_speed, std::shared_ptr<const World> path_world = nullptr);

    // record_costs: keep the best cost over time (intermediate-solution
    // callback, and OMPL's "best cost" progress property polled meanwhile)
    // keep_path: copy the solution's waypoints into the result (raw and simplified)
    // check_limit > 0: the run also ends after that many validity checks, and simplification after
    // simplify_checks more (--deterministic: work, not wall time, bounds the run; limit stays a safety net)
    RunResult run(double limit, bool simplify, double simplify_time, bool record_costs, bool keep_path = false,
                  std::uint64_t check_limit = 0, std::uint64_t simplify_checks = 0);

    std::vector<std::string> progressProperties() const;
    // the planner's parameters as OMPL reports them now
    std::map<std::string, std::string> paramValues() const;

private:
    // the steps of run()
    void startRun();
    void recordCost(std::chrono::steady_clock::time_point started, double cost, double tolerance);
    // OMPL's status, or nothing when the planner threw (what it said in message)
    std::optional<ompl::base::PlannerStatus> solve(double limit, std::uint64_t check_limit, std::string* message);
    std::string outcome(const std::optional<ompl::base::PlannerStatus>& status) const;
    void readSolution(RunResult& r, bool simplify, double simplify_time, bool keep_path, std::uint64_t check_limit,
                      std::uint64_t simplify_checks);
    void simplifySolution(ompl::geometric::PathGeometric& path, double simplify_time, std::uint64_t check_limit,
                          std::uint64_t simplify_checks);
    void collectCosts(RunResult& r, bool record_costs);
    // The lazy self check after the first attempt (status): an exact solution path that collides on
    // path_world is thrown away and planned again (the self check on every state once one has
    // self-collided), until one passes or the run's limit (then a timeout); an approximate one is
    // cut before its first colliding state (nothing better is known).
    std::optional<ompl::base::PlannerStatus> lazySelfCheck(std::optional<ompl::base::PlannerStatus> status,
                                                           std::chrono::steady_clock::time_point started,
                                                           double limit, std::uint64_t check_limit, RunResult& r);
    // the waypoint index k and fraction f (of the edge k -> k+1) of the path's last state before its
    // first colliding one on path_world; (size, 0) when none collides, (0, -1) when the first waypoint
    // does. self: whether that state self-collides (on the world's self-collision model).
    std::pair<std::size_t, double> firstPathContact(const ompl::geometric::PathGeometric& path, bool* self) const;

    std::shared_ptr<const World> world_;
    ProblemSpec problem_;
    std::shared_ptr<ompl::geometric::SimpleSetup> ss_;
    ompl::base::PlannerPtr planner_;
    std::shared_ptr<std::atomic<std::uint64_t>> checks_;
    std::shared_ptr<std::atomic<bool>> self_on_;  // collision: vamp's self check is on (off: lazy's first attempt)
    std::shared_ptr<const World> path_world_;
    bool lazy_;
    std::optional<double> cut_goal_distance_;  // an approximate path cut by the lazy self check: its distance
    std::mutex cost_mutex_;
    std::vector<std::pair<double, double>> costs_;
};

}  // namespace hp
