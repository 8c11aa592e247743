// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

#include "net/protocol/messages.h"

namespace rc2d::replay {

/// Game logs write the same play-mode names the protocol uses, so the replay shares the
/// protocol's one play-mode table (net/protocol/play_mode.cpp) instead of keeping its own.
using net::PlayMode;

/// The mode for a game-log play-mode string ("play_on", "goal_l", ...); nullopt if unknown.
std::optional<PlayMode> playModeFromString(std::string_view s);
/// The game-log string of a mode ("" for Unknown).
std::string_view toString(PlayMode m);
/// True for the modes in which the server's clock stands still (after_goal, offside, fouls...),
/// so several show frames share one time and count the stoppage cycles instead.
bool isStoppageMode(PlayMode m);

}  // namespace rc2d::replay
