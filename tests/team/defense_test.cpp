// SPDX-License-Identifier: MIT
// Defence: tackles, pressing, marking, the goalie and the stamina policy, each on hand-made
// views (own frame = world frame for the left team).
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "team/defense.h"
#include "team/goalie_geometry.h"
#include "team/kick_planner.h"
#include "team/reach_model.h"
#include "team/movement.h"
#include "team/tackle.h"
#include "team/team_brain.h"
#include "team_fixture.h"

namespace rc2d::team {
namespace {

using test::defaultModel;
using test::makeBrain;
using test::player;
using test::playOnView;

template <class T>
bool is(const TeamAction& a) {
    return std::holds_alternative<T>(a.body);
}

TEST(Tackle, ProbabilityFollowsThePlayerTackleArea) {
    const auto m = defaultModel();
    SelfView self;
    self.pos = {0.0, 0.0};
    self.body_rad = 0.0;
    // 1 m straight ahead: fail = (1/2)^6.
    EXPECT_NEAR(tackleProbability(m, self, {1.0, 0.0}), 1.0 - std::pow(0.5, 6), 1e-12);
    // Behind the body (tackle_back_dist 0) and beyond tackle_dist: never.
    EXPECT_EQ(tackleProbability(m, self, {-0.5, 0.0}), 0.0);
    EXPECT_EQ(tackleProbability(m, self, {2.1, 0.0}), 0.0);
    // Sideways the width is 1.25 m.
    EXPECT_GT(tackleProbability(m, self, {0.5, 1.0}), 0.7);
    EXPECT_EQ(tackleProbability(m, self, {0.5, 1.3}), 0.0);
    // The full-power forward tackle gives max_tackle_power * tackle_power_rate, less by the
    // ball's angle in the body frame.
    EXPECT_NEAR(tackleAccel(m, self, {1.0, 0.0}, 0.0).x, 100.0 * 0.027, 1e-12);
    EXPECT_NEAR(tackleAccel(m, self, {1.0, 0.0}, 180.0).norm(), 0.0, 1e-12);
}

TEST(Tackle, ChargingFromBehindIsAFoulRisk) {
    const auto m = defaultModel();
    // We stand behind the opponent who dribbles away from us, the ball beyond him.
    auto v = playOnView(m, 4, {-30.0, 0.0}, {-28.4, 0.0});
    v.self.body_rad = 0.0;
    auto o = player(9, {-29.2, 0.0});
    o.body_rad = 0.0;  // facing away from us
    v.opponents.push_back(o);
    EXPECT_TRUE(tackleRisksFoul(m, v));
    // Facing us (he comes at us), or off the line to the ball: no charge.
    v.opponents[0].body_rad = geom::kPi;
    EXPECT_FALSE(tackleRisksFoul(m, v));
    v.opponents[0].body_rad = 0.0;
    v.opponents[0].pos = {-29.2, 1.2};
    EXPECT_FALSE(tackleRisksFoul(m, v));
}

TEST(TeamBrain, RisksTheChargeOutsideOurAreaNotInsideIt) {
    const auto m = defaultModel();
    // Behind a dribbler running away from us, the ball beyond him (a charge if he dashes): in
    // midfield the free kick it may cost is theirs anyway, in our area it is nearly a shot.
    auto at = [&](Vec2 self) {
        auto v = playOnView(m, 4, self, self + Vec2{1.4, 0.0});  // p = 1 - 0.7^6 = 0.88
        v.self.body_rad = 0.0;
        auto o = player(9, self + Vec2{0.8, 0.0});
        o.body_rad = 0.0;
        v.opponents.push_back(o);
        EXPECT_TRUE(tackleRisksFoul(m, v));
        return makeBrain(m).decide(v);
    };
    EXPECT_EQ(at({-10.0, 5.0}).intent, "tackle");
    EXPECT_NE(at({-45.0, 5.0}).intent, "tackle");
}

TEST(Tackle, NeverIntoOurOwnGoal) {
    const auto m = defaultModel();
    const ReachModel reach(m);
    const KickPlanner planner(reach);
    // A shot at 2.5 m/cycle passes 1.6 m in front of us, 8.5 m out (a match's own goal came
    // from the tackle on such a ball): no tackle direction may keep it, or send it, on target.
    const Vec2 ball{-44.0, 0.0}, self{-43.5, 1.5};
    for (const Vec2 shot : {Vec2{-2.5, -0.3}, Vec2{-2.5, 0.5}, Vec2{-2.4, -1.0}}) {
        auto v = playOnView(m, 3, self, ball, shot);
        v.self.body_rad = (ball - self).angleRad();
        v.opponents.push_back(player(9, {-38.0, 1.0}));
        const auto t = chooseTackle(m, planner, v, 0.3, true, true);
        if (!t) continue;
        EXPECT_FALSE(crossesOurGoal(BallPath{v.ball.pos, t->ball_vel}, m.server.ball_decay,
                                    m.server.goal_width / 2.0, 1.0, 50))
            << "shot " << shot.x << "," << shot.y << " dir " << t->dir_deg;
    }
}

TEST(TeamBrain, NoTackleThatLandsTheBallAtAnOpponentsFeet) {
    const auto m = defaultModel();
    const ReachModel reach(m);
    const KickPlanner planner(reach);
    // The dribbler 0.8 m beyond the ball, coming at us: a forward tackle pushes it away.
    auto v = playOnView(m, 4, {-10.0, 5.0}, {-8.6, 5.0});
    v.self.body_rad = 0.0;
    auto o = player(9, {-7.8, 5.0});
    o.body_rad = geom::kPi;
    v.opponents.push_back(o);
    EXPECT_EQ(makeBrain(m).decide(v).intent, "tackle");
    // An opponent on the landing spot of every tackle direction: whatever we do, the ball is
    // at someone's feet the next cycle, and we would stand frozen for tackle_cycles.
    for (int k = -18; k < 18; ++k) {
        const Vec2 land = v.ball.pos + tackleAccel(m, v.self, v.ball.pos, 10.0 * k);
        v.opponents.push_back(player(2 + (k + 18) % 9, land));
    }
    const auto t = chooseTackle(m, planner, v, 0.5, true, true);
    ASSERT_TRUE(t);
    EXPECT_TRUE(t->theirs_next);
    EXPECT_NE(makeBrain(m).decide(v).intent, "tackle");
}

TEST(TeamBrain, TacklesTheDribblerWhenTheBallIsInReach) {
    const auto m = defaultModel();
    auto brain = makeBrain(m);
    // An opponent has the ball 1.2 m in front of our centre back, coming at him.
    auto v = playOnView(m, 3, {-35.0, 0.0}, {-33.8, 0.0});
    v.self.body_rad = 0.0;
    auto o = player(9, {-33.2, 0.0});
    o.body_rad = geom::kPi;
    v.opponents.push_back(o);
    const auto a = brain.decide(v);
    ASSERT_TRUE(is<physics::Tackle>(a)) << a.intent;
    EXPECT_EQ(a.intent, "tackle");
    // The ball goes away from our goal.
    const ReachModel reach(m);
    const KickPlanner planner(reach);
    const auto t = chooseTackle(m, planner, v, 0.8, true);
    ASSERT_TRUE(t);
    EXPECT_GT(t->ball_vel.x, 0.0);
    // Not when the ball would be ours anyway (nobody else near it).
    auto brain2 = makeBrain(m);
    v.opponents[0].pos = {-20.0, 10.0};
    EXPECT_FALSE(is<physics::Tackle>(brain2.decide(v)));
}

TEST(Tackle, SendsTheBallWhereATeammateGetsItFirstNotJustForward) {
    const auto m = defaultModel();
    const ReachModel reach(m);
    const KickPlanner planner(reach);
    // The dribbler comes at our centre back; straight ahead waits another opponent, a teammate
    // stands 8 m to the side. A forward tackle (2.7 m/cycle) rolls to the second opponent; half
    // power sideways reaches the teammate first (by hand: ball 1.35, 2.62, 3.81, 4.93 m up the
    // side; the teammate, 1 m reach, meets it in cycle 4; the dribbler must turn first).
    auto v = playOnView(m, 3, {-35.0, 0.0}, {-33.8, 0.0});
    v.self.body_rad = 0.0;
    auto o = player(9, {-33.2, 0.0});
    o.body_rad = geom::kPi;
    v.opponents.push_back(o);
    auto ahead = player(10, {-25.0, 0.0});
    ahead.body_rad = geom::kPi;
    v.opponents.push_back(ahead);
    auto mate = player(4, {-33.8, 8.0});
    mate.body_rad = -geom::kPi / 2;
    v.teammates.push_back(mate);
    const auto t = chooseTackle(m, planner, v, 0.8, true);
    ASSERT_TRUE(t);
    EXPECT_GT(t->ball_vel.y, 0.5) << "dir " << t->dir_deg;
    // From the cycle after the tackle (the dribbler touches the ball now, whatever we do).
    const BallPath path{v.ball.pos + t->ball_vel, t->ball_vel * m.server.ball_decay};
    const auto mine = planner.teammatesReach(v, path, 30);
    const auto theirs = planner.opponentsReach(v, path, 30, 0.5);
    ASSERT_TRUE(mine);
    EXPECT_TRUE(!theirs || *mine < *theirs);
}

TEST(TeamBrain, TheFirstToMeetTheDribblersRunBlocksIt) {
    const auto m = defaultModel();
    auto brain = makeBrain(m);
    // The opponent has the ball at (-20, 5); we are 8 m away, goal-side, a teammate further.
    auto v = playOnView(m, 6, {-27.0, 3.0}, {-20.0, 5.0});
    v.self.body_rad = 0.0;
    v.opponents.push_back(player(10, {-19.6, 5.0}));
    v.teammates.push_back(player(3, {-40.0, -5.0}));
    const auto a = brain.decide(v);
    EXPECT_EQ(a.intent, "block");
    // A teammate already standing on the run, nearer the ball, blocks instead; we do not.
    const Vec2 block = blockPoint({-20.0, 5.0}, 1.2);
    EXPECT_LT(block.x, -20.0);
    EXPECT_NEAR((block - Vec2{-20.0, 5.0}).norm(), 1.2, 1e-9);
    auto brain2 = makeBrain(m);
    v.teammates.push_back(player(4, block));
    EXPECT_NE(brain2.decide(v).intent, "block");
}

TEST(TeamBrain, TheBlockerKeepsTheDribblerUnlessClearlyBeatenAndNobodyElsePresses) {
    const auto m = defaultModel();
    // Self (6) and teammate 4 stand on the same spot: equal times, the lower number blocks.
    auto v = playOnView(m, 6, {-27.0, 3.0}, {-20.0, 5.0});
    v.self.body_rad = 0.0;
    v.opponents.push_back(player(10, {-19.6, 5.0}));
    auto with_mate = v;
    with_mate.teammates.push_back(player(4, {-27.0, 3.0}));
    auto fresh = makeBrain(m);
    const auto a = fresh.decide(with_mate);
    EXPECT_NE(a.intent, "block");
    EXPECT_NE(a.intent, "press");  // the dribbler is taken: no second man running at him
    // Having blocked last cycle, self keeps the job on a tie (the handover needs 2 cycles).
    auto blocker = makeBrain(m);
    v.time = 99;
    ASSERT_EQ(blocker.decide(v).intent, "block");
    EXPECT_EQ(blocker.decide(with_mate).intent, "block");
}

TEST(Movement, AShortRunOffTheBodyAxisDashesObliquelyALongOneTurnsFirst) {
    const auto m = defaultModel();
    SelfView self;
    self.pos = {0.0, 0.0};
    self.body_rad = 0.0;
    // 3 m at 30 deg, standing (type 0: 0.6 m/cycle^2, decay 0.4; dash rate at 30 deg 0.8).
    // Over 3 cycles, turn + 2 dashes: 0 + 0.6 + 0.84 = 1.44 m; 3 oblique dashes: 0.48 + 0.672 +
    // 0.749 = 1.90 m. The oblique dash wins.
    const Vec2 near = Vec2::polar(3.0, geom::degToRad(30.0));
    EXPECT_TRUE(obliqueDashBeatsTurn(m, self, near, 100.0, 30.0));
    const auto cmd = goTo(m, self, near, 0.3, 100.0);
    ASSERT_TRUE(std::holds_alternative<physics::Dash>(cmd));
    EXPECT_NEAR(std::get<physics::Dash>(cmd).dir_deg, 30.0, 1e-9);
    // 20 m at 45 deg (rate 0.7): over 8 cycles the turn and 7 straight dashes cover about
    // 6.3 m, 8 oblique dashes about 5.2 m. Turn first.
    const Vec2 far = Vec2::polar(20.0, geom::degToRad(45.0));
    EXPECT_FALSE(obliqueDashBeatsTurn(m, self, far, 100.0, 45.0));
    EXPECT_TRUE(std::holds_alternative<physics::Turn>(goTo(m, self, far, 0.3, 100.0)));
    // Never beyond 60 deg, where the side dash rate makes it slow.
    EXPECT_FALSE(obliqueDashBeatsTurn(m, self, Vec2::polar(2.0, geom::degToRad(70.0)), 100.0, 70.0));
}

TEST(TeamBrain, TheBlockerOnTheSpotFacesTheBall) {
    const auto m = defaultModel();
    // On the dribbler's run, 1.8 m goal-side of the ball (out of our kickable area), but the
    // body points along the goal line: turn to the ball first (the tackle area is in front).
    const Vec2 ball{-40.0, -10.0};
    const Vec2 goal{-52.5, 0.0};
    const Vec2 spot = ball + (goal - ball) / (goal - ball).norm() * 1.8;
    auto v = playOnView(m, 3, spot, ball);
    v.self.body_rad = geom::kPi / 2;
    v.opponents.push_back(player(11, ball + Vec2{0.5, 0.0}));
    auto brain = makeBrain(m);
    const auto a = brain.decide(v);
    EXPECT_EQ(a.intent, "block_face");
    ASSERT_TRUE(is<physics::Turn>(a));
    // Already facing the ball: no turn for that (tackle, or stay on the run).
    v.self.body_rad = (ball - spot).angleRad();
    auto brain2 = makeBrain(m);
    EXPECT_NE(brain2.decide(v).intent, "block_face");
}

TEST(Defense, ADefenderBehindTheDribblerMeetsHimGoalSide) {
    // The situation of a goal against (match 1 of the series, cycle 302): the dribbler has
    // passed our defender, who stands 1.3 m beside and behind the ball.
    const auto m = defaultModel();
    const ReachModel reach(m);
    const Vec2 ball{-24.5, 17.1};
    Mover d;
    d.pos = {-23.5, 16.2};
    d.body_rad = geom::kPi;
    const auto meet = meetDribbler(reach, d, ball, 0.7, 1.0, 30);
    ASSERT_TRUE(meet);
    // In front of the dribbler on his way to our goal, and later than now (he is past us).
    const Vec2 goal{-52.5, 0.0};
    EXPECT_GT(meet->t, 0);
    EXPECT_LT((meet->point - goal).norm(), (ball - goal).norm() - 1.0);
    // The ball carried at 0.7 m/cycle is not yet there when we are.
    EXPECT_GE((meet->point - ball).norm(), 0.7 * meet->t + 1.0 - 1e-9);
    EXPECT_LE(reach.cyclesToPoint(d, meet->point, 0.5), meet->t);
    // Standing on the run itself: met at once, one metre in front of the ball.
    Mover on;
    on.pos = ball + (goal - ball) / (goal - ball).norm() * 1.0;
    const auto now = meetDribbler(reach, on, ball, 0.7, 1.0, 30);
    ASSERT_TRUE(now);
    EXPECT_EQ(now->t, 0);
    // Far behind: never first within the horizon.
    Mover far;
    far.pos = {10.0, 30.0};
    EXPECT_FALSE(meetDribbler(reach, far, ball, 0.7, 1.0, 30));
}

TEST(Defense, MarksTheOpponentsNearestOurGoalGoalSide) {
    const auto m = defaultModel();
    auto v = playOnView(m, 3, {-40.0, 0.0}, {-20.0, 20.0});
    v.opponents.push_back(player(9, {-19.5, 20.0}));   // the ball holder: not marked
    v.opponents.push_back(player(10, {-35.0, 2.0}));   // the most dangerous
    v.opponents.push_back(player(11, {-30.0, -12.0}));
    v.opponents.push_back(player(1, {50.0, 0.0}, true));
    const std::vector<MarkCandidate> cands{{3, {-40.0, 0.0}}, {2, {-38.0, -12.0}}, {6, {-28.0, 8.0}}};
    const auto marks = assignMarks(v, cands, 0, -10.0, 18.0);
    ASSERT_EQ(marks.size(), 2u);
    EXPECT_EQ(marks[0].marker, 3);
    EXPECT_EQ(marks[0].opponent, 1);
    EXPECT_EQ(marks[1].marker, 2);
    EXPECT_EQ(marks[1].opponent, 2);
    // Goal-side: nearer our goal than the opponent, 1.5 m off.
    EXPECT_LT((marks[0].point - Vec2{-52.5, 0.0}).norm(), (Vec2{-35.0, 2.0} - Vec2{-52.5, 0.0}).norm());
    EXPECT_NEAR((marks[0].point - Vec2{-35.0, 2.0}).norm(), 1.5, 1e-9);
}

TEST(Goalie, GuardPointStaysOnTheShotAngleBisector) {
    const double hw = 7.01;
    // A central ball: on the goal's axis, out of the goal but at most 2 m.
    const Vec2 c = goalieGuardPoint({-30.0, 0.0}, hw);
    EXPECT_NEAR(c.y, 0.0, 1e-9);
    EXPECT_GT(c.x, -52.0);
    EXPECT_LE(c.x, -50.5 + 1e-9);
    // The point is equally far from both ball-post lines (the bisector), for a ball off-centre.
    const Vec2 b{-40.0, 12.0};
    const Vec2 g = goalieGuardPoint(b, hw);
    auto distToLine = [](Vec2 p, Vec2 a, Vec2 q) {
        const Vec2 d = (q - a) / (q - a).norm();
        return std::abs((p - a).cross(d));
    };
    EXPECT_NEAR(distToLine(g, b, {-52.5, -hw}), distToLine(g, b, {-52.5, hw}), 1e-6);
    EXPECT_GT(g.y, 0.0);
    EXPECT_LE(g.y, hw);
    // A ball level with the goal line at the side: at the near post.
    const Vec2 s = goalieGuardPoint({-52.3, 20.0}, hw);
    EXPECT_GT(s.y, 5.0);
    EXPECT_LT(s.x, -51.0);
}

TEST(Goalie, GoesForTheSaveOfABallRollingIn) {
    const auto m = defaultModel();
    auto brain = makeBrain(m);
    // A shot from 20 m towards the far post; the goalie stands in the middle, facing the ball.
    auto v = playOnView(m, 1, {-50.0, 0.0}, {-32.0, 4.0}, {-2.5, -0.8});
    v.self.body_rad = 0.0;
    v.opponents.push_back(player(9, {-31.0, 4.5}));
    const auto crossing = crossesOurGoal(BallPath{v.ball.pos, v.ball.vel}, 0.94, 7.01, 1.0, 50);
    ASSERT_TRUE(crossing);
    EXPECT_LT(crossing->y, 0.0);
    EXPECT_EQ(brain.decide(v).intent, "goalie_save");  // tests/team/goalie_save_test.cpp: it holds
    // A ball going wide is not chased as a shot.
    EXPECT_FALSE(crossesOurGoal(BallPath{{-32.0, 4.0}, {-2.5, 2.0}}, 0.94, 7.01, 1.0, 50));
}

TEST(Goalie, CatchesATeammatesBallOnlyWhenItWouldGoIn) {
    const auto m = defaultModel();
    auto brain = makeBrain(m);
    // A teammate kicks the ball towards our goal; it passes the goalie just out of kick reach.
    auto v = playOnView(m, 1, {-50.0, 0.0}, {-44.0, 0.0});
    v.teammates.push_back(player(3, {-43.6, 0.0}));
    brain.decide(v);
    ++v.time;
    v.ball.pos = {-46.0, 1.0};
    v.ball.vel = {-1.6, -0.05};
    brain.decide(v);
    ++v.time;
    v.ball.pos = {-49.2, 0.8};  // 1.13 m away: catchable, not kickable
    v.ball.vel = {-1.5, -0.05};
    v.teammates[0].pos = {-40.0, 0.0};
    const auto a = brain.decide(v);
    EXPECT_TRUE(is<physics::Catch>(a)) << a.intent;
}

TEST(Goalie, FacesTheFieldWhenItHasLostTheBall) {
    const auto m = defaultModel();
    auto brain = makeBrain(m);
    auto v = playOnView(m, 1, {-51.0, 10.0}, {-51.0, 12.0});
    v.self.body_rad = geom::degToRad(110.0);
    v.ball.age = 8;
    const auto a = brain.decide(v);
    EXPECT_EQ(a.intent, "goalie_look");
    ASSERT_TRUE(is<physics::Turn>(a));
    EXPECT_LT(std::get<physics::Turn>(a.body).moment_deg, 0.0);
}

TEST(Movement, OmniDashMovesSidewaysWithoutTurning) {
    const auto m = defaultModel();
    SelfView self;
    self.pos = {0.0, 0.0};
    self.body_rad = 0.0;
    // 1.5 m to the left of the body (negative y): a dash at about -90 degrees.
    const auto cmd = omniDashTo(m, self, {0.0, -1.5}, 0.2, 100.0);
    ASSERT_TRUE(std::holds_alternative<physics::Dash>(cmd));
    EXPECT_LE(std::get<physics::Dash>(cmd).dir_deg, -45.0);
    EXPECT_GE(std::get<physics::Dash>(cmd).dir_deg, -90.0);
    // Within tolerance: nothing.
    EXPECT_TRUE(std::holds_alternative<physics::NoCommand>(omniDashTo(m, self, {0.1, 0.0}, 0.2, 100.0)));
    // goTo would turn first.
    EXPECT_TRUE(std::holds_alternative<physics::Turn>(goTo(m, self, {0.0, -1.5}, 0.2, 100.0)));
}

TEST(TeamBrain, ATiredChaserDashesOnlyWhatTheStaminaRecovers) {
    const auto m = defaultModel();
    // A loose ball rolling away, nobody else near: we chase it.
    auto v = playOnView(m, 7, {0.0, 0.0}, {6.0, 0.0}, {0.8, 0.0});
    v.self.body_rad = 0.0;
    v.self.stamina = 8000.0;
    const auto fresh = makeBrain(m).decide(v);
    ASSERT_TRUE(is<physics::Dash>(fresh)) << fresh.intent;
    EXPECT_DOUBLE_EQ(std::get<physics::Dash>(fresh.body).power, 100.0);
    // Near effort_dec_thr (2400 of 8000) the same chase dashes at stamina_inc_max (45).
    v.self.stamina = 2600.0;
    const auto tired = makeBrain(m).decide(v);
    ASSERT_TRUE(is<physics::Dash>(tired)) << tired.intent;
    EXPECT_LE(std::get<physics::Dash>(tired.body).power, m.types[0].stamina_inc_max + 1e-9);
}

TEST(Movement, DashPowerFollowsEffortStaminaAndCapacity) {
    const auto m = defaultModel();
    SelfView self;
    self.stamina = 8000.0;
    EXPECT_EQ(dashPowerFor(m, self, Effort::Sprint), 100.0);
    const double normal = dashPowerFor(m, self, Effort::Normal);
    EXPECT_LT(normal, 100.0);
    EXPECT_GT(normal, m.types[0].stamina_inc_max);
    EXPECT_LT(dashPowerFor(m, self, Effort::Recover), m.types[0].stamina_inc_max);
    // Nearly exhausted: even a sprint only spends what comes back.
    self.stamina = 2500.0;
    EXPECT_LE(dashPowerFor(m, self, Effort::Sprint), m.types[0].stamina_inc_max);
    // Capacity running out for the rest of the half: shorter sprints, slower positioning.
    self.stamina = 8000.0;
    self.stamina_budget = 10.0;
    EXPECT_LT(dashPowerFor(m, self, Effort::Sprint), 100.0);
    EXPECT_LT(dashPowerFor(m, self, Effort::Normal), normal);
}

TEST(TeamBrain, EstimatesTheStaminaCapacitySpent) {
    const auto m = defaultModel();
    auto brain = makeBrain(m);
    // A player far from the ball, stamina below the maximum: every cycle it recovers
    // stamina_inc_max, which comes out of the capacity.
    auto v = playOnView(m, 9, {20.0, -20.0}, {-30.0, 10.0});
    v.self.stamina = 6000.0;
    for (int i = 0; i < 10; ++i) {
        brain.decide(v);
        ++v.time;
        v.self.stamina += m.types[0].stamina_inc_max - brain.memory().last_dash_cost;
    }
    EXPECT_NEAR(brain.memory().capacity_used, 9 * m.types[0].stamina_inc_max, 1e-6);
}

}  // namespace
}  // namespace rc2d::team

