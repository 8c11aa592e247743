// SPDX-License-Identifier: MIT
// The player's only brain (TeamPlay: team brain for the body, look planner for neck and view)
// on hand-built beliefs: what it does before it knows where it is, before kick-off, and while
// the ball is lost.
#include "agent/team_play_adapter.h"

#include <gtest/gtest.h>

#include <variant>

#include "see_synth.h"

namespace {

using rc2d::agent::TeamPlay;
using rc2d::agent::TeamPlayConfig;
using rc2d::geom::degToRad;
using rc2d::geom::Vec2;
using rc2d::wm::WorldModel;
namespace net = rc2d::net;
namespace physics = rc2d::physics;

WorldModel connected(net::PlayMode mode) {
    WorldModel wm;
    net::InitReply init;
    init.side = net::Side::Left;
    init.unum = 2;
    init.play_mode = mode;
    wm.onInit(init, "Us", false);
    net::SenseBody sb;
    sb.time = 0;
    sb.stamina = 8000;
    sb.effort = 1;
    wm.onSenseBody(sb);
    return wm;
}

TeamPlayConfig config(const char* intercept = "mb") {
    TeamPlayConfig c;
    c.intercept = intercept;
    return c;
}

TEST(TeamPlay, TurnsToLocaliseBeforeTheFirstSee) {
    const WorldModel wm = connected(net::PlayMode::PlayOn);
    ASSERT_FALSE(wm.self().localized);
    TeamPlay team(config());
    const auto d = team.decide(wm, 0);
    ASSERT_TRUE(std::holds_alternative<physics::Turn>(d.commands.body));
    EXPECT_NE(std::get<physics::Turn>(d.commands.body).moment_deg, 0.0);
}

// Before kick-off the player moves to its formation's kick-off spot (Player::move is legal).
TEST(TeamPlay, MovesToItsKickOffSpotBeforeKickOff) {
    WorldModel wm = connected(net::PlayMode::BeforeKickOff);
    wm.onSee(rc2d::wm::test::synthSee({0, 0}, 0.0, 60.0));
    ASSERT_TRUE(wm.self().localized);
    TeamPlay team(config());
    const auto d = team.decide(wm, 2);
    ASSERT_TRUE(std::holds_alternative<physics::Move>(d.commands.body));
    const auto& mv = std::get<physics::Move>(d.commands.body);
    EXPECT_LT(mv.x, 0.0);  // own half
    EXPECT_GT(Vec2(mv.x, mv.y).norm(), 1.0);
}

// Play on, ball never seen, --search-body neck: the brain would turn to look, but the neck
// reaches directions not yet looked at, so the body stays (turn 0) and the neck turns.
TEST(TeamPlay, SearchesWithTheNeckBeforeTurningTheBody) {
    WorldModel wm = connected(net::PlayMode::PlayOn);
    wm.onSee(rc2d::wm::test::synthSee({0, 0}, 0.0, 60.0));
    TeamPlayConfig c = config();
    c.search_body = rc2d::agent::SearchBody::NeckFirst;
    TeamPlay team(c);
    const auto d = team.decide(wm, 0);
    ASSERT_TRUE(std::holds_alternative<physics::Turn>(d.commands.body));
    EXPECT_EQ(std::get<physics::Turn>(d.commands.body).moment_deg, 0.0);
    ASSERT_TRUE(d.commands.turn_neck_deg.has_value());
    EXPECT_GE(std::abs(*d.commands.turn_neck_deg), 60.0);
    EXPECT_STREQ(d.look, "search");
}

// The default search turns the body to the next look (not the brain's blind 60 degrees).
TEST(TeamPlay, SearchTurnsTheBodyToTheNextLook) {
    WorldModel wm = connected(net::PlayMode::PlayOn);
    wm.onSee(rc2d::wm::test::synthSee({0, 0}, 0.0, 60.0));
    TeamPlay team(config());
    const auto d = team.decide(wm, 0);
    ASSERT_TRUE(std::holds_alternative<physics::Turn>(d.commands.body));
    EXPECT_NEAR(std::abs(std::get<physics::Turn>(d.commands.body).moment_deg), 90.0, 1.0);
    EXPECT_STREQ(d.look, "search");
}

// --model is folded into the intercept spec; a bad spec is a start-up error.
TEST(TeamPlay, InterceptSpecTakesTheModelAndRejectsNonsense) {
    TeamPlayConfig c = config("learnt");
    c.model = "some/file.rc2dv";
    EXPECT_EQ(c.interceptSpec(), "learnt:model=some/file.rc2dv");
    EXPECT_THROW(TeamPlay(config("no_such_policy")), std::invalid_argument);
}

}  // namespace
