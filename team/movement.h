// SPDX-License-Identifier: MIT
#pragma once

#include "team/team_view.h"
#include "sim/physics/command.h"
#include "sim/physics/model.h"

namespace rc2d::team {

/// The turn command that makes the body face direction dir_rad next cycle, with the moment
/// scaled up for the current speed (Player::turn divides by 1 + inertia_moment * speed).
physics::Turn turnTowards(const physics::Model& m, const SelfView& self, double dir_rad);

/// Turn-then-dash towards target: turns when the body is off by more than the angle the
/// target subtends at `tolerance` (at least 12 deg), else dashes at `power`. NoCommand when
/// already within tolerance (m).
physics::BodyCommand goTo(const physics::Model& m, const SelfView& self, Vec2 target,
                          double tolerance, double power);

/// A dash power that keeps stamina out of the effort/recovery loss zone (model §3.5):
/// `wanted` while stamina is high, at most the type's stamina_inc_max when it is low.
double staminaAwarePower(const physics::Model& m, const SelfView& self, double wanted);

}  // namespace rc2d::team
