#include "world.hpp"

#include "simd.hpp"
#include "spheres.hpp"
#include "vamp.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

namespace hp {

// ---------------------------------------------------------------- Affine
Affine Affine::identity() {
    Affine a{};
    a.m[0] = a.m[5] = a.m[10] = 1.0;
    return a;
}

Affine Affine::from4x4(const double* r) {
    Affine a;
    for (int i = 0; i < 12; ++i) a.m[i] = r[i];
    return a;
}

void Affine::apply(const double* p, double* out) const {
    for (int i = 0; i < 3; ++i)
        out[i] = m[4 * i] * p[0] + m[4 * i + 1] * p[1] + m[4 * i + 2] * p[2] + m[4 * i + 3];
}

fcl::Transform3d Affine::toFcl() const {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    auto& mat = t.matrix();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) mat(i, j) = m[4 * i + j];
    return t;
}

// ---------------------------------------------------------------- shapes
std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const ShapeSpec& s) {
    std::shared_ptr<fcl::CollisionGeometryd> g;
    if (s.kind == "box") {
        if (s.size.size() != 3) throw std::invalid_argument("box needs 3 sizes");
        g = std::make_shared<fcl::Boxd>(s.size[0], s.size[1], s.size[2]);
    } else if (s.kind == "cylinder") {
        if (s.size.size() != 2) throw std::invalid_argument("cylinder needs radius and length");
        g = std::make_shared<fcl::Cylinderd>(s.size[0], s.size[1]);
    } else if (s.kind == "sphere") {
        if (s.size.size() != 1) throw std::invalid_argument("sphere needs a radius");
        g = std::make_shared<fcl::Sphered>(s.size[0]);
    } else if (s.kind == "mesh") {
        const std::size_t nv = s.vertices.size() / 3, nf = s.faces.size() / 3;
        std::vector<fcl::Vector3d> pts(nv);
        for (std::size_t i = 0; i < nv; ++i)
            pts[i] = fcl::Vector3d(s.vertices[3 * i], s.vertices[3 * i + 1], s.vertices[3 * i + 2]);
        std::vector<fcl::Triangle> tris(nf);
        for (std::size_t i = 0; i < nf; ++i) {
            for (int k = 0; k < 3; ++k)
                if (s.faces[3 * i + k] < 0 || static_cast<std::size_t>(s.faces[3 * i + k]) >= nv)
                    throw std::invalid_argument("mesh face refers to a missing vertex");
            tris[i] = fcl::Triangle(s.faces[3 * i], s.faces[3 * i + 1], s.faces[3 * i + 2]);
        }
        auto m = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        m->beginModel(static_cast<int>(nf), static_cast<int>(nv));
        m->addSubModel(pts, tris);
        m->endModel();
        g = m;
    } else {
        throw std::invalid_argument("unknown shape kind " + s.kind);
    }
    g->computeLocalAABB();
    return g;
}

