// SPDX-License-Identifier: MIT
// The whole session in-process against the scripted fake server (no processes started):
// trials, retries, timeouts, referee ends, the noisy start check, and set-up errors.
#include "rig/bench_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/sinks/null_sink.h>

#include "fake_coach_server.h"

namespace rc2d::rig {
namespace {

using testing::FakeBody;
using testing::FakeCoachServer;

BenchSituation sit(std::int64_t id, double bx, double by, double bvx, double bvy, double pvx = 0,
                   double pvy = 0) {
    BenchSituation b;
    b.situation.id = id;
    b.situation.ball_x = bx;
    b.situation.ball_y = by;
    b.situation.ball_vx = bvx;
    b.situation.ball_vy = bvy;
    b.situation.player_vx = pvx;
    b.situation.player_vy = pvy;
    return b;
}

/// The fake's world: nobody acts, ball and player drift. Cycles until kickable (1.085 m).
int driftCycles(const learn::Situation& s, int horizon) {
    double bx = s.ball_x, by = s.ball_y, bvx = s.ball_vx, bvy = s.ball_vy;
    double px = s.player_x, py = s.player_y, pvx = s.player_vx, pvy = s.player_vy;
    for (int n = 0; n < horizon; ++n) {
        if (std::hypot(bx - px, by - py) <= 1.085) return n;
        bx += bvx, by += bvy, bvx *= 0.94, bvy *= 0.94;
        px += pvx, py += pvy, pvx *= 0.4, pvy *= 0.4;
    }
    return -1;
}

struct BenchRun {
    BenchOutcome outcome;
    std::vector<nlohmann::json> lines;
    int progress_calls = 0;
};

BenchRun runAgainst(FakeCoachServer& fake, const std::vector<BenchSituation>& sits,
               BenchOptions o = {}) {
    o.start_server = false;
    o.host = "127.0.0.1";
    o.port = fake.playerPort();
    o.trainer_port = fake.coachPort();
    o.team = "FAKE";
    o.unum = 2;
    o.horizon = 30;
    o.warmup_s = 0.1;
    if (o.player_connect_timeout_s == 30.0) o.player_connect_timeout_s = 5.0;
    o.workdir = (std::filesystem::temp_directory_path() /
                 ("rc2d_bench_net_" + std::to_string(::getpid())))
                    .string();
    std::ostringstream out;
    BenchRun run;
    BenchSinks sinks;
    sinks.results = &out;
    sinks.log = std::make_shared<spdlog::logger>("t", std::make_shared<spdlog::sinks::null_sink_mt>());
    sinks.progress = [&](const BenchProgress& p) {
        ++run.progress_calls;
        EXPECT_EQ(p.total, static_cast<int>(sits.size()));
        EXPECT_EQ(p.summary->n, p.done);
    };
    run.outcome = runServerBench(o, sits, sinks);
    std::istringstream in(out.str());
    for (std::string l; std::getline(in, l);) run.lines.push_back(nlohmann::json::parse(l));
    std::filesystem::remove_all(o.workdir);
    return run;
}

TEST(BenchSession, ScriptedTrialsGiveTheExpectedLinesAndSummary) {
    FakeCoachServer fake({{"FAKE", 2, -10.0, 6.0, 0.0, 0.0, 0.0}});
    // The first launch of situation 3 lands 0.5 m off: one retry.
    fake.setLaunchHook([](int launch, double& bx, double&, double&, double&) {
        if (launch == 3) bx += 0.5;
    });
    const std::vector<BenchSituation> sits = {
        sit(0, 3.0, 0.0, -0.3, 0.0),    // rolls in: 8 cycles (0.94^8 = 0.61 -> x = 1.048)
        sit(1, 1.0, 0.0, 0.0, 0.0),     // kickable at once: 0
        sit(2, 5.0, 0.0, 1.0, 0.0),     // rolls away: timeout at the horizon (30)
        sit(3, 3.0, 0.0, -0.3, 0.0),    // as 0, after one retry
        sit(4, 48.0, 0.0, 2.0, 0.0),    // over the goal line at n = 3: goal_kick_l
        sit(5, 1.4, 0.2, 0.0, 0.0, 0.2, 0.1),  // the player drifts in: 4 cycles
    };
    ASSERT_EQ(driftCycles(sits[0].situation, 30), 8);
    ASSERT_EQ(driftCycles(sits[5].situation, 30), 4);
    const BenchRun run = runAgainst(fake, sits);
    ASSERT_EQ(run.outcome.exit_code, 0) << run.outcome.error;
    ASSERT_EQ(run.lines.size(), 6u);
    EXPECT_EQ(run.progress_calls, 6);
    const auto& l = run.lines;
    for (std::size_t i = 0; i < l.size(); ++i) {
        EXPECT_EQ(l[i]["id"], static_cast<int>(i));
        EXPECT_DOUBLE_EQ(l[i]["kickable_area"].get<double>(), 1.085);
        EXPECT_EQ(l[i]["player_type"], 0);
    }
    EXPECT_EQ(l[0]["status"], "ok");
    EXPECT_EQ(l[0]["cycles"], 8);
    EXPECT_EQ(l[0]["t_end"].get<int>() - l[0]["t_start"].get<int>(), 8);
    EXPECT_NEAR(l[0]["final_dist"].get<double>(), 3.0 - 5.0 * (1.0 - std::pow(0.94, 8)), 1e-4);
    EXPECT_EQ(l[0]["setup_retries"], 0);
    EXPECT_LE(l[0]["start_error"]["ball_pos"].get<double>(), 1e-5);
    EXPECT_EQ(l[1]["cycles"], 0);
    EXPECT_EQ(l[2]["status"], "timeout");
    EXPECT_TRUE(l[2]["cycles"].is_null());
    EXPECT_EQ(l[2]["t_end"].get<int>() - l[2]["t_start"].get<int>(), 30);
    EXPECT_NEAR(l[2]["min_dist"].get<double>(), 5.0, 1e-4);
    EXPECT_EQ(l[3]["status"], "ok");
    EXPECT_EQ(l[3]["cycles"], 8);
    EXPECT_EQ(l[3]["setup_retries"], 1);
    ASSERT_EQ(l[3]["retry_errors"].size(), 1u);
    EXPECT_NEAR(l[3]["retry_errors"][0]["ball_pos"].get<double>(), 0.5, 1e-4);
    EXPECT_EQ(l[3]["retry_errors"][0]["t"].get<int>(), l[3]["retry_errors"][0]["t_launch"].get<int>() + 1);
    EXPECT_EQ(l[4]["status"], "playmode");
    EXPECT_EQ(l[4]["playmode"], "goal_kick_l");
    EXPECT_EQ(l[4]["t_end"].get<int>() - l[4]["t_start"].get<int>(), 3);
    EXPECT_EQ(l[5]["cycles"], 4);
    // Consecutive trials: each starts after the previous one ended (fresh PARK in that think).
    for (std::size_t i = 1; i < l.size(); ++i)
        EXPECT_GT(l[i]["t_start"].get<int>(), l[i - 1]["t_end"].get<int>());

    const auto& s = run.outcome.summary;
    EXPECT_EQ(s["n"], 6);
    EXPECT_EQ(s["n_ok"], 4);
    EXPECT_EQ(s["n_failed"], 2);
    EXPECT_DOUBLE_EQ(s["mean_cycles"].get<double>(), 5.0);  // (8 + 0 + 8 + 4) / 4
    EXPECT_EQ(s["median_cycles"], 8);
    EXPECT_DOUBLE_EQ(s["mean_cycles_failures_as_limit"].get<double>(), (20.0 + 60.0) / 6.0);
    EXPECT_DOUBLE_EQ(s["mean_cycles_playmode_excluded"].get<double>(), (20.0 + 30.0) / 5.0);
    EXPECT_EQ(s["status_counts"]["playmode"], 1);
    EXPECT_EQ(s["setup_retries_total"], 1);
    EXPECT_EQ(s["start_check"], "exact");
    EXPECT_EQ(s["team"], "FAKE");

    // The trainer's side of the protocol as the fake received it.
    const auto rx = fake.received();
    ASSERT_GE(rx.size(), 3u);
    EXPECT_EQ(rx[0], "(eye on)");
    EXPECT_EQ(rx[1], "(ear on)");
    EXPECT_NE(std::find(rx.begin(), rx.end(), "(change_player_type FAKE 2 0)"), rx.end());
    EXPECT_NE(std::find(rx.begin(), rx.end(),
                        "(move (ball) 3.3191489362 0.0000000000 0 -0.3191489362 0.0000000000)"),
              rx.end());
    EXPECT_EQ(rx.back(), "(done)");
}

TEST(BenchSession, NoisyModeAcceptsOneStepOfNoiseAndRecordsTheObservedStart) {
    FakeCoachServer fake({{"FAKE", 2, -10.0, 6.0, 0.0, 0.0, 0.0}});
    // Launch 0: noise n = (0.01, 0) on the step's velocity (pos +n, vel +0.94 n): accepted.
    // Launch 1: the ball 0.5 m off without the velocity: not one step of noise, retried.
    fake.setLaunchHook([](int launch, double& bx, double&, double& bvx, double&) {
        if (launch == 0) bvx += 0.01;
        if (launch == 1) bx += 0.5;
    });
    BenchOptions o;
    o.noisy = true;  // the captured server_param has ball_rand 0.05
    const BenchRun run = runAgainst(fake, {sit(0, 3.0, 0.0, -0.3, 0.0), sit(1, 3.0, 0.0, -0.3, 0.0)}, o);
    ASSERT_EQ(run.outcome.exit_code, 0) << run.outcome.error;
    ASSERT_EQ(run.lines.size(), 2u);
    const auto& a = run.lines[0];
    EXPECT_EQ(a["setup_retries"], 0);
    EXPECT_NEAR(a["start_state"]["ball_x"].get<double>(), 3.01, 1e-5);
    EXPECT_NEAR(a["start_state"]["ball_vx"].get<double>(), -0.3 + 0.0094, 1e-5);
    EXPECT_NEAR(a["start_error"]["ball_pos"].get<double>(), 0.01, 1e-5);
    EXPECT_NEAR(a["start_bound"]["ball_pos"].get<double>(), 0.05 * 0.3 / 0.94 + 0.002, 1e-6);
    EXPECT_LE(a["start_consistency"]["ball"].get<double>(), 1e-5);
    EXPECT_EQ(run.lines[1]["setup_retries"], 1);
    EXPECT_TRUE(run.lines[1]["retry_errors"][0].contains("cons_ball"));
    const auto& s = run.outcome.summary;
    EXPECT_EQ(s["start_check"], "noisy");
    EXPECT_DOUBLE_EQ(s["start_rand"]["ball_rand"].get<double>(), 0.05);
    EXPECT_EQ(s["start_stats"]["n"], 2);
    EXPECT_EQ(s["start_stats"]["n_with_retries"], 1);
}

TEST(BenchSession, APlayerCommandThatExitsIsAClearError) {
    FakeCoachServer fake;
    BenchOptions o;
    o.player_cmds = {"echo no such agent; exit 3"};
    const BenchRun run = runAgainst(fake, {sit(0, 3, 0, 0, 0)}, o);
    EXPECT_EQ(run.outcome.exit_code, 1);
    EXPECT_NE(run.outcome.error.find("exited (exit status 3)"), std::string::npos)
        << run.outcome.error;
    EXPECT_NE(run.outcome.error.find("no such agent"), std::string::npos) << run.outcome.error;
    EXPECT_TRUE(run.lines.empty());
    EXPECT_EQ(run.outcome.summary["n"], 0);
    EXPECT_TRUE(run.outcome.summary.contains("error"));
}

TEST(BenchSession, AMissingPlayerIsAnError) {
    FakeCoachServer fake({{"OTHER", 2, 0.0, 0.0, 0.0, 0.0, 0.0}});
    BenchOptions o;
    o.player_connect_timeout_s = 0.5;
    const BenchRun run = runAgainst(fake, {sit(0, 3, 0, 0, 0)}, o);
    EXPECT_EQ(run.outcome.exit_code, 1);
    EXPECT_NE(run.outcome.error.find("FAKE 2 is not on the field"), std::string::npos)
        << run.outcome.error;
}

TEST(BenchSession, NothingMeasuredIsNotSuccess) {
    FakeCoachServer fake({{"FAKE", 2, -10.0, 6.0, 0.0, 0.0, 0.0}});
    fake.setLaunchHook([](int, double& bx, double&, double&, double&) { bx += 1.0; });
    BenchOptions o;
    o.max_retries = 1;
    const BenchRun run = runAgainst(fake, {sit(0, 3, 0, 0, 0)}, o);
    EXPECT_EQ(run.outcome.exit_code, 3);
    ASSERT_EQ(run.lines.size(), 1u);
    EXPECT_EQ(run.lines[0]["status"], "setup_failed");
    EXPECT_EQ(run.lines[0]["setup_retries"], 2);
}

}  // namespace
}  // namespace rc2d::rig
