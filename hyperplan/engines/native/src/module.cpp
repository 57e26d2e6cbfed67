// Python bindings of the native engine (module hyperplan.engines.native._native).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "check_timer.hpp"
#include "nearest.hpp"
#include "planning.hpp"
#include "simd.hpp"
#include "spheres.hpp"
#include "vamp.hpp"
#include "world.hpp"

namespace py = pybind11;
using hp::Affine;

namespace {

using DArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IArray = py::array_t<long long, py::array::c_style | py::array::forcecast>;

std::vector<Affine> transforms(const DArray& a, const char* what) {
    if (a.ndim() != 3 || a.shape(1) != 4 || a.shape(2) != 4)
        throw std::invalid_argument(std::string(what) + ": expected an (N, 4, 4) array");
    std::vector<Affine> out(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = Affine::from4x4(a.data(i, 0, 0));
    return out;
}

Affine transform(const DArray& a, const char* what) {
    if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
        throw std::invalid_argument(std::string(what) + ": expected a 4x4 array");
    return Affine::from4x4(a.data());
}

std::vector<int> ints(const IArray& a) {
    std::vector<int> out(a.size());
    for (py::ssize_t i = 0; i < a.size(); ++i) out[i] = static_cast<int>(a.data()[i]);
    return out;
}

void vec3(const py::dict& d, const char* key, double* out) {
    DArray a = d[key].cast<DArray>();
    if (a.size() != 3) throw std::invalid_argument(std::string("shape ") + key + ": expected 3 numbers");
    for (int i = 0; i < 3; ++i) out[i] = a.data()[i];
}

// {kind, size, vertices, faces, sphere_centre, sphere_radius, aabb_centre, aabb_half}
hp::ShapeSpec shapeSpec(const py::dict& d) {
    hp::ShapeSpec s;
    s.kind = d["kind"].cast<std::string>();
    s.size = d["size"].cast<std::vector<double>>();
    if (s.kind == "mesh") {
        DArray v = d["vertices"].cast<DArray>();
        IArray f = d["faces"].cast<IArray>();
        if (v.ndim() != 2 || v.shape(1) != 3) throw std::invalid_argument("mesh vertices: expected (N, 3)");
        if (f.ndim() != 2 || f.shape(1) != 3) throw std::invalid_argument("mesh faces: expected (M, 3)");
        s.vertices.assign(v.data(), v.data() + v.size());
        s.faces = ints(f);
    }
    vec3(d, "sphere_centre", s.sphere_centre);
    s.sphere_radius = d["sphere_radius"].cast<double>();
    vec3(d, "aabb_centre", s.aabb_centre);
    vec3(d, "aabb_half", s.aabb_half);
    return s;
}

std::shared_ptr<hp::Robot> makeRobot(const py::dict& tree, int dof, const py::list& shapes,
                                     const std::vector<std::string>& names, const IArray& self_pairs,
                                     int ee_anchor, const DArray& ee_const) {
    hp::JointTree t;
    t.parent = ints(tree["parent"].cast<IArray>());
    t.pre = transforms(tree["pre"].cast<DArray>(), "pre");
    t.k1 = transforms(tree["k1"].cast<DArray>(), "k1");
    t.k2 = transforms(tree["k2"].cast<DArray>(), "k2");
    for (auto v : ints(tree["is_prismatic"].cast<IArray>())) t.prismatic.push_back(v != 0);
    t.qindex = ints(tree["qindex"].cast<IArray>());
    auto anchor = ints(tree["frame_anchor"].cast<IArray>());
    auto consts = transforms(tree["frame_const"].cast<DArray>(), "frame_const");
    std::vector<hp::ShapeSpec> specs;
    for (auto s : shapes) specs.push_back(shapeSpec(s.cast<py::dict>()));
    std::vector<std::pair<int, int>> pairs;
    auto flat = ints(self_pairs);
    if (flat.size() % 2) throw std::invalid_argument("self_pairs: expected (P, 2)");
    for (std::size_t i = 0; i < flat.size(); i += 2) pairs.emplace_back(flat[i], flat[i + 1]);
    return std::make_shared<hp::Robot>(std::move(t), dof, std::move(anchor), std::move(consts), std::move(specs),
                                       names, std::move(pairs), ee_anchor, transform(ee_const, "ee_const"));
}

const double* row(const DArray& q, int dof, py::ssize_t i) {
    if (q.ndim() != 2 || q.shape(1) != dof) throw std::invalid_argument("expected an (N, dof) array of states");
    return q.data(i, 0);
}

DArray asBatch(DArray q) {
    if (q.ndim() == 1) return DArray(q.reshape({py::ssize_t(1), q.shape(0)}));
    return q;
}

py::dict toDict(const hp::RunResult& r) {
    py::dict d;
    d["status"] = r.status;
    d["time"] = r.time;
    d["length"] = r.length ? py::cast(*r.length) : py::none();
    d["simplified_length"] = r.simplified_length ? py::cast(*r.simplified_length) : py::none();
    d["duration"] = r.duration ? py::cast(*r.duration) : py::none();
    d["goal_distance"] = r.goal_distance ? py::cast(*r.goal_distance) : py::none();
    py::list cot;
    for (const auto& c : r.cost_over_time) cot.append(py::make_tuple(c.first, c.second));
    d["cost_over_time"] = cot;
    d["checks"] = r.checks;
    d["message"] = r.message;
    d["replans"] = r.replans;
    auto rows = [](const std::vector<std::vector<double>>& path) -> py::object {
        if (path.empty()) return py::none();
        py::array_t<double> a({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(path[0].size())});
        auto o = a.mutable_unchecked<2>();
        for (std::size_t i = 0; i < path.size(); ++i)
            for (std::size_t j = 0; j < path[i].size(); ++j) o(i, j) = path[i][j];
        return std::move(a);
    };
    d["raw_path"] = rows(r.raw_path);
    d["simplified_path"] = rows(r.simplified_path);
    return d;
}

// {groups: [{link, anchor, centres (N, 3), radii (N,), optional inner_centres (M, 3), inner_radii (M,),
//            optional fine_centres (K, 3), fine_radii (K,)}],
//  self_pairs: (P, 2) group indices,
//  confirm: bool (optional, default true: a sphere hit is confirmed on the meshes)}
hp::SphereModelSpec sphereModel(const py::dict& d) {
    hp::SphereModelSpec m;
    for (auto item : d["groups"].cast<py::list>()) {
        auto g = item.cast<py::dict>();
        hp::SphereGroupSpec s;
        s.link = g["link"].cast<std::string>();
        s.anchor = g["anchor"].cast<int>();
        DArray c = g["centres"].cast<DArray>();
        DArray r = g["radii"].cast<DArray>();
        if (c.ndim() != 2 || c.shape(1) != 3 || r.ndim() != 1 || r.shape(0) != c.shape(0))
            throw std::invalid_argument("sphere group " + s.link + ": expected centres (N, 3) and radii (N,)");
        s.centres.assign(c.data(), c.data() + c.size());
        s.radii.assign(r.data(), r.data() + r.size());
        // optional sphere sets: inner_centres (M, 3) and inner_radii (M,); fine_centres and fine_radii
        auto optional = [&](const char* centres, const char* radii, std::vector<double>& c_out,
                            std::vector<double>& r_out) {
            if (!g.contains(centres)) return;
            DArray oc = g[centres].cast<DArray>();
            DArray orr = g[radii].cast<DArray>();
            if (oc.ndim() != 2 || oc.shape(1) != 3 || orr.ndim() != 1 || orr.shape(0) != oc.shape(0))
                throw std::invalid_argument("sphere group " + s.link + ": expected " + centres + " (M, 3) and " +
                                            radii + " (M,)");
            c_out.assign(oc.data(), oc.data() + oc.size());
            r_out.assign(orr.data(), orr.data() + orr.size());
        };
        optional("inner_centres", "inner_radii", s.inner_centres, s.inner_radii);
        optional("fine_centres", "fine_radii", s.fine_centres, s.fine_radii);
        m.groups.push_back(std::move(s));
    }
    auto flat = ints(d["self_pairs"].cast<IArray>());
    if (flat.size() % 2) throw std::invalid_argument("sphere self_pairs: expected (P, 2)");
    for (std::size_t i = 0; i < flat.size(); i += 2) m.self_pairs.emplace_back(flat[i], flat[i + 1]);
    if (d.contains("confirm")) m.confirm = d["confirm"].cast<bool>();
    return m;
}

// the tests' k-d trees hold rows of an array, identified by their index
struct Row {
    const double* v;
    long long index;
    bool operator==(const Row& o) const { return index == o.index; }
};
struct RowCoords {
    const double* operator()(const Row& r) const { return r.v; }
};
using RowTree = hp::KdNearest<Row, RowCoords>;

// The k-d tree the tree planners search, over the rows of `points` (added in order, then every
// `remove_every`-th one removed), asked for each row of `queries`: the indices of the k nearest
// rows, nearest first (-1 pads), the nearest one alone, and those within `radius` (nearest first).
// For the tests.
py::tuple kdNearest(const DArray& points, const DArray& queries, int k, double radius, int remove_every) {
    if (points.ndim() != 2 || queries.ndim() != 2 || points.shape(1) != queries.shape(1))
        throw std::invalid_argument("points, queries: expected (N, D) and (M, D) arrays");
    const unsigned int dim = static_cast<unsigned int>(points.shape(1));
    RowTree tree(dim);
    for (py::ssize_t i = 0; i < points.shape(0); ++i) tree.add(Row{points.data(i, 0), i});
    if (remove_every > 0)
        for (py::ssize_t i = 0; i < points.shape(0); i += remove_every)
            if (!tree.remove(Row{points.data(i, 0), i})) throw std::logic_error("k-d tree: a point added was not found");
    IArray nearestk({static_cast<py::ssize_t>(queries.shape(0)), static_cast<py::ssize_t>(k)});
    IArray nearest1({static_cast<py::ssize_t>(queries.shape(0))});
    py::list within;
    std::vector<Row> nbh;
    for (py::ssize_t j = 0; j < queries.shape(0); ++j) {
        const Row q{queries.data(j, 0), -1};
        tree.nearestK(q, static_cast<std::size_t>(k), nbh);
        for (int c = 0; c < k; ++c) nearestk.mutable_at(j, c) = c < static_cast<int>(nbh.size()) ? nbh[c].index : -1;
        nearest1.mutable_at(j) = tree.size() > 0 ? tree.nearest(q).index : -1;
        tree.nearestR(q, radius, nbh);
        py::list r;
        for (const auto& row : nbh) r.append(row.index);
        within.append(r);
    }
    return py::make_tuple(nearestk, nearest1, within, tree.size());
}

// The nearest of one query point after each step of growing a k-d tree by the points in order;
// with remove_every > 0, every remove_every-th step also removes the point added the step
// before. This is how RRTConnect asks (the same query between additions). For the tests.
IArray kdNearestGrowing(const DArray& points, const DArray& query, int remove_every) {
    if (points.ndim() != 2 || query.ndim() != 1 || points.shape(1) != query.shape(0))
        throw std::invalid_argument("points, query: expected an (N, D) and a (D,) array");
    RowTree tree(static_cast<unsigned int>(points.shape(1)));
    const Row q{query.data(0), -1};
    IArray out({static_cast<py::ssize_t>(points.shape(0))});
    for (py::ssize_t i = 0; i < points.shape(0); ++i) {
        tree.add(Row{points.data(i, 0), i});
        if (remove_every > 0 && i > 0 && i % remove_every == 0 && !tree.remove(Row{points.data(i - 1, 0), i - 1}))
            throw std::logic_error("k-d tree: a point added was not found");
        out.mutable_at(i) = tree.nearest(q).index;
    }
    return out;
}

template <std::size_t N>
std::vector<std::array<float, N>> floatRows(const DArray& a, const char* what) {
    std::vector<std::array<float, N>> out;
    if (a.size() == 0) return out;
    if (a.ndim() != 2 || a.shape(1) != static_cast<py::ssize_t>(N))
        throw std::invalid_argument(std::string(what) + ": expected an (M, " + std::to_string(N) + ") array");
    out.resize(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
        for (std::size_t j = 0; j < N; ++j) out[i][j] = static_cast<float>(a.at(i, j));
    return out;
}

const double* state(const DArray& q, int dof) {
    if (q.ndim() != 1 || q.shape(0) != dof) throw std::invalid_argument("expected one state of dof values");
    return q.data();
}

// the module's classes, one group each (below PYBIND11_MODULE, in the order it binds them)
void bindVamp(py::module_& m);
void bindRobot(py::module_& m);
void bindWorld(py::module_& m);
void bindPlanning(py::module_& m);

}  // namespace

PYBIND11_MODULE(_native, m) {
    m.doc() = "HyperPlan's native engine: FK, FCL collision checking and OMPL planning in C++";
    m.attr("OMPL_VERSION") = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                              std::to_string(OMPL_PATCH_VERSION);

    m.def("set_log_level", [](int level) { ompl::msg::setLogLevel(static_cast<ompl::msg::LogLevel>(level)); },
          "OMPL's console level: 0 dev2, 1 dev1, 2 debug, 3 info, 4 warn, 5 error, 6 none");
    // RNG::setSeed reseeds the generator of the seeds that every RNG made afterwards takes (a
    // planner's own RNG, its samplers, the path simplifier's). After the first RNG exists OMPL
    // logs an error (RNGs made before keep their streams); callers make the planner anew after it.
    m.def("set_seed", [](std::uint32_t seed) {
        const auto level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(level);
    }, "seed OMPL's seed generator (nonzero): RNGs made afterwards draw reproducible numbers");
    m.def("kd_nearest", &kdNearest, py::arg("points"), py::arg("queries"), py::arg("k"), py::arg("radius"),
          py::arg("remove_every") = 0, "the tree planners' k-d tree asked directly (for the tests)");
    m.def("kd_nearest_growing", &kdNearestGrowing, py::arg("points"), py::arg("query"), py::arg("remove_every") = 0,
          "the nearest of one query after each point added to a k-d tree (for the tests)");
    m.attr("CHECK_TIMERS") = hp::kCheckTimers;
    m.def("check_seconds", &hp::checkSeconds,
          "seconds spent in collision checks while planning, by every thread so far (0 unless built "
          "with -DHP_CHECK_TIMERS: benchmarks/native_ab.py build --timers)");
    m.def("sin_cos", [](const DArray& x) {
        DArray s(x.size()), c(x.size());
        hp::sinCos(x.data(), static_cast<int>(x.size()), s.mutable_data(), c.mutable_data());
        return py::make_tuple(s, c);
    }, py::arg("x"), "forward kinematics' sines and cosines of a flat array of angles (for the tests)");
    m.def("use_kd_trees", &hp::useKdTrees, py::arg("on"),
          "tree planners (the RRT family, SST, the PRMs) made afterwards search a k-d tree (True, the default) or OMPL's GNAT");
    m.def("planner_names", &hp::plannerNames);
    m.def("planner_info", [](const std::string& name) {
        const auto info = hp::plannerInfo(name);
        py::dict d;
        d["name"] = info.name;
        py::list params;
        for (const auto& p : info.params) {
            py::dict pd;
            pd["name"] = p.name;
            pd["type"] = p.type;
            pd["range"] = p.range;
            pd["default"] = p.value;
            params.append(pd);
        }
        d["params"] = params;
        d["projection"] = info.projection;
        d["optimizing"] = info.optimizing;
        d["multithreaded"] = info.multithreaded;
        return d;
    });
    bindVamp(m);
    bindRobot(m);
    bindWorld(m);
    bindPlanning(m);
}

namespace {

void bindVamp(py::module_& m) {
    m.attr("VAMP_BUILT") = hp::vampBuilt();
    m.def("vamp_cpu", &hp::cpuHasAvx2, "whether this CPU runs AVX2 and FMA code (collision: vamp needs it)");
    m.def("vamp_robots", [] {
        py::list out;
        for (const auto& r : hp::vampRobots()) {
            py::dict d;
            d["name"] = r.name;
            d["joints"] = r.joints;
            d["resolution"] = r.resolution;
            d["spheres"] = r.spheres;
            out.append(d);
        }
        return out;
    }, "VAMP's robots compiled in: [{name, joints, resolution, spheres}] (empty without VAMP or AVX2)");
    py::class_<hp::VampChecker, std::shared_ptr<hp::VampChecker>>(m, "VampChecker")
        .def(py::init([](const std::string& robot, std::vector<int> qindex, std::vector<double> held,
                         const DArray& cuboids, const DArray& capsules, const DArray& spheres, const DArray& points,
                         double point_radius) {
                 hp::VampScene scene;
                 scene.cuboids = floatRows<15>(cuboids, "cuboids");
                 scene.capsules = floatRows<7>(capsules, "capsules");
                 scene.spheres = floatRows<4>(spheres, "spheres");
                 scene.points = floatRows<3>(points, "points");
                 scene.point_radius = static_cast<float>(point_radius);
                 return hp::makeVampChecker(robot, qindex, held, scene);
             }),
             py::arg("robot"), py::arg("qindex"), py::arg("held"), py::arg("cuboids"), py::arg("capsules"),
             py::arg("spheres"), py::arg("points"), py::arg("point_radius") = 0.0,
             "VAMP's robot `robot` in a scene; qindex[j]: our joint index of VAMP joint j, or -1 (held[j])")
        .def_property_readonly("dof", &hp::VampChecker::dof)
        .def("is_valid", [](const hp::VampChecker& c, const DArray& q) { return c.isValid(state(q, c.dof())); })
        .def("is_valid_many",
             [](const hp::VampChecker& c, const DArray& q) {
                 const py::ssize_t n = q.ndim() == 2 ? q.shape(0) : 0;
                 if (n) row(q, c.dof(), 0);
                 std::unique_ptr<bool[]> buf(new bool[n > 0 ? n : 1]);
                 {
                     py::gil_scoped_release release;
                     c.validMany(q.data(), static_cast<std::size_t>(n), buf.get());
                 }
                 py::array_t<bool> out(n);
                 std::copy(buf.get(), buf.get() + n, out.mutable_data());
                 return out;
             },
             "Validity of each row of an (N, dof) array, eight distinct states per SIMD call")
        .def("check_motion",
             [](const hp::VampChecker& c, const DArray& a, const DArray& b) {
                 std::uint64_t checked = 0;
                 const bool ok = c.checkMotion(state(a, c.dof()), state(b, c.dof()), &checked);
                 return py::make_tuple(ok, checked);
             },
             "(valid, states checked) of the edge a-b in VAMP's rake order")
        .def("check_motion_last_valid",
             [](const hp::VampChecker& c, const DArray& a, const DArray& b) {
                 std::uint64_t checked = 0;
                 double t = 1.0;
                 const bool ok = c.checkMotion(state(a, c.dof()), state(b, c.dof()), &t, &checked);
                 return py::make_tuple(ok, t, checked);
             },
             "(valid, fraction of the edge at the last valid state, states checked), in order along a-b")
        .def("edge_states", [](const hp::VampChecker& c, const DArray& a, const DArray& b) {
            return c.edgeStates(state(a, c.dof()), state(b, c.dof()));
        });
}

void bindRobot(py::module_& m) {
    py::class_<hp::Robot, std::shared_ptr<hp::Robot>>(m, "Robot")
        .def(py::init(&makeRobot), py::arg("tree"), py::arg("dof"), py::arg("shapes"), py::arg("names"),
             py::arg("self_pairs"), py::arg("ee_anchor"), py::arg("ee_const"))
        .def_property_readonly("dof", &hp::Robot::dof)
        .def_property_readonly("n_frames", &hp::Robot::nFrames)
        .def("frames",
             [](const hp::Robot& r, const DArray& q0) {
                 DArray q = asBatch(q0);
                 const py::ssize_t n = q.shape(0), nf = static_cast<py::ssize_t>(r.nFrames());
                 py::array_t<double> out({n, nf, py::ssize_t(4), py::ssize_t(4)});
                 auto o = out.mutable_unchecked<4>();
                 std::vector<Affine> f(nf);
                 for (py::ssize_t i = 0; i < n; ++i) {
                     r.frames(row(q, r.dof(), i), f.data());
                     for (py::ssize_t k = 0; k < nf; ++k) {
                         for (int a = 0; a < 3; ++a)
                             for (int b = 0; b < 4; ++b) o(i, k, a, b) = f[k].m[4 * a + b];
                         o(i, k, 3, 0) = o(i, k, 3, 1) = o(i, k, 3, 2) = 0.0;
                         o(i, k, 3, 3) = 1.0;
                     }
                 }
                 return out;
             },
             "World transforms of the geometry frames: (N, F, 4, 4)")
        .def("end_effector",
             [](const hp::Robot& r, const DArray& q0) {
                 DArray q = asBatch(q0);
                 const py::ssize_t n = q.shape(0);
                 py::array_t<double> out({n, py::ssize_t(4), py::ssize_t(4)});
                 auto o = out.mutable_unchecked<3>();
                 for (py::ssize_t i = 0; i < n; ++i) {
                     const Affine t = r.endEffector(row(q, r.dof(), i));
                     for (int a = 0; a < 3; ++a)
                         for (int b = 0; b < 4; ++b) o(i, a, b) = t.m[4 * a + b];
                     o(i, 3, 0) = o(i, 3, 1) = o(i, 3, 2) = 0.0;
                     o(i, 3, 3) = 1.0;
                 }
                 return out;
             },
             "World transform(s) of the end effector link: (N, 4, 4)");
}

void bindWorld(py::module_& m) {
    py::class_<hp::World, std::shared_ptr<hp::World>>(m, "World")
        .def(py::init([](std::shared_ptr<hp::Robot> robot, const py::list& obstacles, py::bytes octree,
                         double resolution, const py::object& spheres,
                         std::shared_ptr<hp::VampChecker> vamp) {
                 std::vector<hp::ObstacleSpec> obs;
                 for (auto item : obstacles) {
                     auto d = item.cast<py::dict>();
                     hp::ObstacleSpec o;
                     o.name = d["name"].cast<std::string>();
                     o.shape = shapeSpec(d["shape"].cast<py::dict>());
                     o.pose = transform(d["pose"].cast<DArray>(), "obstacle pose");
                     obs.push_back(std::move(o));
                 }
                 std::optional<hp::SphereModelSpec> model;
                 if (!spheres.is_none()) model = sphereModel(spheres.cast<py::dict>());
                 return std::make_shared<hp::World>(robot, std::move(obs), std::string(octree), resolution,
                                                    model ? &*model : nullptr, std::move(vamp));
             }),
             py::arg("robot"), py::arg("obstacles"), py::arg("octree") = py::bytes(), py::arg("resolution") = 0.0,
             py::arg("spheres") = py::none(), py::arg("vamp") = nullptr,
             "spheres: check the robot as this sphere model (hyperplan.robot.spheres) instead of its meshes; "
             "vamp: check robot and scene as this VampChecker (collision: vamp; obstacles are then unused)")
        .def_property_readonly("n_spheres",
                               [](const hp::World& w) { return w.spheres() ? w.spheres()->nSpheres() : 0; })
        .def_property_readonly("n_fine_spheres",
                               [](const hp::World& w) { return w.spheres() ? w.spheres()->nFineSpheres() : 0; })
        .def_property_readonly("static_collisions", &hp::World::staticCollisions)
        .def_property_readonly("has_octree", &hp::World::hasOctree)
        .def("is_valid",
             [](const hp::World& w, const DArray& q) {
                 if (q.ndim() != 1 || q.shape(0) != w.robot->dof())
                     throw std::invalid_argument("expected one state of dof values");
                 return w.isValid(q.data());
             })
        .def("is_valid_many",
             [](const hp::World& w, const DArray& q) {
                 const int dof = w.robot->dof();
                 const py::ssize_t n = q.ndim() == 2 ? q.shape(0) : 0;
                 if (n) row(q, dof, 0);
                 py::array_t<bool> out(n);
                 bool* o = out.mutable_data();
                 {
                     py::gil_scoped_release release;
                     for (py::ssize_t i = 0; i < n; ++i) o[i] = w.isValid(q.data(i, 0));
                 }
                 return out;
             },
             "Validity of each row of an (N, dof) array (the GIL is released)")
        .def("contact", [](const hp::World& w, const DArray& q) {
            if (q.ndim() != 1 || q.shape(0) != w.robot->dof())
                throw std::invalid_argument("expected one state of dof values");
            return w.contact(q.data());
        });
}

void bindPlanning(py::module_& m) {
    m.def("check_motions",
          [](std::shared_ptr<hp::World> world, std::vector<double> lower, std::vector<double> upper,
             double segment_fraction, const DArray& a, const DArray& b, bool last_valid) {
              hp::ProblemSpec p;
              p.lower = std::move(lower);
              p.upper = std::move(upper);
              p.segment_fraction = segment_fraction;
              std::vector<double> va(a.data(), a.data() + a.size()), vb(b.data(), b.data() + b.size());
              hp::MotionChecks r;
              {
                  py::gil_scoped_release release;
                  r = hp::checkMotions(world, p, va, vb, last_valid);
              }
              py::array_t<bool> valid(static_cast<py::ssize_t>(r.valid.size()));
              for (std::size_t i = 0; i < r.valid.size(); ++i) valid.mutable_data()[i] = r.valid[i];
              return py::make_tuple(valid, r.checks);
          },
          py::arg("world"), py::arg("lower"), py::arg("upper"), py::arg("segment_fraction"), py::arg("a"), py::arg("b"),
          py::arg("last_valid") = false,
          "(verdicts, states checked) of the edges a[i] -> b[i] as a planner on this world checks them "
          "(for benchmarks/collision_vamp.py)");

    py::class_<hp::Planning>(m, "Planning")
        .def(py::init([](std::shared_ptr<hp::World> world, std::vector<double> lower, std::vector<double> upper,
                         std::vector<double> start, std::vector<double> goal, std::vector<double> velocity,
                         double segment_fraction, std::vector<unsigned int> projection_joints,
                         double projection_cells, const std::string& planner, const std::vector<std::pair<std::string, std::string>>& params,
                         const std::string& projection, bool speed, std::shared_ptr<hp::World> path_world) {
                 hp::ProblemSpec p;
                 p.lower = std::move(lower);
                 p.upper = std::move(upper);
                 p.start = std::move(start);
                 p.goal = std::move(goal);
                 p.velocity = std::move(velocity);
                 p.segment_fraction = segment_fraction;
                 p.projection_joints = std::move(projection_joints);
                 p.projection_cells = projection_cells;
                 return std::make_unique<hp::Planning>(world, p, planner, params, projection, speed,
                                                       std::move(path_world));
             }),
             py::arg("world"), py::arg("lower"), py::arg("upper"), py::arg("start"), py::arg("goal"),
             py::arg("velocity"), py::arg("segment_fraction"), py::arg("projection_joints"),
             py::arg("projection_cells"), py::arg("planner"),
             py::arg("params"), py::arg("projection"), py::arg("speed"),
             py::arg("path_world") = nullptr)
        .def("run",
             [](hp::Planning& p, double limit, bool simplify, double simplify_time, bool record_costs,
                bool keep_path, std::uint64_t check_limit, std::uint64_t simplify_checks) {
                 hp::RunResult r;
                 {
                     py::gil_scoped_release release;
                     r = p.run(limit, simplify, simplify_time, record_costs, keep_path, check_limit, simplify_checks);
                 }
                 return toDict(r);
             },
             py::arg("limit"), py::arg("simplify") = false, py::arg("simplify_time") = 1.0,
             py::arg("record_costs") = false, py::arg("keep_path") = false, py::arg("check_limit") = 0,
             py::arg("simplify_checks") = 0,
             "One planning run of at most limit seconds (the GIL is released); keep_path adds the "
             "waypoints as raw_path / simplified_path ((N, dof) arrays, or None); check_limit > 0 also ends "
             "the run after that many validity checks (simplification after simplify_checks more)")
        .def_property_readonly("progress_properties", &hp::Planning::progressProperties)
        .def("param_values", &hp::Planning::paramValues, "The planner's parameters as OMPL reports them");
}

}  // namespace
