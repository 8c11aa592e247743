// SPDX-License-Identifier: MIT
#include "team/defense.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include "sim/pitch/dimensions.h"

namespace rc2d::team {
namespace {
constexpr Vec2 kOwnGoal{-pitch::kHalfLength, 0.0};
}

Vec2 markPoint(Vec2 opp, Vec2 ball, double distance) {
    const Vec2 to_goal = kOwnGoal - opp;
    const Vec2 to_ball = ball - opp;
    Vec2 dir = to_goal.norm() > 1e-6 ? to_goal / to_goal.norm() : Vec2{-1.0, 0.0};
    if (to_ball.norm() > 1e-6) dir = dir * 0.75 + (to_ball / to_ball.norm()) * 0.25;
    if (dir.norm() < 1e-6) dir = {-1.0, 0.0};
    return opp + dir / dir.norm() * distance;
}

Vec2 blockPoint(Vec2 ball, double distance) {
    const Vec2 to_goal = kOwnGoal - ball;
    if (to_goal.norm() <= distance) return (ball + kOwnGoal) * 0.5;
    return ball + to_goal / to_goal.norm() * distance;
}

std::optional<DribbleMeet> meetDribbler(const ReachModel& reach, const Mover& mover, Vec2 ball,
                                        double dribble_speed, double ahead, int horizon) {
    const Vec2 to_goal = kOwnGoal - ball;
    const double length = to_goal.norm();
    if (length < 1e-6) return std::nullopt;
    const Vec2 u = to_goal / length;
    // The dribbler stops short of the goal to shoot: the run ends a few metres before it.
    const double run_max = std::max(0.0, length - ahead - 3.0);
    for (int t = 0; t <= horizon; ++t) {
        const Vec2 p = ball + u * (std::min(dribble_speed * t, run_max) + ahead);
        if (reach.cyclesToPoint(mover, p, 0.5) <= t) return DribbleMeet{p, t};
    }
    return std::nullopt;
}

std::vector<MarkAssignment> assignMarks(const TeamView& own,
                                        const std::vector<MarkCandidate>& candidates,
                                        std::optional<int> ball_holder, double max_x,
                                        double max_reach) {
    std::vector<int> threats;
    for (int i = 0; i < static_cast<int>(own.opponents.size()); ++i) {
        const auto& o = own.opponents[static_cast<size_t>(i)];
        if (o.goalie || o.pos.x > max_x || (ball_holder && *ball_holder == i)) continue;
        threats.push_back(i);
    }
    std::sort(threats.begin(), threats.end(), [&](int a, int b) {
        const double da = (own.opponents[static_cast<size_t>(a)].pos - kOwnGoal).norm();
        const double db = (own.opponents[static_cast<size_t>(b)].pos - kOwnGoal).norm();
        return da < db || (da == db && a < b);
    });
    std::vector<MarkAssignment> out;
    std::vector<bool> used(candidates.size(), false);
    for (int i : threats) {
        const auto& o = own.opponents[static_cast<size_t>(i)];
        const Vec2 p = markPoint(o.pos, own.ball.pos, 1.5);
        int best = -1;
        double best_d = max_reach;
        for (size_t k = 0; k < candidates.size(); ++k) {
            if (used[k]) continue;
            const double d = (candidates[k].slot - p).norm();
            if (d < best_d || (d == best_d && best >= 0 && candidates[k].unum < candidates[static_cast<size_t>(best)].unum)) {
                best_d = d;
                best = static_cast<int>(k);
            }
        }
        if (best < 0) continue;
        used[static_cast<size_t>(best)] = true;
        out.push_back({candidates[static_cast<size_t>(best)].unum, i, p});
    }
    return out;
}

}  // namespace rc2d::team
