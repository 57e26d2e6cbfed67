// Every OMPL 1.5 geometric planner that plans on a plain state space with a
// start and a goal state, allocated by name; its ParamSet described.
// Left out: LazyLBTRRT (Debian's 1.5.2 aborts on an assertion in
// LPAstarOnGraph::removeEdge on the Fetch box problem), and the planners that
// need more than a space and a goal (QRRT, TSRRT, VFRRT, XXL, the
// experience-based Lightning/Thunder).
#include <atomic>
#include <functional>
#include <map>
#include <stdexcept>

#include <ompl/base/GenericParam.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "nearest.hpp"
#include "planning.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace hp {
namespace {

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

// The tree planners search exact k-d tree nearest neighbours (nearest.hpp says
// why) instead of GNAT: the same algorithms, parameters and answers, in less
// time. Only in a real vector space, whose (Euclidean) distance is the one the
// tree computes; elsewhere they keep OMPL's default. The roadmaps of PRM,
// PRM*, LazyPRM and LazyPRM* too.
std::atomic<bool> use_kd_trees{true};

// a motion's coordinates: planners name its state `state` or `state_`
struct State {
    template <class Motion>
    const double* operator()(const Motion* m) const {
        return m->state->template as<ob::RealVectorStateSpace::StateType>()->values;
    }
};
struct State_ {
    template <class Motion>
    const double* operator()(const Motion* m) const {
        return m->state_->template as<ob::RealVectorStateSpace::StateType>()->values;
    }
};

bool kdTreesFor(const ob::SpaceInformationPtr& si) {
    return use_kd_trees.load() && dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
}

template <class Motion, class Field = State>
std::shared_ptr<ompl::NearestNeighbors<Motion*>> kdTree(const ob::SpaceInformationPtr& si) {
    if (!kdTreesFor(si)) return nullptr;  // setup() makes OMPL's default
    return std::make_shared<KdNearest<Motion*, Field>>(si->getStateDimension());
}

// (setup() keeps the trees it finds made)
template <class P, class Field = State>
class KdTree : public P {  // planners with one tree, nn_
public:
    explicit KdTree(const ob::SpaceInformationPtr& si) : P(si) { this->nn_ = kdTree<typename P::Motion, Field>(si); }
};

template <class P>
class KdTrees : public P {  // bidirectional: tStart_, tGoal_
public:
    explicit KdTrees(const ob::SpaceInformationPtr& si) : P(si) {
        this->tStart_ = kdTree<typename P::Motion>(si);
        this->tGoal_ = kdTree<typename P::Motion>(si);
    }
};

class KdTRRT : public og::TRRT {
public:
    explicit KdTRRT(const ob::SpaceInformationPtr& si) : og::TRRT(si) { nearestNeighbors_ = kdTree<Motion>(si); }
};

// PRM and LazyPRM (and their star variants): a roadmap's vertices, whose states are in a property
// map. LazyPRM removes a vertex from the tree before it frees the vertex's state, so the tree can
// still read the state to find its leaf.
template <class P>
class KdRoadmap : public P {
public:
    explicit KdRoadmap(const ob::SpaceInformationPtr& si) : P(si) {
        if (!kdTreesFor(si)) return;
        this->nn_ = std::make_shared<KdNearest<typename P::Vertex, VertexState>>(si->getStateDimension(),
                                                                               VertexState{&this->stateProperty_});
    }

private:
    struct VertexState {
        const typename boost::property_map<typename P::Graph, typename P::vertex_state_t>::type* states;
        const double* operator()(const typename P::Vertex v) const {
            return (*states)[v]->template as<ob::RealVectorStateSpace::StateType>()->values;
        }
    };
};

class KdSST : public og::SST {  // its motions and its witnesses
public:
    explicit KdSST(const ob::SpaceInformationPtr& si) : og::SST(si) {
        nn_ = kdTree<Motion, State_>(si);
        witnesses_ = kdTree<Motion, State_>(si);
    }
};

template <class P>
Factory make() {
    return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); };
}

