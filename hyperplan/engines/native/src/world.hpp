// The robot and its scene, natively: forward kinematics over the compiled
// joint tree (the arrays of hyperplan.robot.kinematics.Kinematics) and FCL
// collision checks with the same pruning as hyperplan.robot.collision.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fcl/geometry/collision_geometry.h>
#include <fcl/math/geometry.h>

namespace hp {

// A rigid transform as the top three rows of a 4x4 matrix, row-major.
struct Affine {
    double m[12];
    static Affine identity();
    static Affine from4x4(const double* rowmajor16);
    // (defined below, inline: forward kinematics takes one product per joint per check)
    Affine operator*(const Affine& o) const;
    void apply(const double* p, double* out) const;  // out = R p + t
    fcl::Transform3d toFcl() const;
};

inline Affine Affine::operator*(const Affine& o) const {
    Affine r;
    const double* a = m;
    const double* b = o.m;
    for (int i = 0; i < 3; ++i) {
        const double a0 = a[4 * i], a1 = a[4 * i + 1], a2 = a[4 * i + 2];
        r.m[4 * i + 0] = a0 * b[0] + a1 * b[4] + a2 * b[8];
        r.m[4 * i + 1] = a0 * b[1] + a1 * b[5] + a2 * b[9];
        r.m[4 * i + 2] = a0 * b[2] + a1 * b[6] + a2 * b[10];
        r.m[4 * i + 3] = a0 * b[3] + a1 * b[7] + a2 * b[11] + a[4 * i + 3];
    }
    return r;
}

// One collision shape: box (x, y, z), cylinder (radius, length), sphere
// (radius) or a triangle mesh, with a bounding sphere and an AABB in its own
// frame (as hyperplan.geometry.Shape computes them).
struct ShapeSpec {
    std::string kind;
    std::vector<double> size;
    std::vector<double> vertices;  // 3 per vertex
    std::vector<int> faces;        // 3 per triangle
    double sphere_centre[3];
    double sphere_radius;
    double aabb_centre[3];
    double aabb_half[3];
};

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const ShapeSpec& s);

struct JointTree {
    std::vector<int> parent;          // anchor of the parent, -1 for the root
    std::vector<Affine> pre, k1, k2;  // per actuated joint
    std::vector<bool> prismatic;
    std::vector<int> qindex;
};

class Robot {
public:
    Robot(JointTree tree, int dof, std::vector<int> frame_anchor, std::vector<Affine> frame_const,
          std::vector<ShapeSpec> shapes, std::vector<std::string> names,
          std::vector<std::pair<int, int>> self_pairs, int ee_anchor, Affine ee_const);

    int dof() const { return dof_; }
    std::size_t nFrames() const { return frame_anchor_.size(); }
    // anchors: n_joints + 1 entries, the last the identity (the root)
    void anchors(const double* q, Affine* out) const;
    void frames(const double* q, Affine* out) const;
    Affine endEffector(const double* q) const;

    const JointTree tree;
    const int dof_;
    const std::vector<int> frame_anchor_;
    const std::vector<Affine> frame_const_;
    const std::vector<ShapeSpec> shapes_;
    const std::vector<std::string> names_;
    const std::vector<std::pair<int, int>> self_pairs_;
    const int ee_anchor_;
    const Affine ee_const_;
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geoms_;
};

class SphereChecker;
struct SphereModelSpec;
class VampChecker;

struct ObstacleSpec {
    std::string name;
    ShapeSpec shape;
    Affine pose;
};

class World {
public:
    // octree: an OctoMap binary file (.bt, with its header) or the bare
    // binary data that fcl.OcTree(resolution, data) takes; empty for none
    // spheres: check the robot as this sphere model instead of its meshes
    World(std::shared_ptr<const Robot> robot, std::vector<ObstacleSpec> obstacles,
          const std::string& octree, double octree_resolution, const SphereModelSpec* spheres = nullptr,
          std::shared_ptr<const VampChecker> vamp = nullptr);

    // self_check false: with vamp(), VAMP's verdict alone (the self-collision model is skipped;
    // collision: vamp's lazy self check plans so and checks the solution path afterwards)
    bool isValid(const double* q, bool self_check = true) const;
    // a description of the first collision found at q, or nothing
    std::optional<std::string> contact(const double* q) const;

    const std::shared_ptr<const Robot> robot;
    const std::vector<std::string>& staticCollisions() const;
    const std::vector<std::string>& notes() const { return notes_; }
    bool hasOctree() const { return octree_ != nullptr; }
    // the sphere model this world checks, or null (meshes); with vamp(), a model of the robot
    // alone that checks its self-collisions after VAMP (confirmed on the meshes), or null
    const SphereChecker* spheres() const { return spheres_.get(); }
    // VAMP's model of the robot and this world's scene (collision: vamp), or null
    const VampChecker* vamp() const { return vamp_.get(); }

private:
    struct Placement;  // the robot's geometry at one state (world.cpp)
    template <bool Describe>
    bool firstContact(const double* q, std::string* what) const;
    // whether a pair (see pairTouches) is in collision at the placement
    bool pairTouches(Placement& at, int id) const;
    bool obstacleTouches(Placement& at, int obstacle, int geometry) const;
    bool selfTouches(Placement& at, int i, int j) const;
    bool octreeTouches(Placement& at, int geometry) const;
    std::string describePair(int id) const;

    std::vector<std::string> obstacle_names_;
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> obstacle_geoms_;
    std::vector<fcl::Transform3d> obstacle_tf_;
    std::vector<Affine> obstacle_inv_;  // world -> obstacle AABB centre frame
    std::vector<std::array<double, 3>> obstacle_half_;
    std::vector<Affine> obstacle_box_;  // frame of the obstacle's AABB
    std::shared_ptr<fcl::CollisionGeometryd> octree_;
    Affine octree_box_;  // centre of the box around the octree's known cells
    double octree_half_[3] = {0.0, 0.0, 0.0};
    std::vector<int> moving_;
    std::vector<std::string> static_collisions_;
    std::vector<std::string> notes_;
    std::shared_ptr<const SphereChecker> spheres_;
    std::shared_ptr<const VampChecker> vamp_;
};

}  // namespace hp
