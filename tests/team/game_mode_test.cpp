// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "team/team_view.h"

namespace rc2d::team {
namespace {

TEST(GameMode, RestartModesFavourTheNamedSide) {
    EXPECT_EQ(parseGameMode("kick_in_l"), (GameMode{PlayMode::KickIn, Side::Left}));
    EXPECT_EQ(parseGameMode("corner_kick_r"), (GameMode{PlayMode::CornerKick, Side::Right}));
    EXPECT_EQ(parseGameMode("free_kick_l"), (GameMode{PlayMode::FreeKick, Side::Left}));
    EXPECT_EQ(parseGameMode("goal_kick_r"), (GameMode{PlayMode::GoalKick, Side::Right}));
    EXPECT_EQ(parseGameMode("indirect_free_kick_l"),
              (GameMode{PlayMode::IndirectFreeKick, Side::Left}));
    EXPECT_EQ(parseGameMode("kick_off_r"), (GameMode{PlayMode::KickOff, Side::Right}));
    EXPECT_EQ(parseGameMode("penalty_setup_l"), (GameMode{PlayMode::PenaltySetup, Side::Left}));
}

TEST(GameMode, OffenceModesFavourTheOtherSide) {
    // rcssserver places the ball for the other team: placeBall(PM_OffSide_Left, RIGHT, ...),
    // placeBall(PM_Back_Pass_Left, RIGHT, ...), and FreeKickRef turns free_kick_fault_l into
    // free_kick_r.
    EXPECT_EQ(parseGameMode("offside_l"), (GameMode{PlayMode::Offside, Side::Right}));
    EXPECT_EQ(parseGameMode("back_pass_r"), (GameMode{PlayMode::BackPass, Side::Left}));
    EXPECT_EQ(parseGameMode("free_kick_fault_l"), (GameMode{PlayMode::FreeKickFault, Side::Right}));
    EXPECT_EQ(parseGameMode("catch_fault_r"), (GameMode{PlayMode::CatchFault, Side::Left}));
    EXPECT_EQ(parseGameMode("foul_charge_l"), (GameMode{PlayMode::FoulCharge, Side::Right}));
}

TEST(GameMode, GoalsAndPlainModes) {
    EXPECT_EQ(parseGameMode("goal_l_1"), (GameMode{PlayMode::AfterGoal, Side::Right}));
    EXPECT_EQ(parseGameMode("goal_r_3"), (GameMode{PlayMode::AfterGoal, Side::Left}));
    EXPECT_EQ(parseGameMode("play_on").mode, PlayMode::PlayOn);
    EXPECT_EQ(parseGameMode("before_kick_off").mode, PlayMode::BeforeKickOff);
    EXPECT_EQ(parseGameMode("time_over").mode, PlayMode::TimeOver);
    EXPECT_EQ(parseGameMode("nonsense").mode, PlayMode::Unknown);
    EXPECT_EQ(parseGameMode("kick_in_x").mode, PlayMode::Unknown);
    EXPECT_EQ(parseGameMode("").mode, PlayMode::Unknown);
}

TEST(GameMode, KickFaultModesMatchPlayerKick) {
    EXPECT_TRUE(kicksForbidden(PlayMode::Offside));
    EXPECT_TRUE(kicksForbidden(PlayMode::BackPass));
    EXPECT_TRUE(kicksForbidden(PlayMode::AfterGoal));
    EXPECT_FALSE(kicksForbidden(PlayMode::KickIn));
    EXPECT_FALSE(kicksForbidden(PlayMode::PlayOn));
    EXPECT_TRUE(isSetPlay(PlayMode::CornerKick));
    EXPECT_FALSE(isSetPlay(PlayMode::PlayOn));
}

}  // namespace
}  // namespace rc2d::team
