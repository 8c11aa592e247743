// SPDX-License-Identifier: MIT
#pragma once

#include "team/team_view.h"
#include "sim/physics/command.h"
#include "sim/physics/model.h"

namespace rc2d::team {

/// The physics state of self (post-step, as the view holds it; the type index clamped into the
/// model's table), for simulating his own moves.
physics::PlayerState playerStateOf(const physics::Model& m, const SelfView& self);

/// The turn command that makes the body face direction dir_rad next cycle, with the moment
/// scaled up for the current speed (Player::turn divides by 1 + inertia_moment * speed).
physics::Turn turnTowards(const physics::Model& m, const SelfView& self, double dir_rad);

/// Turn-then-dash towards target: when the body is off by more than the angle the target
/// subtends at `tolerance` (at least 12 deg) it turns, unless a dash off the body axis gets
/// nearer within two cycles (obliqueDashBeatsTurn); else dashes at `power`. NoCommand when
/// already within tolerance (m).
physics::BodyCommand goTo(const physics::Model& m, const SelfView& self, Vec2 target,
                          double tolerance, double power);

/// Whether dashing off the body axis (at most 60 deg; the dash direction rate makes it slower),
/// re-aimed at the target every cycle, leaves self nearer to it after the run's cycles (2-8)
/// than turning now and then dashing straight. `dir_deg` is the target's angle to the body. A
/// moving target (a dribbler's run) shifts a little every cycle; with turn-then-dash alone,
/// defenders spent half their cycles turning (series match, cycles 1138-1153: eight turns in
/// sixteen cycles).
bool obliqueDashBeatsTurn(const physics::Model& m, const SelfView& self, Vec2 target,
                          double power, double dir_deg);

/// A dash power that keeps stamina out of the effort/recovery loss zone (model §3.5):
/// `wanted` while stamina is high, at most the type's stamina_inc_max when it is low.
double staminaAwarePower(const physics::Model& m, const SelfView& self, double wanted);

/// How urgently a player moves; the dash power follows from it and the stamina.
enum class Effort {
    Sprint,   ///< chasing, pressing, goal-side recovery: full power unless nearly exhausted
    Normal,   ///< positioning: what the stamina recovers per cycle and a bit more
    Recover,  ///< nothing urgent: below the recovery rate, so stamina comes back
};

/// The dash power for an effort (helios-style): Sprint 100 until the stamina nears the level
/// where effort starts to drop (then the type's stamina_inc_max); Normal 1.5 x the recovery per
/// cycle (capped at 100), and the recovery rate only once the stamina is below half; Recover
/// half the recovery rate.
double dashPowerFor(const physics::Model& m, const SelfView& self, Effort effort);

/// One dash without turning (any direction the server allows, 5-degree steps) that brings
/// `self` nearest to `target` next cycle, power at most `max_power` and less near the target.
/// NoCommand within `tolerance` (m). For short moves where a turn would waste a cycle.
physics::BodyCommand omniDashTo(const physics::Model& m, const SelfView& self, Vec2 target,
                                double tolerance, double max_power);

/// goTo for far targets, omniDashTo for near ones (within `omni_radius` m) or when the body
/// should keep facing where it faces (the goalie).
physics::BodyCommand moveTo(const physics::Model& m, const SelfView& self, Vec2 target,
                            double tolerance, double power, double omni_radius);

}  // namespace rc2d::team
