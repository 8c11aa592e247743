// SPDX-License-Identifier: MIT
#pragma once

#include <span>

#include "worldmodel/physics/command.h"
#include "worldmodel/physics/model.h"
#include "worldmodel/physics/rng.h"
#include "worldmodel/physics/state.h"

namespace rc2d::physics {

/// The play-mode facts the step needs. The full referee is not modelled here.
enum class StepMode {
    PlayOn,      ///< motion, collisions move the ball, kicks allowed
    BeforeKickOff,  ///< nothing moves, velocities zeroed, kicks fail
    SetPlay,     ///< motion runs; ball-player overlaps push the player only (not play_on)
};

/// What one server cycle looks like for the physics: the ball, the players (in the server's
/// index order l1..l11, r1..r11) and the commands each sent, commands[i] for players[i].
struct StepInput {
    StepMode mode = StepMode::PlayOn;
};

/// Advances the world by one rcssserver 19 cycle: applies the commands as the server does on
/// receipt (kick/tackle/catch act on the current state, turn/turn_neck set pending angles,
/// dash is stored), then Stadium::step(): dash effects, per-object motion (MPObject::_inc),
/// goal posts, collisions, the field clamp, stamina update. commands.size() must equal
/// players.size(). Pure: all randomness comes from rng.
void step(const Model& model, BallState& ball, std::span<PlayerState> players,
          std::span<const PlayerCommands> commands, Rng& rng, StepInput input = {});

}  // namespace rc2d::physics
