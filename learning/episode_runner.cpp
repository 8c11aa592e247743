// SPDX-License-Identifier: MIT
#include "learning/episode_runner.h"

#include <array>
#include <chrono>
#include <span>

#include "learning/situations.h"
#include "sim/physics/formulas.h"
#include "sim/physics/step.h"

namespace rc2d::learn {

namespace ph = rc2d::physics;

EpisodeTrace runEpisode(skills::InterceptPolicy& policy, const Situation& situation,
                        const ph::Model& env_model, const ph::Model& plan_model, ph::Rng& rng,
                        const EpisodeOptions& options) {
    EpisodeTrace trace;
    trace.result.id = situation.id;
    ph::BallState ball = ballStateOf(situation);
    std::array<ph::PlayerState, 1> players{playerStateOf(situation, env_model)};
    std::array<ph::PlayerCommands, 1> commands;
    policy.reset();
    if (options.time_decisions) trace.decision_us.reserve(32);
    for (int k = 0;; ++k) {
        if (ph::ballKickable(env_model, ball, players[0])) {
            trace.result.cycles = k;
            trace.result.success = true;
            return trace;
        }
        if (k >= options.max_cycles) {
            trace.result.cycles = options.max_cycles;
            trace.result.success = false;
            return trace;
        }
        // The same call the player's team brain makes (skills::decideIntercept).
        bool violation = false;
        skills::InterceptDecision d;
        if (options.time_decisions) {
            const auto t0 = std::chrono::steady_clock::now();
            d = skills::decideIntercept(policy, plan_model, players[0], ball, options.action_set,
                                        &violation, &env_model);
            const auto t1 = std::chrono::steady_clock::now();
            trace.decision_us.push_back(
                std::chrono::duration<double, std::micro>(t1 - t0).count());
        } else {
            d = skills::decideIntercept(policy, plan_model, players[0], ball, options.action_set,
                                        &violation, &env_model);
        }
        if (k == 0 && d.predicted_cycles) trace.first_prediction = *d.predicted_cycles;
        if (violation) ++trace.action_violations;
        commands[0].body = d.command;
        ph::step(env_model, ball, std::span<ph::PlayerState>(players),
                 std::span<const ph::PlayerCommands>(commands), rng);
    }
}

}  // namespace rc2d::learn
