// SPDX-License-Identifier: MIT
#include "valuefn/intercept_state.h"

#include <gtest/gtest.h>

namespace rc2d::valuefn {
namespace {

using geom::Vec2;

TEST(InterceptState, HandComputedFrame) {
    // Ball straight "below" the player (+y) at 5 m, moving towards +x at 1; player facing +x,
    // still. Rotating by -90 deg puts the ball on +x; its velocity (1,0) becomes (0,-1); the body
    // (0 deg) becomes -90 deg, so the frame is mirrored: alpha = 90 deg and vby = +1.
    const auto s = encodeInterceptState({3, 7}, {1, 0}, {3, 2}, {0, 0}, 0.0);
    EXPECT_NEAR(s.dist, 5.0, 1e-12);
    EXPECT_NEAR(s.alpha_rad, geom::kPi / 2, 1e-12);
    EXPECT_NEAR(s.ball_vx, 0.0, 1e-12);
    EXPECT_NEAR(s.ball_vy, 1.0, 1e-12);
}

TEST(InterceptState, InvariantUnderRotationAndMirroring) {
    const Vec2 bp{4, -2}, bv{-0.7, 1.3}, pp{1, 1}, pv{0.2, -0.1};
    const double body = 0.8;
    const auto a = encodeInterceptState(bp, bv, pp, pv, body);
    for (double rot : {0.3, -2.0, 3.0}) {
        auto R = [&](Vec2 v) { return v.rotated(rot); };
        const auto b = encodeInterceptState(R(bp), R(bv), R(pp), R(pv), body + rot);
        EXPECT_NEAR(a.ball_vx, b.ball_vx, 1e-12);
        EXPECT_NEAR(a.ball_vy, b.ball_vy, 1e-12);
        EXPECT_NEAR(a.player_vy, b.player_vy, 1e-12);
        EXPECT_NEAR(a.alpha_rad, b.alpha_rad, 1e-12);
    }
    auto M = [](Vec2 v) { return Vec2{v.x, -v.y}; };  // reflection in the x axis
    const auto m = encodeInterceptState(M(bp), M(bv), M(pp), M(pv), -body);
    EXPECT_NEAR(a.ball_vy, m.ball_vy, 1e-12);
    EXPECT_NEAR(a.player_vx, m.player_vx, 1e-12);
    EXPECT_NEAR(a.alpha_rad, m.alpha_rad, 1e-12);
}

TEST(InterceptState, NormalisationRoundTripsInsideTheUnitCube) {
    InterceptState s{.ball_vx = -1.5, .ball_vy = 2.0, .player_vx = 0.3, .player_vy = -0.6,
                     .dist = 10.0, .alpha_rad = 1.0};
    const auto u = normaliseInterceptState(s);
    for (double v : u) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
    }
    EXPECT_DOUBLE_EQ(u[0], 0.25);
    EXPECT_DOUBLE_EQ(u[4], 0.5);  // sqrt(10/40)
    const auto t = denormaliseInterceptState(u);
    EXPECT_NEAR(t.dist, 10.0, 1e-12);
    EXPECT_NEAR(t.player_vy, -0.6, 1e-12);
    EXPECT_NEAR(t.alpha_rad, 1.0, 1e-12);
}

}  // namespace
}  // namespace rc2d::valuefn
