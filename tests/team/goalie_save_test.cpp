// SPDX-License-Identifier: MIT
// The goalie's save on shots on target, closed loop: the team brain decides on a view
// made from the exact physics state, its body command is stepped through physics, and the
// save counts only when the brain sends a catch while the ball is truly catchable, before the
// ball crosses the goal line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>
#include <variant>

#include "sim/physics/rng.h"
#include "skills/intercept/sim.h"
#include "team/goalie_geometry.h"
#include "team/goalie_save.h"
#include "team/team_brain.h"
#include "team_fixture.h"

namespace rc2d::team {
namespace {

using test::defaultModel;
using test::makeBrain;
using test::playOnView;

struct Shot {
    Vec2 goalie, goalie_vel;
    double body_deg;
    Vec2 ball, ball_vel;
};

// Cycles until the brain has the ball safe (a catch while it is truly catchable, or a kick
// while it is kickable), or -1 when the ball went in, a catch missed, or the loop ran out.
int closedLoopSave(const physics::Model& m, const Shot& shot) {
    auto brain = makeBrain(m);
    skills::SimState s;
    s.self.pos = shot.goalie;
    s.self.vel = shot.goalie_vel;
    s.self.body_rad = s.self.pending_body_rad = geom::degToRad(shot.body_deg);
    s.self.goalie = true;
    s.self.capacity = m.server.stamina_capacity;
    s.ball.pos = shot.ball;
    s.ball.vel = shot.ball_vel;
    physics::Rng rng(1);
    for (int k = 0; k < 30; ++k) {
        auto v = playOnView(m, 1, s.self.pos, s.ball.pos, s.ball.vel);
        v.time = 200 + k;
        v.self.vel = s.self.vel;
        v.self.body_rad = s.self.body_rad;
        const TeamAction a = brain.decide(v);
        if (std::holds_alternative<physics::Catch>(a.body)) {
            // The server's rule: the ball inside catchable_area_l (1.2 m for type 0) in the
            // direction of the catch, which may point at most 90 deg off the body.
            return ballCatchable(s.self, s.ball, 1.2) ? k : -1;
        }
        if (std::holds_alternative<physics::Kick>(a.body)) {
            return skills::SimState{s.ball, s.self}.kickable(m) ? k : -1;
        }
        s.advance(m, a.body, rng);
        if (s.ball.pos.x < -52.5) return -1;
    }
    return -1;
}

// Shots on target from 8-24 m (2.0-2.9 m/cycle, aimed across the goal mouth), the goalie at
// rest on his guard point facing the ball.
std::vector<Shot> shotGrid() {
    std::vector<Shot> out;
    for (double bx : {-44.0, -40.0, -36.0, -32.0, -28.0}) {
        for (double by : {-12.0, -6.0, 0.0, 6.0, 12.0}) {
            for (double aim : {-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0}) {
                for (double speed : {2.0, 2.5, 2.9}) {
                    const Vec2 ball{bx, by};
                    const Vec2 to = Vec2{-52.5, aim} - ball;
                    const Vec2 g = goalieGuardPoint(ball, 7.01);
                    out.push_back({g, {0.0, 0.0}, geom::radToDeg((ball - g).angleRad()), ball,
                                   to * (speed / to.norm())});
                }
            }
        }
    }
    return out;
}

// Planned is realised: every shot the save planner says can be caught from the start is held
// in the closed loop.
TEST(GoalieSave, EveryPlannedSaveIsMadeInTheClosedLoop) {
    const auto m = defaultModel().noiseFree();
    int planned = 0, saved = 0, planned_saved = 0;
    const auto shots = shotGrid();
    for (const Shot& shot : shots) {
        physics::PlayerState g;
        g.pos = shot.goalie;
        g.body_rad = g.pending_body_rad = geom::degToRad(shot.body_deg);
        g.goalie = true;
        physics::BallState b;
        b.pos = shot.ball;
        b.vel = shot.ball_vel;
        const auto crossing = crossesOurGoal(BallPath{b.pos, b.vel}, 0.94, 7.01, 1.0, 50);
        ASSERT_TRUE(crossing);
        const bool plan = planSave(m, g, b, 1.08, crossing->cycle).has_value();
        const bool held = closedLoopSave(m, shot) >= 0;
        planned += plan;
        saved += held;
        planned_saved += plan && held;
    }
    std::printf("shots %zu, planned %d, held %d, planned and held %d\n", shots.size(), planned,
                saved, planned_saved);
    EXPECT_GT(planned, 0);
    EXPECT_EQ(planned_saved, planned);
}

// The goalie reacts a cycle late (the see after the kick shows the shot): at the guard point
// he holds more shots aimed just inside the posts than on the same bisector 5 m out of the goal
// (where the guard point used to stop).
TEST(GoalieSave, TheGuardPointHoldsMorePostShotsThanFiveMetresOut) {
    const auto m = defaultModel().noiseFree();
    int at_guard = 0, further_out = 0;
    for (double bx : {-44.0, -40.0, -36.0, -32.0}) {
        for (double by : {-10.0, -4.0, 0.0, 4.0, 10.0}) {
            for (double aim : {-6.5, -5.5, 5.5, 6.5}) {
                for (double speed : {2.3, 2.7, 3.0}) {
                    const Vec2 ball{bx, by};
                    const Vec2 to = Vec2{-52.5, aim} - ball;
                    const Vec2 vel = to * (speed / to.norm());
                    // One cycle of the shot before the goalie moves.
                    const Vec2 ball1 = ball + vel;
                    const Vec2 vel1 = vel * m.server.ball_decay;
                    const Vec2 g = goalieGuardPoint(ball, 7.01);
                    const Vec2 dir = (ball - g) / (ball - g).norm();
                    const Vec2 out = g + dir * ((-47.5 - g.x) / dir.x);
                    const double face_g = geom::radToDeg((ball - g).angleRad());
                    const double face_o = geom::radToDeg((ball - out).angleRad());
                    at_guard += closedLoopSave(m, {g, {0.0, 0.0}, face_g, ball1, vel1}) >= 0;
                    further_out += closedLoopSave(m, {out, {0.0, 0.0}, face_o, ball1, vel1}) >= 0;
                }
            }
        }
    }
    std::printf("post shots held: %d at the guard point, %d 5 m out\n", at_guard, further_out);
    EXPECT_GT(at_guard, further_out);
}

// A 20 m shot towards the far post with the goalie in the middle of his goal.
TEST(GoalieSave, LongShotFromTheSide) {
    EXPECT_GE(closedLoopSave(defaultModel().noiseFree(), {{-50.0, 0.0}, {0.0, 0.0}, 0.0, {-32.0, 4.0}, {-2.5, -0.8}}), 1);
}

// The ball moved across (a pass from one wing to the other, 25 m out): the goalie reaches his
// new guard point no later than by either way alone, re-aimed every cycle: dashing at it with
// his body on the ball (side dashes), or turning to it and running.
TEST(GoalieSave, GetsToANewGuardPointNoLaterThanEitherWayAlone) {
    const auto m = defaultModel().noiseFree();
    for (double y : {2.0, 4.0, 8.0, 15.0, 25.0}) {
        const Vec2 old_ball{-30.0, -y}, ball{-30.0, y};
        const Vec2 start = goalieGuardPoint(old_ball, 7.01);
        const Vec2 goal = goalieGuardPoint(ball, 7.01);
        auto run = [&](int way) {  // 0: the brain, 1: dash at it, 2: turn then dash
            auto brain = makeBrain(m);
            skills::SimState s;
            s.self.pos = start;
            s.self.body_rad = s.self.pending_body_rad = (old_ball - start).angleRad();
            s.self.goalie = true;
            s.self.capacity = m.server.stamina_capacity;
            s.ball.pos = ball;
            physics::Rng rng(1);
            bool turned = false;
            for (int k = 0; k < 40; ++k) {
                if ((s.self.pos - goal).norm() <= 0.5) return k;
                physics::BodyCommand cmd;
                if (way == 0) {
                    auto v = playOnView(m, 1, s.self.pos, s.ball.pos);
                    v.time = 300 + k;
                    v.self.vel = s.self.vel;
                    v.self.body_rad = s.self.body_rad;
                    cmd = brain.decide(v).body;
                } else {
                    const double rel = geom::radToDeg(
                        geom::normalizeRad((goal - s.self.pos).angleRad() - s.self.body_rad));
                    if (way == 2 && !turned && std::abs(rel) > 5.0) {
                        cmd = skills::turnOrDash(m, s.self, goal, skills::TurnTolerance{false, geom::degToRad(5.0)});
                    } else {
                        turned = true;
                        cmd = physics::Dash{100.0, way == 1 ? rel : 0.0};
                    }
                }
                s.advance(m, cmd, rng);
            }
            return 40;
        };
        const int brain_k = run(0), dash_k = run(1), turn_k = run(2);
        EXPECT_LE(brain_k, std::min(dash_k, turn_k)) << "ball at y " << y << ": dash " << dash_k
                                                       << ", turn " << turn_k;
    }
}

TEST(GoalieSave, PlanNeedsNoTurnForABallStraightAtHim) {
    const auto m = defaultModel().noiseFree();
    physics::PlayerState g;
    g.pos = {-50.0, 0.0};
    g.goalie = true;
    physics::BallState b;
    b.pos = {-40.0, 0.0};
    b.vel = {-2.0, 0.0};
    const auto plan = planSave(m, g, b, 1.08, 10);
    ASSERT_TRUE(plan);
    // Standing still the ball arrives within reach: 10 m at 2.0 m/cycle decaying by 0.94 is
    // 2.0 + 1.88 + 1.77 + 1.66 + 1.56 = 8.87 m after five cycles, 8.9 m from 9.0 needed.
    EXPECT_LE(plan->cycle, 6);
    EXPECT_FALSE(std::holds_alternative<physics::Turn>(plan->command));
}

TEST(GoalieSave, NoPlanForABallOutOfReach) {
    const auto m = defaultModel().noiseFree();
    physics::PlayerState g;
    g.pos = {-51.0, 6.0};
    g.goalie = true;
    physics::BallState b;
    b.pos = {-45.0, -6.0};
    b.vel = {-2.8, 0.0};
    // Two cycles to the line, 12 m away: nobody gets there.
    EXPECT_FALSE(planSave(m, g, b, 1.08, 3));
}

TEST(GoalieSave, CatchableOnlyInFrontOfTheBody) {
    physics::PlayerState g;
    g.pos = {-50.0, 0.0};
    g.body_rad = 0.0;
    physics::BallState b;
    b.pos = {-49.0, 0.5};
    EXPECT_TRUE(ballCatchable(g, b, 1.2));
    b.pos = {-50.9, 0.5};  // behind him
    EXPECT_FALSE(ballCatchable(g, b, 1.2));
    b.pos = {-48.7, 0.0};  // too far
    EXPECT_FALSE(ballCatchable(g, b, 1.2));
}

}  // namespace
}  // namespace rc2d::team
