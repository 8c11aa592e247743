// SPDX-License-Identifier: MIT
#include "learning/episode_runner.h"

#include <chrono>

namespace rc2d::learn {

namespace ph = rc2d::physics;

EpisodeTrace runEpisode(skills::InterceptPolicy& policy, const Situation& situation,
                        const ph::Model& env_model, const ph::Model& plan_model, ph::Rng& rng,
                        const EpisodeOptions& options) {
    EpisodeTrace trace;
    trace.result.id = situation.id;
    skills::InterceptEnv env(env_model, rng, options.max_cycles);
    env.reset(situation);
    policy.reset();
    if (options.time_decisions) trace.decision_us.reserve(32);
    while (!env.done()) {
        const skills::SimState& s = env.state();
        // The same call the player's team brain makes (skills::decideIntercept).
        bool violation = false;
        skills::InterceptDecision d;
        if (options.time_decisions) {
            const auto t0 = std::chrono::steady_clock::now();
            d = skills::decideIntercept(policy, plan_model, s.self, s.ball, options.action_set,
                                        &violation, &env_model);
            const auto t1 = std::chrono::steady_clock::now();
            trace.decision_us.push_back(
                std::chrono::duration<double, std::micro>(t1 - t0).count());
        } else {
            d = skills::decideIntercept(policy, plan_model, s.self, s.ball, options.action_set,
                                        &violation, &env_model);
        }
        if (env.cycles() == 0) trace.first_prediction = d.predicted_cycles;
        if (violation) ++trace.action_violations;
        env.step(d.command);
    }
    trace.result.cycles = env.cycles();
    trace.result.success = env.success();
    return trace;
}

}  // namespace rc2d::learn
