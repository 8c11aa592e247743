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

bool allowedInActionSet(const ph::BodyCommand& cmd, skills::ActionSet set) {
    if (std::holds_alternative<ph::NoCommand>(cmd) || std::holds_alternative<ph::Turn>(cmd))
        return true;
    if (const auto* d = std::get_if<ph::Dash>(&cmd))
        return set == skills::ActionSet::Modern || d->dir_deg == 0.0;
    if (std::holds_alternative<ph::BipedalDash>(cmd)) return set == skills::ActionSet::Modern;
    return false;  // kick, tackle, catch, move: not part of an intercept
}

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
        skills::InterceptContext ctx{&plan_model, players[0], ball, options.action_set};
        skills::InterceptDecision d;
        if (options.time_decisions) {
            const auto t0 = std::chrono::steady_clock::now();
            d = policy.decide(ctx);
            const auto t1 = std::chrono::steady_clock::now();
            trace.decision_us.push_back(
                std::chrono::duration<double, std::micro>(t1 - t0).count());
        } else {
            d = policy.decide(ctx);
        }
        if (k == 0 && d.predicted_cycles) trace.first_prediction = *d.predicted_cycles;
        if (!allowedInActionSet(d.command, options.action_set)) {
            ++trace.action_violations;
            d.command = ph::NoCommand{};
        }
        commands[0].body = d.command;
        ph::step(env_model, ball, std::span<ph::PlayerState>(players),
                 std::span<const ph::PlayerCommands>(commands), rng);
    }
}

}  // namespace rc2d::learn
