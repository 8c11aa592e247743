// SPDX-License-Identifier: MIT
// The look planner against hand-worked cases of the server's view rules (rcssserver-model.md
// §9.4: synch see intervals narrow 1, normal 2, wide 3; cones ±30/±60/±90 degrees; the neck
// within ±90 degrees of the body; VisualSenderPlayerV1::sendVisual's counter).
#include "agent/perception.h"

#include <gtest/gtest.h>

#include <cmath>

#include "see_synth.h"

namespace {

using rc2d::agent::LookPlanner;
using rc2d::agent::ViewRules;
using rc2d::geom::degToRad;
using rc2d::geom::normalizeRad;
using rc2d::geom::radToDeg;
using rc2d::geom::Vec2;
using rc2d::wm::WorldModel;
namespace net = rc2d::net;
namespace physics = rc2d::physics;

net::SenseBody senseBody(int time, net::ViewWidth w, double head_deg = 0.0) {
    net::SenseBody sb;
    sb.time = time;
    sb.stamina = 8000;
    sb.effort = 1;
    sb.view_width = w;
    sb.head_angle_deg = head_deg;
    return sb;
}

WorldModel startAt(Vec2 pos, double body_deg, net::ViewWidth w) {
    WorldModel wm;
    net::InitReply init;
    init.side = net::Side::Left;
    init.unum = 2;
    init.play_mode = net::PlayMode::PlayOn;
    wm.onInit(init, "Us", false);
    wm.onSenseBody(senseBody(0, w));
    wm.onSee(rc2d::wm::test::synthSee(pos, degToRad(body_deg), ViewRules::halfAngleDeg(w)));
    return wm;
}

/// A see at cycle t from (pos, body + neck), with the ball at `ball` if it is in the cone.
net::See seeWithBall(int time, Vec2 pos, double head_deg, net::ViewWidth w,
                     std::optional<Vec2> ball) {
    net::See see = rc2d::wm::test::synthSee(pos, degToRad(head_deg), ViewRules::halfAngleDeg(w));
    see.time = time;
    if (ball) {
        const Vec2 rel = *ball - pos;
        net::SeenBall b;
        b.obs.dist = rc2d::wm::test::seenDist(rel.norm(), 0.1);
        b.obs.dir_deg = std::rint(radToDeg(normalizeRad(rel.angleRad() - degToRad(head_deg))));
        b.obs.dist_change = 0.0;
        b.obs.dir_change = 0.0;
        see.ball = b;
    }
    return see;
}

// sendVisual counts cycles since the last see and sends once the count reaches the interval
// of the width in force: after a see at t, narrow sees at t+1, normal at t+2, wide at t+3;
// a width change does not reset the count.
TEST(ViewRules, NextSeeFollowsTheServersCounter) {
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Narrow, 10, 10), 11);
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Normal, 10, 10), 12);
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Wide, 10, 10), 13);
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Wide, 10, 9), 12);
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Wide, 10, 5), 11);
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Normal, 10, 9), 11);
    // Before the first see: the next cycle, whatever the width.
    EXPECT_EQ(ViewRules::nextSee(net::ViewWidth::Wide, 10, std::nullopt), 11);
}

// A ball seen 40 degrees to the left of the body, the player at rest: the next see holds it in
// the narrow cone with the neck at +40, and narrow gives that see next cycle.
TEST(LookPlanner, TracksTheBallWithTheNarrowestConeThatHoldsIt) {
    WorldModel wm = startAt({0, 0}, 0.0, net::ViewWidth::Normal);
    const Vec2 ball = Vec2::polar(10.0, degToRad(40.0));
    wm.onSee(seeWithBall(0, {0, 0}, 0.0, net::ViewWidth::Normal, ball));
    ASSERT_TRUE(wm.ball().known);
    LookPlanner look;
    look.observe(wm);
    ASSERT_FALSE(look.ballLost(wm));
    const auto cmd = look.plan(wm, physics::Turn{0.0});
    ASSERT_TRUE(cmd.view.has_value());
    EXPECT_EQ(*cmd.view, net::ViewWidth::Narrow);
    ASSERT_TRUE(cmd.turn_neck_deg.has_value());
    EXPECT_NEAR(*cmd.turn_neck_deg, 40.0, 1.0);
}

// The neck is aimed for the body the command gives: a turn of 60 at rest (type 0, no noise)
// puts the body at 60, so the ball at 40 needs the neck at -20.
TEST(LookPlanner, AimsTheNeckForTheBodyOfTheCommandSent) {
    WorldModel wm = startAt({0, 0}, 0.0, net::ViewWidth::Normal);
    const Vec2 ball = Vec2::polar(10.0, degToRad(40.0));
    wm.onSee(seeWithBall(0, {0, 0}, 0.0, net::ViewWidth::Normal, ball));
    LookPlanner look;
    look.observe(wm);
    const auto cmd = look.plan(wm, physics::Turn{60.0});
    ASSERT_TRUE(cmd.turn_neck_deg.has_value());
    EXPECT_NEAR(*cmd.turn_neck_deg, -20.0, 1.0);
}

