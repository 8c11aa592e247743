// SPDX-License-Identifier: MIT
#pragma once

// The one play-mode enum of rc2d: the server's modes, named as the server names them. The
// protocol parser, the world model, the game-log reader and the team's restart logic all use
// it (team::gameModeOf classifies it without the side); nothing converts through a string.

#include <cstdint>
#include <string_view>

namespace rc2d::physics {

/// Play modes in rcssserver's enum order (types.h PLAYMODE_STRINGS), plus the fullstate-only
/// goalie_catch_ball_l/r names. Unknown = a name this table does not know.
enum class PlayMode : std::uint8_t {
    Unknown, BeforeKickOff, TimeOver, PlayOn, KickOffL, KickOffR, KickInL, KickInR, FreeKickL,
    FreeKickR, CornerKickL, CornerKickR, GoalKickL, GoalKickR, AfterGoalL, AfterGoalR, DropBall,
    OffsideL, OffsideR, PenaltyKickL, PenaltyKickR, FirstHalfOver, Pause, HumanJudge,
    FoulChargeL, FoulChargeR, FoulPushL, FoulPushR, FoulMultipleAttackL, FoulMultipleAttackR,
    FoulBallOutL, FoulBallOutR, BackPassL, BackPassR, FreeKickFaultL, FreeKickFaultR,
    CatchFaultL, CatchFaultR, IndFreeKickL, IndFreeKickR, PenaltySetupL, PenaltySetupR,
    PenaltyReadyL, PenaltyReadyR, PenaltyTakenL, PenaltyTakenR, PenaltyMissL, PenaltyMissR,
    PenaltyScoreL, PenaltyScoreR, IllegalDefenseL, IllegalDefenseR, GoalieCatchBallL,
    GoalieCatchBallR,
};

/// The PlayMode of a server play-mode string ("play_on", "goal_kick_l", "goal_l", ...);
/// Unknown if none matches.
PlayMode playModeFromString(std::string_view name);
/// The server's string of a play mode ("" for Unknown).
std::string_view playModeName(PlayMode mode);

}  // namespace rc2d::physics
