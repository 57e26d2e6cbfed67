// The sphere model of a robot: every link a set of spheres, checked against
// the scene with closed-form sphere-box / sphere-cylinder / sphere-sphere
// tests, FCL sphere-BVH for scene meshes, a distance field plus cell look-up
// for an octree, and sphere-sphere tests for self-collision.
//
// A check is sound for the mesh model only as far as the spheres cover the
// link meshes; hyperplan.robot.spheres builds (and measures) sphere sets that do.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fcl/geometry/collision_geometry.h>

#include "world.hpp"

namespace octomap {
class OcTree;
}

namespace hp {

// One link's spheres, centres in the frame of the link's anchor (the frame
// after actuated joint `anchor`; -1: the robot's root).
struct SphereGroupSpec {
    std::string link;
    int anchor = -1;
    std::vector<double> centres;  // 3 per sphere
    std::vector<double> radii;
    // spheres inside the link's solid: one touching something is a collision (no mesh test needed)
    std::vector<double> inner_centres;
    std::vector<double> inner_radii;
    // A second, tighter covering of the link (none: the spheres' hit stands), asked only where
    // the spheres hit: it too covers the meshes, so a miss there is a miss, and a hit is
    // confirmed on the meshes (or taken as a collision without confirmation).
    std::vector<double> fine_centres;
    std::vector<double> fine_radii;
};

struct SphereModelSpec {
    std::vector<SphereGroupSpec> groups;
    std::vector<std::pair<int, int>> self_pairs;  // group indices
    // a sphere hit is confirmed on the link's meshes (so the verdicts are the meshes'),
    // or taken as a collision (pure spheres: conservative, with false collisions)
    bool confirm = true;
};

// what touches what (SphereChecker::describe's arguments)
struct SphereHit {
    int kind, a, b, sphere;
};

// Occupied cells of an octree on a regular grid, with the distance from each
// cell centre to the nearest occupied cell centre (metres).
class VoxelField {
public:
    explicit VoxelField(const octomap::OcTree& tree);
    // does a sphere (centre, radius) touch an occupied cell?
    bool touches(const double* c, double r) const;
    bool empty() const { return n_[0] == 0; }

private:
    bool occupied(int i, int j, int k) const { return occ_[index(i, j, k)] != 0; }
    std::size_t index(int i, int j, int k) const {
        return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
    }
    double lo_[3] = {0, 0, 0};
    double res_ = 0.0;
    int n_[3] = {0, 0, 0};
    std::vector<unsigned char> occ_;
    std::vector<float> dist_;
};

class SphereChecker {
public:
    SphereChecker(std::shared_ptr<const Robot> robot, const SphereModelSpec& model,
                  const std::vector<ObstacleSpec>& obstacles, const octomap::OcTree* octree,
                  std::shared_ptr<const fcl::CollisionGeometryd> octree_geometry);

    bool isValid(const double* q) const;
    std::optional<std::string> contact(const double* q) const;
    // the first invalid state of k states (rows of dof values), or k when all are valid;
    // counts how many it checked in *checked
    int firstInvalid(const double* qs, int k, int* checked) const;

