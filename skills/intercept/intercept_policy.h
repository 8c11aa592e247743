// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "sim/physics/command.h"
#include "sim/physics/model.h"
#include "sim/physics/state.h"

namespace rc2d::skills {

/// Which body commands an intercept may use (docs/intercept-benchmark.md "action set").
enum class ActionSet {
    Classic,  ///< turn and forward dash only (the 2006 server the paper used)
    Modern,   ///< also dashes with a direction (omni-directional), as rcssserver 19 allows
};

/// What a policy sees each cycle: the model it may plan with, itself and the ball, in the
/// server's world frame, post-step and post-decay (what fullstate or a good world model gives).
struct InterceptContext {
    const physics::Model* model = nullptr;  ///< never null when passed to a policy
    physics::PlayerState self;
    physics::BallState ball;
    ActionSet action_set = ActionSet::Classic;
    /// The model of the world the player acts in, with its noise (the server's player_rand,
    /// ball_rand, ...), when the caller knows it and `model` is not that model (rc2d eval hands
    /// the planners the noise-free model); null: `model` is the world's model (the player).
    const physics::Model* world = nullptr;
};

/// The world's model of a context: ctx.world when given, else ctx.model.
inline const physics::Model& worldModelOf(const InterceptContext& ctx) {
    return ctx.world ? *ctx.world : *ctx.model;
}

/// True when the model draws motion noise (player_rand or ball_rand above zero).
inline bool hasMotionNoise(const physics::Model& m) {
    return m.server.player_rand > 0.0 || m.server.ball_rand > 0.0;
}

/// A policy's answer for this cycle.
struct InterceptDecision {
    physics::BodyCommand command = physics::NoCommand{};
    /// The policy's own estimate of cycles until the ball is kickable, where it has one.
    std::optional<int> predicted_cycles;
};

/// The one intercept interface: the agent, the trainer and the evaluation all call this.
/// Implementations are chosen by name (makeInterceptPolicy). decide() must not allocate per
/// call in the hot path where avoidable and must be deterministic for a given input.
class InterceptPolicy {
public:
    virtual ~InterceptPolicy() = default;
    /// The registered name ("mb", "cmu", "newton", "omni", "oracle", "learnt", "auto").
    virtual std::string name() const = 0;
    /// Called at the start of every episode (policies with per-episode state reset it).
    virtual void reset() {}
    /// This cycle's body command.
    virtual InterceptDecision decide(const InterceptContext& ctx) = 0;
    /// True when decide() is a function of its context alone (no state carried from one call
    /// to the next, reset() irrelevant): a caller may then reuse a decision for the same
    /// context, e.g. the suffix of an earlier rollout (auto's rollout memo).
    virtual bool isStateless() const { return false; }
};

/// Whether `cmd` is a legal intercept command under the action set: no command, a turn or a
/// forward dash; under Modern also a dash with a direction and a bipedal dash. Kicks, tackles,
/// catches and moves never are.
inline bool allowedInActionSet(const physics::BodyCommand& cmd, ActionSet set) {
    if (std::holds_alternative<physics::NoCommand>(cmd) || std::holds_alternative<physics::Turn>(cmd))
        return true;
    if (const auto* d = std::get_if<physics::Dash>(&cmd))
        return set == ActionSet::Modern || d->dir_deg == 0.0;
    if (std::holds_alternative<physics::BipedalDash>(cmd)) return set == ActionSet::Modern;
    return false;
}

/// One cycle of an intercept, the single call through which the evaluation harness
/// (learn::runEpisode, i.e. `rc2d eval`) and the player (the team brain's chase) ask a policy:
/// its decision for the post-step state (self, ball), planned with `model`. A command outside
/// the action set becomes NoCommand and sets *violation. With an exact belief the player
/// therefore sends what the evaluation simulates from the same state. `world` (optional) is the
/// model of the simulated world when it differs from `model` (InterceptContext::world).
inline InterceptDecision decideIntercept(InterceptPolicy& policy, const physics::Model& model,
                                         const physics::PlayerState& self,
                                         const physics::BallState& ball, ActionSet set,
                                         bool* violation = nullptr,
                                         const physics::Model* world = nullptr) {
    const InterceptContext ctx{&model, self, ball, set, world};
    InterceptDecision d = policy.decide(ctx);
    const bool bad = !allowedInActionSet(d.command, set);
    if (violation) *violation = bad;
    if (bad) d.command = physics::NoCommand{};
    return d;
}

}  // namespace rc2d::skills
