// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "sim/geom/vec2.h"
#include "sim/physics/command.h"
#include "sim/physics/model.h"
#include "sim/physics/state.h"

namespace rc2d::team {

/// The goalie's way to a ball on its way into our goal.
struct SavePlan {
    physics::BodyCommand command;  ///< this cycle's body command
    int cycle = 0;                 ///< cycles from now until the ball is catchable
};

/// True when a catch now would hold the ball: it is within `catch_radius` (m) of the goalie
/// and no further than 90 deg off his body (the catch box turns at most that far).
bool ballCatchable(const physics::PlayerState& goalie, const physics::BallState& ball,
                   double catch_radius);

/// The earliest save of the next `last_cycle` cycles. For each cycle t the ball's predicted
/// position then is the aim, and three ways there are stepped through the physics of the
/// goalie and the ball (`model` should be noise-free): dashes straight at the aim in its
/// direction without turning, turning to face it and then dashing forward, and standing.
/// The first cycle at whose start the ball is catchable, and the command that gets there,
/// win; nullopt when no way gets there by last_cycle.
std::optional<SavePlan> planSave(const physics::Model& model, const physics::PlayerState& goalie,
                                 const physics::BallState& ball, double catch_radius,
                                 int last_cycle);

/// The fastest of the same ways (dashes at `target` in its direction, or a turn to face it and
/// forward dashes, at `power`) to within `tolerance` m of a fixed target, stepped through
/// physics; `cycle` is horizon + 1 when neither gets there within `horizon` cycles (the
/// command is then the one that ends nearest). For the goalie, whose side dashes
/// (side_dash_rate) are slow: he turns for a long run across his goal.
SavePlan fastestMove(const physics::Model& model, const physics::PlayerState& self,
                     geom::Vec2 target, double tolerance, double power, int horizon);

}  // namespace rc2d::team
