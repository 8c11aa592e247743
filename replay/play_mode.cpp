// SPDX-License-Identifier: MIT
#include "replay/play_mode.h"

namespace rc2d::replay {

std::optional<PlayMode> playModeFromString(std::string_view s) {
    const PlayMode m = net::playModeFromString(s);
    if (m == PlayMode::Unknown) return std::nullopt;
    return m;
}

std::string_view toString(PlayMode m) { return net::playModeName(m); }

bool isStoppageMode(PlayMode m) {
    // Stadium::step(): these modes run the motion update but do not advance the time.
    switch (m) {
        case PlayMode::AfterGoalL: case PlayMode::AfterGoalR:
        case PlayMode::OffsideL: case PlayMode::OffsideR:
        case PlayMode::FoulChargeL: case PlayMode::FoulChargeR:
        case PlayMode::FoulPushL: case PlayMode::FoulPushR:
        case PlayMode::BackPassL: case PlayMode::BackPassR:
        case PlayMode::FreeKickFaultL: case PlayMode::FreeKickFaultR:
        case PlayMode::CatchFaultL: case PlayMode::CatchFaultR:
        case PlayMode::IllegalDefenseL: case PlayMode::IllegalDefenseR:
            return true;
        default:
            return false;
    }
}

}  // namespace rc2d::replay
