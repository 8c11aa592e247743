// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "net/protocol/commands.h"
#include "sim/physics/command.h"
#include "worldmodel/world_model.h"

namespace rc2d::agent {

/// One cycle's commands: one body command, a turn_neck and a view change, all legal for the
/// current play mode and within the server's ranges.
struct Decision {
    physics::PlayerCommands commands;
    std::optional<net::ChangeView> view;
    const char* intent = "";  ///< for the log
};

/// Which view width the player keeps (Auto: normal, wide while searching for the ball).
enum class ViewPolicy { Auto, Narrow, Normal, Wide };

/// Memory the simple behaviour keeps between cycles.
struct BehaviorMemory {
    int last_catch_time = -100;
    int last_move_time = -100;
};

/// The simple behaviour of issue 3: move to the kick-off position before kick-off, go to the
/// ball if we are the closest teammate (else hold a formation position), kick towards the
/// opponent goal when kickable; the goalie guards the goal and catches. The neck keeps the
/// ball in view. `slot` is the formation number (1..11).
Decision decide(const wm::WorldModel& wm, int slot, ViewPolicy view, BehaviorMemory& memory);

}  // namespace rc2d::agent
