// SPDX-License-Identifier: MIT
#include "learning/train_episode.h"

#include <algorithm>
#include <limits>
#include <thread>
#include <variant>

#include "learning/situations.h"
#include "skills/intercept/mb_policy.h"

namespace rc2d::learn {

namespace ph = rc2d::physics;

skills::SimState simStateOfSituation(const Situation& s) {
    // The evaluation harness's conversion, so training and evaluation start identically.
    static const physics::Model kModel =
        physics::Model::withDefaultType(params::ServerParams::v19Defaults());
    return skills::SimState{ballStateOf(s), playerStateOf(s, kModel)};
}

std::vector<double> TrainingEpisode::returns() const {
    std::vector<double> g(visited.size(), std::numeric_limits<double>::infinity());
    if (truncated) return g;  // the outcome is unknown: no Monte Carlo target
    // A failed episode is charged like the benchmark charges it: every remaining cycle up to
    // the limit, which is what the visited states already paid (the last state pays nothing
    // extra), so the tail sum is the right target either way.
    double acc = 0.0;
    for (std::size_t k = visited.size(); k-- > 0;) {
        acc += visited[k].cost;
        g[k] = acc;
    }
    return g;
}

TrainingEpisode runTrainingEpisode(const ph::Model& model, const ph::Model& noise_free,
                                   const skills::SimState& start, const valuefn::ValueFunction& v,
                                   const skills::LearntActionConfig& cfg, double epsilon,
                                   ph::Rng& rng, int max_cycles) {
    TrainingEpisode ep;
    std::vector<skills::LearntAction> actions;
    skills::SimState s = start;
    for (int k = 0; k <= kMaxEpisodeCycles; ++k) {
        if (s.kickable(model)) {
            ep.cycles = k;
            ep.success = true;
            return ep;
        }
        if (k == kMaxEpisodeCycles) break;
        if (k >= max_cycles) {
            ep.cycles = kMaxEpisodeCycles;
            ep.truncated = true;
            return ep;
        }
        int best = 0;
        skills::greedyLookahead(noise_free, s, v, cfg, actions, &best);
        if (epsilon > 0.0 && rng.bernoulli(epsilon)) {
            std::uniform_int_distribution<int> pick(0, static_cast<int>(actions.size()) - 1);
            best = pick(rng.engine());
        }
        const auto& a = actions[static_cast<std::size_t>(best)];
        ep.visited.push_back({s, a.cost});
        s.advance(model, a.command, rng);
    }
    ep.cycles = kMaxEpisodeCycles;
    ep.success = false;
    return ep;
}

TrainingEpisode runTeacherEpisode(const ph::Model& model, const ph::Model& noise_free,
                                  const skills::SimState& start, const skills::LearntActionConfig& cfg,
                                  double epsilon, ph::Rng& rng, int max_cycles) {
    TrainingEpisode ep;
    std::vector<skills::LearntAction> actions;
    skills::MbPolicy mb(skills::TurnTolerance{});
    skills::InterceptContext ctx;
    ctx.model = &noise_free;
    skills::SimState s = start;
    for (int k = 0; k <= kMaxEpisodeCycles; ++k) {
        if (s.kickable(model)) {
            ep.cycles = k;
            ep.success = true;
            return ep;
        }
        if (k == kMaxEpisodeCycles) break;
        if (k >= max_cycles) {
            ep.cycles = kMaxEpisodeCycles;
            ep.truncated = true;
            return ep;
        }
        ph::BodyCommand cmd;
        if (epsilon > 0.0 && rng.bernoulli(epsilon)) {
            skills::buildLearntActions(noise_free, s, cfg, actions);
            std::uniform_int_distribution<int> pick(0, static_cast<int>(actions.size()) - 1);
            cmd = actions[static_cast<std::size_t>(pick(rng.engine()))].command;
        } else {
            ctx.self = s.self;
            ctx.ball = s.ball;
            cmd = mb.decide(ctx).command;
        }
        const bool turn = std::holds_alternative<ph::Turn>(cmd);
        ep.visited.push_back({s, turn ? cfg.turn_cost_factor : 1.0});
        s.advance(model, cmd, rng);
    }
    ep.cycles = kMaxEpisodeCycles;
    ep.success = false;
    return ep;
}

int greedyEpisodeCycles(const ph::Model& model, const ph::Model& noise_free,
                        const skills::SimState& start, const valuefn::ValueFunction& v,
                        const skills::LearntActionConfig& cfg, ph::Rng& rng) {
    std::vector<skills::LearntAction> actions;
    skills::SimState s = start;
    for (int k = 0; k < kMaxEpisodeCycles; ++k) {
        if (s.kickable(model)) return k;
        int best = 0;
        skills::greedyLookahead(noise_free, s, v, cfg, actions, &best);
        s.advance(model, actions[static_cast<std::size_t>(best)].command, rng);
    }
    return kMaxEpisodeCycles;  // not kickable within the limit (or only at it): counted as 100
}

void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& fn) {
    const std::size_t t = static_cast<std::size_t>(std::max(1, threads));
    if (t == 1 || n < 2) {
        for (std::size_t i = 0; i < n; ++i) fn(i);
        return;
    }
    // Interleaved assignment balances short and long episodes; each slot is still written by
    // exactly one thread, so the outcome is independent of scheduling.
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < t; ++w)
        pool.emplace_back([&, w] {
            for (std::size_t i = w; i < n; i += t) fn(i);
        });
    for (auto& th : pool) th.join();
}

}  // namespace rc2d::learn
