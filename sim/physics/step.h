// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <span>

#include "sim/physics/command.h"
#include "sim/physics/model.h"
#include "sim/physics/play_mode.h"
#include "sim/physics/rng.h"
#include "sim/physics/state.h"

namespace rc2d::physics {

/// The play-mode facts the step needs. The full referee is not modelled here. Server modes:
/// play_on -> PlayOn; before_kick_off -> BeforeKickOff; kick_off_*, kick_in_*, free_kick_*,
/// corner_kick_*, goal_kick_*, indirect_free_kick_*, drop_ball, goalie_catch_ball_* -> SetPlay;
/// after_goal_* (fullstate goal_l / goal_r) -> AfterGoal; catch_fault_*, back_pass_*,
/// free_kick_fault_* -> Fault; offside_*, illegal_defense_*, foul_* -> Stopped
/// (time_over: do not step). stepModeOf() maps the server's play modes.
enum class StepMode {
    PlayOn,      ///< motion, collisions move the ball, kicks allowed
    BeforeKickOff,  ///< nothing moves, velocities zeroed, kicks fail
    SetPlay,     ///< motion runs; ball-player overlaps push the player only (not play_on)
    Stopped,     ///< offside/foul/...: motion as SetPlay, kicks and tackles have no effect
                 ///< (Player::kick, Player::tackle mode lists), a held ball is let go
                 ///< (Stadium::step clearBallCatcher)
    AfterGoal,   ///< as Stopped, and every player's own (move) works (Player::move)
    Fault,       ///< catch_fault/back_pass/free_kick_fault: as Stopped, and FreeKickRef does
                 ///< not clamp the players into the field (FreeKickRef::analyse returns early)
};

/// Kicks, tackles and catches have no effect and the ball is not held (Stopped, AfterGoal, Fault).
inline bool isStopped(StepMode m) {
    return m == StepMode::Stopped || m == StepMode::AfterGoal || m == StepMode::Fault;
}

/// The StepMode of a server play mode (Unknown: SetPlay). The strings stay at the parse
/// boundary (physics::playModeFromString).
StepMode stepModeOf(PlayMode mode);

/// What one server cycle looks like for the physics: the ball, the players (in the server's
/// index order l1..l11, r1..r11) and the commands each sent, commands[i] for players[i].
struct StepInput {
    StepMode mode = StepMode::PlayOn;
    /// The referees run (a normal game, or server::coach_w_referee). Then FreeKickRef clamps
    /// the players into the pitch + 5 m box every cycle and CatchRef turns a successful catch
    /// inside the own penalty area into a held ball (free kick). false = server::coach mode
    /// without referees (the bundled noise-free trace): no clamp, a caught ball is not held.
    bool referees = true;
    /// The ball's position after the previous step (TouchRef::M_prev_ball_pos), for the goal
    /// line test. Unset: the ball's position at the start of this step (no trainer move).
    std::optional<Vec2> prev_ball_pos;
    /// With referees: also the restarts that move the ball or change the play mode (goal,
    /// goal kick, corner, kick-in, drop ball, catch fault, a set play turned into play_on by
    /// its kick; referee.cpp). Off by default, so planners that roll the ball on see it keep
    /// rolling past the lines; the trace replay turns it on for traces with referees.
    bool restarts = false;
};

/// What happened in the step that a caller may need to change the play mode.
struct StepEvents {
    std::optional<int> caught_by;   ///< index of the goalie that caught the ball this cycle
    std::optional<int> punched_by;  ///< index of the goalie whose catch failed in its area (ball punched)
    bool kicked = false;   ///< some kick or tackle accelerated the ball
    StepMode mode_after = StepMode::PlayOn;  ///< after this step's referee calls, else input.mode
    /// The referee (StepInput::referees) changed the play mode in this step: a caught ball
    /// (free kick or catch fault), a goal, a goal kick, corner kick, kick-in or drop ball
    /// (referee.cpp; see docs/physics.md for what is and is not modelled).
    bool mode_changed = false;
    std::optional<double> touch_accel;  ///< strongest touch of the ball this cycle (TouchRef)
};

/// Advances the world by one rcssserver 19 cycle: applies the commands as the server does on
/// receipt (kick/tackle/catch act on the current state, turn/turn_neck set pending angles,
/// dash is stored), then Stadium::step(): dash effects, per-object motion (MPObject::_inc),
/// goal posts, collisions, the field clamp, stamina update. commands.size() must equal
/// players.size(); players may be empty (the ball alone, e.g. for ball-path prediction).
/// Pure: all randomness comes from rng; a Model::noiseFree() step draws nothing. No heap
/// allocation for up to 63 players.
StepEvents step(const Model& model, BallState& ball, std::span<PlayerState> players,
                std::span<const PlayerCommands> commands, Rng& rng, StepInput input = {});

/// Stadium::collisions(): separates overlapping ball/player and player/player pairs at their
/// current positions (midpoint rule, up to 10 passes) and multiplies the velocity of every
/// object that collided by -0.1. The server also runs it right after every trainer or
/// before_kick_off (move), so replays call it after such moves. Sets the collision flags.
/// touches: where the referees' record of who touched the ball goes (none: not recorded).
void resolveCollisions(const Model& model, BallState& ball, std::span<PlayerState> players,
                       StepMode mode, Rng& rng, StepEvents* touches = nullptr);

/// FreeKickRef's Stadium::placePlayersInField(): a player outside |x| <= 57.5, |y| <= 39 is
/// moved to the nearest edge of that box; its velocity is kept.
void clampPlayersIntoField(std::span<PlayerState> players);

}  // namespace rc2d::physics
