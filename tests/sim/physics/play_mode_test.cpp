// SPDX-License-Identifier: MIT
// The one play-mode table: every mode's server name reads back as the mode.
#include "sim/physics/play_mode.h"

#include <gtest/gtest.h>

#include "sim/physics/step.h"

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

// The step's view of each mode, by the server's mode lists (Player::kick, Player::tackle,
// Stadium::step, FreeKickRef::analyse; step.h): names from the server, not from the enum.
TEST(PlayMode, StepModeFollowsTheServersModeLists) {
    const auto of = [](const char* name) { return stepModeOf(playModeFromString(name)); };
    EXPECT_EQ(of("play_on"), StepMode::PlayOn);
    EXPECT_EQ(of("before_kick_off"), StepMode::BeforeKickOff);
    EXPECT_EQ(of("goal_l"), StepMode::AfterGoal);
    EXPECT_EQ(of("goal_r"), StepMode::AfterGoal);
    for (const char* n : {"goal_kick_l", "kick_in_r", "free_kick_l", "corner_kick_r", "kick_off_l",
                          "indirect_free_kick_r", "drop_ball", "goalie_catch_ball_l"})
        EXPECT_EQ(of(n), StepMode::SetPlay) << n;
    for (const char* n : {"catch_fault_l", "back_pass_r", "free_kick_fault_l"})
        EXPECT_EQ(of(n), StepMode::Fault) << n;
    for (const char* n : {"offside_l", "illegal_defense_r", "foul_charge_l", "foul_push_r",
                          "foul_multiple_attack_l", "foul_ballout_r"})
        EXPECT_EQ(of(n), StepMode::Stopped) << n;
    EXPECT_EQ(stepModeOf(PlayMode::Unknown), StepMode::SetPlay);
}

}  // namespace
}  // namespace rc2d::physics
