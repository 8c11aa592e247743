// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace rc2d::replay {

/// rcssserver's play modes in the server's enum order (types.h PLAYMODE_STRINGS), as written
/// in (playmode T mode) lines of a game log.
enum class PlayMode : std::uint8_t {
    Null, BeforeKickOff, TimeOver, PlayOn, KickOffL, KickOffR, KickInL, KickInR, FreeKickL,
    FreeKickR, CornerKickL, CornerKickR, GoalKickL, GoalKickR, AfterGoalL, AfterGoalR, DropBall,
    OffsideL, OffsideR, PenaltyKickL, PenaltyKickR, FirstHalfOver, Pause, Human,
    FoulChargeL, FoulChargeR, FoulPushL, FoulPushR, FoulMultipleAttackerL,
    FoulMultipleAttackerR, FoulBallOutL, FoulBallOutR, BackPassL, BackPassR, FreeKickFaultL,
    FreeKickFaultR, CatchFaultL, CatchFaultR, IndFreeKickL, IndFreeKickR, PenaltySetupL,
    PenaltySetupR, PenaltyReadyL, PenaltyReadyR, PenaltyTakenL, PenaltyTakenR, PenaltyMissL,
    PenaltyMissR, PenaltyScoreL, PenaltyScoreR, IllegalDefenseL, IllegalDefenseR,
};

/// The mode for a game-log play-mode string ("play_on", "goal_l", ...); nullopt if unknown.
std::optional<PlayMode> playModeFromString(std::string_view s);
/// The game-log string of a mode ("" for Null).
std::string_view toString(PlayMode m);
/// True for the modes in which the server's clock stands still (after_goal, offside, fouls...),
/// so several show frames share one time and count the stoppage cycles instead.
bool isStoppageMode(PlayMode m);

}  // namespace rc2d::replay