    std::size_t nSpheres() const { return coarse_.r.size(); }
    std::size_t nFineSpheres() const { return fine_.r.size(); }
    const std::vector<std::string>& staticCollisions() const { return static_collisions_; }

private:
    struct Group {
        std::string link;
        int anchor;
        int ifirst, icount;       // range in the inner sphere arrays
        std::vector<int> meshes;  // the robot's geometries of this link (to confirm self-collisions)
    };
    // One covering of the links: each link's spheres grouped into clusters of at most kLeaf
    // nearby ones, each with a bounding sphere, stored cluster by cluster (structure of arrays,
    // centres in the anchor frame). A check places and tests a cluster's spheres only when its
    // bound meets something.
    struct SphereSet {
        std::vector<double> lx, ly, lz, r;
        std::vector<int> orig;  // a sphere's index in its link's spec
        std::vector<double> clx, cly, clz, cr;
        std::vector<int> cl_first, cl_count, cl_anchor;
        std::vector<int> cfirst, ccount;  // per link: its clusters (none: the link has no spheres here)
        std::vector<double> bc, br;       // per link: bounding sphere, centre (3 each, anchor frame) and radius
        // appends the next link's spheres (centres: 3 per sphere)
        void add(int anchor, const std::vector<double>& centres, const std::vector<double>& radii);
        bool has(int g) const { return ccount[g] > 0; }
    };
    struct Obstacle {
        std::string name;
        int kind;  // 0 box, 1 cylinder, 2 sphere, 3 mesh
        double size[3];
        Affine inv;   // world -> obstacle frame
        Affine pose;  // obstacle frame -> world
        // bounding box (obstacle frame) of a mesh: centre, half extents
        double aabb_c[3], aabb_h[3];
        double lo[3], hi[3];  // world-axis box around the obstacle (a quick first test)
        std::shared_ptr<fcl::CollisionGeometryd> geom;  // FCL's, to confirm a sphere hit
        fcl::Transform3d tf;
    };

    // A SphereSet in the world at one state, each cluster bound and sphere placed on first use
    // (most links never come near anything, so most spheres are never placed).
    struct Placed {
        double *x, *y, *z;     // spheres
        double *cx, *cy, *cz;  // cluster bounds
        char* group_placed;    // the link's cluster bounds are placed
        char* cluster_placed;  // the cluster's spheres are placed
        const Affine* anchors; // the joint frames of the state (the last: the root)
    };
    struct Placement {
        Placed coarse, fine;
        double *ix, *iy, *iz;  // inner spheres
        char* inner_placed;    // the link's inner spheres are placed
    };
    // What a check needs to confirm a hit on the meshes: the state, and the geometry frames
    // (placed on first use).
    struct Confirm {
        const double* q;
        std::vector<Affine>& frames;
        bool placed;
    };

    // the joint frames at q (kept in thread-local scratch) and every link's bounding sphere centre
    void place(const double* q, double* bx, double* by, double* bz) const;
    // a placement with nothing placed yet, in thread-local scratch
    Placement placement() const;
    // the cluster bounds of link g / the spheres of cluster c of a set, from the frames of the last place()
    void placeClusters(const SphereSet& s, int g, Placed& p) const;
    void placeSpheres(const SphereSet& s, int c, Placed& p) const;
    void placeInner(int g, Placement& p) const;
    // the world frame of an anchor (-1: the root) at the placement's state
    const Affine& anchor(const Placed& p, int a) const;
    // the meshes' frames at the state being confirmed, placed on first use
    const std::vector<Affine>& meshFrames(Confirm& c) const;
    // the constructor's steps: the links' sphere sets, the obstacles, the root's fixed verdicts
    void addGroups(const SphereModelSpec& model);
    void addObstacles(const std::vector<ObstacleSpec>& obstacles);
    void decideStatic();
    template <bool Describe>
    bool collides(const double* q, std::string* what) const;
    // collides()'s steps, each a kind of contact: true on a sure collision (in *h), and a hit for the
    // meshes to confirm added to pending; then the pending hits against the meshes
    int obstaclePairs(const double* bx, const double* by, const double* bz) const;
    bool obstacleHits(const double* bx, const double* by, const double* bz, Placement& pl,
                      std::vector<SphereHit>& pending, SphereHit* h) const;
    bool voxelHits(const double* bx, const double* by, const double* bz, Placement& pl,
                   std::vector<SphereHit>& pending, SphereHit* h) const;
    bool selfHits(const double* bx, const double* by, const double* bz, Placement& pl,
                  std::vector<SphereHit>& pending, SphereHit* h) const;
    bool confirmed(const std::vector<SphereHit>& pending, Confirm& c, SphereHit* h) const;

