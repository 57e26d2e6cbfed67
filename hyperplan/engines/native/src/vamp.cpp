// The non-AVX side of collision: vamp: the CPU check and the robot table. Built without AVX2
// flags, so a CPU without AVX2 can ask and be told no before any VAMP code runs.
#include "vamp.hpp"

#include <stdexcept>

namespace hp {

#ifdef HP_VAMP
// defined in vamp_<robot>.cpp (AVX2)
VampRobotInfo vampFetchInfo();
VampRobotInfo vampBaxterInfo();
VampRobotInfo vampPandaInfo();
VampRobotInfo vampUr5Info();
std::shared_ptr<VampChecker> makeVampFetch(const std::vector<int>&, const std::vector<double>&, const VampScene&);
std::shared_ptr<VampChecker> makeVampBaxter(const std::vector<int>&, const std::vector<double>&, const VampScene&);
std::shared_ptr<VampChecker> makeVampPanda(const std::vector<int>&, const std::vector<double>&, const VampScene&);
std::shared_ptr<VampChecker> makeVampUr5(const std::vector<int>&, const std::vector<double>&, const VampScene&);
#endif

bool vampBuilt() {
#ifdef HP_VAMP
    return true;
#else
    return false;
#endif
}

bool cpuHasAvx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

std::vector<VampRobotInfo> vampRobots() {
#ifdef HP_VAMP
    if (cpuHasAvx2()) return {vampFetchInfo(), vampBaxterInfo(), vampPandaInfo(), vampUr5Info()};
#endif
    return {};
}

std::shared_ptr<VampChecker> makeVampChecker(const std::string& robot, const std::vector<int>& qindex,
                                             const std::vector<double>& held, const VampScene& scene) {
#ifdef HP_VAMP
    if (!cpuHasAvx2()) throw std::invalid_argument("collision: vamp needs a CPU with AVX2 and FMA; this one has not");
    if (robot == "fetch") return makeVampFetch(qindex, held, scene);
    if (robot == "baxter") return makeVampBaxter(qindex, held, scene);
    if (robot == "panda") return makeVampPanda(qindex, held, scene);
    if (robot == "ur5") return makeVampUr5(qindex, held, scene);
    throw std::invalid_argument("collision: vamp has no robot '" + robot + "' (fetch, baxter, panda, ur5)");
#else
    (void)robot, (void)qindex, (void)held, (void)scene;
    throw std::invalid_argument("collision: vamp is not built into this native engine (no VAMP headers at build time)");
#endif
}

}  // namespace hp
