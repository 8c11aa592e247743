// SPDX-License-Identifier: MIT
// The goalie: positioning between the ball and the goal centre, catching inside the own
// penalty area (never a ball a teammate played last: back_pass), clearing, goal kicks and
// the free kick after a catch.
#include <algorithm>
#include <cmath>

#include "team/brain_cycle.h"
#include "team/movement.h"

namespace rc2d::team::detail {
namespace {

constexpr double kOwnGoalX = -52.5;

// The ball is in our penalty area with a margin for belief errors (CatchRef: a catch outside
// is a catch_fault).
bool ballInOwnArea(Vec2 b) { return b.x < -36.3 && b.x > -52.4 && std::abs(b.y) < 19.9; }

Vec2 guardSpot(Vec2 ball) {
    const Vec2 goal{kOwnGoalX, 0.0};
    const Vec2 d = ball - goal;
    const double dist = d.norm();
    // Further out as the ball comes closer to narrow the angle, but never off the line by
    // more than 7 m, and back on the line when the ball is at the goal mouth.
    const double r = std::clamp(0.12 * dist + 1.0, 1.0, 7.0);
    Vec2 p = dist > 0.1 ? goal + d * (r / dist) : goal + Vec2{1.0, 0.0};
    p.x = std::max(p.x, -51.5);
    p.y = std::clamp(p.y, -6.5, 6.5);
    return p;
}

TeamAction goalieKick(const Cycle& c, KickOptions o) {
    // No dribbling in front of our own goal: a safe pass, else a clearance.
    if (auto pass = c.planner.bestPass(c.v, o); pass && pass->margin >= 3) {
        c.memory.last_touch_ours = true;
        return {pass->command, "goalie_pass"};
    }
    c.memory.last_touch_ours = true;
    return {c.planner.clearance(c.v, o).command, "goalie_clear"};
}

}  // namespace

TeamAction goalieDecision(const Cycle& c) {
    const auto& v = c.v;
    const PlayMode m = v.mode.mode;
    const bool ours = ourRestart(c);

    if (ours && m == PlayMode::GoalKick) {
        if (!c.kickable) {
            const double tol = c.reach.reachRadius(moverOf(v.self)) * 0.6;
            auto cmd = goTo(c.model, v.self, v.ball.pos, tol, 100.0);
            if (!std::holds_alternative<physics::NoCommand>(cmd)) return {cmd, "goalkick_approach"};
            return faceBall(c);
        }
        if (c.memory.mode_cycles < c.options.setplay_wait_cycles) {
            return {physics::NoCommand{}, "setplay_wait"};
        }
        c.memory.setplay_kick_time = v.time;
        auto a = goalieKick(c, kickOptions(c));
        a.intent = "setplay_kick";
        return a;
    }
    if (ours && m == PlayMode::FreeKick && c.kickable && ballInOwnArea(v.ball.pos)) {
        // We hold the ball after a catch: let the field players spread out, then play it.
        if (c.memory.mode_cycles < c.options.goalie_hold_cycles) {
            return {physics::NoCommand{}, "goalie_hold"};
        }
        c.memory.setplay_kick_time = v.time;
        auto a = goalieKick(c, kickOptions(c));
        a.intent = "setplay_kick";
        return a;
    }
    if (!isPlayOn(m) && m != PlayMode::Unknown) {
        // Every other stopped mode: guard the goal.
        return position(c, guardSpot(v.ball.pos), "goalie_guard");
    }

    if (!v.ball.known || v.ball.age > c.options.max_ball_age) return faceBall(c);
    const bool back_pass = c.memory.last_touch_ours.value_or(false);
    if (c.catchable && ballInOwnArea(v.ball.pos) && !back_pass &&
        v.time - c.memory.last_catch_time >= c.model.server.catch_ban_cycle) {
        const double rel =
            geom::normalizeRad((v.ball.pos - v.self.pos).angleRad() - v.self.body_rad);
        if (std::abs(rel) <= geom::kPi / 2) {
            c.memory.last_catch_time = v.time;
            return {physics::Catch{geom::radToDeg(rel)}, "catch"};
        }
    }
    if (c.kickable) return goalieKick(c, kickOptions(c));
    if (c.race.self_is_fastest_mate && c.race.self) {
        const BallPath path{v.ball.pos, v.ball.vel};
        const Vec2 meet = path.at(*c.race.self, c.reach.ballDecay());
        if (ballInOwnArea(meet) || meet.x < -40.0) return intercept(c);
    }
    const Vec2 spot = guardSpot(v.ball.pos);
    const double dist = (spot - v.self.pos).norm();
    if (dist < 0.6) return faceBall(c);
    const double power = v.ball.pos.x < -20.0 ? 100.0 : staminaAwarePower(c.model, v.self, 60.0);
    auto cmd = goTo(c.model, v.self, spot, 0.6, power);
    if (std::holds_alternative<physics::NoCommand>(cmd)) return faceBall(c);
    return {cmd, "goalie_guard"};
}

}  // namespace rc2d::team::detail
