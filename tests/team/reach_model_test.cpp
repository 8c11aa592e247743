// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "team/reach_model.h"
#include "team_fixture.h"

namespace rc2d::team {
namespace {

TEST(ReachModel, DashDistanceFollowsTheServerDashFromRest) {
    const auto m = test::defaultModel();
    const ReachModel rm(m);
    // Model §1.4: from rest (dash 100) moves 0.6 m, then v = 0.6 + 0.4 v each cycle.
    EXPECT_NEAR(rm.dashDistance(0, 1), 0.6, 1e-9);
    EXPECT_NEAR(rm.dashDistance(0, 2), 0.6 + 0.84, 1e-9);
    EXPECT_NEAR(rm.dashDistance(0, 3), 0.6 + 0.84 + 0.936, 1e-9);
    // Terminal displacement 1 m/cycle: x_n = n - (0.4/0.6)(1 - 0.4^n).
    EXPECT_NEAR(rm.dashDistance(0, 10), 10.0 - (0.4 / 0.6) * (1.0 - std::pow(0.4, 10)), 1e-9);
}

TEST(ReachModel, CyclesToPointChargesATurnWhenFacingAway) {
    const auto m = test::defaultModel();
    const ReachModel rm(m);
    Mover mv;
    mv.body_rad = 0.0;
    // 10 m straight ahead: x_10 = 9.333 < 10 <= x_11 = 10.333.
    EXPECT_EQ(rm.cyclesToPoint(mv, {10.0, 0.0}, 0.0), 11);
    mv.body_rad = geom::kPi;
    EXPECT_EQ(rm.cyclesToPoint(mv, {10.0, 0.0}, 0.0), 12);
    mv.body_rad.reset();  // unknown body: one turn assumed
    EXPECT_EQ(rm.cyclesToPoint(mv, {10.0, 0.0}, 0.0), 12);
    EXPECT_EQ(rm.cyclesToPoint(mv, {0.5, 0.0}, 1.0), 0);
}

TEST(ReachModel, CyclesToBallMeetsARollingBall) {
    const auto m = test::defaultModel();
    const ReachModel rm(m);
    Mover mv;
    mv.body_rad = 0.0;
    // Ball from (10,0) at -1 m/cycle: at t=5 it is 4.48 m beyond the kickable area but the
    // player covers 4.34 m; at t=6 3.75 m against 5.34 m (hand computed).
    const BallPath ball{{10.0, 0.0}, {-1.0, 0.0}};
    ASSERT_TRUE(rm.cyclesToBall(mv, ball, 50).has_value());
    EXPECT_EQ(*rm.cyclesToBall(mv, ball, 50), 6);
}

// A tackler stands frozen for tackle_cycles: the ball rolling past him at cycles 1-3 is out
// of his reach until the freeze ends, after which he chases it as if from where he stood.
TEST(ReachModel, AFrozenPlayerStartsAfterTheFreeze) {
    const auto m = test::defaultModel();
    const ReachModel rm(m);
    Mover mv;
    mv.body_rad = 0.0;
    const BallPath ball{{1.5, 0.0}, {0.5, 0.0}};  // 0.5 m/cycle away from him, straight ahead
    ASSERT_TRUE(rm.cyclesToBall(mv, ball, 50).has_value());
    EXPECT_LE(*rm.cyclesToBall(mv, ball, 50), 2);
    mv.frozen = 6;
    const auto t = rm.cyclesToBall(mv, ball, 50);
    ASSERT_TRUE(t.has_value());
    EXPECT_GE(*t, 7);  // six cycles still, then at least a dash
    EXPECT_EQ(rm.cyclesToPoint(mv, {0.5, 0.0}, 1.0), 6);  // already there: free at six
}

TEST(ReachModel, BallLeavingThePitchIsNeverReached) {
    const auto m = test::defaultModel();
    const ReachModel rm(m);
    Mover mv;
    mv.pos = {0.0, 0.0};
    const BallPath ball{{50.0, 0.0}, {3.0, 0.0}};
    EXPECT_FALSE(rm.cyclesToBall(mv, ball, 50).has_value());
}

TEST(ReachModel, FasterTypeReachesSooner) {
    auto m = test::defaultModel();
    params::PlayerType fast = m.types[0];
    fast.id = 1;
    fast.dash_power_rate = 0.0068;
    fast.player_decay = 0.5;  // speed_max_reached 0.68/0.5 > 1.05: capped at speed max
    m.types.push_back(fast);
    m.derived.push_back(params::deriveType(m.server, fast));
    const ReachModel rm(m);
    Mover slow, quick;
    slow.body_rad = quick.body_rad = 0.0;
    quick.type_index = 1;
    EXPECT_LT(rm.cyclesToPoint(quick, {20.0, 0.0}, 0.0), rm.cyclesToPoint(slow, {20.0, 0.0}, 0.0));
}

}  // namespace
}  // namespace rc2d::team