// A ball 150 degrees off the body: the neck reaches 90, so narrow (90 + 30) and normal
// (90 + 60, the cone is open) cannot hold it; wide (90 + 90) can.
TEST(LookPlanner, WidensTheViewWhenTheNeckCannotReach) {
    WorldModel wm = startAt({0, 0}, 0.0, net::ViewWidth::Normal);
    // Seen with the neck at +90 so that the ball is in that cone.
    physics::PlayerCommands c;
    c.turn_neck_deg = 90.0;
    wm.onCommandsSent(c);
    wm.onSenseBody(senseBody(1, net::ViewWidth::Normal, 90.0));
    const Vec2 ball = Vec2::polar(10.0, degToRad(150.0));
    wm.onSee(seeWithBall(1, {0, 0}, 90.0, net::ViewWidth::Normal, ball));
    ASSERT_TRUE(wm.ball().known);
    LookPlanner look;
    look.observe(wm);
    const auto cmd = look.plan(wm, physics::Turn{0.0});
    ASSERT_TRUE(cmd.view.has_value());
    EXPECT_EQ(*cmd.view, net::ViewWidth::Wide);
    EXPECT_FALSE(cmd.turn_neck_deg.has_value());  // already at +90
}

// Searching: the cone of the last see (normal, head 0: -60..60) showed no ball. The next look
// must show directions outside it, and the neck alone can do that (NeckFirst: no body turn).
TEST(LookPlanner, SearchLooksWhereItHasNotLooked) {
    WorldModel wm = startAt({0, 0}, 0.0, net::ViewWidth::Normal);
    LookPlanner look(rc2d::agent::ViewPolicy::Auto, rc2d::agent::SearchBody::NeckFirst);
    look.observe(wm);
    ASSERT_TRUE(look.ballLost(wm));
    EXPECT_FALSE(look.searchTurn(wm).has_value());
    const auto cmd = look.plan(wm, physics::Turn{0.0});
    ASSERT_TRUE(cmd.turn_neck_deg.has_value());
    // At least half of the new cone lies outside the old one (|neck| >= 60 for any width).
    EXPECT_GE(std::abs(*cmd.turn_neck_deg), 60.0);
}

// Once every direction the neck can reach (body ± 150 with normal sees at -90, 0, +90) has
// been looked at since the ball was lost, only the back is left: the body turns to it.
TEST(LookPlanner, TurnsTheBodyOnlyWhenTheNeckCannotReach) {
    WorldModel wm = startAt({0, 0}, 0.0, net::ViewWidth::Normal);
    LookPlanner look(rc2d::agent::ViewPolicy::Auto, rc2d::agent::SearchBody::NeckFirst);
    look.observe(wm);
    double neck = 0.0;
    int t = 1;
    for (double want : {90.0, -90.0}) {
        physics::PlayerCommands c;
        c.turn_neck_deg = want - neck;
        wm.onCommandsSent(c);
        neck = want;
        wm.onSenseBody(senseBody(t, net::ViewWidth::Normal, neck));
        wm.onSee(seeWithBall(t, {0, 0}, neck, net::ViewWidth::Normal, std::nullopt));
        look.observe(wm);
        ++t;
    }
    const auto turn = look.searchTurn(wm);
    ASSERT_TRUE(turn.has_value());
    EXPECT_GE(std::abs(turn->moment_deg), 150.0);
}

// FaceTheLook: the body turns toward the nearest look not yet taken (a narrow cone just
// outside the last one: its centre at ±90), and the neck then has (almost) nothing to do.
TEST(LookPlanner, FaceTheLookTurnsTheBodyToTheNextLook) {
    WorldModel wm = startAt({0, 0}, 0.0, net::ViewWidth::Normal);
    LookPlanner look;
    look.observe(wm);
    const auto turn = look.searchTurn(wm);
    ASSERT_TRUE(turn.has_value());
    EXPECT_NEAR(std::abs(turn->moment_deg), 90.0, 1.0);  // at rest: the moment is the turn
    const auto cmd = look.plan(wm, *turn);
    EXPECT_LE(std::abs(cmd.turn_neck_deg.value_or(0.0)), 5.0);
    EXPECT_EQ(cmd.view.value_or(net::ViewWidth::Normal), net::ViewWidth::Narrow);
}

}  // namespace
