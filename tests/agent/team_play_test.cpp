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

// The online coach's substitutions reach the brain: our own type (physics, intercept, kicks
// read it from TeamView::self) and a teammate's (the pass receiver's reach) from the notices.
TEST(TeamPlay, TheViewCarriesTheTypesTheNoticesGave) {
    WorldModel wm = connected(net::PlayMode::BeforeKickOff);
    for (int id = 0; id < 18; ++id) {
        rc2d::params::PlayerType t = wm.model().types[0];
        t.id = id;
        t.player_decay = 0.4 + 0.005 * id;
        wm.onPlayerType(t);
    }
    net::ChangePlayerType self_notice;
    self_notice.unum = 2;
    self_notice.type = 7;
    wm.onChangePlayerType(self_notice);
    net::ChangePlayerType mate_notice;
    mate_notice.unum = 5;
    mate_notice.type = 11;
    wm.onChangePlayerType(mate_notice);
    net::ChangePlayerType opp_notice;  // (change_player_type 3): an opponent's, no type
    opp_notice.unum = 3;
    wm.onChangePlayerType(opp_notice);
    EXPECT_EQ(wm.self().type, 7);
    EXPECT_NEAR(wm.playerDecay(), 0.435, 1e-12);
    EXPECT_EQ(wm.teammateType(5), 11);
    EXPECT_FALSE(wm.teammateType(3).has_value());

    auto see = rc2d::wm::test::synthSee({0, 0}, 0.0, 60.0);
    net::SeenPlayer mate;
    mate.team = "Us";
    mate.unum = 5;
    mate.obs.dist = 10.0;
    mate.obs.dir_deg = 0.0;
    see.players.push_back(mate);
    wm.onSee(see);
    const auto v = rc2d::agent::makeTeamView(wm, 2);
    EXPECT_EQ(v.self.type_index, 7);
    ASSERT_EQ(v.teammates.size(), 1u);
    EXPECT_EQ(v.teammates[0].unum, 5);
    EXPECT_EQ(v.teammates[0].type_index, 11);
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
