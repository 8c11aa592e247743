// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skills/intercept/intercept_policy.h"
#include "sim/physics/model.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// Options of the per-cycle arbiter.
struct AutoConfig {
    int horizon = 60;            ///< cycles each candidate is rolled forward at most
    double max_dist = 40.0;      ///< m, the learnt model's training domain (valuefn ranges)
    double max_player_speed = 0.6;  ///< m/cycle per component, ditto
    double max_ball_speed = 3.0;    ///< m/cycle per component, ditto
    /// How the arbiter treats a noisy world (InterceptContext::world, else the context's model,
    /// has player_rand or ball_rand > 0): Model = compare the candidates by their expected
    /// cycles under that noise (decideNoisy); Ignore = always the noise-free rollouts.
    enum class Noise { Model, Ignore } noise = Noise::Model;
    int noise_samples = 8;       ///< noisy one-step samples per candidate (common random numbers)
    std::uint64_t noise_seed = 1;  ///< seed of those samples: sample k uses Rng(seedFor(seed, k))
    /// cycles: under noise the learnt candidate must be expected to need this many fewer
    /// cycles than the base before the arbiter deviates from the base
    double noise_margin = 1.5;
};

/// The per-cycle arbiter `auto`: each cycle it rolls the model-based policy (mb or omni) and
/// the learnt policy forward through the noise-free physics model from the current state and
/// acts with the one that makes the ball kickable sooner (ties go to the model-based one). It
/// falls back to the model-based policy when no learnt policy is given (missing model file or
/// load failure) or when the state is outside the learnt model's training domain.
/// Each candidate has two instances: one that acts, one that is rolled out, so a stateful
/// policy's acting state is never disturbed by the what-if rollouts.
///
/// In a noisy world (the server's default player_rand 0.1, ball_rand 0.05) the noise-free
/// rollouts are not what a candidate will need: a plan that arrives a cycle earlier noise-free
/// is often one that noise breaks. There the reference is mb (the policy that re-plans most
/// robustly under noise; setNoisyReference, the factory sets it when the base is not mb) and
/// the alternatives are the base (when it is not mb) and the learnt policy. Each candidate's
/// command a for this cycle is scored by a one-step rollout over the reference with common
/// random numbers: Q(a) = mean over k of [1 + C_ref(s'_k)], s'_k = one step of the noisy world
/// from the current state with a and the k-th seeded noise draw, C_ref = mb's own (noise-free)
/// cycles-to-go from s'_k (0 when the ball is kickable there). An alternative is taken only when
/// its Q is below the reference's by more than noise_margin (a rollout-algorithm improvement
/// step over mb, judged under the noise; the lowest Q among those wins). Deterministic: the
/// draws are seeded by AutoConfig.
class AutoPolicy final : public InterceptPolicy {
public:
    AutoPolicy(std::unique_ptr<InterceptPolicy> base_act, std::unique_ptr<InterceptPolicy> base_roll,
               std::unique_ptr<InterceptPolicy> learnt_act,
               std::unique_ptr<InterceptPolicy> learnt_roll, AutoConfig cfg = {},
               std::string learnt_status = "ok");

    std::string name() const override { return "auto"; }
    /// The reference of the noisy rule when it is not the base (two instances, as above).
    void setNoisyReference(std::unique_ptr<InterceptPolicy> act, std::unique_ptr<InterceptPolicy> roll) {
        ref_act_ = std::move(act);
        ref_roll_ = std::move(roll);
    }
    void reset() override;
    InterceptDecision decide(const InterceptContext& ctx) override;

    /// True when the state lies inside the learnt model's domain.
    bool inLearntDomain(const InterceptContext& ctx) const;
    /// Why the learnt candidate is (not) available: "ok" or the load error.
    const std::string& learntStatus() const { return learnt_status_; }
    /// The expected cycles Q(cmd) of decideNoisy's one-step rollout over the reference (1 + its
    /// cycles-to-go after one step of `world`, mean over the seeded samples).
    double expectedCyclesUnderNoise(const physics::BodyCommand& cmd, const InterceptContext& ctx,
                                    const physics::Model& world);
    /// How often each candidate was chosen ("mb", "learnt", "fallback_domain", "fallback_missing";
    /// under noise "noisy_mb" (the reference), "noisy_base", "noisy_learnt", and "noisy_same"
    /// when every candidate gives the reference's command).
    const std::map<std::string, std::int64_t>& choices() const { return choices_; }

private:
    /// A candidate's noise-free rollout kept from earlier decisions: states[j + 1] is one
    /// step of states[j] with the policy's command there (ended: states.back() is kickable).
    /// For a stateless policy the rollout from any states[k] is the suffix from k, so a decision
    /// on the path the last one predicted (the common case: the arbiter followed that
    /// candidate, or both candidates gave the same command) costs no new rollout steps.
    struct RolloutMemo {
        std::vector<SimState> states;
        bool ended = false;
        const physics::Model* model = nullptr;  ///< the planning model and the rest of the
        const physics::Model* world = nullptr;  ///< context the rollout's decisions saw
        ActionSet action_set = ActionSet::Classic;
    };
    /// rolloutCycles(p, ctx) through the memo (p stateless): the cycles; none when not within
    /// the horizon or when the rollout is proved to need `beat` or more cycles (outOfReach;
    /// beat = 0: no such test, the exact answer). Either way it cannot beat the other candidate.
    std::optional<int> memoCycles(InterceptPolicy& p, RolloutMemo& memo, const InterceptContext& ctx,
                                  int beat);
    /// The cycles until kickable when `p` drives the player from ctx on the noise-free model,
    /// none when not within the horizon.
    std::optional<int> rolloutCycles(InterceptPolicy& p, const InterceptContext& ctx);
    InterceptDecision decideNoisy(const InterceptContext& ctx, const physics::Model& world);

    std::unique_ptr<InterceptPolicy> base_act_, base_roll_, learnt_act_, learnt_roll_;
    std::unique_ptr<InterceptPolicy> ref_act_, ref_roll_;  ///< null: the base is the reference
    AutoConfig cfg_;
    std::string learnt_status_;
    std::map<std::string, std::int64_t> choices_;
    physics::NoiseFreeCache nf_;  ///< the planning model of the caller's model
    RolloutMemo base_memo_, learnt_memo_;
    std::vector<geom::Vec2> reach_traj_;  ///< outOfReach's scratch
    std::vector<double> reach_;
};

/// Builds `auto` from factory options: base=mb|omni (default mb), model=<file> (default
/// defaultLearntModelPath()), horizon=<cycles>, noise=model|ignore, samples=<1..64>,
/// seed=<integer>, margin=<cycles, 0..100>. A missing or unreadable model is not an error:
/// the arbiter then always uses the base policy (learntStatus() says why).
std::unique_ptr<InterceptPolicy> makeAutoPolicy(const std::map<std::string, std::string>& options);

}  // namespace rc2d::skills
