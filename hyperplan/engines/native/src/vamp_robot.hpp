// VampChecker over one of VAMP's generated robots. Include only from an AVX2 translation unit
// (vamp_<robot>.cpp): VAMP's x86 vectors are AVX2 intrinsics.
#pragma once

#include "vamp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <vamp/collision/environment.hh>
#include <vamp/collision/factory.hh>
#include <vamp/vector.hh>

namespace hp {

template <typename R>
class VampRobotChecker final : public VampChecker {
public:
    static constexpr std::size_t kRake = vamp::FloatVectorWidth;
    static constexpr std::size_t kDim = R::dimension;
    using Env = vamp::collision::Environment<vamp::FloatVector<kRake>>;
    using Block = typename R::template ConfigurationBlock<kRake>;
    using Lane = vamp::FloatVector<kRake, 1>;

    VampRobotChecker(const std::vector<int>& qindex, const std::vector<double>& held, const VampScene& scene)
        : qindex_(qindex), held_(held), env_(environment(scene)) {
        if (qindex_.size() != kDim || held_.size() != kDim)
            throw std::invalid_argument(std::string("collision: vamp: ") + R::name + " takes " +
                                        std::to_string(kDim) + " joints");
        for (int i : qindex_)
            if (i >= 0) dof_ = std::max(dof_, i + 1);
    }

    static VampRobotInfo info() {
        VampRobotInfo r;
        r.name = R::name;
        for (const auto& j : R::joint_names) r.joints.emplace_back(j);
        r.resolution = static_cast<int>(R::resolution);
        r.spheres = static_cast<int>(R::n_spheres);
        return r;
    }

    int dof() const override { return dof_; }

    bool isValid(const double* q) const override {
        float x[kDim];
        full(q, x);
        Block block;
        for (std::size_t j = 0; j < kDim; ++j) block[j] = Lane(x[j]);
        return R::template fkcc<kRake>(env_, block);
    }

    void validMany(const double* q, std::size_t n, bool* out) const override {
        alignas(32) float lanes[kDim][kRake];
        for (std::size_t s = 0; s < n; s += kRake) {
            const std::size_t k = std::min(kRake, n - s);
            for (std::size_t i = 0; i < kRake; ++i) {
                float x[kDim];
                full(q + (s + std::min(i, k - 1)) * dof_, x);  // a short last block repeats its last state
                for (std::size_t j = 0; j < kDim; ++j) lanes[j][i] = x[j];
            }
            Block block;
            load(lanes, block);
            if (R::template fkcc<kRake>(env_, block)) {
                std::fill(out + s, out + s + k, true);
                continue;
            }
            // a block fails as a whole: which of its states collide, one at a time
            for (std::size_t i = 0; i < k; ++i) out[s + i] = isValid(q + (s + i) * dof_);
        }
    }

    std::uint64_t edgeStates(const double* a, const double* b) const override { return kRake * steps(a, b); }

    bool checkMotion(const double* a, const double* b, std::uint64_t* checked) const override {
        float xa[kDim], xb[kDim];
        full(a, xa);
        full(b, xb);
        const std::size_t n = steps(xa, xb);
        const float total = static_cast<float>(kRake * n);
        alignas(32) float lanes[kDim][kRake];
        // VAMP's rake: lane i starts at (i + 1) / rake of the edge and all lanes step back together,
        // so the first call already spans the edge (its end state included)
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t i = 0; i < kRake; ++i) {
                const float t = static_cast<float>((i + 1) * n - k) / total;
                for (std::size_t j = 0; j < kDim; ++j) lanes[j][i] = xa[j] + t * (xb[j] - xa[j]);
            }
            Block block;
            load(lanes, block);
            *checked += kRake;
            if (!R::template fkcc<kRake>(env_, block)) return false;
        }
        return true;
    }

    bool checkMotion(const double* a, const double* b, double* last_valid, std::uint64_t* checked) const override {
        float xa[kDim], xb[kDim];
        full(a, xa);
        full(b, xb);
        const std::size_t n = steps(xa, xb);
        const std::size_t total = kRake * n;
        alignas(32) float lanes[kDim][kRake];
        // the same states as the rake, in order from a, so the first colliding one is known
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t i = 0; i < kRake; ++i) {
                const float t = static_cast<float>(k * kRake + i + 1) / static_cast<float>(total);
                for (std::size_t j = 0; j < kDim; ++j) lanes[j][i] = xa[j] + t * (xb[j] - xa[j]);
            }
            Block block;
            load(lanes, block);
            *checked += kRake;
            if (R::template fkcc<kRake>(env_, block)) continue;
            for (std::size_t i = 0; i < kRake; ++i) {
                Block one;
                for (std::size_t j = 0; j < kDim; ++j) one[j] = Lane(lanes[j][i]);
                ++*checked;
                if (!R::template fkcc<kRake>(env_, one)) {
                    *last_valid = static_cast<double>(k * kRake + i) / static_cast<double>(total);
                    return false;
                }
            }
            // every state of the block passed alone (float rounding): it counts as the block failing
            *last_valid = static_cast<double>(k * kRake) / static_cast<double>(total);
            return false;
        }
        *last_valid = 1.0;
        return true;
    }

