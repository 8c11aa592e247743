// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "learning/evaluation.h"
#include "learning/situations.h"

namespace rc2d::learn {
namespace {

TEST(Evaluation, SummaryStatisticsByHand) {
    PolicyRun run, mb;
    run.policy = "x";
    run.ids = mb.ids = {0, 1, 2, 3};
    run.cycles = {{4, 6, 10, 100}};
    run.success = {{true, true, true, false}};
    mb.cycles = {{5, 6, 8, 100}};
    mb.success = {{true, true, true, false}};
    run.decision_us = {1, 2, 3, 4, 100};
    const EvalSummary s = summarize(run, &mb, EvalSettings{});
    EXPECT_EQ(s.n, 4);
    EXPECT_DOUBLE_EQ(s.mean, 30.0);
    // sample sd of {4,6,10,100}: sqrt(((26^2)+(24^2)+(20^2)+(70^2))/3) = sqrt(2184)
    EXPECT_NEAR(s.stderr_, std::sqrt(2184.0) / 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.median, 8.0);
    EXPECT_EQ(s.failures, 1);
    // diffs {-1, 0, 2, 0}: mean 0.25, sd sqrt((1.5625+0.0625+3.0625+0.0625)/3)
    EXPECT_DOUBLE_EQ(s.vs_mb_mean_diff, 0.25);
    EXPECT_NEAR(s.vs_mb_stderr, std::sqrt(4.75 / 3.0) / 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.vs_mb_faster, 0.25);
    EXPECT_DOUBLE_EQ(s.vs_mb_equal, 0.5);
    EXPECT_DOUBLE_EQ(s.vs_mb_slower, 0.25);
    EXPECT_DOUBLE_EQ(s.decision_us_median, 3.0);
    EXPECT_DOUBLE_EQ(s.decision_us_p99, 100.0);
    const auto j = summaryToJson(s);
    for (const char* k : {"policy", "n", "mean", "stderr", "median", "failures", "vs_mb_mean_diff",
                          "decision_us_median", "decision_us_p99"})
        EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Evaluation, SeedsAreAveragedPerSituation) {
    PolicyRun run;
    run.ids = {7, 8};
    run.cycles = {{10, 20}, {12, 20}, {14, 23}};
    run.success = {{true, true}, {true, true}, {true, true}};
    const auto c = perSituationCycles(run);
    EXPECT_DOUBLE_EQ(c[0], 12.0);
    EXPECT_DOUBLE_EQ(c[1], 21.0);
    const auto s = summarize(run, nullptr, EvalSettings{});
    ASSERT_EQ(s.seed_means.size(), 3u);
    EXPECT_DOUBLE_EQ(s.seed_means[2], 18.5);
    EXPECT_FALSE(s.has_vs_mb);
}

TEST(Evaluation, EpisodeCountsCyclesLikeTheBenchmark) {
    // The straight roll of tests/skills (hand-computed: 6 cycles for mb) through the runner.
    Situation s;
    s.ball_x = 10;
    s.ball_vx = -1;
    EvalSettings settings;
    const auto env = environmentModel(settings);
    auto p = skills::makeInterceptPolicy("mb");
    physics::Rng rng(1);
    const EpisodeTrace t = runEpisode(*p, s, env, env, rng, {});
    EXPECT_EQ(t.result.cycles, 6);
    EXPECT_TRUE(t.result.success);
    EXPECT_EQ(t.first_prediction, std::optional<int>(6));
    EXPECT_EQ(t.action_violations, 0);
}

TEST(Evaluation, ActionSetIsEnforced) {
    using skills::ActionSet;
    EXPECT_TRUE(allowedInActionSet(physics::Dash{100, 0}, ActionSet::Classic));
    EXPECT_FALSE(allowedInActionSet(physics::Dash{100, 45}, ActionSet::Classic));
    EXPECT_TRUE(allowedInActionSet(physics::Dash{100, 45}, ActionSet::Modern));
    EXPECT_FALSE(allowedInActionSet(physics::Kick{100, 0}, ActionSet::Modern));
    struct Sideways final : skills::InterceptPolicy {
        std::string name() const override { return "sideways"; }
        skills::InterceptDecision decide(const skills::InterceptContext&) override {
            return {physics::Dash{100, 90}, std::nullopt};
        }
    } sideways;
    Situation s;
    s.ball_x = 3;
    const auto env = environmentModel(EvalSettings{});
    physics::Rng rng(1);
    const EpisodeTrace t = runEpisode(sideways, s, env, env, rng, {});
    EXPECT_FALSE(t.result.success);  // replaced by no command, the player never moves
    EXPECT_EQ(t.result.cycles, skills::kInterceptHorizon);
    EXPECT_EQ(t.action_violations, skills::kInterceptHorizon);
}

}  // namespace
}  // namespace rc2d::learn
