// SPDX-License-Identifier: MIT
// The trial state machine against hand-computed protocol sequences.
#include "rig/trial.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rc2d::rig {
namespace {

namespace tc = net::trainer;

learn::Situation situation(double bx, double by, double bvx, double bvy, double px = 0,
                           double py = 0, double pvx = 0, double pvy = 0, double body = 0) {
    learn::Situation s;
    s.id = 7;
    s.ball_x = bx;
    s.ball_y = by;
    s.ball_vx = bvx;
    s.ball_vy = bvy;
    s.player_x = px;
    s.player_y = py;
    s.player_vx = pvx;
    s.player_vy = pvy;
    s.player_body_dir = body;
    return s;
}

TrialConfig config() {
    TrialConfig c;
    c.team = "T";
    c.unum = 2;
    return c;
}

/// The see_global the server would show for the situation itself at `time`.
Observation at(const learn::Situation& s, int time) {
    Observation o;
    o.time = time;
    o.ball_x = s.ball_x;
    o.ball_y = s.ball_y;
    o.ball_vx = s.ball_vx;
    o.ball_vy = s.ball_vy;
    o.me = PlayerView{s.player_x, s.player_y, s.player_vx, s.player_vy, s.player_body_dir,
                      false, false, false};
    return o;
}

std::vector<std::string> texts(const TrialStep& st) {
    std::vector<std::string> out;
    for (const auto& c : st.commands) out.push_back(tc::toString(c));
    return out;
}

TEST(Trial, ParkThenLaunchSendTheDocumentedCommands) {
    // Ball (10, 0) with v (0.94, 0): pre-step (9, 0) with v (1, 0). Player v (0.2, -0.4)
    // with decay 0.4: pre-step (-0.5, 1) with v (0.5, -1); body 200 deg goes out as -160.
    const auto s = situation(10, 0, 0.94, 0, 0, 0, 0.2, -0.4, 200);
    Trial t(s, config());
    const auto park = t.onThink(at(s, 5));
    EXPECT_FALSE(park.finished);
    EXPECT_FALSE(park.reset_referee);
    EXPECT_EQ(texts(park), (std::vector<std::string>{
                               "(change_mode before_kick_off)",
                               "(move (ball) 10.0000000000 0.0000000000)",
                               "(move (player T 2) 0.0000000000 0.0000000000 -160.0000000000 "
                               "0.0000000000 0.0000000000)"}));
    const auto launch = t.onThink(at(s, 5));
    EXPECT_TRUE(launch.reset_referee);
    EXPECT_EQ(texts(launch),
              (std::vector<std::string>{
                  "(change_mode play_on)",
                  "(move (ball) 9.0000000000 0.0000000000 0 1.0000000000 0.0000000000)",
                  "(move (player T 2) -0.5000000000 1.0000000000 -160.0000000000 0.5000000000 "
                  "-1.0000000000)",
                  "(recover)"}));
}

TEST(Trial, CountsCyclesFromTheFirstCycleAfterTheLaunch) {
    const auto s = situation(5, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 10));  // park
    t.onThink(at(s, 10));  // launch (before_kick_off kept the clock at 10)
    auto o = at(s, 11);    // the start: n = 0, 5 m away
    EXPECT_TRUE(t.onThink(o).commands.empty());
    o.time = 12;
    o.ball_x = 3.0;
    EXPECT_FALSE(t.onThink(o).finished);
    o.time = 13;
    o.ball_x = 1.085;  // exactly the kickable area of type 0: kickable
    o.me->kicking = false;
    const auto end = t.onThink(o);
    ASSERT_TRUE(end.finished);
    const auto& r = t.result();
    EXPECT_EQ(r.status, TrialStatus::Ok);
    EXPECT_EQ(r.cycles, 2);
    EXPECT_EQ(r.t_start, 11);
    EXPECT_EQ(r.t_end, 13);
    EXPECT_DOUBLE_EQ(r.final_dist, 1.085);
    EXPECT_DOUBLE_EQ(r.min_dist, 1.085);
    EXPECT_EQ(r.setup_retries, 0);
    ASSERT_TRUE(r.start_error.has_value());
    EXPECT_DOUBLE_EQ(r.start_error->ball_pos, 0.0);
    EXPECT_EQ(r.id, 7);
}

