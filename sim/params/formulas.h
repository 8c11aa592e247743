// SPDX-License-Identifier: MIT
#pragma once
// The server formulas that need only the parameters (rcssserver 19 player.cpp, leg.cpp,
// heteroplayer.cpp), written once. Physics builds its step on them and every other layer
// calls them (or the physics helpers in sim/physics/formulas.h built on them); nobody
// re-derives them. Units: power in server power units, acceleration in m/cycle^2, speed in
// m/cycle, angles in radians unless named _deg.

#include <algorithm>

#include "sim/params/player_type.h"
#include "sim/params/server_params.h"

namespace rc2d::params {

/// Magnitude of a leg's dash acceleration before slowness and clamps, in the server's order of
/// operations (Leg::calcDashAccel: |effort * power * dir_rate * dash_power_rate|, signed here).
inline double dashAccelMagnitude(const PlayerType& type, double effort, double power, double dir_rate) {
    return effort * power * dir_rate * type.dash_power_rate;
}

/// Dash acceleration of `power` straight ahead at `effort` (dir_rate 1).
inline double dashPowerAccel(const PlayerType& type, double power, double effort) {
    return dashAccelMagnitude(type, effort, power, 1.0);
}

/// The largest acceleration one dash can give at `effort`: max_dash_power * dash_power_rate *
/// effort, capped at player_accel_max (Player::dash, MPObject::_inc's accel clamp).
inline double maxDashAccel(const ServerParams& sp, const PlayerType& type, double effort) {
    return std::min(dashPowerAccel(type, sp.max_dash_power, effort), sp.player_accel_max);
}

/// The damping of a turn at `speed` (m/cycle, post-decay): 1 + inertia_moment * speed; the body
/// turns by moment / this (Player::turn).
inline double turnDivisor(const PlayerType& type, double speed) { return 1.0 + type.inertia_moment * speed; }

/// The body turn (rad) a turn moment of `moment_rad` gives at `speed` (Player::turn, no noise).
inline double turnAngle(const PlayerType& type, double speed, double moment_rad) {
    return moment_rad / turnDivisor(type, speed);
}

/// The turn moment (same unit as angle) that turns the body by `angle` at `speed`: the inverse
/// of turnAngle, before the [minmoment, maxmoment] clamp.
inline double turnMomentFor(const PlayerType& type, double speed, double angle) {
    return angle * turnDivisor(type, speed);
}

/// Kick power rate for a ball at `dir_diff_rad` (|angle from the body|) and `dist_ball` (gap
/// between the ball's and the player's edges, m): kick_power_rate * (1 - 0.25 dir_diff/pi -
/// 0.25 dist_ball/kickable_margin) (Player::kick).
double kickPowerRate(const PlayerType& type, double dir_diff_rad, double dist_ball);

/// The stamina at or below which effort starts to drop (effort_dec_thr * stamina_max;
/// Player::updateStamina), never to come back fully within a half.
inline double effortDropStamina(const ServerParams& sp) { return sp.effort_dec_thr * sp.stamina_max; }

/// The stamina at or below which recovery drops for the rest of the half (recover_dec_thr *
/// stamina_max; Player::updateStamina).
inline double recoveryDropStamina(const ServerParams& sp) { return sp.recover_dec_thr * sp.stamina_max; }

/// The stamina at or above which effort rises again (effort_inc_thr * stamina_max).
inline double effortRiseStamina(const ServerParams& sp) { return sp.effort_inc_thr * sp.stamina_max; }

/// player_size + kickable_margin + ball_size (Player::kickableArea).
inline double kickableArea(const ServerParams& sp, const PlayerType& type) {
    return type.player_size + type.kickable_margin + sp.ball_size;
}

}  // namespace rc2d::params
