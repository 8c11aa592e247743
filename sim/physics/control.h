// SPDX-License-Identifier: MIT
#pragma once

#include "sim/physics/model.h"
#include "sim/physics/state.h"

namespace rc2d::physics {

// Inverse helpers for planners (added by the intercept engineer, issue 4). They only choose a
// command; its effect is always computed by physics::step(), so planner and simulator agree.

/// The largest body rotation one noise-free (turn maxmoment) gives at the player's current
/// speed, radians >= 0 (Player::turn: moment / (1 + inertia_moment * |v|)).
double maxTurnRad(const Model& model, const PlayerState& self);

/// The turn moment in degrees (clamped to [minmoment, maxmoment]) whose noise-free effect is
/// the body rotation delta_rad (normalised to [-pi, pi]), or the largest turn towards it.
double turnMomentDegFor(const Model& model, const PlayerState& self, double delta_rad);

/// Upper bound on the acceleration one dash can add, m/cycle^2: max_dash_power *
/// dash_power_rate * effort_max of the type, clamped to player_accel_max (Player::dash).
double maxDashAccel(const Model& model, const PlayerState& self);

}  // namespace rc2d::physics