private:
    void full(const double* q, float* x) const {
        for (std::size_t j = 0; j < kDim; ++j)
            x[j] = static_cast<float>(qindex_[j] >= 0 ? q[qindex_[j]] : held_[j]);
    }

    static void load(const float (&lanes)[kDim][kRake], Block& block) {
        for (std::size_t j = 0; j < kDim; ++j) block[j] = Lane(lanes[j]);
    }

    // how many rake steps the edge takes: states at most 1 / resolution apart (VAMP's rule)
    std::size_t steps(const float* xa, const float* xb) const {
        float d2 = 0.0f;
        for (std::size_t j = 0; j < kDim; ++j) d2 += (xb[j] - xa[j]) * (xb[j] - xa[j]);
        const float n = std::ceil(std::sqrt(d2) / static_cast<float>(kRake) * static_cast<float>(R::resolution));
        return static_cast<std::size_t>(std::max(n, 1.0f));
    }
    std::size_t steps(const double* a, const double* b) const {
        float xa[kDim], xb[kDim];
        full(a, xa);
        full(b, xb);
        return steps(xa, xb);
    }

    static Env environment(const VampScene& s) {
        vamp::collision::Environment<float> e;
        for (const auto& c : s.cuboids) {
            vamp::collision::Cuboid<float> box(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10],
                                               c[11], c[12], c[13], c[14]);
            // its third axis vertical: VAMP's cheaper z-aligned test applies
            const bool z_aligned = std::fabs(c[11]) > 1.0f - 1e-6f;
            (z_aligned ? e.z_aligned_cuboids : e.cuboids).push_back(box);
        }
        for (const auto& c : s.capsules) {
            auto cap = vamp::collision::factory::capsule::endpoints::flat(c[0], c[1], c[2], c[3], c[4], c[5], c[6]);
            const bool z_aligned = std::fabs(c[0] - c[3]) < 1e-6f && std::fabs(c[1] - c[4]) < 1e-6f;
            (z_aligned ? e.z_aligned_capsules : e.capsules).push_back(cap);
        }
        for (const auto& c : s.spheres) e.spheres.emplace_back(c[0], c[1], c[2], c[3]);
        if (!s.points.empty()) {
            std::vector<vamp::collision::Point> pts(s.points.begin(), s.points.end());
            e.pointclouds.emplace_back(pts, R::min_radius, R::max_radius, s.point_radius);
        }
        e.sort();
        return Env(e);
    }

    std::vector<int> qindex_;
    std::vector<double> held_;
    Env env_;
    int dof_ = 0;
};

}  // namespace hp

// one robot's entry points, for vamp.cpp
#define HP_VAMP_ROBOT(Type, Name)                                                                                 \
    namespace hp {                                                                                                \
    VampRobotInfo vamp##Name##Info() { return VampRobotChecker<vamp::robots::Type>::info(); }                    \
    std::shared_ptr<VampChecker> makeVamp##Name(const std::vector<int>& qindex, const std::vector<double>& held, \
                                                const VampScene& scene) {                                         \
        return std::make_shared<VampRobotChecker<vamp::robots::Type>>(qindex, held, scene);                      \
    }                                                                                                             \
    }
