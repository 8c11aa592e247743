// SPDX-License-Identifier: MIT
// Why the learnt intercept has aimed turns: with them the candidate set contains MB's own
// choice in every state, so the greedy one-step lookahead over MB's exact cost-to-go is a
// policy-improvement step and can never be slower than MB (policy improvement theorem,
// deterministic shortest path). With a grid of turns alone it can be, and is.
#include <gtest/gtest.h>

#include <cstdio>

#include "learning/evaluation.h"
#include "learning/situations.h"
#include "learning/train_episode.h"
#include "skills/intercept/learnt_policy.h"
#include "skills/intercept/mb_policy.h"

namespace rc2d::learn {
namespace {

namespace ph = rc2d::physics;

/// MB's cycles from s (noise-free), 100 when it does not get there.
int mbCycles(const ph::Model& m, skills::SimState s) {
    skills::MbPolicy mb(skills::TurnTolerance{});
    skills::InterceptContext ctx;
    ctx.model = &m;
    ph::Rng rng(0);
    for (int k = 0; k < skills::kInterceptHorizon; ++k) {
        if (s.kickable(m)) return k;
        ctx.self = s.self;
        ctx.ball = s.ball;
        s.advance(m, mb.decide(ctx).command, rng);
    }
    return skills::kInterceptHorizon;
}

/// Greedy over Q(a) = 1 + MB's cycles from the successor, first minimum wins.
int rolloutCycles(const ph::Model& m, skills::SimState s, const skills::LearntActionConfig& cfg) {
    std::vector<skills::LearntAction> actions;
    ph::Rng rng(0);
    for (int k = 0; k < skills::kInterceptHorizon; ++k) {
        if (s.kickable(m)) return k;
        skills::buildLearntActions(m, s, cfg, actions);
        int best = skills::kInterceptHorizon + 1;
        skills::SimState next = s;
        for (const auto& a : actions) {
            skills::SimState n = s;
            n.advance(m, a.command, rng);
            const int q = 1 + (n.kickable(m) ? 0 : mbCycles(m, n));
            if (q < best) {
                best = q;
                next = n;
            }
        }
        s = next;
    }
    return skills::kInterceptHorizon;
}

TEST(AimedTurns, GreedyOverMbsExactValueIsNeverSlowerThanMb) {
    const auto model = environmentModel(EvalSettings{});
    const auto sits = generateSituations(24, 4242, EvalSettings{}.server);
    skills::LearntActionConfig aimed;
    aimed.turn_step_deg = 10.0;
    aimed.aimed_turns = 30;
    skills::LearntActionConfig grid = aimed;
    grid.aimed_turns = 0;
    std::vector<int> mb(sits.size()), with(sits.size()), without(sits.size());
    parallelFor(sits.size(), 2, [&](std::size_t i) {
        const auto s0 = skills::simStateOf(sits[i], model);
        mb[i] = mbCycles(model, s0);
        with[i] = rolloutCycles(model, s0, aimed);
        without[i] = rolloutCycles(model, s0, grid);
    });
    int sum_mb = 0, sum_with = 0, sum_without = 0;
    for (std::size_t i = 0; i < sits.size(); ++i) {
        EXPECT_LE(with[i], mb[i]) << "situation " << i;
        sum_mb += mb[i];
        sum_with += with[i];
        sum_without += without[i];
    }
    std::printf("cycles over %zu situations: mb %d, greedy over MB's value with aimed turns %d, "
                "10-degree grid only %d\n", sits.size(), sum_mb, sum_with, sum_without);
    // The grid alone loses cycles against MB on this set (turns it cannot aim exactly).
    EXPECT_GT(sum_without, sum_mb);
    EXPECT_LE(sum_with, sum_mb);
}

}  // namespace
}  // namespace rc2d::learn
