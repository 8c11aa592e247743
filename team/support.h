// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "team/team_view.h"

namespace rc2d::team {

/// How a teammate without the ball offers himself for a pass (defaults are what the team plays
/// with). Distances in m.
struct SupportOptions {
    double radius = 5.0;        ///< how far from the formation slot he may go
    double step = 2.5;          ///< grid spacing of the candidate points
    double min_pass = 5.0;      ///< shorter passes gain nothing
    double max_pass = 32.0;     ///< longer passes are slow enough to be cut out
    double offside_margin = 0.7;  ///< stay this far onside
};

/// Where a teammate without the ball should stand to receive a pass from `ball` (own frame):
/// of the points on a grid around `slot` (within `radius`), the one whose pass lane from the
/// ball is clearest of opponents (an opponent beside the lane closes in while the ball rolls,
/// so the further along, the wider the lane must be), away from opponents, onside, a little
/// forward, and not far from the slot. `previous`, the point chosen last cycle, wins ties so the
/// run does not zigzag. Pure and deterministic.
Vec2 supportSpot(const TeamView& own, Vec2 slot, Vec2 ball, double offside_x,
                 std::optional<Vec2> previous, const SupportOptions& o = {});

/// The part of supportSpot's score that measures the lane from `ball` to `p`: the smallest
/// margin, over opponents, between an opponent's distance to the lane and what he covers
/// while the ball gets level with him (m; larger is safer, capped at 10).
double passLaneMargin(const TeamView& own, Vec2 ball, Vec2 p);

}  // namespace rc2d::team
