// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "team/reach_model.h"

namespace rc2d::team {

/// Where the goalie waits for a ball at `ball` (own frame, our goal line at x = -52.5): on the
/// bisector of the angle under which the ball sees the goal mouth, further out of the goal the
/// closer the ball is (up to 2 m), never wider than the posts. m.
Vec2 goalieGuardPoint(Vec2 ball, double goal_half_width);

/// Where and when a freely rolling ball crosses our goal line (x = -52.5 - ball radius).
struct GoalLineCrossing {
    double y = 0.0;  ///< m
    int cycle = 0;   ///< cycles from now
};

/// The crossing of our goal line of the ball path within `horizon` cycles, if it gets there
/// with |y| <= goal_half_width + margin.
std::optional<GoalLineCrossing> crossesOurGoal(const BallPath& path, double decay,
                                               double goal_half_width, double margin,
                                               int horizon);

}  // namespace rc2d::team
