// SPDX-License-Identifier: MIT
// Referee play-mode strings (rcssserver types.h, PlayModeString) mapped to the restart they
// lead to.
#include <array>
#include <string>

#include "team/team_view.h"

namespace rc2d::team {
namespace {

struct ModeName {
    std::string_view stem;
    PlayMode mode;
    bool names_offender;  ///< the _l/_r suffix names the offending team, not the favoured one
};

// Longest stems first where one is a prefix of another (free_kick_fault_ before free_kick_).
constexpr std::array kModes = {
    ModeName{"kick_off_", PlayMode::KickOff, false},
    ModeName{"kick_in_", PlayMode::KickIn, false},
    ModeName{"free_kick_fault_", PlayMode::FreeKickFault, true},
    ModeName{"free_kick_", PlayMode::FreeKick, false},
    ModeName{"corner_kick_", PlayMode::CornerKick, false},
    ModeName{"goal_kick_", PlayMode::GoalKick, false},
    ModeName{"offside_", PlayMode::Offside, true},
    ModeName{"penalty_kick_", PlayMode::PenaltyKick, false},
    ModeName{"foul_charge_", PlayMode::FoulCharge, true},
    ModeName{"foul_push_", PlayMode::FoulPush, true},
    ModeName{"foul_multiple_attack_", PlayMode::FoulMultipleAttack, true},
    ModeName{"foul_ballout_", PlayMode::FoulBallOut, true},
    ModeName{"back_pass_", PlayMode::BackPass, true},
    ModeName{"catch_fault_", PlayMode::CatchFault, true},
    ModeName{"indirect_free_kick_", PlayMode::IndirectFreeKick, false},
    ModeName{"penalty_setup_", PlayMode::PenaltySetup, false},
    ModeName{"penalty_ready_", PlayMode::PenaltyReady, false},
    ModeName{"penalty_taken_", PlayMode::PenaltyTaken, false},
    ModeName{"penalty_miss_", PlayMode::PenaltyMiss, false},
    ModeName{"penalty_score_", PlayMode::PenaltyScore, false},
    ModeName{"illegal_defense_", PlayMode::IllegalDefense, true},
};

Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

}  // namespace

GameMode parseGameMode(std::string_view msg) {
    if (msg == "before_kick_off") return {PlayMode::BeforeKickOff, std::nullopt};
    if (msg == "time_over") return {PlayMode::TimeOver, std::nullopt};
    if (msg == "play_on") return {PlayMode::PlayOn, std::nullopt};
    if (msg == "drop_ball") return {PlayMode::DropBall, std::nullopt};
    if (msg == "first_half_over") return {PlayMode::FirstHalfOver, std::nullopt};
    if (msg == "pause") return {PlayMode::Pause, std::nullopt};
    if (msg == "human_judge") return {PlayMode::HumanJudge, std::nullopt};
    // goal_l_N: the left team scored, the right team kicks off (Referee::awardGoal).
    if (msg.starts_with("goal_l") && !msg.starts_with("goal_kick")) {
        return {PlayMode::AfterGoal, Side::Right};
    }
    if (msg.starts_with("goal_r")) return {PlayMode::AfterGoal, Side::Left};
    for (const ModeName& m : kModes) {
        if (msg.size() == m.stem.size() + 1 && msg.starts_with(m.stem)) {
            const char c = msg.back();
            if (c != 'l' && c != 'r') break;
            const Side named = c == 'l' ? Side::Left : Side::Right;
            return {m.mode, m.names_offender ? other(named) : named};
        }
    }
    return {PlayMode::Unknown, std::nullopt};
}

bool isPlayOn(PlayMode m) { return m == PlayMode::PlayOn || m == PlayMode::DropBall; }

bool isPenaltyMode(PlayMode m) {
    return m == PlayMode::PenaltySetup || m == PlayMode::PenaltyReady ||
           m == PlayMode::PenaltyTaken || m == PlayMode::PenaltyMiss ||
           m == PlayMode::PenaltyScore || m == PlayMode::PenaltyKick;
}

bool isSetPlay(PlayMode m) {
    switch (m) {
        case PlayMode::KickOff:
        case PlayMode::KickIn:
        case PlayMode::FreeKick:
        case PlayMode::CornerKick:
        case PlayMode::GoalKick:
        case PlayMode::IndirectFreeKick:
        case PlayMode::Offside:
        case PlayMode::FoulCharge:
        case PlayMode::FoulPush:
        case PlayMode::FoulMultipleAttack:
        case PlayMode::FoulBallOut:
        case PlayMode::BackPass:
        case PlayMode::FreeKickFault:
        case PlayMode::CatchFault:
        case PlayMode::IllegalDefense:
            return true;
        default:
            return false;
    }
}

bool kicksForbidden(PlayMode m) {
    // Player::kick: KICK_FAULT in these modes (model §5.1).
    switch (m) {
        case PlayMode::BeforeKickOff:
        case PlayMode::AfterGoal:
        case PlayMode::Offside:
        case PlayMode::IllegalDefense:
        case PlayMode::FoulCharge:
        case PlayMode::FoulPush:
        case PlayMode::BackPass:
        case PlayMode::FreeKickFault:
        case PlayMode::CatchFault:
        case PlayMode::TimeOver:
            return true;
        default:
            return false;
    }
}

}  // namespace rc2d::team
