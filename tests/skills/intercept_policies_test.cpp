// SPDX-License-Identifier: MIT
// Hand-computed intercept cases for every built-in policy, the planning helpers against
// physics::step, and the factory.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "skills/intercept/intercept_factory.h"
#include "skills/intercept/sim.h"
#include "sim/physics/control.h"

namespace rc2d::skills {
namespace {

namespace ph = rc2d::physics;
using geom::Vec2;

ph::Model noiseFreeModel() {
    return ph::Model::withDefaultType(params::ServerParams::v19Defaults()).noiseFree();
}

SimState makeState(Vec2 ball, Vec2 ball_vel, Vec2 self, Vec2 self_vel, double body_deg) {
    SimState s;
    s.ball.pos = ball;
    s.ball.vel = ball_vel;
    s.self.pos = self;
    s.self.vel = self_vel;
    s.self.body_rad = geom::degToRad(body_deg);
    s.self.pending_body_rad = s.self.body_rad;
    return s;
}

/// Runs a policy as the benchmark defines an episode; returns cycles or -1 on failure.
int episode(InterceptPolicy& p, const ph::Model& m, SimState s, ActionSet set) {
    p.reset();
    ph::Rng rng(0);
    for (int k = 0; k <= kInterceptHorizon; ++k) {
        if (s.kickable(m)) return k;
        if (k == kInterceptHorizon) break;
        s.advance(m, p.decide({&m, s.self, s.ball, set}).command, rng);
    }
    return -1;
}

std::vector<PolicySpec> everyPolicy() {
    auto v = defaultComparisonSpecs();
    v.push_back({"oracle", {}});
    return v;
}

// Ball at 10 m rolling straight at a still player that faces it at 1 m/cycle. By hand
// (ball_decay 0.94; dash 100 from rest moves 0.6 then 0.84, 0.936, 0.9744, 0.98976, ...):
// gaps after 1..6 cycles 8.4, 6.62, 4.8004, 2.995416, 1.224906 (> 1.085), then -0.505 m, so
// full dashes make it kickable at cycle 6 and nothing can do better (cycle 5 would need 0.14 m
// more than full dashes give). Standing still: the ball has to cover 8.915 m,
// (1 - 0.94^t) / 0.06 >= 8.915 first at t = 13.
TEST(InterceptHandComputed, BallRollingStraightAtStillPlayer) {
    const ph::Model m = noiseFreeModel();
    const SimState s = makeState({10, 0}, {-1, 0}, {0, 0}, {0, 0}, 0);
    for (ActionSet set : {ActionSet::Classic, ActionSet::Modern}) {
        for (const auto& spec : everyPolicy()) {
            auto p = makeInterceptPolicy(spec);
            EXPECT_EQ(episode(*p, m, s, set), 6) << spec.str();
        }
    }
    struct Idle final : InterceptPolicy {
        std::string name() const override { return "idle"; }
        InterceptDecision decide(const InterceptContext&) override { return {}; }
    } idle;
    EXPECT_EQ(episode(idle, m, s, ActionSet::Classic), 13);
}

TEST(InterceptHandComputed, BallAlreadyKickableTakesZeroCycles) {
    const ph::Model m = noiseFreeModel();
    // |(0.5, 0.5)| = 0.707 m <= 1.085 m.
    const SimState s = makeState({0.5, 0.5}, {1, 0}, {0, 0}, {0.2, 0}, 90);
    for (const auto& spec : everyPolicy()) {
        auto p = makeInterceptPolicy(spec);
        EXPECT_EQ(episode(*p, m, s, ActionSet::Classic), 0) << spec.str();
        const auto d = p->decide({&m, s.self, s.ball, ActionSet::Classic});
        ASSERT_TRUE(d.predicted_cycles.has_value()) << spec.str();
        EXPECT_EQ(*d.predicted_cycles, 0) << spec.str();
    }
}

// Ball 60 m away running away at 3 m/cycle: at cycle t it is 60 + 50 (1 - 0.94^t) m away, the
// player covers at most 1.05 t m (player_speed_max), and 60 + 50 (1 - 0.94^t) - 1.05 t - 1.085
// is concave in t and positive at t = 0 and t = 100 (3.8 m): no policy can make it by 100.
TEST(InterceptHandComputed, BallTooFastToCatchFails) {
    const ph::Model m = noiseFreeModel();
    const SimState s = makeState({60, 0}, {3, 0}, {0, 0}, {0, 0}, 0);
    for (ActionSet set : {ActionSet::Classic, ActionSet::Modern}) {
        for (const auto& spec : everyPolicy()) {
            auto p = makeInterceptPolicy(spec);
            EXPECT_EQ(episode(*p, m, s, set), -1) << spec.str();
        }
    }
}

TEST(InterceptPlanning, TurnMomentForReachesTheAngleThroughStep) {
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(0);
    for (double speed : {0.0, 0.2, 0.6}) {
        for (double want_deg : {10.0, -35.0, 44.0, 120.0}) {
            SimState s = makeState({30, 30}, {0, 0}, {0, 0}, {speed, 0}, 20);
            const double max_rad = ph::maxTurnRad(m, s.self);
            const double want = geom::degToRad(want_deg);
            s.advance(m, ph::Turn{ph::turnMomentDegFor(m, s.self, want)}, rng);
            const double got = geom::normalizeRad(s.self.body_rad - geom::degToRad(20));
            // 180 / (1 + 5 v) degrees at most (rcssserver-model.md section 4).
            EXPECT_NEAR(max_rad, geom::kPi / (1 + 5 * speed), 1e-12);
            EXPECT_NEAR(got, std::copysign(std::min(std::abs(want), max_rad), want), 1e-9)
                << speed << " " << want_deg;
        }
    }
}

TEST(InterceptPlanning, ReachBoundIsNeverExceeded) {
    // Random command sequences from random states never move the player further than the
    // bound says (the admissibility the oracle's pruning relies on).
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(7), sim_rng(0);
    for (int trial = 0; trial < 300; ++trial) {
        const double a = rng.uniform(-geom::kPi, geom::kPi);
        const double v = rng.uniform(0, 0.6);
        SimState s = makeState({80, 80}, {0, 0}, {0, 0}, Vec2::polar(v, a),
                               rng.uniform(-180, 180));
        std::vector<double> bound;
        reachBoundTable(m, s.self, 30, bound);
        const Vec2 start = s.self.pos;
        for (int r = 1; r <= 30; ++r) {
            ph::BodyCommand cmd;
            const double u = rng.uniform(0, 1);
            if (u < 0.2) cmd = ph::Turn{rng.uniform(-180, 180)};
            else if (u < 0.9) cmd = ph::Dash{rng.uniform(0, 100), rng.uniform(-180, 180)};
            else cmd = ph::Dash{100, 0};
            s.advance(m, cmd, sim_rng);
            ASSERT_LE((s.self.pos - start).norm(), bound[static_cast<std::size_t>(r)] + 1e-12)
                << trial << " " << r;
        }
        // Full dashes straight ahead from rest reach the bound exactly: it is tight.
    }
    SimState rest = makeState({80, 80}, {0, 0}, {0, 0}, {0, 0}, 0);
    EXPECT_NEAR(reachBound(m, rest.self, 2), 0.6 + 0.84, 1e-12);
}

TEST(InterceptPlanning, MbPredictionMatchesItsEpisode) {
    // In the noise-free setting MB's predicted cycles at cycle 0 is what its episode takes
    // (it simulates its own rule with physics::step).
    const ph::Model m = noiseFreeModel();
    auto p = makeInterceptPolicy("mb");
    const SimState s = makeState({8, -6}, {0.3, 1.2}, {0, 0}, {0.1, 0.2}, 135);
    const auto d = p->decide({&m, s.self, s.ball, ActionSet::Classic});
    ASSERT_TRUE(d.predicted_cycles.has_value());
    EXPECT_EQ(episode(*p, m, s, ActionSet::Classic), *d.predicted_cycles);
}

TEST(InterceptFactory, NamesSpecsAndErrors) {
    for (const auto& n : interceptPolicyNames()) EXPECT_NE(makeInterceptPolicy(n), nullptr) << n;
    EXPECT_EQ(makeInterceptPolicy("mb", {{"eps_deg", "5"}})->name(), "mb:eps_deg=5");
    const PolicySpec spec = parsePolicySpec("oracle:seeds=mb+cmu,max_turn_cycles=2");
    EXPECT_EQ(spec.name, "oracle");
    EXPECT_EQ(spec.options.at("seeds"), "mb+cmu");
    EXPECT_EQ(spec.str(), "oracle:max_turn_cycles=2,seeds=mb+cmu");
    EXPECT_NE(makeInterceptPolicy(spec), nullptr);
    EXPECT_THROW(makeInterceptPolicy("nope"), std::invalid_argument);
    EXPECT_THROW(makeInterceptPolicy("mb", {{"eps_deg", "x"}}), std::invalid_argument);
    EXPECT_THROW(makeInterceptPolicy("omni", {{"foo", "1"}}), std::invalid_argument);
    EXPECT_THROW(parsePolicySpec("mb:eps_deg"), std::invalid_argument);
}

TEST(InterceptFactory, ClassicPoliciesNeverDashSideways) {
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(3);
    for (const auto& spec : everyPolicy()) {
        auto p = makeInterceptPolicy(spec);
        for (int i = 0; i < 30; ++i) {
            const SimState s = makeState(Vec2::polar(rng.uniform(3, 20), rng.uniform(-3, 3)),
                                         Vec2::polar(rng.uniform(0, 3), rng.uniform(-3, 3)),
                                         {0, 0}, Vec2::polar(rng.uniform(0, 0.6), 1.0),
                                         rng.uniform(-180, 180));
            p->reset();
            const auto cmd = p->decide({&m, s.self, s.ball, ActionSet::Classic}).command;
            if (const auto* d = std::get_if<ph::Dash>(&cmd)) {
                EXPECT_EQ(d->dir_deg, 0.0) << spec.str();
            }
            EXPECT_FALSE(std::holds_alternative<ph::BipedalDash>(cmd));
        }
    }
}

}  // namespace
}  // namespace rc2d::skills