    // do the meshes of two links touch? / does a link's mesh touch a scene geometry?
    bool meshesTouch(const Group& a, const Group& b, Confirm& c) const;
    bool meshTouches(const Group& a, const fcl::CollisionGeometryd* geom, const fcl::Transform3d& tf,
                     Confirm& c) const;
    // the first sphere of link g in set s that touches obstacle o / the octree (its index in *sphere),
    // descending through the clusters
    bool setHitsObstacle(const SphereSet& s, int g, const Obstacle& o, Placed& p, int* sphere) const;
    bool setHitsVoxels(const SphereSet& s, int g, Placed& p, int* sphere) const;
    // do link a's spheres in set sa and link b's in set sb touch? (ca, cb: the links' bound
    // centres in those sets, in the world)
    bool setsTouch(const SphereSet& sa, int a, Placed& pa, const double* ca, const SphereSet& sb, int b,
                   Placed& pb, const double* cb) const;
    // Does link g touch obstacle o / the octree / link b? Its spheres first: a miss is a miss (they
    // cover the meshes). For a pair of links, on a hit their inner spheres: touching too, the solids
    // overlap, a collision (against obstacles collides() asks the inner spheres before anything
    // else). Then the fine spheres where the link has them (for a pair, each side's where it has
    // them, else its spheres): a miss is a miss. What is left is a collision, or with confirmation
    // a hit for the meshes to confirm. FCL tests surfaces, so it calls an obstacle wholly inside a
    // link free, where the inner spheres call it a collision (it is one): the one case where the
    // verdicts differ from the meshes'.
    enum Verdict { kMiss, kCollision, kConfirm };
    // a pair's verdict taken: a sure collision ends the check (true, the hit in *h), a hit for the
    // meshes to confirm waits in pending, a miss is nothing
    static bool settle(Verdict v, const SphereHit& hit, std::vector<SphereHit>& pending, SphereHit* h);
    Verdict obstacleVerdict(int g, const Obstacle& o, Placement& p, int* sphere) const;
    Verdict voxelVerdict(int g, Placement& p, int* sphere) const;
    Verdict selfVerdict(int a, int b, const double* bx, const double* by, const double* bz, Placement& p) const;
    // what touches what: link a and obstacle b / the octree / link b (sphere: the coarse sphere that hit)
    enum HitKind { kObstacleHit = 0, kVoxelHit = 1, kSelfHit = 2 };
    std::string describe(int kind, int a, int b, int sphere) const;
    // do the meshes confirm that hit? (the same arguments)
    bool meshesConfirm(int kind, int a, int b, Confirm& c) const;
    // do link g's inner spheres touch obstacle o / link h's inner spheres? (a sure collision)
    bool innerHitsObstacle(int g, const Obstacle& o, Placement& p) const;
    bool innersTouch(int g, int h, Placement& p) const;
    // do the bounding spheres of links a and b meet? (bx, by, bz: from the last place())
    bool boundsMeet(int a, int b, const double* bx, const double* by, const double* bz) const;

    std::shared_ptr<const Robot> robot_;
    std::vector<Group> groups_;
    std::vector<int> moving_;       // groups not on the root's rigid body
    std::vector<double> moving_r_;  // their bounding radii
    std::vector<std::pair<int, int>> self_pairs_;
    bool confirm_;
    std::shared_ptr<const fcl::CollisionGeometryd> octree_geom_;
    SphereSet coarse_, fine_;
    bool has_fine_ = false;
    // inner spheres: centres in the anchor frame (structure of arrays) and radii
    std::vector<double> ilx_, ily_, ilz_, inner_r_;
    bool has_inner_ = false;
    std::vector<Obstacle> obstacles_;
    std::unique_ptr<VoxelField> voxels_;
    std::vector<std::string> static_collisions_;
};

}  // namespace hp
