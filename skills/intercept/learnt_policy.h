// SPDX-License-Identifier: MIT
#pragma once

#include <map>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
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

/// How many successors the lookahead values per batch call of V (stack buffers of this size).
inline constexpr std::size_t kLookaheadChunk = 64;

/// successorValue of every state in `next`, the non-kickable ones' V in batch calls
/// (ValueFunction::evaluateBatch): out[i] is exactly successorValue(model, next[i], v).
void successorValues(const physics::Model& model, std::span<const SimState> next,
                     const valuefn::ValueFunction& v, std::span<double> out);

/// Q(a) = cost(a) + successorValue(step(s, a)) through the noise-free model (rng is never
/// drawn from; passed in so a caller's loop does not construct one per action).
double actionValue(const physics::Model& noise_free, const SimState& s, const LearntAction& a,
                   const valuefn::ValueFunction& v, physics::Rng& rng);

/// actionValue of every action (q.size() == actions.size()), the successors valued in batches:
/// q[i] is exactly actionValue(noise_free, s, actions[i], v, rng).
void actionValues(const physics::Model& noise_free, const SimState& s,
                  std::span<const LearntAction> actions, const valuefn::ValueFunction& v,
                  std::span<double> q);

/// Greedy one-step lookahead (actionValues, the argmin): Q(a) = cost(a) + V(step(s, a)) through the noise-free model, the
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

/// The shipped value under the server's noise (models/learnt_intercept_noisy.rc2dv, the
/// shipped model refitted by `rc2d finetune-noisy`), found like defaultLearntModelPath().
std::string defaultLearntNoisyModelPath();

/// How the learnt lookahead scores actions when the world draws motion noise (player_rand or
/// ball_rand > 0); a noise-free world always takes greedyLookahead.
struct LearntNoiseConfig {
    int samples = 0;      ///< K noisy successors per scored action; 0: the noise-free lookahead always
    int contenders = 0;   ///< only the M best actions by the noise-free Q are scored under noise (0: all)
    double margin = 0.0;  ///< cycles: the noise-free choice is left only for a noisy Q lower by more
    double risk = 0.0;    ///< Q adds risk x the standard deviation of the K successor values
    int depth = 1;        ///< 1: mean V(s'_k); 2: mean of the noise-free lookahead's min Q from s'_k
    std::uint64_t seed = 1;  ///< mixed with the state's hash into the K streams
};

/// A seed from the exact bits of the state (ball and player position, velocity, body): the
/// same state gives the same noise draws, so the noisy lookahead is a function of its input.
std::uint64_t stateSeed(const SimState& s);

/// Scratch space of noisyLookahead (reused, no allocation once warm).
struct NoisyLookaheadScratch {
    std::vector<LearntAction> actions;
    std::vector<LearntAction> inner;  ///< depth 2: the successors' actions
    std::vector<double> q_nf;
    std::vector<int> order;
    std::vector<physics::Rng> streams;
    std::vector<SimState> samples;       ///< the K noisy successors of one action
    std::vector<double> sample_values;   ///< their values
};

/// The lookahead under a noisy world: the noise-free Q of every action as in greedyLookahead,
/// then the `contenders` best of them scored by cost(a) + the mean (+ risk x sd) over K
/// successors stepped through `world` with K seeded noise streams (Rng(seedFor(seed ^
/// stateSeed(s), k)), the same K streams for every action: common random numbers). The
/// noise-free argmin is kept unless a contender's noisy Q is lower by more than `margin`.
/// Returns the chosen action's noisy Q; best_index gets it (index into scratch.actions). With a
/// noise-free `world` every successor is the noise-free one and the choice is greedyLookahead's.
double noisyLookahead(const physics::Model& noise_free, const physics::Model& world,
                      const SimState& s, const valuefn::ValueFunction& v,
                      const LearntActionConfig& cfg, const LearntNoiseConfig& noise,
                      NoisyLookaheadScratch& scratch, int* best_index = nullptr);

/// The noisy lookahead of the shipped `learnt` (the factory's default, `samples=0` for none);
/// chosen on a held-out situation set (docs/benchmarks.md "learnt under noise").
LearntNoiseConfig defaultLearntNoiseConfig();

/// The factory's maker of `learnt[:model=FILE,noisy_model=FILE|none,samples=K,contenders=M,
/// margin=C,risk=R,depth=D,seed=S]` (LearntNoiseConfig; noisy_model: the value under noise,
/// by default the shipped one with the shipped model, none with another model); throws
/// std::invalid_argument when a model does not load or an option is unknown (start-up only).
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
    bool isStateless() const override { return true; }  ///< buffers only

    /// Under a noisy world (InterceptContext::world, else the context's model) with
    /// noise.samples > 0 the action comes from noisyLookahead; otherwise (and always in a
    /// noise-free world) from greedyLookahead. Default: samples = 0.
    void setNoiseConfig(const LearntNoiseConfig& noise) { noise_ = noise; }
    const LearntNoiseConfig& noiseConfig() const { return noise_; }
    /// The value the lookahead uses when the world draws motion noise (null: the noise-free
    /// value there too). A noise-free world never uses it.
    void setNoisyValue(std::shared_ptr<const valuefn::ValueFunction> v) { v_noisy_ = std::move(v); }
    const valuefn::ValueFunction* noisyValue() const { return v_noisy_.get(); }

    const LearntActionConfig& config() const { return cfg_; }
    const valuefn::ValueFunction& value() const { return *v_; }

private:

    std::shared_ptr<const valuefn::ValueFunction> v_;
    std::shared_ptr<const valuefn::ValueFunction> v_noisy_;
    LearntActionConfig cfg_;
    LearntActionConfig run_cfg_;  ///< cfg_ with the context's action set (no per-call copy)
    std::vector<LearntAction> scratch_;
    physics::NoiseFreeCache nf_;  ///< the planning model of the caller's model
    LearntNoiseConfig noise_;
    NoisyLookaheadScratch noisy_scratch_;
};

}  // namespace rc2d::skills
