// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "team/support.h"
#include "team_fixture.h"

namespace rc2d::team {
namespace {

using test::defaultModel;
using test::player;
using test::playOnView;

TEST(Support, StaysOnTheSlotWhenNothingIsInTheWay) {
    const auto m = defaultModel();
    auto v = playOnView(m, 9, {20.0, 5.0}, {0.0, 0.0});
    EXPECT_EQ(supportSpot(v, {20.0, 5.0}, {0.0, 0.0}, 40.0, std::nullopt), (Vec2{20.0, 5.0}));
}

TEST(Support, StepsOutOfABlockedLane) {
    const auto m = defaultModel();
    auto v = playOnView(m, 9, {20.0, 0.0}, {0.0, 0.0});
    v.opponents.push_back(player(4, {10.0, 0.0}));  // half way, on the line ball -> slot
    // Hand-computed: on the slot's lane he is 0 m off the line at 10 m along: margin
    // 0 - 1.5 - 0.45 * 10 = -6.
    EXPECT_NEAR(passLaneMargin(v, {0.0, 0.0}, {20.0, 0.0}), -6.0, 1e-9);
    const Vec2 s = supportSpot(v, {20.0, 0.0}, {0.0, 0.0}, 40.0, std::nullopt);
    EXPECT_GT(passLaneMargin(v, {0.0, 0.0}, s), passLaneMargin(v, {0.0, 0.0}, {20.0, 0.0}) + 2.0);
    EXPECT_LE((s - Vec2{20.0, 0.0}).norm(), SupportOptions{}.radius + 1e-9);
}

TEST(Support, NeverRunsOffside) {
    const auto m = defaultModel();
    auto v = playOnView(m, 9, {20.0, 0.0}, {0.0, 0.0});
    v.opponents.push_back(player(4, {10.0, 0.0}));
    v.opponents.push_back(player(3, {21.0, 4.0}));
    for (double off : {20.5, 22.0, 25.0}) {
        const Vec2 s = supportSpot(v, {20.0, 0.0}, {0.0, 0.0}, off, std::nullopt);
        EXPECT_LE(s.x, std::max(20.0, off - SupportOptions{}.offside_margin)) << off;
    }
}

TEST(Support, KeepsLastCyclesChoiceOnANearTie) {
    // Two mirror-image spots score the same; the previous one wins.
    const auto m = defaultModel();
    auto v = playOnView(m, 9, {20.0, 0.0}, {0.0, 0.0});
    v.opponents.push_back(player(4, {10.0, 0.0}));
    const Vec2 a = supportSpot(v, {20.0, 0.0}, {0.0, 0.0}, 40.0, std::nullopt);
    const Vec2 mirrored{a.x, -a.y};
    ASSERT_NE(a, mirrored);
    EXPECT_EQ(supportSpot(v, {20.0, 0.0}, {0.0, 0.0}, 40.0, mirrored), mirrored);
}

}  // namespace
}  // namespace rc2d::team