namespace {

bool collide(const fcl::CollisionGeometryd* a, const fcl::Transform3d& ta,
             const fcl::CollisionGeometryd* b, const fcl::Transform3d& tb) {
    static const fcl::CollisionRequestd request;  // one contact, no contact data: a yes/no answer
    thread_local fcl::CollisionResultd result;
    result.clear();
    return fcl::collide(a, ta, b, tb, request, result) > 0;
}

// Bounding volumes get this much slack, so rounding can never make the
// pre-filter rule out a pair that FCL would call touching.
constexpr double kSlack = 1e-9;

// Separating-axis test of two oriented boxes, each given by a frame (rotation
// columns are the box axes, translation its centre) and half extents: true
// when they are certainly apart.
bool obbApart(const Affine& a, const double* ha, const Affine& b, const double* hb) {
    double R[3][3], AR[3][3], t[3];
    const double d[3] = {b.m[3] - a.m[3], b.m[7] - a.m[7], b.m[11] - a.m[11]};
    for (int i = 0; i < 3; ++i) {
        // t in a's axes; R = Ra^T Rb
        t[i] = a.m[i] * d[0] + a.m[4 + i] * d[1] + a.m[8 + i] * d[2];
        for (int j = 0; j < 3; ++j) {
            R[i][j] = a.m[i] * b.m[j] + a.m[4 + i] * b.m[4 + j] + a.m[8 + i] * b.m[8 + j];
            AR[i][j] = std::fabs(R[i][j]) + 1e-12;
        }
    }
    for (int i = 0; i < 3; ++i) {
        const double ra = ha[i] + kSlack;
        const double rb = hb[0] * AR[i][0] + hb[1] * AR[i][1] + hb[2] * AR[i][2] + kSlack;
        if (std::fabs(t[i]) > ra + rb) return true;
    }
    for (int j = 0; j < 3; ++j) {
        const double ra = ha[0] * AR[0][j] + ha[1] * AR[1][j] + ha[2] * AR[2][j] + kSlack;
        const double rb = hb[j] + kSlack;
        if (std::fabs(t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j]) > ra + rb) return true;
    }
    for (int i = 0; i < 3; ++i) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; ++j) {
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            const double ra = ha[i1] * AR[i2][j] + ha[i2] * AR[i1][j] + kSlack;
            const double rb = hb[j1] * AR[i][j2] + hb[j2] * AR[i][j1] + kSlack;
            if (std::fabs(t[i2] * R[i1][j] - t[i1] * R[i2][j]) > ra + rb) return true;
        }
    }
    return false;
}

// The frame of a shape's AABB (in the shape's frame), placed by the shape's pose.
Affine boxFrame(const Affine& pose, const double* centre) {
    Affine f = pose;
    double c[3];
    pose.apply(centre, c);
    f.m[3] = c[0];
    f.m[7] = c[1];
    f.m[11] = c[2];
    return f;
}

}  // namespace

// ---------------------------------------------------------------- Robot
Robot::Robot(JointTree tree_, int dof, std::vector<int> frame_anchor, std::vector<Affine> frame_const,
             std::vector<ShapeSpec> shapes, std::vector<std::string> names,
             std::vector<std::pair<int, int>> self_pairs, int ee_anchor, Affine ee_const)
    : tree(std::move(tree_)),
      dof_(dof),
      frame_anchor_(std::move(frame_anchor)),
      frame_const_(std::move(frame_const)),
      shapes_(std::move(shapes)),
      names_(std::move(names)),
      self_pairs_(std::move(self_pairs)),
      ee_anchor_(ee_anchor),
      ee_const_(ee_const) {
    const int n = static_cast<int>(tree.parent.size());
    if (tree.pre.size() != static_cast<std::size_t>(n) || tree.k1.size() != tree.pre.size() ||
        tree.k2.size() != tree.pre.size() || tree.prismatic.size() != tree.pre.size() ||
        tree.qindex.size() != tree.pre.size())
        throw std::invalid_argument("joint tree arrays differ in length");
    for (int i = 0; i < n; ++i) {
        if (tree.parent[i] < -1 || tree.parent[i] >= i)
            throw std::invalid_argument("joint tree: a parent must come before its child");
        if (tree.qindex[i] < 0 || tree.qindex[i] >= dof)
            throw std::invalid_argument("joint tree: state index out of range");
    }
    if (frame_const_.size() != frame_anchor_.size() || shapes_.size() != frame_anchor_.size() ||
        names_.size() != shapes_.size())
        throw std::invalid_argument("one frame, shape and name per geometry");
    for (int a : frame_anchor_)
        if (a < -1 || a >= n) throw std::invalid_argument("frame anchor out of range");
    if (ee_anchor_ < -1 || ee_anchor_ >= n) throw std::invalid_argument("end effector anchor out of range");
    for (auto& p : self_pairs_)
        if (p.first < 0 || p.second < 0 || p.first >= static_cast<int>(shapes_.size()) ||
            p.second >= static_cast<int>(shapes_.size()))
            throw std::invalid_argument("self pair index out of range");
    geoms_.reserve(shapes_.size());
    for (auto& s : shapes_) geoms_.push_back(makeGeometry(s));
}

