// collision: vamp — VAMP's generated sphere FK and SIMD collision checks (KavrakiLab, Apache-2.0),
// compiled from the headers of the vamp-planner sdist that setup caches; nothing of VAMP is in
// this repository. This header names no VAMP type: the VAMP code lives in its own translation
// units, built for AVX2 (vamp_<robot>.cpp), and everything here may be called on any CPU.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hp {

// The scene as VAMP shapes, in the robot's base frame (float, as VAMP takes it).
struct VampScene {
    std::vector<std::array<float, 15>> cuboids;  // centre, axis 1, axis 2, axis 3, half extents
    std::vector<std::array<float, 7>> capsules;  // end point 1, end point 2, radius
    std::vector<std::array<float, 4>> spheres;   // centre, radius
    std::vector<std::array<float, 3>> points;    // a point cloud (VAMP's CAPT)
    float point_radius = 0.0f;                   // the radius of each point
};

// One robot in one scene. q: the planning joints of our robot file; the checker places them
// into VAMP's joint vector (qindex) and fills the rest with the held values.
class VampChecker {
public:
    virtual ~VampChecker() = default;
    virtual bool isValid(const double* q) const = 0;
    // The edge from a (excluded) to b (included) at the robot's resolution, in VAMP's rake order
    // (states spread over the whole edge per SIMD call). checked: states checked, added to.
    virtual bool checkMotion(const double* a, const double* b, std::uint64_t* checked) const = 0;
    // The same states in order along the edge; on a collision, last_valid is the fraction of
    // the edge at the last free state before the first colliding one.
    virtual bool checkMotion(const double* a, const double* b, double* last_valid, std::uint64_t* checked) const = 0;
    // the states the edge a-b is checked at (a multiple of the rake)
    virtual std::uint64_t edgeStates(const double* a, const double* b) const = 0;
    // validity of n states, rake at a time (one SIMD call per rake distinct states)
    virtual void validMany(const double* q, std::size_t n, bool* out) const = 0;
    virtual int dof() const = 0;
};

struct VampRobotInfo {
    std::string name;
    std::vector<std::string> joints;
    int resolution = 0;
    int spheres = 0;
};

// built with VAMP's headers (found at configure time, with an AVX2 compiler)
bool vampBuilt();
// whether this CPU runs AVX2 and FMA code (checked from code built without them)
bool cpuHasAvx2();
// the robots VAMP has code for; only with vampBuilt() and cpuHasAvx2()
std::vector<VampRobotInfo> vampRobots();
// throws std::invalid_argument for an unknown robot, a bad joint map, or a CPU without AVX2
std::shared_ptr<VampChecker> makeVampChecker(const std::string& robot, const std::vector<int>& qindex,
                                             const std::vector<double>& held, const VampScene& scene);

}  // namespace hp
