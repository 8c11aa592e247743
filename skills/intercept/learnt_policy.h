// SPDX-License-Identifier: MIT
#pragma once

#include <map>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "valuefn/intercept_state.h"
#include "valuefn/kinematic_bound.h"
#include "valuefn/result.h"
#include "valuefn/value_function.h"
#include "skills/intercept/intercept_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// The discretised action set of the learnt intercept.
/// classic: body turns of turn_step_deg, 2*turn_step_deg, ... up to +-180 deg of *achieved*
///   turn (the moment is scaled by 1 + inertia_moment*|v| so each action is a distinct
///   heading; turns beyond the inertia limit collapse into one maximal turn), forward dashes at
///   each of dash_powers, and doing nothing.
/// modern: classic plus a full-power dash in each of dash_dirs_deg (relative to the body).
/// aimed turns (both sets): for t = 1..aimed_turns, the turn that points the body exactly at
///   the ball's noise-free position t cycles ahead (the largest turn towards it where the
///   inertia does not allow that), the turns MB's Algorithm 1 makes. A grid of turns cannot
///   hit those angles, and missing them costs cycles even with an exact value function.
///   A candidate whose moment is within 0.25 deg of an earlier aimed turn's (or of 0) is dropped.
struct LearntActionConfig {
    ActionSet action_set = ActionSet::Classic;
    double turn_step_deg = 5.0;
    std::vector<double> dash_powers{100.0, 60.0, 30.0};
    std::vector<double> dash_dirs_deg{45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0};
    /// Shaping: a turn costs this many cycles in the lookahead (1 = the true cost).
    double turn_cost_factor = 1.0;
    int aimed_turns = 0;  ///< 0: grid turns only (models written before aimed turns existed)
};

/// One candidate action with its immediate cost in cycles.
struct LearntAction {
    physics::BodyCommand command;
    double cost = 1.0;
    bool is_turn = false;
};

/// The candidate actions in state `s` (turn limits depend on the player's speed, aimed turns
/// on the ball).
void buildLearntActions(const physics::Model& model, const SimState& s,
                        const LearntActionConfig& cfg, std::vector<LearntAction>& out);

/// The constants of valuefn::kinematicCycles for the player's type in `model` (type 0 when
/// type_index is out of range).
valuefn::KinematicParams kinematicParamsOf(const physics::Model& model, int type_index = 0);

/// The normalised 6-D state of a SimState (ranges as in valuefn::InterceptStateRanges).
std::array<double, 6> encodeSim(const SimState& s);

/// The value of a successor: 0 when the ball is kickable (episode over), else V clamped to
/// [0, kInterceptHorizon].
double successorValue(const physics::Model& model, const SimState& next,
                      const valuefn::ValueFunction& v);

/// Q(a) = cost(a) + successorValue(step(s, a)) through the noise-free model (rng is never
/// drawn from; passed in so a caller's loop does not construct one per action).
double actionValue(const physics::Model& noise_free, const SimState& s, const LearntAction& a,
                   const valuefn::ValueFunction& v, physics::Rng& rng);

/// Greedy one-step lookahead: Q(a) = cost(a) + V(step(s, a)) through the noise-free model, the
/// minimum over the actions. Returns min Q; best_index (optional) gets the argmin (first on
/// ties, so the choice is deterministic). `actions` is scratch space (reused, no allocation
/// once warm).
double greedyLookahead(const physics::Model& noise_free, const SimState& s,
                       const valuefn::ValueFunction& v, const LearntActionConfig& cfg,
                       std::vector<LearntAction>& actions, int* best_index = nullptr);

/// Metadata line format stored beside a learnt model (valuefn file metadata).
std::string learntMetadata(const LearntActionConfig& cfg, const std::string& note);
/// Parses learntMetadata's text.
valuefn::Result<LearntActionConfig> parseLearntMetadata(const std::string& text);

/// The shipped model (models/learnt_intercept.rc2dv): the file below the current directory if
/// it exists, else the one in the source tree (another model: the policy's model=FILE option,
/// i.e. `--model` of rc2d eval and rc2d play).
std::string defaultLearntModelPath();

/// Noisy samples per action of the learnt lookahead under a noisy world (LearntPolicy::
/// setNoiseSamples; the factory's `samples=` option overrides it).
inline constexpr int kLearntNoiseSamples = 0;

/// The factory's maker of `learnt[:model=FILE]`; throws std::invalid_argument when the model
/// does not load or an option is unknown (start-up only).
std::unique_ptr<InterceptPolicy> makeLearntPolicy(const std::map<std::string, std::string>& options);

/// The `learnt` InterceptPolicy: greedy one-step lookahead through the physics model over a
/// learnt value function V (expected cycles to interception).
class LearntPolicy final : public InterceptPolicy {
public:
    LearntPolicy(std::shared_ptr<const valuefn::ValueFunction> v, LearntActionConfig cfg);
    /// Loads a model file written by the trainer (value file + learnt metadata).
    static valuefn::Result<std::unique_ptr<LearntPolicy>> fromFile(const std::string& path);

    std::string name() const override { return "learnt"; }
    InterceptDecision decide(const InterceptContext& ctx) override;

    /// Under a noisy world (InterceptContext::world, else the context's model): score each
    /// action by the mean successor value over `samples` seeded noisy steps of that world
    /// (common random numbers across the actions; sample k uses Rng(seedFor(seed, k))) instead
    /// of the one noise-free successor. 0 = always the noise-free lookahead.
    void setNoiseSamples(int samples, std::uint64_t seed = 1) {
        noise_samples_ = samples;
        noise_seed_ = seed;
    }

    const LearntActionConfig& config() const { return cfg_; }
    const valuefn::ValueFunction& value() const { return *v_; }

private:

    std::shared_ptr<const valuefn::ValueFunction> v_;
    LearntActionConfig cfg_;
    LearntActionConfig run_cfg_;  ///< cfg_ with the context's action set (no per-call copy)
    std::vector<LearntAction> scratch_;
    physics::NoiseFreeCache nf_;  ///< the planning model of the caller's model
    int noise_samples_ = 0;
    std::uint64_t noise_seed_ = 1;
};

}  // namespace rc2d::skills