void Robot::anchors(const double* q, Affine* out) const {
    const int n = static_cast<int>(tree.parent.size());
    out[n] = Affine::identity();
    // every joint's sine and cosine in one vectorized pass (on the stack for any real robot)
    constexpr int kStack = 64;
    double stack[3 * kStack];
    std::vector<double> heap;
    double* v = stack;
    if (n > kStack) {
        heap.resize(3 * static_cast<std::size_t>(n));
        v = heap.data();
    }
    double* sines = v + n;
    double* cosines = sines + n;
    for (int i = 0; i < n; ++i) v[i] = q[tree.qindex[i]];
    sinCos(v, n, sines, cosines);
    for (int i = 0; i < n; ++i) {
        double a, b;
        if (tree.prismatic[i]) {
            a = v[i];
            b = 0.0;
        } else {
            a = sines[i];
            b = 1.0 - cosines[i];
        }
        Affine local;
        const double* p = tree.pre[i].m;
        const double* k1 = tree.k1[i].m;
        const double* k2 = tree.k2[i].m;
        for (int j = 0; j < 12; ++j) local.m[j] = p[j] + a * k1[j] + b * k2[j];
        const int par = tree.parent[i] < 0 ? n : tree.parent[i];
        out[i] = out[par] * local;
    }
}

void Robot::frames(const double* q, Affine* out) const {
    const std::size_t n = tree.parent.size();
    thread_local std::vector<Affine> anc;
    anc.resize(n + 1);
    anchors(q, anc.data());
    for (std::size_t f = 0; f < frame_anchor_.size(); ++f) {
        const int a = frame_anchor_[f] < 0 ? static_cast<int>(n) : frame_anchor_[f];
        out[f] = anc[a] * frame_const_[f];
    }
}

Affine Robot::endEffector(const double* q) const {
    const std::size_t n = tree.parent.size();
    thread_local std::vector<Affine> anc;
    anc.resize(n + 1);
    anchors(q, anc.data());
    const int a = ee_anchor_ < 0 ? static_cast<int>(n) : ee_anchor_;
    return anc[a] * ee_const_;
}

// ---------------------------------------------------------------- World
World::World(std::shared_ptr<const Robot> robot_, std::vector<ObstacleSpec> obstacles,
             const std::string& octree, double octree_resolution, const SphereModelSpec* spheres,
             std::shared_ptr<const VampChecker> vamp)
    : robot(std::move(robot_)), vamp_(std::move(vamp)) {
    if (vamp_ && vamp_->dof() > robot->dof())
        throw std::invalid_argument("collision: vamp: the joint map names more joints than the robot has");
    std::shared_ptr<octomap::OcTree> octomap_tree;
    for (auto& o : obstacles) {
        obstacle_names_.push_back(o.name);
        obstacle_geoms_.push_back(makeGeometry(o.shape));
        obstacle_tf_.push_back(o.pose.toFcl());
        // the obstacle's AABB (in its own frame) as an oriented box in the world
        const double* m = o.pose.m;
        double centre[3];
        o.pose.apply(o.shape.aabb_centre, centre);
        Affine inv;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) inv.m[4 * i + j] = m[4 * j + i];  // R^T
            inv.m[4 * i + 3] = -(m[i] * centre[0] + m[4 + i] * centre[1] + m[8 + i] * centre[2]);
        }
        obstacle_inv_.push_back(inv);
        obstacle_box_.push_back(boxFrame(o.pose, o.shape.aabb_centre));
        obstacle_half_.push_back({o.shape.aabb_half[0], o.shape.aabb_half[1], o.shape.aabb_half[2]});
    }
    if (!octree.empty()) {
        static const std::string header = "# Octomap OcTree binary file";
        auto tree = std::make_shared<octomap::OcTree>(octree_resolution > 0 ? octree_resolution : 0.1);
        std::istringstream in(octree);
        bool ok = octree.compare(0, header.size(), header) == 0 ? tree->readBinary(in)
                                                                 : static_cast<bool>(tree->readBinaryData(in));
        if (!ok) throw std::invalid_argument("could not read the octree data");
        octomap_tree = tree;
        octree_ = std::make_shared<fcl::OcTreed>(tree);
        octree_->computeLocalAABB();
        // the box around every known cell: links outside it cannot touch the octree
        double lo[3], hi[3];
        tree->getMetricMin(lo[0], lo[1], lo[2]);
        tree->getMetricMax(hi[0], hi[1], hi[2]);
        octree_box_ = Affine::identity();
        for (int a = 0; a < 3; ++a) {
            octree_box_.m[4 * a + 3] = 0.5 * (lo[a] + hi[a]);
            octree_half_[a] = std::max(0.0, 0.5 * (hi[a] - lo[a]));
        }
    }

    if (spheres) {
        spheres_ = std::make_shared<SphereChecker>(robot, *spheres, obstacles, octomap_tree.get(), octree_);
        return;
    }

    // geometries on the root's rigid body never move: decide them once
    const std::size_t nf = robot->nFrames();
    std::vector<Affine> f0(nf);
    std::vector<double> q0(robot->dof(), 0.0);
    robot->frames(q0.data(), f0.data());
    for (std::size_t i = 0; i < nf; ++i) {
        if (robot->frame_anchor_[i] >= 0) {
            moving_.push_back(static_cast<int>(i));
            continue;
        }
        const auto ti = f0[i].toFcl();
        for (std::size_t k = 0; k < obstacle_geoms_.size(); ++k)
            if (collide(robot->geoms_[i].get(), ti, obstacle_geoms_[k].get(), obstacle_tf_[k]))
                static_collisions_.push_back(robot->names_[i] + " touches " + obstacle_names_[k]);
        if (octree_ && collide(robot->geoms_[i].get(), ti, octree_.get(), fcl::Transform3d::Identity()))
            static_collisions_.push_back(robot->names_[i] + " touches the octomap");
    }
}

