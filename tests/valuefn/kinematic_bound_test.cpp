// SPDX-License-Identifier: MIT
#include "valuefn/kinematic_bound.h"

#include <gtest/gtest.h>

namespace rc2d::valuefn {
namespace {

InterceptState at(double dist, double bvx = 0, double bvy = 0, double pvx = 0, double pvy = 0) {
    InterceptState s;
    s.dist = dist;
    s.ball_vx = bvx;
    s.ball_vy = bvy;
    s.player_vx = pvx;
    s.player_vy = pvy;
    return s;
}

TEST(KinematicCycles, HandComputedStillBall) {
    // Defaults: kickable 1.085 m, one dash adds at most 0.6 m/cycle, player decay 0.4.
    // Ball at rest 3 m away, player at rest. Controlled displacement after t cycles:
    // 0.6 * (S1 + ... + St), S1 = 1, S2 = 1.4, S3 = 1.56: 0.6, 1.44, 2.376 (below 1.05 t).
    // Gaps 3 - 1.085 - those: 1.315, 0.475, -0.461; the crossing is at 2 + 0.475 / 0.936.
    const KinematicParams p;
    EXPECT_NEAR(kinematicCycles(at(3.0), p), 2.0 + 0.475 / 0.936, 1e-12);
    EXPECT_EQ(kinematicCycles(at(1.0), p), 0.0);  // already kickable
    // Top speed caps the controlled part: at 20 m the cap 1.05 t binds from t = 3 on.
    const double t20 = kinematicCycles(at(20.0), p);
    EXPECT_GT(t20, (20.0 - 1.085) / 1.05 - 1e-9);
}

TEST(KinematicCycles, ADelayedFirstDashShiftsAStillCaseByTheDelay) {
    // Still ball, still player: nothing moves during the delay, so the crossing moves by it.
    const KinematicParams p;
    const double t0 = kinematicEstimate(at(3.0), p).cycles;
    EXPECT_NEAR(kinematicEstimate(at(3.0), p, 1).cycles, t0 + 1.0, 1e-12);
    EXPECT_NEAR(kinematicEstimate(at(3.0), p, 2).cycles, t0 + 2.0, 1e-12);
    // A ball passing close by: caught early if the player dashes at once, much later (or
    // not within the horizon) when the first dash waits two cycles.
    const auto pass = at(1.5, 0.0, 0.9);
    EXPECT_LT(kinematicEstimate(pass, p).cycles, 2.0);
    EXPECT_GT(kinematicEstimate(pass, p, 2).cycles, kinematicEstimate(pass, p).cycles + 4.0);
}

TEST(KinematicCycles, MonotoneInTheObviousDirections) {
    const KinematicParams p;
    // Farther is later; a ball rolling towards the player is earlier, away later.
    EXPECT_LT(kinematicCycles(at(5.0), p), kinematicCycles(at(8.0), p));
    EXPECT_LT(kinematicCycles(at(8.0, -1.0), p), kinematicCycles(at(8.0), p));
    EXPECT_GT(kinematicCycles(at(8.0, 1.0), p), kinematicCycles(at(8.0), p));
    // The player's own drift counts with its direction (a bound on speed alone would not).
    EXPECT_LT(kinematicCycles(at(8.0, 0, 0, 0.5, 0), p), kinematicCycles(at(8.0), p));
    EXPECT_GT(kinematicCycles(at(8.0, 0, 0, -0.5, 0), p), kinematicCycles(at(8.0), p));
    // Unreachable within the horizon: a slow player (0.5 m/cycle: 50 m in 100 cycles) and a
    // ball 40 m away rolling off at 3 m/cycle (it ends near 90 m).
    KinematicParams slow = p;
    slow.player_speed_max = 0.5;
    EXPECT_EQ(kinematicCycles(at(40.0, 3.0), slow), 100.0);
}

}  // namespace
}  // namespace rc2d::valuefn
