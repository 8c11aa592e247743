// SPDX-License-Identifier: MIT
// The one play-mode table: every mode's server name reads back as the mode.
#include "sim/physics/play_mode.h"

#include <gtest/gtest.h>

namespace rc2d::physics {
namespace {

TEST(PlayMode, EveryNameRoundTrips) {
    for (int i = 1; i <= static_cast<int>(PlayMode::GoalieCatchBallR); ++i) {
        const auto m = static_cast<PlayMode>(i);
        EXPECT_FALSE(playModeName(m).empty()) << i;
        EXPECT_EQ(playModeFromString(playModeName(m)), m) << i;
    }
    EXPECT_EQ(playModeName(PlayMode::Unknown), "");
}

TEST(PlayMode, ServerNames) {
    EXPECT_EQ(playModeFromString("play_on"), PlayMode::PlayOn);
    EXPECT_EQ(playModeFromString("goal_l"), PlayMode::AfterGoalL);  // fullstate's after_goal_l
    EXPECT_EQ(playModeFromString("indirect_free_kick_r"), PlayMode::IndFreeKickR);
    EXPECT_EQ(playModeName(PlayMode::FoulBallOutL), "foul_ballout_l");
}

TEST(PlayMode, UnknownNamesAreUnknown) {
    for (const char* s : {"", "Play_on", "play_on ", "goal_l_1", "kick_in", "kick_in_x"})
        EXPECT_EQ(playModeFromString(s), PlayMode::Unknown) << s;
}

}  // namespace
}  // namespace rc2d::physics
