// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "learning/episode.h"
#include "skills/intercept/intercept_policy.h"
#include "sim/physics/model.h"
#include "sim/physics/rng.h"

namespace rc2d::learn {

/// How one intercept episode is run (docs/intercept-benchmark.md "An episode").
struct EpisodeOptions {
    skills::ActionSet action_set = skills::ActionSet::Classic;
    int max_cycles = skills::kInterceptHorizon;
    bool time_decisions = false;  ///< measure each decide() call (steady_clock, microseconds)
};

/// One episode with what the evaluation wants beyond the result.
struct EpisodeTrace {
    EpisodeResult result;
    std::vector<double> decision_us;  ///< per decide() call, when timed
    int action_violations = 0;  ///< commands outside the action set (replaced by no command)
    std::optional<int> first_prediction;  ///< the policy's predicted cycles at cycle 0, if any
};

/// Runs one episode in a skills::InterceptEnv of `env_model` and `rng` with max_cycles as its
/// limit: at each cycle k the policy sees the state (with `plan_model`, the model it may plan
/// with, normally env_model.noiseFree(), and env_model as InterceptContext::world) and returns a
/// body command, which the environment steps. Ends at the first k at whose start the ball is
/// kickable (cycles = k) or fails at the limit (cycles = max_cycles). Calls policy.reset()
/// first. A command outside the action set (a dash with a direction or a bipedal dash under
/// Classic; kicks, tackles, catches, moves always) is replaced by no command.
EpisodeTrace runEpisode(skills::InterceptPolicy& policy, const Situation& situation,
                        const physics::Model& env_model, const physics::Model& plan_model,
                        physics::Rng& rng, const EpisodeOptions& options = {});

// Whether a command is legal under an action set: skills::allowedInActionSet
// (skills/intercept/intercept_policy.h), shared with the player.

}  // namespace rc2d::learn
