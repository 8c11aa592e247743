// SPDX-License-Identifier: MIT
#include "worldmodel/world_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>

#include "net/protocol/commands.h"
#include "net/protocol/parser.h"
#include "see_synth.h"
#include "worldmodel/accuracy_replay.h"

namespace {

using rc2d::geom::degToRad;
using rc2d::geom::normalizeRad;
using rc2d::geom::radToDeg;
using rc2d::geom::Vec2;
using rc2d::wm::WorldModel;
namespace net = rc2d::net;
namespace physics = rc2d::physics;

net::SenseBody senseBody(int time, double speed = 0.0, double speed_dir = 0.0, double head = 0.0) {
    net::SenseBody sb;
    sb.time = time;
    sb.stamina = 8000;
    sb.effort = 1;
    sb.speed = speed;
    sb.speed_dir_deg = speed_dir;
    sb.head_angle_deg = head;
    return sb;
}

WorldModel localisedAt(Vec2 pos, double body_deg, net::PlayMode mode = net::PlayMode::PlayOn) {
    WorldModel wm;
    net::InitReply init;
    init.side = net::Side::Left;
    init.unum = 7;
    init.play_mode = mode;
    wm.onInit(init, "Us", false);
    wm.onSenseBody(senseBody(0));
    wm.onSee(rc2d::wm::test::synthSee(pos, degToRad(body_deg), 60.0));
    return wm;
}

// Player::turn: the body turns by moment / (1 + inertia_moment * speed); at rest that is the
// full moment (type 0, no noise in the mean).
TEST(WorldModel, TurnSentIsPredictedIntoTheBody) {
    WorldModel wm = localisedAt({-10, 5}, 20.0);
    ASSERT_TRUE(wm.self().localized);
    const double before = radToDeg(wm.self().body_rad);
    EXPECT_NEAR(before, 20.0, 1.0);
    physics::PlayerCommands c;
    c.body = physics::Turn{60.0};
    wm.onCommandsSent(c);
    wm.onSenseBody(senseBody(1));
    EXPECT_NEAR(radToDeg(normalizeRad(wm.self().body_rad)), before + 60.0, 1e-6);
}

// A dash of 100 from rest moves type 0 by 0.6 m and leaves 0.24 m/cycle (§1.4); sense_body
// reports the post-decay speed 0.24 in the head's direction.
TEST(WorldModel, DashSentMovesThePositionByTheReportedVelocity) {
    WorldModel wm = localisedAt({-10, 5}, 0.0);
    const Vec2 p0 = wm.self().pos;
    const double body = wm.self().body_rad;
    physics::PlayerCommands c;
    c.body = physics::Dash{100.0, 0.0};
    wm.onCommandsSent(c);
    wm.onSenseBody(senseBody(1, 0.24, 0.0));
    const Vec2 d = wm.self().pos - p0;
    EXPECT_NEAR(d.norm(), 0.6, 0.01);
    EXPECT_NEAR(normalizeRad(d.angleRad() - body), 0.0, degToRad(1.0));
    EXPECT_NEAR(wm.self().vel.norm(), 0.24, 1e-9);
}

TEST(WorldModel, TurnNeckIsTrackedExactly) {
    WorldModel wm = localisedAt({0, 0}, 0.0);
    physics::PlayerCommands c;
    c.turn_neck_deg = 37.0;
    wm.onCommandsSent(c);
    wm.onSenseBody(senseBody(1, 0, 0, 37.0));
    EXPECT_NEAR(radToDeg(wm.self().neck_rad), 37.0, 1e-9);
    // A neck belief that contradicts the (truncated) sensor is corrected.
    wm.onSenseBody(senseBody(2, 0, 0, -12.0));
    EXPECT_NEAR(radToDeg(wm.self().neck_rad), -12.5, 1e-9);
}

TEST(WorldModel, MoveIsAppliedAtOnceAndBallIsPredictedWhenUnseen) {
    WorldModel wm = localisedAt({-10, 5}, 0.0, net::PlayMode::BeforeKickOff);
    physics::PlayerCommands c;
    c.body = physics::Move{-20.0, 3.0};
    wm.onCommandsSent(c);
    EXPECT_EQ(wm.self().pos, (Vec2{-20.0, 3.0}));
    // A ball seen 5 m ahead rolling away at 1 m/cycle, then two cycles without a see.
    WorldModel w2 = localisedAt({0, 0}, 0.0);
    net::See see = rc2d::wm::test::synthSee({0, 0}, 0.0, 60.0);
    net::SeenBall b;
    b.obs.dist = 5.0;
    b.obs.dir_deg = 0.0;
    b.obs.dist_change = 1.0;
    b.obs.dir_change = 0.0;
    see.ball = b;
    w2.onSee(see);
    ASSERT_TRUE(w2.ball().known);
    EXPECT_NEAR(w2.ball().vel.x, 1.0, 0.1);
    const Vec2 p0 = w2.ball().pos;
    w2.onSenseBody(senseBody(1));
    w2.onSenseBody(senseBody(2));
    EXPECT_EQ(w2.ball().cycles_since_seen, 2);
    // Two noise-free steps: 1 + 0.94 metres further.
    EXPECT_NEAR(w2.ball().pos.x - p0.x, 1.0 * w2.ball().vel.x / (0.94 * 0.94) * (1 + 0.94), 0.05);
}

TEST(WorldModel, RefereeModesAndGoals) {
    WorldModel wm = localisedAt({0, 0}, 0.0, net::PlayMode::BeforeKickOff);
    net::Hear h;
    h.sender = net::HearSender::Referee;
    h.referee = net::parseRefereeMessage("play_on");
    wm.onHear(h);
    EXPECT_EQ(wm.playMode(), net::PlayMode::PlayOn);
    h.referee = net::parseRefereeMessage("goal_l_1");
    wm.onHear(h);
    EXPECT_EQ(wm.playMode(), net::PlayMode::AfterGoalL);
    EXPECT_EQ(wm.ourScore(), 1);
}


}  // namespace
