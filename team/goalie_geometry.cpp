// SPDX-License-Identifier: MIT
#include "team/goalie_geometry.h"

#include <algorithm>
#include <cmath>
#include "sim/pitch/dimensions.h"

namespace rc2d::team {
namespace {
constexpr double kGoalX = -pitch::kHalfLength;
}

Vec2 goalieGuardPoint(Vec2 ball, double goal_half_width) {
    const Vec2 post_l{kGoalX, -goal_half_width}, post_r{kGoalX, goal_half_width};
    const Vec2 to_l = post_l - ball, to_r = post_r - ball;
    if (to_l.norm() < 1e-6 || to_r.norm() < 1e-6 || ball.x < kGoalX + 0.5) {
        // On or behind our goal line: stand at the near post.
        return {kGoalX + 0.8, std::clamp(ball.y, -goal_half_width + 0.7, goal_half_width - 0.7)};
    }
    const Vec2 ul = to_l / to_l.norm(), ur = to_r / to_r.norm();
    Vec2 bis = ul + ur;
    bis = bis / bis.norm();
    // Half the angle under which the ball sees the goal mouth.
    const double half_angle = 0.5 * std::acos(std::clamp(ul.dot(ur), -1.0, 1.0));
    // On the bisector, s m from the ball, a goalie covers s sin(half_angle) to either side and
    // the shot needs about s / 2.7 cycles to get level with him, in which side dashes carry him
    // about 0.5 m per cycle: stand where 1.2 m of catch reach plus that run covers the angle.
    const double lateral = std::sin(half_angle) - 0.5 / 2.7;
    double s = lateral > 0.02 ? 1.2 / lateral : 100.0;
    // Not behind the goal line, and at most 2 m out of the goal: shots at the posts (4-16 m
    // out, 2.3-3.0 m/cycle, the goalie reacting 1-2 cycles late), stepped through the save
    // planner in the closed loop, were held 60% / 41% of the time (delay 1 / 2) with the goalie
    // up to 5 m out and 67% / 53% with him up to 2 m out; the time he wins for the run
    // outweighs the angle he gives away.
    const double s_line = (kGoalX + 0.5 - ball.x) / bis.x;
    const double s_out = (kGoalX + 2.0 - ball.x) / bis.x;
    s = std::clamp(s, std::max(0.0, s_out), std::max(0.0, s_line));
    Vec2 p = ball + bis * s;
    p.y = std::clamp(p.y, -goal_half_width + 0.3, goal_half_width - 0.3);
    return p;
}

std::optional<GoalLineCrossing> crossesOurGoal(const BallPath& path, double decay,
                                               double goal_half_width, double margin,
                                               int horizon) {
    if (path.vel.x >= -1e-6) return std::nullopt;
    Vec2 prev = path.pos;
    for (int t = 1; t <= horizon; ++t) {
        const Vec2 b = path.at(t, decay);
        if (b.x < kGoalX - 0.085) {
            const double u = (kGoalX - prev.x) / (b.x - prev.x);
            const double y = prev.y + u * (b.y - prev.y);
            if (std::abs(y) <= goal_half_width + margin) return GoalLineCrossing{y, t};
            return std::nullopt;
        }
        if ((b - prev).norm() < 0.02) return std::nullopt;  // it stops short
        prev = b;
    }
    return std::nullopt;
}

}  // namespace rc2d::team
