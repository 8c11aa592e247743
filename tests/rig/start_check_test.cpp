// SPDX-License-Identifier: MIT
#include "rig/start_check.h"

#include <gtest/gtest.h>

namespace rc2d::rig {
namespace {

learn::Situation sit() {
    learn::Situation s;
    s.ball_x = -9.0;
    s.ball_y = 4.0;
    s.ball_vx = 2.4;  // |v| = 3.0
    s.ball_vy = -1.8;
    s.player_x = 1.0;
    s.player_y = -1.0;
    s.player_vx = 0.36;  // |v| = 0.6
    s.player_vy = 0.48;
    s.player_body_dir = 179.5;
    return s;
}

TEST(StartCheck, PreStepStateUndoesOneNoiseFreeStep) {
    LaunchModel m;  // ball_decay 0.94, player_decay 0.4
    const auto p = preStepState(sit(), m);
    EXPECT_DOUBLE_EQ(p.ball_vx, 2.4 / 0.94);
    EXPECT_DOUBLE_EQ(p.ball_vy, -1.8 / 0.94);
    EXPECT_DOUBLE_EQ(p.player_vx, 0.9);
    EXPECT_DOUBLE_EQ(p.player_vy, 1.2);
    // pos + vel = the situation's position; vel * decay = its velocity.
    EXPECT_NEAR(p.ball_x + p.ball_vx, -9.0, 1e-12);
    EXPECT_NEAR(p.ball_y + p.ball_vy, 4.0, 1e-12);
    EXPECT_NEAR(p.player_x + p.player_vx, 1.0, 1e-12);
    EXPECT_NEAR(p.player_y + p.player_vy, -1.0, 1e-12);
    EXPECT_NEAR(p.ball_vx * 0.94, 2.4, 1e-12);
    EXPECT_DOUBLE_EQ(p.player_body_dir, 179.5);
}

TEST(StartCheck, ExactCheckToleratesPrintPrecisionAndWholeDegrees) {
    const auto s = sit();
    StartState o{s.ball_x + 0.0015, s.ball_y, s.ball_vx, s.ball_vy - 0.0019, s.player_x,
                 s.player_y, s.player_vx, s.player_vy, -180.0};  // 179.5 printed as 180 = -180
    const auto e = startError(s, o);
    EXPECT_NEAR(e.ball_pos, 0.0015, 1e-12);
    EXPECT_NEAR(e.ball_vel, 0.0019, 1e-12);
    EXPECT_NEAR(e.body, 0.5, 1e-12);  // across the +-180 seam
    EXPECT_TRUE(exactStartOk(e, StartTolerance{}));
    o.player_y += 0.003;
    EXPECT_FALSE(exactStartOk(startError(s, o), StartTolerance{}));
}

TEST(StartCheck, NoisyBoundsAreOneStepOfNoisePlusTheTolerance) {
    LaunchModel m;
    m.ball_rand = 0.05;
    m.player_rand = 0.1;
    const auto b = noisyStartBound(sit(), m, StartTolerance{});
    // The README's largest bounds: |v_ball| = 3, |v_player| = 0.6.
    EXPECT_NEAR(b.ball_pos, 0.05 * 3.0 / 0.94 + 0.002, 1e-12);  // 0.16157
    EXPECT_NEAR(b.ball_vel, 0.152, 1e-12);
    EXPECT_NEAR(b.player_pos, 0.152, 1e-12);
    EXPECT_NEAR(b.player_vel, 0.062, 1e-12);
    EXPECT_DOUBLE_EQ(b.body, 1.01);
}

TEST(StartCheck, OneNoiseVectorIsConsistentAndAcceptedAnotherIsNot) {
    LaunchModel m;
    m.ball_rand = 0.05;
    m.player_rand = 0.1;
    const auto s = sit();
    // n_ball = (0.1, -0.05), n_player = (-0.08, 0.05): pos += n, vel += decay n.
    StartState o{s.ball_x + 0.1,           s.ball_y - 0.05,          s.ball_vx + 0.094,
                 s.ball_vy - 0.047,        s.player_x - 0.08,        s.player_y + 0.05,
                 s.player_vx - 0.032,      s.player_vy + 0.02,       180.0};
    const StartTolerance tol;
    const auto e = startError(s, o);
    const auto b = noisyStartBound(s, m, tol);
    const auto c = startConsistency(s, o, m);
    EXPECT_NEAR(c.ball, 0.0, 1e-12);
    EXPECT_NEAR(c.player, 0.0, 1e-12);
    EXPECT_TRUE(noisyStartOk(e, b, c, tol));
    o.ball_vx += 0.01;  // the velocity no longer moved with the position
    const auto c2 = startConsistency(s, o, m);
    EXPECT_NEAR(c2.ball, 0.01, 1e-12);
    EXPECT_FALSE(noisyStartOk(startError(s, o), b, c2, tol));
}

TEST(StartCheck, NormalizeDegIsHalfOpen) {
    EXPECT_DOUBLE_EQ(normalizeDeg180(180.0), 180.0);
    EXPECT_DOUBLE_EQ(normalizeDeg180(-180.0), 180.0);
    EXPECT_DOUBLE_EQ(normalizeDeg180(200.0), -160.0);
    EXPECT_DOUBLE_EQ(normalizeDeg180(-540.0), 180.0);
    EXPECT_DOUBLE_EQ(normalizeDeg180(0.60354), 0.60354);
}

}  // namespace
}  // namespace rc2d::rig
