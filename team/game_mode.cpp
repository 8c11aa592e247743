// SPDX-License-Identifier: MIT
// The server's play modes (sim/physics/play_mode.h) mapped to the restart they lead to.
#include "team/team_view.h"

namespace rc2d::team {
namespace {

Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

}  // namespace

GameMode gameModeOf(physics::PlayMode m) {
    using P = physics::PlayMode;
    // `favours`: the suffix names the team that takes the restart; `offence`: it names the
    // offender and the other team takes it (placeBall(PM_OffSide_Left, RIGHT, ...)).
    const auto favours = [](ModeKind k, Side s) { return GameMode{k, s}; };
    const auto offence = [](ModeKind k, Side s) { return GameMode{k, other(s)}; };
    constexpr Side L = Side::Left;
    constexpr Side R = Side::Right;
    switch (m) {
        case P::BeforeKickOff: return {ModeKind::BeforeKickOff, std::nullopt};
        case P::TimeOver: return {ModeKind::TimeOver, std::nullopt};
        case P::PlayOn: return {ModeKind::PlayOn, std::nullopt};
        case P::DropBall: return {ModeKind::DropBall, std::nullopt};
        case P::FirstHalfOver: return {ModeKind::FirstHalfOver, std::nullopt};
        case P::Pause: return {ModeKind::Pause, std::nullopt};
        case P::HumanJudge: return {ModeKind::HumanJudge, std::nullopt};
        // goal_l: the left team scored, the right team kicks off (Referee::awardGoal).
        case P::AfterGoalL: return offence(ModeKind::AfterGoal, L);
        case P::AfterGoalR: return offence(ModeKind::AfterGoal, R);
        case P::KickOffL: return favours(ModeKind::KickOff, L);
        case P::KickOffR: return favours(ModeKind::KickOff, R);
        case P::KickInL: return favours(ModeKind::KickIn, L);
        case P::KickInR: return favours(ModeKind::KickIn, R);
        case P::FreeKickL: return favours(ModeKind::FreeKick, L);
        case P::FreeKickR: return favours(ModeKind::FreeKick, R);
        case P::CornerKickL: return favours(ModeKind::CornerKick, L);
        case P::CornerKickR: return favours(ModeKind::CornerKick, R);
        case P::GoalKickL: return favours(ModeKind::GoalKick, L);
        case P::GoalKickR: return favours(ModeKind::GoalKick, R);
        case P::PenaltyKickL: return favours(ModeKind::PenaltyKick, L);
        case P::PenaltyKickR: return favours(ModeKind::PenaltyKick, R);
        case P::IndFreeKickL: return favours(ModeKind::IndirectFreeKick, L);
        case P::IndFreeKickR: return favours(ModeKind::IndirectFreeKick, R);
        case P::PenaltySetupL: return favours(ModeKind::PenaltySetup, L);
        case P::PenaltySetupR: return favours(ModeKind::PenaltySetup, R);
        case P::PenaltyReadyL: return favours(ModeKind::PenaltyReady, L);
        case P::PenaltyReadyR: return favours(ModeKind::PenaltyReady, R);
        case P::PenaltyTakenL: return favours(ModeKind::PenaltyTaken, L);
        case P::PenaltyTakenR: return favours(ModeKind::PenaltyTaken, R);
        case P::PenaltyMissL: return favours(ModeKind::PenaltyMiss, L);
        case P::PenaltyMissR: return favours(ModeKind::PenaltyMiss, R);
        case P::PenaltyScoreL: return favours(ModeKind::PenaltyScore, L);
        case P::PenaltyScoreR: return favours(ModeKind::PenaltyScore, R);
        case P::OffsideL: return offence(ModeKind::Offside, L);
        case P::OffsideR: return offence(ModeKind::Offside, R);
        case P::FoulChargeL: return offence(ModeKind::FoulCharge, L);
        case P::FoulChargeR: return offence(ModeKind::FoulCharge, R);
        case P::FoulPushL: return offence(ModeKind::FoulPush, L);
        case P::FoulPushR: return offence(ModeKind::FoulPush, R);
        case P::FoulMultipleAttackL: return offence(ModeKind::FoulMultipleAttack, L);
        case P::FoulMultipleAttackR: return offence(ModeKind::FoulMultipleAttack, R);
        case P::FoulBallOutL: return offence(ModeKind::FoulBallOut, L);
        case P::FoulBallOutR: return offence(ModeKind::FoulBallOut, R);
        case P::BackPassL: return offence(ModeKind::BackPass, L);
        case P::BackPassR: return offence(ModeKind::BackPass, R);
        case P::FreeKickFaultL: return offence(ModeKind::FreeKickFault, L);
        case P::FreeKickFaultR: return offence(ModeKind::FreeKickFault, R);
        case P::CatchFaultL: return offence(ModeKind::CatchFault, L);
        case P::CatchFaultR: return offence(ModeKind::CatchFault, R);
        case P::IllegalDefenseL: return offence(ModeKind::IllegalDefense, L);
        case P::IllegalDefenseR: return offence(ModeKind::IllegalDefense, R);
        // Announced when the goalie catches; the mode itself becomes free_kick_l/r.
        case P::GoalieCatchBallL:
        case P::GoalieCatchBallR:
        case P::Unknown: return {ModeKind::Unknown, std::nullopt};
    }
    return {ModeKind::Unknown, std::nullopt};
}

bool isPlayOn(ModeKind m) { return m == ModeKind::PlayOn || m == ModeKind::DropBall; }

bool isPenaltyMode(ModeKind m) {
    return m == ModeKind::PenaltySetup || m == ModeKind::PenaltyReady ||
           m == ModeKind::PenaltyTaken || m == ModeKind::PenaltyMiss ||
           m == ModeKind::PenaltyScore || m == ModeKind::PenaltyKick;
}

bool isSetPlay(ModeKind m) {
    switch (m) {
        case ModeKind::KickOff:
        case ModeKind::KickIn:
        case ModeKind::FreeKick:
        case ModeKind::CornerKick:
        case ModeKind::GoalKick:
        case ModeKind::IndirectFreeKick:
        case ModeKind::Offside:
        case ModeKind::FoulCharge:
        case ModeKind::FoulPush:
        case ModeKind::FoulMultipleAttack:
        case ModeKind::FoulBallOut:
        case ModeKind::BackPass:
        case ModeKind::FreeKickFault:
        case ModeKind::CatchFault:
        case ModeKind::IllegalDefense:
            return true;
        default:
            return false;
    }
}

bool kicksForbidden(ModeKind m) {
    // Player::kick: KICK_FAULT in these modes (model §5.1).
    switch (m) {
        case ModeKind::BeforeKickOff:
        case ModeKind::AfterGoal:
        case ModeKind::Offside:
        case ModeKind::IllegalDefense:
        case ModeKind::FoulCharge:
        case ModeKind::FoulPush:
        case ModeKind::BackPass:
        case ModeKind::FreeKickFault:
        case ModeKind::CatchFault:
        case ModeKind::TimeOver:
            return true;
        default:
            return false;
    }
}

}  // namespace rc2d::team