namespace rc2d::team {
namespace {

TEST(Goalie, DoesNotLeaveTheGoalForABallAnOpponentDribbles) {
    const auto m = test::defaultModel();
    // An opponent dribbles at our goal: the ball 1.5 m ahead of him and running (his own speed
    // is unknown to the view, so the reach model has him start from rest and the goalie
    // "first"). The goalie guards instead of running out to it.
    auto v = test::playOnView(m, 1, {-51.0, 3.0}, {-42.0, 8.0}, {-0.9, 0.0});
    v.self.body_rad = 0.5;
    auto o = test::player(9, {-40.5, 8.0});
    o.body_rad = geom::kPi;
    v.opponents.push_back(o);
    auto brain = test::makeBrain(m);
    const auto a = brain.decide(v);
    EXPECT_NE(a.intent, "intercept");
    EXPECT_NE(a.intent, "chase");  // the cheap model's chase (no intercept policy in tests)
    // A loose ball in our area (nobody near): the goalie takes it.
    auto brain2 = test::makeBrain(m);
    v.opponents[0].pos = {-25.0, 20.0};
    v.ball.pos = {-45.0, 4.0};
    v.ball.vel = {0.2, 0.0};
    EXPECT_EQ(brain2.decide(v).intent, "chase");
}

}  // namespace
}  // namespace rc2d::team
