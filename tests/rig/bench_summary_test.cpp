// SPDX-License-Identifier: MIT
#include "rig/bench_summary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rig/result_json.h"

namespace rc2d::rig {
namespace {

TrialResult ok(int cycles) {
    TrialResult r;
    r.status = TrialStatus::Ok;
    r.cycles = cycles;
    return r;
}
TrialResult failed(TrialStatus s, int retries = 0) {
    TrialResult r;
    r.status = s;
    r.setup_retries = retries;
    return r;
}

TEST(BenchSummary, HandComputedFigures) {
    // ok cycles 10, 20, 30, 40; a timeout; a playmode; a set-up failure with 4 retries.
    const std::vector<TrialResult> rs = {ok(20), ok(10), failed(TrialStatus::Timeout), ok(40),
                                         failed(TrialStatus::Playmode), ok(30),
                                         failed(TrialStatus::SetupFailed, 4)};
    const auto s = summarizeTrials(rs, 100);
    EXPECT_EQ(s.n, 7);
    EXPECT_EQ(s.n_ok, 4);
    EXPECT_EQ(s.n_failed, 3);
    EXPECT_DOUBLE_EQ(*s.mean, 25.0);
    EXPECT_DOUBLE_EQ(*s.stddev, std::sqrt(125.0));  // population: (225+25+25+225)/4
    EXPECT_DOUBLE_EQ(*s.sem, std::sqrt(125.0) / 2.0);
    EXPECT_EQ(*s.median, 30);  // element 4/2 of 10 20 30 40
    EXPECT_EQ(*s.min, 10);
    EXPECT_EQ(*s.max, 40);
    EXPECT_DOUBLE_EQ(*s.mean_failures_as_limit, (100.0 + 300.0) / 7.0);
    EXPECT_EQ(s.n_playmode, 1);
    EXPECT_DOUBLE_EQ(*s.mean_playmode_excluded, (100.0 + 200.0) / 6.0);
    EXPECT_EQ(s.setup_retries_total, 4);
    ASSERT_EQ(s.status_counts.size(), 4u);
    EXPECT_EQ(s.status_counts[0], (std::pair<std::string, int>{"ok", 4}));
    EXPECT_EQ(s.status_counts[1], (std::pair<std::string, int>{"timeout", 1}));
    EXPECT_EQ(s.status_counts[3], (std::pair<std::string, int>{"setup_failed", 1}));
}

TEST(BenchSummary, NoOkTrialLeavesTheCycleFiguresUndefined) {
    const auto s = summarizeTrials({failed(TrialStatus::Timeout)}, 100);
    EXPECT_FALSE(s.mean.has_value());
    EXPECT_FALSE(s.median.has_value());
    EXPECT_DOUBLE_EQ(*s.mean_failures_as_limit, 100.0);
    const auto j = summaryToJson(s);
    EXPECT_TRUE(j["mean_cycles"].is_null());
    EXPECT_TRUE(j["sem_cycles"].is_null());
    EXPECT_EQ(j["n_failed"], 1);
    EXPECT_EQ(j["status_counts"]["timeout"], 1);
}

TEST(BenchSummary, OneOkTrialHasNoStandardError) {
    const auto s = summarizeTrials({ok(5)}, 100);
    EXPECT_DOUBLE_EQ(*s.mean, 5.0);
    EXPECT_DOUBLE_EQ(*s.stddev, 0.0);
    EXPECT_FALSE(s.sem.has_value());
    EXPECT_EQ(*s.median, 5);
}

TEST(BenchSummary, StartStatsOverNoisyStarts) {
    TrialResult a = ok(3), b = ok(4);
    a.start_error = StartDeviation{0.01, 0.02, 0.0, 0.0, 0.0};
    a.start_bound = StartDeviation{0.1, 0.1, 0.1, 0.1, 1.01};
    a.start_consistency = StartConsistency{1e-5, 0.0};
    b.start_error = StartDeviation{0.05, 0.0, 0.0, 0.0, 1.0};
    b.start_bound = StartDeviation{0.1, 0.1, 0.1, 0.1, 1.01};
    b.start_consistency = StartConsistency{2e-5, 3e-6};
    b.setup_retries = 1;
    const auto st = startStats({a, b, failed(TrialStatus::SetupFailed)});
    EXPECT_EQ(st.n, 2);
    EXPECT_EQ(st.n_setup_failed, 1);
    EXPECT_EQ(st.n_with_retries, 1);
    EXPECT_DOUBLE_EQ(st.ball_pos.mean, 0.03);
    EXPECT_DOUBLE_EQ(st.ball_pos.max, 0.05);
    EXPECT_DOUBLE_EQ(st.ball_pos.max_frac_of_bound, 0.5);
    EXPECT_DOUBLE_EQ(st.consistency_max_ball, 2e-5);
    EXPECT_DOUBLE_EQ(st.consistency_max_player, 3e-6);
}

TEST(ResultJson, RoundsLikeTheDecimalText) {
    EXPECT_DOUBLE_EQ(roundDecimals(1.0849996, 5), 1.085);
    EXPECT_DOUBLE_EQ(roundDecimals(2.675, 2), 2.67);  // 2.675 is 2.67499999... in binary
    EXPECT_DOUBLE_EQ(roundDecimals(0.125, 2), 0.12);  // an exact tie rounds to even
    EXPECT_DOUBLE_EQ(roundDecimals(-0.000001, 5), 0.0);
    EXPECT_FALSE(std::signbit(roundDecimals(-0.000001, 5)));
}

TEST(ResultJson, FloatsAreWrittenAsPythonWritesThem) {
    EXPECT_EQ(pythonFloatText(0.195479), "0.195479");  // nlohmann's dump: 0.19547900000000001
    EXPECT_EQ(pythonFloatText(0.441885), "0.441885");
    EXPECT_EQ(pythonFloatText(1.085), "1.085");
    EXPECT_EQ(pythonFloatText(0.0), "0.0");
    EXPECT_EQ(pythonFloatText(100.0), "100.0");
    EXPECT_EQ(pythonFloatText(-2.5), "-2.5");
    EXPECT_EQ(pythonFloatText(0.0001), "0.0001");
    EXPECT_EQ(pythonFloatText(6e-05), "6e-05");
    EXPECT_EQ(pythonFloatText(1.5e-07), "1.5e-07");
    EXPECT_EQ(pythonFloatText(1e16), "1e+16");
    EXPECT_EQ(pythonFloatText(1e15), "1000000000000000.0");
    EXPECT_EQ(pythonFloatText(123456.789), "123456.789");
    EXPECT_EQ(pythonFloatText(-9.491178), "-9.491178");
}

TEST(ResultJson, AnOkLineHasTheSharedRigsKeysInOrder) {
    TrialResult r = ok(12);
    r.id = 3;
    r.t_start = 40;
    r.t_end = 52;
    r.final_dist = 1.0712345;
    r.min_dist = 1.0712345;
    r.start_error = StartDeviation{6e-05, 1.2e-06, 0.0, 0.0, 0.29};
    r.kickable_area = 1.085;
    EXPECT_EQ(trialToJsonLine(r),
              R"({"id":3,"status":"ok","cycles":12,"t_start":40,"t_end":52,"final_dist":1.07123,)"
              R"("min_dist":1.07123,"setup_retries":0,"start_error":{"ball_pos":6e-05,)"
              R"("ball_vel":1e-06,"player_pos":0.0,"player_vel":0.0,"body":0.29},)"
              R"("kickable_area":1.085,"player_type":0})");
}

TEST(ResultJson, FailureLinesCarryWhatTheSharedRigWrites) {
    TrialResult t = failed(TrialStatus::Timeout);
    t.t_start = 1;
    t.t_end = 101;
    t.final_dist = 7.5;
    t.min_dist = 2.25;
    t.start_error = StartDeviation{};
    t.kicked_at = 4;
    t.kickable_area = 1.085;
    EXPECT_EQ(trialToJsonLine(t),
              R"({"id":0,"status":"timeout","cycles":null,"t_start":1,"t_end":101,)"
              R"("final_dist":7.5,"min_dist":2.25,"setup_retries":0,"start_error":{"ball_pos":0.0,)"
              R"("ball_vel":0.0,"player_pos":0.0,"player_vel":0.0,"body":0.0},"kicked_at":4,)"
              R"("kickable_area":1.085,"player_type":0})");
    TrialResult p = failed(TrialStatus::Playmode);
    p.playmode = "kick_in_r";
    const auto pj = trialToJson(p);
    EXPECT_EQ(pj["playmode"], "kick_in_r");
    EXPECT_EQ(std::next(pj.begin(), 3).key(), "playmode");  // after cycles, as in the rig
    TrialResult f = failed(TrialStatus::SetupFailed, 4);
    f.t_start = 9;
    f.retry_errors.push_back({9, 8, StartDeviation{0.5, 0, 0, 0, 0}, StartConsistency{0.25, 0}});
    f.kickable_area = 1.085;
    EXPECT_EQ(trialToJsonLine(f),
              R"({"id":0,"status":"setup_failed","setup_retries":4,"retry_errors":[{"t":9,)"
              R"("t_launch":8,"ball_pos":0.5,"ball_vel":0.0,"player_pos":0.0,"player_vel":0.0,)"
              R"("body":0.0,"cons_ball":0.25,"cons_player":0.0}],"t_start":9,)"
              R"("kickable_area":1.085,"player_type":0})");
    EXPECT_EQ(trialToJsonLine(failed(TrialStatus::PlayerLost)),
              R"({"id":0,"status":"player_lost","kickable_area":0.0,"player_type":0})");
}

}  // namespace
}  // namespace rc2d::rig