const std::map<std::string, Factory>& factories() {
    static const std::map<std::string, Factory> table = {
        {"ABITstar", make<og::ABITstar>()},
        {"AITstar", make<og::AITstar>()},
        {"AnytimePathShortening", make<og::AnytimePathShortening>()},
        {"BFMT", make<og::BFMT>()},
        {"BITstar", make<og::BITstar>()},
        {"BKPIECE1", make<og::BKPIECE1>()},
        {"BiEST", make<og::BiEST>()},
        {"BiRLRT", make<og::BiRLRT>()},
        {"BiTRRT", make<KdTrees<og::BiTRRT>>()},
        {"CForest", make<og::CForest>()},
        {"EST", make<og::EST>()},
        {"FMT", make<og::FMT>()},
        {"InformedRRTstar", make<KdTree<og::InformedRRTstar>>()},
        {"KPIECE1", make<og::KPIECE1>()},
        {"LBKPIECE1", make<og::LBKPIECE1>()},
        {"LBTRRT", make<KdTree<og::LBTRRT, State_>>()},
        {"LazyPRM", make<KdRoadmap<og::LazyPRM>>()},
        {"LazyPRMstar", make<KdRoadmap<og::LazyPRMstar>>()},
        {"LazyRRT", make<KdTree<og::LazyRRT>>()},
        {"PDST", make<og::PDST>()},
        {"PRM", make<KdRoadmap<og::PRM>>()},
        {"PRMstar", make<KdRoadmap<og::PRMstar>>()},
        {"ProjEST", make<og::ProjEST>()},
        {"RLRT", make<og::RLRT>()},
        {"RRT", make<KdTree<og::RRT>>()},
        {"RRTConnect", make<KdTrees<og::RRTConnect>>()},
        {"RRTXstatic", make<KdTree<og::RRTXstatic>>()},
        {"RRTsharp", make<KdTree<og::RRTsharp>>()},
        {"RRTstar", make<KdTree<og::RRTstar>>()},
        {"SBL", make<og::SBL>()},
        {"SORRTstar", make<KdTree<og::SORRTstar>>()},
        {"SPARS", make<og::SPARS>()},
        {"SPARStwo", make<og::SPARStwo>()},
        {"SST", make<KdSST>()},
        {"STRIDE", make<og::STRIDE>()},
        {"TRRT", make<KdTRRT>()},
        {"pRRT", make<og::pRRT>()},
        {"pSBL", make<og::pSBL>()},
    };
    return table;
}

template <class P>
bool trySet(const ob::PlannerPtr& planner, const ob::ProjectionEvaluatorPtr& proj) {
    if (auto p = std::dynamic_pointer_cast<P>(planner)) {
        if (proj) p->setProjectionEvaluator(proj);
        return true;
    }
    return false;
}

// How to hand a projection to the OMPL classes that take one (they share no base class for it).
// Which planners get one is the catalogue's (hyperplan/planning/catalog.py) to say, at job time;
// tests/planning/test_planner_catalog.py checks the two agree.
bool giveProjection(const ob::PlannerPtr& planner, const ob::ProjectionEvaluatorPtr& proj) {
    return trySet<og::BKPIECE1>(planner, proj) || trySet<og::KPIECE1>(planner, proj) ||
           trySet<og::LBKPIECE1>(planner, proj) || trySet<og::PDST>(planner, proj) ||
           trySet<og::ProjEST>(planner, proj) || trySet<og::SBL>(planner, proj) ||
           trySet<og::STRIDE>(planner, proj) || trySet<og::pSBL>(planner, proj);
}

template <class T>
bool isType(const ob::GenericParamPtr& p) {
    return dynamic_cast<const ob::SpecificParam<T>*>(p.get()) != nullptr;
}

std::string paramType(const ob::GenericParamPtr& p) {
    if (isType<bool>(p)) return "bool";
    if (isType<int>(p) || isType<long>(p) || isType<long long>(p) || isType<char>(p)) return "int";
    if (isType<unsigned int>(p) || isType<unsigned long>(p) || isType<unsigned long long>(p)) return "uint";
    if (isType<double>(p) || isType<float>(p) || isType<long double>(p)) return "float";
    if (isType<std::string>(p)) return "string";
    return "unknown";
}

// A throwaway space to ask planners what they offer.
ob::SpaceInformationPtr dummySpace() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    return si;
}

}  // namespace

std::vector<std::string> plannerNames() {
    std::vector<std::string> out;
    for (const auto& kv : factories()) out.push_back(kv.first);
    return out;
}

ob::PlannerPtr allocatePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
    auto it = factories().find(name);
    if (it == factories().end()) {
        std::string valid;
        for (const auto& n : plannerNames()) valid += (valid.empty() ? "" : ", ") + n;
        throw std::invalid_argument("the native engine has no planner '" + name + "'; valid: " + valid);
    }
    return it->second(si);
}

void useKdTrees(bool on) { use_kd_trees.store(on); }

void setProjection(const std::string& name, const ob::PlannerPtr& planner, const ob::ProjectionEvaluatorPtr& proj) {
    if (!giveProjection(planner, proj)) throw std::invalid_argument("planner " + name + " takes no projection");
}

PlannerInfo plannerInfo(const std::string& name) {
    static const ob::SpaceInformationPtr si = dummySpace();
    // reading some defaults makes OMPL warn about options that no longer do anything
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    struct Restore {
        ompl::msg::LogLevel level;
        ~Restore() { ompl::msg::setLogLevel(level); }
    } restore{level};
    auto planner = allocatePlanner(name, si);
    PlannerInfo info;
    info.name = name;
    for (const auto& kv : planner->params().getParams()) {
        ParamInfo p;
        p.name = kv.first;
        p.type = paramType(kv.second);
        p.range = kv.second->getRangeSuggestion();
        p.value = kv.second->getValue();
        info.params.push_back(p);
    }
    info.projection = giveProjection(planner, nullptr);
    info.optimizing = planner->getSpecs().optimizingPaths;
    info.multithreaded = planner->getSpecs().multithreaded;
    return info;
}

}  // namespace hp
