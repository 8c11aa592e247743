// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "team/team_view.h"

namespace rc2d::team {
namespace {

/// The game mode of a server play-mode name, through the one play-mode parser.
GameMode named(std::string_view name) { return gameModeOf(physics::playModeFromString(name)); }

TEST(GameMode, RestartModesFavourTheNamedSide) {
    EXPECT_EQ(named("kick_in_l"), (GameMode{ModeKind::KickIn, Side::Left}));
    EXPECT_EQ(named("corner_kick_r"), (GameMode{ModeKind::CornerKick, Side::Right}));
    EXPECT_EQ(named("free_kick_l"), (GameMode{ModeKind::FreeKick, Side::Left}));
    EXPECT_EQ(named("goal_kick_r"), (GameMode{ModeKind::GoalKick, Side::Right}));
    EXPECT_EQ(named("indirect_free_kick_l"),
              (GameMode{ModeKind::IndirectFreeKick, Side::Left}));
    EXPECT_EQ(named("kick_off_r"), (GameMode{ModeKind::KickOff, Side::Right}));
    EXPECT_EQ(named("penalty_setup_l"), (GameMode{ModeKind::PenaltySetup, Side::Left}));
}

TEST(GameMode, OffenceModesFavourTheOtherSide) {
    // rcssserver places the ball for the other team: placeBall(PM_OffSide_Left, RIGHT, ...),
    // placeBall(PM_Back_Pass_Left, RIGHT, ...), and FreeKickRef turns free_kick_fault_l into
    // free_kick_r.
    EXPECT_EQ(named("offside_l"), (GameMode{ModeKind::Offside, Side::Right}));
    EXPECT_EQ(named("back_pass_r"), (GameMode{ModeKind::BackPass, Side::Left}));
    EXPECT_EQ(named("free_kick_fault_l"), (GameMode{ModeKind::FreeKickFault, Side::Right}));
    EXPECT_EQ(named("catch_fault_r"), (GameMode{ModeKind::CatchFault, Side::Left}));
    EXPECT_EQ(named("foul_charge_l"), (GameMode{ModeKind::FoulCharge, Side::Right}));
}

TEST(GameMode, GoalsAndPlainModes) {
    EXPECT_EQ(named("goal_l"), (GameMode{ModeKind::AfterGoal, Side::Right}));
    EXPECT_EQ(named("goal_r"), (GameMode{ModeKind::AfterGoal, Side::Left}));
    EXPECT_EQ(named("play_on").mode, ModeKind::PlayOn);
    EXPECT_EQ(named("before_kick_off").mode, ModeKind::BeforeKickOff);
    EXPECT_EQ(named("time_over").mode, ModeKind::TimeOver);
    EXPECT_EQ(named("nonsense").mode, ModeKind::Unknown);
    EXPECT_EQ(named("kick_in_x").mode, ModeKind::Unknown);
    EXPECT_EQ(named("").mode, ModeKind::Unknown);
}

TEST(GameMode, EveryPlayModeHasItsKindAndTheTeamThatTakesIt) {
    using P = physics::PlayMode;
    EXPECT_EQ(gameModeOf(P::AfterGoalL), (GameMode{ModeKind::AfterGoal, Side::Right}));
    EXPECT_EQ(gameModeOf(P::IndFreeKickR), (GameMode{ModeKind::IndirectFreeKick, Side::Right}));
    EXPECT_EQ(gameModeOf(P::IllegalDefenseR), (GameMode{ModeKind::IllegalDefense, Side::Left}));
    EXPECT_EQ(gameModeOf(P::GoalieCatchBallL).mode, ModeKind::Unknown);
    EXPECT_EQ(gameModeOf(P::Unknown), (GameMode{ModeKind::Unknown, std::nullopt}));
    // Every sided mode but goalie_catch_ball names a team; the sideless ones name none.
    for (int i = 1; i <= static_cast<int>(P::IllegalDefenseR); ++i) {
        const auto m = static_cast<P>(i);
        const std::string_view name = physics::playModeName(m);
        const bool sided = name.ends_with("_l") || name.ends_with("_r");
        const GameMode g = gameModeOf(m);
        EXPECT_NE(g.mode, ModeKind::Unknown) << name;
        EXPECT_EQ(g.favoured.has_value(), sided) << name;
    }
}

TEST(GameMode, KickFaultModesMatchPlayerKick) {
    EXPECT_TRUE(kicksForbidden(ModeKind::Offside));
    EXPECT_TRUE(kicksForbidden(ModeKind::BackPass));
    EXPECT_TRUE(kicksForbidden(ModeKind::AfterGoal));
    EXPECT_FALSE(kicksForbidden(ModeKind::KickIn));
    EXPECT_FALSE(kicksForbidden(ModeKind::PlayOn));
    EXPECT_TRUE(isSetPlay(ModeKind::CornerKick));
    EXPECT_FALSE(isSetPlay(ModeKind::PlayOn));
}

}  // namespace
}  // namespace rc2d::team
