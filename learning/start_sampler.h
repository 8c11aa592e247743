// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "learning/episode.h"
#include "skills/intercept/sim.h"

namespace rc2d::learn {

/// A draw from the canonical start distribution (docs/intercept-benchmark.md): player at the
/// origin, body uniform, speed U[0,0.6]; ball at U[3,20] m in a uniform direction, speed
/// U[0,3]; redrawn while the noise-free ball leaves the pitch within 60 cycles.
/// dist_min/dist_max override the ball distance range (broad state sampling for fitted VI).
Situation drawCanonicalSituation(physics::Rng& rng, const physics::Model& model, std::int64_t id,
                                 double dist_min = 3.0, double dist_max = 20.0);

/// The paper's difficulty measure A: the area |v_ball x v_player| of the parallelogram spanned
/// by ball and player velocity at the interception the MB policy predicts (its noise-free
/// rollout), m^2/cycle^2. 0 when MB does not intercept within the episode limit.
double difficultyA(const physics::Model& noise_free, const Situation& s);

/// Where the training episodes start.
struct StartSamplerConfig {
    double active_share = 0.0;   ///< share of starts drawn A-weighted (active learning)
    int active_candidates = 8;   ///< candidates per A-weighted draw (picked with p ~ A)
    double weak_share = 0.0;     ///< share of starts taken from the weak-region pool
    double weak_jitter = 0.05;   ///< relative jitter applied to a weak-region start
    std::size_t weak_capacity = 4000;
};

/// Draws training starts: canonical, A-weighted (active learning) or from a pool of situations
/// where the learner lost cycles against MB (closing the loop: the learner's own weak regions).
/// Deterministic: start i of a batch depends only on (seed, i) and the pool contents.
class StartSampler {
public:
    StartSampler(StartSamplerConfig cfg, const physics::Model& noise_free)
        : cfg_(cfg), model_(&noise_free) {}

    /// Start number `index` of the run seeded by `seed`; `kind` receives 0 canonical,
    /// 1 active, 2 weak.
    Situation draw(std::uint64_t seed, std::uint64_t index, int* kind = nullptr) const;
    /// Adds a situation where the learner needed `loss` > 0 more cycles than MB.
    void addWeak(const Situation& s, double loss);
    const std::vector<Situation>& weakPool() const { return weak_; }
    const std::vector<double>& weakLoss() const { return weak_loss_; }
    /// Ring position of the next replacement once the pool is full (checkpointed).
    std::size_t weakNext() const { return weak_next_; }
    /// Restores the pool (resume).
    void setWeakPool(std::vector<Situation> s, std::vector<double> loss, std::size_t next);

private:
    StartSamplerConfig cfg_;
    const physics::Model* model_;
    std::vector<Situation> weak_;
    std::vector<double> weak_loss_;
    std::size_t weak_next_ = 0;  ///< ring position once the pool is full
};

}  // namespace rc2d::learn