// The robot's geometry at one state: each geometry's frame, bounding-sphere centre and AABB frame,
// and its FCL transform, made only once a pair reaches FCL. One per thread, reused across checks.
struct World::Placement {
    std::vector<Affine> frames, boxes;
    std::vector<double> centres;  // 3 per geometry
    std::vector<fcl::Transform3d> tfs;
    std::vector<char> placed;

    void place(const Robot& r, const double* q) {
        const std::size_t nf = r.nFrames();
        frames.resize(nf);
        centres.resize(3 * nf);
        tfs.resize(nf);
        r.frames(q, frames.data());
        boxes.resize(nf);
        placed.assign(nf, 0);
        for (std::size_t f = 0; f < nf; ++f) {
            frames[f].apply(r.shapes_[f].sphere_centre, &centres[3 * f]);
            boxes[f] = boxFrame(frames[f], r.shapes_[f].aabb_centre);
        }
    }

    const fcl::Transform3d& tf(int i) {
        if (!placed[i]) {
            tfs[i] = frames[i].toFcl();
            placed[i] = 1;
        }
        return tfs[i];
    }
};

// Each pair is tested bounding sphere first, then bounding box, then FCL.
bool World::obstacleTouches(Placement& at, int k, int i) const {
    const Robot& r = *robot;
    double local[3];
    obstacle_inv_[k].apply(&at.centres[3 * i], local);
    const auto& half = obstacle_half_[k];
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double e = std::fabs(local[a]) - half[a];
        if (e > 0) d2 += e * e;
    }
    const double rr = r.shapes_[i].sphere_radius + kSlack;
    if (d2 > rr * rr) return false;
    if (obbApart(at.boxes[i], r.shapes_[i].aabb_half, obstacle_box_[k], half.data())) return false;
    return collide(r.geoms_[i].get(), at.tf(i), obstacle_geoms_[k].get(), obstacle_tf_[k]);
}

bool World::selfTouches(Placement& at, int i, int j) const {
    const Robot& r = *robot;
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double d = at.centres[3 * i + a] - at.centres[3 * j + a];
        d2 += d * d;
    }
    const double rs = r.shapes_[i].sphere_radius + r.shapes_[j].sphere_radius + kSlack;
    if (d2 > rs * rs) return false;
    if (obbApart(at.boxes[i], r.shapes_[i].aabb_half, at.boxes[j], r.shapes_[j].aabb_half)) return false;
    return collide(r.geoms_[i].get(), at.tf(i), r.geoms_[j].get(), at.tf(j));
}

