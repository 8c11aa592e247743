// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "team/kick_planner.h"
#include "team_fixture.h"

namespace rc2d::team {
namespace {

using test::defaultModel;
using test::player;
using test::playOnView;

TEST(KickPlanner, KickRateMatchesTheServerTrace) {
    // Model §5.1 (checked on a real server): player (-10,0) body 0, ball (-9.5,0),
    // (kick 100 0) gives eff = 2.7 (1 - 0.25 * 0.115/0.7) = 2.58911.
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    SelfView s;
    s.pos = {-10, 0};
    BallView b;
    b.pos = {-9.5, 0};
    EXPECT_NEAR(kp.kickRate(s, b) * 100.0, 2.58911, 1e-5);
    const auto k = kp.kickFor(s, b, {2.58911, 0.0});
    ASSERT_TRUE(k);
    EXPECT_NEAR(k->power, 100.0, 1e-3);
    EXPECT_NEAR(k->dir_deg, 0.0, 1e-9);
    EXPECT_FALSE(kp.kickFor(s, b, {2.7, 0.0}));  // more than one kick can give
}

TEST(KickPlanner, MaxSpeedAccountsForTheBallsVelocity) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    SelfView s;
    s.pos = {-10, 0};
    BallView b;
    b.pos = {-9.5, 0};
    b.vel = {1.0, 0.0};
    const double a = kp.kickRate(s, b) * 100.0;
    EXPECT_NEAR(kp.maxSpeedTowards(s, b, 0.0), 3.0, 1e-9);  // capped at ball_speed_max
    EXPECT_NEAR(kp.maxSpeedTowards(s, b, geom::kPi), a - 1.0, 1e-9);
    // Sideways: |s u - v| = a  =>  s = sqrt(a^2 - 1).
    EXPECT_NEAR(kp.maxSpeedTowards(s, b, geom::kPi / 2), std::sqrt(a * a - 1.0), 1e-9);
}

TEST(KickPlanner, ShootsIntoAnEmptyGoalButNotThroughAWall) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 10, {38.0, 0.0}, {38.6, 0.0});
    EXPECT_TRUE(kp.bestShot(v, {}));
    for (int i = 0; i < 8; ++i) v.opponents.push_back(player(i + 1, {50.0, -7.0 + 2.0 * i}));
    EXPECT_FALSE(kp.bestShot(v, {}));
    // From 14 m only a goalie in the way: the shot is still taken (close-range rule), but
    // not from 30 m.
    v.opponents = {player(1, {52.0, 0.0}, true)};
    v.opponents[0].body_rad = geom::kPi / 2;
    EXPECT_TRUE(kp.bestShot(v, {}));
    auto far = playOnView(m, 10, {22.0, 0.0}, {22.6, 0.0});
    far.opponents = {player(1, {45.0, 0.0}, true), player(2, {30.0, 0.0})};
    EXPECT_FALSE(kp.bestShot(far, {}));
    KickOptions indirect;
    indirect.allow_shoot = false;
    v.opponents.clear();
    EXPECT_FALSE(kp.bestShot(v, indirect));
}

TEST(KickPlanner, PassesToTheFreeTeammateNotTheMarkedOne) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 6, {0.0, 0.0}, {0.6, 0.0});
    v.teammates.push_back(player(7, {10.0, -12.0}));  // free
    v.teammates.push_back(player(8, {10.0, 12.0}));   // marked: an opponent on the line
    v.opponents.push_back(player(5, {5.5, 6.5}));
    v.opponents.push_back(player(4, {10.5, 11.0}));
    const auto p = kp.bestPass(v, {});
    ASSERT_TRUE(p);
    EXPECT_EQ(p->receiver, 7);
    EXPECT_EQ(p->kind, KickKind::Pass);
    EXPECT_GE(p->margin, 1);
}

TEST(KickPlanner, NoPassToAnOffsideTeammate) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 6, {10.0, 0.0}, {10.6, 0.0});
    v.teammates.push_back(player(9, {30.0, 5.0}));
    KickOptions o;
    o.offside_x = 25.0;
    EXPECT_FALSE(kp.bestPass(v, o));
    o.offside_x = 35.0;
    EXPECT_TRUE(kp.bestPass(v, o));
}

TEST(KickPlanner, DribblesIntoSpaceAndClearsUnderPressure) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 9, {0.0, 0.0}, {0.6, 0.0});
    const auto d = kp.bestDribble(v, {});
    ASSERT_TRUE(d);
    EXPECT_GT(d->target.x, 0.6);  // forwards, towards their goal
    EXPECT_EQ(kp.choose(v, {}).kind, KickKind::Dribble);
    // Surrounded: every dribble loses the ball, there is no teammate: a clearance.
    v.opponents = test::ring(1, {0.6, 0.0}, 1.6);
    EXPECT_FALSE(kp.bestDribble(v, {}));
    EXPECT_EQ(kp.choose(v, {}).kind, KickKind::Clear);
}

