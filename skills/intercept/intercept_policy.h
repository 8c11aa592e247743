// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>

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
};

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
};

}  // namespace rc2d::skills