bool World::octreeTouches(Placement& at, int i) const {
    const Robot& r = *robot;
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double e = std::fabs(at.centres[3 * i + a] - octree_box_.m[4 * a + 3]) - octree_half_[a];
        if (e > 0) d2 += e * e;
    }
    const double rr = r.shapes_[i].sphere_radius + kSlack;
    if (d2 > rr * rr) return false;
    if (obbApart(at.boxes[i], r.shapes_[i].aabb_half, octree_box_, octree_half_)) return false;
    return collide(r.geoms_[i].get(), at.tf(i), octree_.get(), fcl::Transform3d::Identity());
}

// Pair ids: robot geometry moving_[m] against obstacle k is k * nm + m; self pair p is
// no * nm + p (nm moving geometries, no obstacles).
bool World::pairTouches(Placement& at, int id) const {
    const int nm = static_cast<int>(moving_.size());
    const int no = static_cast<int>(obstacle_geoms_.size());
    if (id < no * nm) return obstacleTouches(at, id / nm, moving_[id % nm]);
    const auto& p = robot->self_pairs_[id - no * nm];
    return selfTouches(at, p.first, p.second);
}

std::string World::describePair(int id) const {
    const Robot& r = *robot;
    const int nm = static_cast<int>(moving_.size());
    const int no = static_cast<int>(obstacle_geoms_.size());
    if (id < no * nm) return r.names_[moving_[id % nm]] + " touches " + obstacle_names_[id / nm];
    const auto& p = r.self_pairs_[id - no * nm];
    return r.names_[p.first] + " touches " + r.names_[p.second];
}

template <bool Describe>
bool World::firstContact(const double* q, std::string* what) const {
    thread_local Placement at;
    at.place(*robot, q);
    const int obstacle_pairs = static_cast<int>(obstacle_geoms_.size() * moving_.size());
    const int pairs = obstacle_pairs + static_cast<int>(robot->self_pairs_.size());
    // The pair that collided last (in this thread) is tried first: consecutive
    // states of a planner are close, and the answer does not depend on order.
    thread_local const World* last_world = nullptr;
    thread_local int last_id = -1;
    // (a World built where a freed one was must not inherit its index: hence the range check)
    if (!Describe && last_world == this && last_id >= 0 && last_id < pairs && pairTouches(at, last_id)) return true;
    auto found = [&](int id) {
        if (Describe) *what = describePair(id);
        last_world = this;
        last_id = id;
        return true;
    };
    for (int id = 0; id < obstacle_pairs; ++id)
        if (pairTouches(at, id)) return found(id);
    if (octree_)
        for (int i : moving_)
            if (octreeTouches(at, i)) {
                if (Describe) *what = robot->names_[i] + " touches the octomap";
                return true;
            }
    for (int id = obstacle_pairs; id < pairs; ++id)
        if (pairTouches(at, id)) return found(id);
    return false;
}

const std::vector<std::string>& World::staticCollisions() const {
    return spheres_ ? spheres_->staticCollisions() : static_collisions_;
}

bool World::isValid(const double* q, bool self_check) const {
    // collision: vamp with a sphere model: VAMP for robot and scene, then the model (no obstacles)
    // for self-collisions, where VAMP's spheres fall millimetres inside the meshes
    if (vamp_) return vamp_->isValid(q) && (!self_check || !spheres_ || spheres_->isValid(q));
    if (spheres_) return spheres_->isValid(q);
    if (!static_collisions_.empty()) return false;
    return !firstContact<false>(q, nullptr);
}

std::optional<std::string> World::contact(const double* q) const {
    if (vamp_) {
        if (!vamp_->isValid(q)) return std::string("in collision (VAMP's spheres)");
        if (spheres_) return spheres_->contact(q);
        return std::nullopt;
    }
    if (spheres_) return spheres_->contact(q);
    if (!static_collisions_.empty()) return static_collisions_.front();
    std::string what;
    if (firstContact<true>(q, &what)) return what;
    return std::nullopt;
}

}  // namespace hp