TEST(Trial, AnAlreadyKickableStartIsZeroCycles) {
    const auto s = situation(1.0, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    ASSERT_TRUE(t.onThink(at(s, 1)).finished);
    EXPECT_EQ(t.result().status, TrialStatus::Ok);
    EXPECT_EQ(t.result().cycles, 0);
}

TEST(Trial, AWrongStartIsRetriedThenSetupFailed) {
    const auto s = situation(5, 0, 0, 0);
    auto cfg = config();
    cfg.max_retries = 2;
    Trial t(s, cfg);
    t.onThink(at(s, 3));
    t.onThink(at(s, 3));
    auto bad = at(s, 4);
    bad.ball_x += 0.0021;  // just outside 2e-3
    const auto retry = t.onThink(bad);
    EXPECT_FALSE(retry.finished);
    ASSERT_FALSE(retry.commands.empty());
    EXPECT_EQ(tc::toString(retry.commands[0]), "(change_mode before_kick_off)");
    t.onThink(at(s, 4));  // launch again at 4
    auto late = at(s, 6);  // right state, wrong cycle
    EXPECT_FALSE(t.onThink(late).finished);
    t.onThink(at(s, 6));
    bad.time = 7;
    ASSERT_TRUE(t.onThink(bad).finished);
    const auto& r = t.result();
    EXPECT_EQ(r.status, TrialStatus::SetupFailed);
    EXPECT_EQ(r.setup_retries, 3);
    ASSERT_EQ(r.retry_errors.size(), 3u);
    EXPECT_EQ(r.retry_errors[0].t, 4);
    EXPECT_EQ(r.retry_errors[0].t_launch, 3);
    EXPECT_NEAR(r.retry_errors[0].error.ball_pos, 0.0021, 1e-12);
    EXPECT_EQ(r.retry_errors[1].t, 6);
    EXPECT_EQ(r.retry_errors[1].t_launch, 4);
    EXPECT_EQ(r.t_start, 7);
    EXPECT_FALSE(r.start_error.has_value());
    EXPECT_FALSE(r.measured());
}

TEST(Trial, ARetriedStartCountsItsRetries) {
    const auto s = situation(1.0, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    auto bad = at(s, 1);
    bad.me->body_deg += 2.0;  // more than 1.01 deg
    t.onThink(bad);
    t.onThink(at(s, 1));
    ASSERT_TRUE(t.onThink(at(s, 2)).finished);
    EXPECT_EQ(t.result().status, TrialStatus::Ok);
    EXPECT_EQ(t.result().setup_retries, 1);
    EXPECT_NEAR(t.result().retry_errors.at(0).error.body, 2.0, 1e-12);
}

TEST(Trial, TimeoutAtTheHorizon) {
    const auto s = situation(5, 0, 0, 0);
    auto cfg = config();
    cfg.horizon = 3;
    Trial t(s, cfg);
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    for (int time = 1; time <= 3; ++time) EXPECT_FALSE(t.onThink(at(s, time)).finished);
    ASSERT_TRUE(t.onThink(at(s, 4)).finished);  // n = 3
    EXPECT_EQ(t.result().status, TrialStatus::Timeout);
    EXPECT_FALSE(t.result().cycles.has_value());
    EXPECT_EQ(t.result().t_end, 4);
    EXPECT_TRUE(t.result().measured());
}

TEST(Trial, ARefereeMessageOtherThanPlayOnEndsTheTrial) {
    const auto s = situation(5, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    auto o = at(s, 1);
    o.referee = "play_on";  // the trainer's own change_mode
    EXPECT_FALSE(t.onThink(o).finished);
    o.time = 2;
    o.referee = "goal_kick_r";
    ASSERT_TRUE(t.onThink(o).finished);
    EXPECT_EQ(t.result().status, TrialStatus::Playmode);
    EXPECT_EQ(t.result().playmode, "goal_kick_r");
    EXPECT_EQ(t.result().t_end, 2);
}

TEST(Trial, KickableWinsOverAPlayModeChangeInTheSameCycle) {
    const auto s = situation(0.5, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    auto o = at(s, 1);
    o.referee = "kick_in_l";
    ASSERT_TRUE(t.onThink(o).finished);
    EXPECT_EQ(t.result().status, TrialStatus::Ok);
}

TEST(Trial, APlayerMissingFromTheFieldIsLost) {
    const auto s = situation(5, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    t.onThink(at(s, 1));
    auto o = at(s, 2);
    o.me.reset();
    ASSERT_TRUE(t.onThink(o).finished);
    EXPECT_EQ(t.result().status, TrialStatus::PlayerLost);
    EXPECT_FALSE(t.result().t_start.has_value());
    EXPECT_FALSE(t.result().measured());
}

TEST(Trial, AFrozenPlayerIsParkedAgainBeforeTheLaunch) {
    const auto s = situation(5, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    auto frozen = at(s, 0);
    frozen.me->tackling = true;
    const auto again = t.onThink(frozen);
    ASSERT_FALSE(again.commands.empty());
    EXPECT_EQ(tc::toString(again.commands[0]), "(change_mode before_kick_off)");
    const auto launch = t.onThink(at(s, 0));
    EXPECT_EQ(tc::toString(launch.commands.at(0)), "(change_mode play_on)");
}

TEST(Trial, ParkCyclesWaitThatManyThinksAndTheTypeChangeGoesOnce) {
    const auto s = situation(5, 0, 0, 0);
    auto cfg = config();
    cfg.park_cycles = 2;
    cfg.change_type = 3;
    cfg.player_type = 3;
    Trial t(s, cfg);
    const auto park = t.onThink(at(s, 0));
    EXPECT_EQ(tc::toString(park.commands.at(0)), "(change_player_type T 2 3)");
    EXPECT_TRUE(t.onThink(at(s, 0)).commands.empty());  // the second park cycle
    EXPECT_EQ(tc::toString(t.onThink(at(s, 0)).commands.at(0)), "(change_mode play_on)");
    auto bad = at(s, 1);
    bad.ball_y = 1;
    const auto repark = t.onThink(bad);
    EXPECT_EQ(tc::toString(repark.commands.at(0)), "(change_mode before_kick_off)");
    EXPECT_EQ(t.result().player_type, 3);
}

TEST(Trial, KickedAtIsTheFirstCycleWithAKickFlag) {
    const auto s = situation(5, 0, 0, 0);
    Trial t(s, config());
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    t.onThink(at(s, 1));
    auto o = at(s, 2);
    o.me->kicking = true;
    t.onThink(o);
    o.time = 3;
    o.ball_x = 0.2;
    ASSERT_TRUE(t.onThink(o).finished);
    EXPECT_EQ(t.result().kicked_at, 1);
    EXPECT_EQ(t.result().cycles, 2);
}

TEST(Trial, NoisyModeAcceptsOneStepOfNoiseAndRecordsTheStart) {
    // Ball v (0.3, 0), ball_rand 0.05: position bound 0.05*0.3/0.94 + 0.002 = 0.017957 m.
    // A noise vector n = (0.01, 0) moves the position by n and the velocity by 0.94 n.
    const auto s = situation(5, 0, 0.3, 0);
    auto cfg = config();
    cfg.noisy = true;
    cfg.launch.ball_rand = 0.05;
    cfg.launch.player_rand = 0.1;
    Trial t(s, cfg);
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    auto o = at(s, 1);
    o.ball_x += 0.01;
    o.ball_vx += 0.0094;
    EXPECT_FALSE(t.onThink(o).finished);
    const auto& r = t.result();
    ASSERT_TRUE(r.start_state.has_value());
    EXPECT_DOUBLE_EQ(r.start_state->ball_x, 5.01);
    ASSERT_TRUE(r.start_bound.has_value());
    EXPECT_NEAR(r.start_bound->ball_pos, 0.05 * 0.3 / 0.94 + 0.002, 1e-12);
    EXPECT_NEAR(r.start_consistency->ball, 0.0, 1e-12);
    EXPECT_NEAR(r.start_error->ball_pos, 0.01, 1e-12);
    EXPECT_EQ(r.setup_retries, 0);
}

TEST(Trial, NoisyModeRetriesWhenPositionAndVelocityErrorsAreNotOneNoiseVector) {
    const auto s = situation(5, 0, 0.3, 0);
    auto cfg = config();
    cfg.noisy = true;
    cfg.launch.ball_rand = 0.05;
    Trial t(s, cfg);
    t.onThink(at(s, 0));
    t.onThink(at(s, 0));
    auto o = at(s, 1);
    o.ball_x += 0.01;  // within the bound, but the velocity did not move with it
    const auto st = t.onThink(o);
    EXPECT_FALSE(st.finished);
    EXPECT_EQ(tc::toString(st.commands.at(0)), "(change_mode before_kick_off)");
    ASSERT_EQ(t.result().retry_errors.size(), 1u);
    ASSERT_TRUE(t.result().retry_errors[0].consistency.has_value());
    EXPECT_NEAR(t.result().retry_errors[0].consistency->ball, 0.0094, 1e-12);
}

}  // namespace
}  // namespace rc2d::rig