TEST(KickPlanner, ClearsWideRatherThanIntoACloseRaceInFrontOfOurGoal) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    // In our area, pressed from the side: a teammate 10 m out in the middle, an opponent 4.5 m
    // behind him (the cheap model gives us the ball there 2 cycles sooner, within its errors).
    // Lost, that race is a shot; a clearance to the wing reaches them late, 30 m from goal.
    auto v = playOnView(m, 4, {-42.0, 3.0}, {-41.4, 3.0});
    v.self.body_rad = 0.0;
    v.opponents.push_back(player(9, {-42.2, 4.4}));
    auto mate = player(6, {-31.0, 2.5});
    mate.body_rad = geom::kPi;
    v.teammates.push_back(mate);
    auto opp = player(10, {-26.5, 2.5});
    opp.body_rad = geom::kPi;
    v.opponents.push_back(opp);
    // Their wide men take a ball to the touch line late, about 30 m from our goal.
    v.opponents.push_back(player(7, {-20.0, 25.0}));
    v.opponents.push_back(player(8, {-20.0, -19.0}));
    const Vec2 to_mate = (mate.pos - v.ball.pos) / (mate.pos - v.ball.pos).norm();
    const BallPath central{v.ball.pos, to_mate * 2.5};
    const BallPath wide{v.ball.pos, Vec2::polar(2.5, geom::degToRad(60.0))};
    int t_central = 0, t_wide = 0;
    const double s_central = kp.loosePathScore(v, central, &t_central);
    const double s_wide = kp.loosePathScore(v, wide, &t_wide);
    EXPECT_GT(s_wide, s_central);
}

TEST(KickPlanner, HoldsTheBallOnTheSideAwayFromThePresser) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 7, {0.0, 0.0}, {0.6, 0.0});
    v.opponents.push_back(player(5, {2.8, 0.0}));
    const auto h = kp.bestHold(v, {});
    ASSERT_TRUE(h);
    EXPECT_EQ(h->kind, KickKind::Hold);
    // Behind us, still within our kickable area (1.085 m) next cycle, and out of his reach:
    // his kickable area plus a dash (0.6 m) is 1.685 m, the tackle 1.7 m, with 0.2 m slack.
    EXPECT_LT(h->target.x, 0.0);
    EXPECT_LE(h->target.norm(), 1.085);
    EXPECT_GT((h->target - Vec2{2.8, 0.0}).norm(), 1.9);
    EXPECT_GT(h->margin, 0);
    // The kick does what it says: the ball's next position is the spot.
    const double rate = kp.kickRate(v.self, v.ball);
    const Vec2 accel = Vec2::polar(h->command.power * rate, geom::degToRad(h->command.dir_deg));
    EXPECT_NEAR((v.ball.pos + accel - h->target).norm(), 0.0, 1e-9);
    // Surrounded at 1.8 m: no spot within our reach is out of theirs.
    v.opponents.clear();
    v.opponents = test::ring(2, {0.0, 0.0}, 1.8);
    EXPECT_FALSE(kp.bestHold(v, {}));
    KickOptions no;
    no.allow_hold = false;
    v.opponents = {player(5, {2.8, 0.0})};
    EXPECT_FALSE(kp.bestHold(v, no));
    // One who can tackle the ball now (1.6 m from it, the tackle reaches 2 m) plays it this
    // cycle with us, wherever we would put it.
    v.opponents = {player(5, {2.2, 0.0})};
    EXPECT_FALSE(kp.bestHold(v, {}));
}

TEST(KickPlanner, HoldsRatherThanClearsInMidfieldWhenNothingIsOn) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 7, {0.0, 0.0}, {0.6, 0.0});
    v.opponents = test::ring(2, {0.6, 0.0}, 3.2);
    EXPECT_FALSE(kp.bestDribble(v, {}));
    EXPECT_EQ(kp.choose(v, {}).kind, KickKind::Hold);
    KickOptions no;
    no.allow_hold = false;
    EXPECT_EQ(kp.choose(v, no).kind, KickKind::Clear);
}

TEST(KickPlanner, LeadsAForwardButNotIntoADefender) {
    const auto m = defaultModel();
    const ReachModel rm(m);
    const KickPlanner kp(rm);
    auto v = playOnView(m, 6, {0.0, 0.0}, {0.6, 0.0});
    v.teammates.push_back(player(9, {15.0, 8.0}));
    v.opponents.push_back(player(1, {50.0, 0.0}, true));
    KickOptions o;
    o.offside_x = 16.0;  // onside now; where he receives it does not matter
    const auto p = kp.bestPass(v, o);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->receiver, 9);
    // Nothing near: a through ball, faster than the longest lead of a direct pass gives
    // (6 m ahead of him, 21.9 m away: 0.74 + 21.9 (1 - 0.94) = 2.05 m/cycle), met running.
    EXPECT_GT(p->first_speed, 2.05 + 0.2);
    EXPECT_GE(p->margin, o.pass_safety_cycles);
    // A defender in that space: the ball goes to his feet or short of the defender instead.
    v.opponents.push_back(player(4, {21.0, 8.0}));
    const auto q = kp.bestPass(v, o);
    ASSERT_TRUE(q);
    EXPECT_LT(q->target.x, 15.5);
}

}  // namespace
}  // namespace rc2d::team
