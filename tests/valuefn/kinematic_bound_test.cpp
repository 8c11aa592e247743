// SPDX-License-Identifier: MIT
#include "valuefn/kinematic_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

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

/// The estimate by its definition, every cycle's gap computed (the shape of the code before the
/// squared-distance shortcut and the control table): the truth for the fast version.
KinematicEstimate everyGapEstimate(const InterceptState& s, const KinematicParams& p, int delay) {
    geom::Vec2 ball{s.dist, 0.0}, ball_vel{s.ball_vx, s.ball_vy};
    geom::Vec2 drift{0.0, 0.0}, drift_vel{s.player_vx, s.player_vy};
    double gap_prev = s.dist - p.kickable_area;
    if (gap_prev <= 0.0) return {0.0, ball};
    double s_m = 0.0, sum_s = 0.0, decay_pow = 1.0;
    for (int t = 1; t <= 100; ++t) {
        ball = ball + ball_vel;
        ball_vel = ball_vel * p.ball_decay;
        drift = drift + drift_vel;
        drift_vel = drift_vel * p.player_decay;
        const double dist = (ball - drift).norm();
        if (t > delay) {
            s_m += decay_pow;
            decay_pow *= p.player_decay;
            sum_s += s_m;
        }
        const double control = std::min(p.dash_accel_max * sum_s, p.player_speed_max * std::max(0, t - delay));
        const double gap = dist - p.kickable_area - control;
        if (gap <= 0.0) return {(t - 1) + gap_prev / (gap_prev - gap), ball};
        gap_prev = gap;
    }
    return {100.0, ball};
}

TEST(KinematicCycles, EqualsTheEveryGapDefinitionBitForBit) {
    // Random states over the whole domain (and beyond: fast players), both public entry points
    // and all three delays: the same doubles as computing every cycle's gap.
    std::mt19937_64 g(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), d(0.0, 1.0);
    KinematicParams p;
    for (int i = 0; i < 20000; ++i) {
        const InterceptState s = at(45.0 * d(g) * d(g), 3.0 * u(g), 3.0 * u(g), 0.8 * u(g), 0.8 * u(g));
        if (i % 2) p.player_speed_max = 0.7 + 0.5 * d(g);
        const auto e = kinematicEstimates(s, p, kMaxKinematicDelay + 1);
        for (int delay = 0; delay <= kMaxKinematicDelay; ++delay) {
            const auto ref = everyGapEstimate(s, p, delay);
            const auto one = kinematicEstimate(s, p, delay);
            const auto& all = e[static_cast<std::size_t>(delay)];
            ASSERT_EQ(one.cycles, ref.cycles) << "state " << i << " delay " << delay;
            ASSERT_EQ(all.cycles, ref.cycles) << "state " << i << " delay " << delay;
            ASSERT_EQ(all.aim.x, ref.aim.x);
            ASSERT_EQ(all.aim.y, ref.aim.y);
        }
    }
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
