// SPDX-License-Identifier: MIT
#pragma once
// The pitch's dimensions, which rcssserver 19 hard-codes (they are constants, not server
// parameters; rcssserver-model.md §0): the one table every layer reads. World frame: the
// centre spot at (0, 0), the left goal at x = -kHalfLength, "top" at y < 0.

#include <cmath>

#include "sim/geom/vec2.h"

namespace rc2d::pitch {

inline constexpr double kHalfLength = 52.5;         ///< m, centre spot to goal line
inline constexpr double kHalfWidth = 34.0;          ///< m, centre spot to touch line
inline constexpr double kMargin = 5.0;              ///< m, the field clamp and outer flags beyond the lines
inline constexpr double kPenaltyAreaLength = 16.5;  ///< m, from the goal line
inline constexpr double kPenaltyAreaWidth = 40.32;  ///< m, across
inline constexpr double kGoalAreaLength = 5.5;      ///< m
inline constexpr double kGoalAreaWidth = 18.32;     ///< m
inline constexpr double kGoalPostRadius = 0.06;     ///< m, ServerParam::goalPostRadius

/// Whether p lies in the penalty area of the goal at x = -kHalfLength (in a team's own frame:
/// its own penalty area).
inline bool inLeftPenaltyArea(geom::Vec2 p) {
    return p.x < -kHalfLength + kPenaltyAreaLength && std::abs(p.y) < kPenaltyAreaWidth / 2.0;
}

}  // namespace rc2d::pitch
