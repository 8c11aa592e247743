// SPDX-License-Identifier: MIT
#include "skills/intercept/learnt_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <variant>

#include "valuefn/grid_value.h"
#include "valuefn/value_file.h"

namespace rc2d::skills {
namespace {

namespace ph = rc2d::physics;

/// V = distance to the ball in metres (a hand-made value: decreasing as the player closes in).
class DistanceValue final : public valuefn::ValueFunction {
public:
    std::string kind() const override { return "test"; }
    int inputDim() const override { return 6; }
    double evaluate(std::span<const double> x) const override {
        return valuefn::denormaliseInterceptState({x[0], x[1], x[2], x[3], x[4], x[5]}).dist;
    }
    valuefn::FitReport fit(const Eigen::MatrixXd&, const Eigen::VectorXd&, const valuefn::FitOptions&) override { return {}; }
    void update(std::span<const double>, double, double) override {}
    void savePayload(valuefn::ByteWriter&) const override {}
    std::size_t parameterCount() const override { return 0; }
    std::string describe() const override { return "distance"; }
    std::unique_ptr<ValueFunction> clone() const override { return std::make_unique<DistanceValue>(); }
};

ph::Model model() { return ph::Model::withDefaultType(params::ServerParams::v19Defaults()).noiseFree(); }

TEST(LearntActions, CountsFollowTheDiscretisation) {
    const auto m = model();
    ph::PlayerState self;
    std::vector<LearntAction> a;
    LearntActionConfig c;  // 5 deg turns, 3 forward dashes, no-op
    buildLearntActions(m, SimState{ph::BallState{}, self}, c, a);
    EXPECT_EQ(a.size(), 72U + 3U + 1U);  // at rest every turn up to 180 deg is reachable
    c.action_set = ActionSet::Modern;
    buildLearntActions(m, SimState{ph::BallState{}, self}, c, a);
    EXPECT_EQ(a.size(), 72U + 3U + 7U + 1U);
    // At 0.4 m/cycle the largest turn is 180/(1+5*0.4) = 60 deg: 12 steps of 5 deg per side.
    self.vel = {0.4, 0.0};
    c.action_set = ActionSet::Classic;
    buildLearntActions(m, SimState{ph::BallState{}, self}, c, a);
    EXPECT_EQ(a.size(), 24U + 3U + 1U);
    const auto* t = std::get_if<ph::Turn>(&a[3].command);  // after the 3 dashes
    ASSERT_NE(t, nullptr);
    EXPECT_NEAR(t->moment_deg, 5.0 * 3.0, 1e-12);  // moment = turn * (1 + I|v|)
}

TEST(LearntActions, AimedTurnsPointTheBodyAtTheBallsPredictedPositions) {
    const auto m = model();
    SimState s;
    s.ball.pos = {4.0, 3.0};
    s.ball.vel = {0.0, 1.0};  // rolling along +y: 1, 1.94, 2.8236 m after 1, 2, 3 cycles
    LearntActionConfig c;
    c.turn_step_deg = 180.0;  // grid: one 180 deg turn each way
    c.aimed_turns = 3;
    std::vector<LearntAction> a;
    buildLearntActions(m, s, c, a);
    ASSERT_EQ(a.size(), 3U + 2U + 3U + 1U);  // dashes, grid turns, aimed turns, no-op
    const double ys[] = {3.0 + 1.0, 3.0 + 1.94, 3.0 + 2.8236};
    for (int t = 0; t < 3; ++t) {
        const auto* turn = std::get_if<ph::Turn>(&a[5 + static_cast<std::size_t>(t)].command);
        ASSERT_NE(turn, nullptr);
        // At rest the achieved turn is the moment itself.
        EXPECT_NEAR(turn->moment_deg, std::atan2(ys[t], 4.0) * 180.0 / geom::kPi, 1e-9) << "t=" << t + 1;
        EXPECT_TRUE(a[5 + static_cast<std::size_t>(t)].is_turn);
    }
    // A still ball straight ahead needs no turn at all: no aimed turn is added.
    s.ball.pos = {5.0, 0.0};
    s.ball.vel = {0.0, 0.0};
    buildLearntActions(m, s, c, a);
    EXPECT_EQ(a.size(), 3U + 2U + 1U);
    // A still ball beside the player: the three predictions coincide, one aimed turn.
    s.ball.pos = {0.0, -5.0};
    buildLearntActions(m, s, c, a);
    ASSERT_EQ(a.size(), 3U + 2U + 1U + 1U);
    EXPECT_NEAR(std::get<ph::Turn>(a[5].command).moment_deg, -90.0, 1e-9);
}

TEST(LearntPolicy, GreedyLookaheadDashesAtABallStraightAheadAndTurnsToOneBehind) {
    const auto m = model();
    LearntPolicy p(std::make_shared<DistanceValue>(), LearntActionConfig{});
    InterceptContext ctx;
    ctx.model = &m;
    ctx.ball.pos = {5.0, 0.0};
    auto d = p.decide(ctx);
    const auto* dash = std::get_if<ph::Dash>(&d.command);
    ASSERT_NE(dash, nullptr);
    EXPECT_DOUBLE_EQ(dash->power, 100.0);  // 1 + (5 - 0.6) beats every other action
    EXPECT_NEAR(*d.predicted_cycles, std::lround(1 + 4.4), 0);
    // Ball behind: a dash moves away (V grows), a turn keeps the distance: turn wins.
    ctx.ball.pos = {-5.0, 0.0};
    d = p.decide(ctx);
    EXPECT_NE(std::get_if<ph::Turn>(&d.command), nullptr);
}

TEST(LearntPolicy, ModelFileRoundTripAndBadMetadata) {
    const std::string path = (std::filesystem::temp_directory_path() / "rc2d_learnt_test.rc2dv").string();
    LearntActionConfig c;
    c.action_set = ActionSet::Modern;
    c.turn_step_deg = 7.5;
    c.dash_powers = {100, 50};
    c.turn_cost_factor = 1.21;
    c.aimed_turns = 12;
    valuefn::GridValue g({2, 2, 2, 2, 2, 2}, valuefn::GridValue::Mode::Multilinear, 3.0);
    ASSERT_TRUE(valuefn::saveValue(path, g, learntMetadata(c, "unit\ntest")).ok());
    auto p = LearntPolicy::fromFile(path);
    ASSERT_TRUE(p.ok()) << p.message();
    EXPECT_EQ(p.value()->config().action_set, ActionSet::Modern);
    EXPECT_DOUBLE_EQ(p.value()->config().turn_step_deg, 7.5);
    EXPECT_EQ(p.value()->config().dash_powers, (std::vector<double>{100, 50}));
    EXPECT_DOUBLE_EQ(p.value()->config().turn_cost_factor, 1.21);
    EXPECT_EQ(p.value()->config().aimed_turns, 12);
    ASSERT_TRUE(valuefn::saveValue(path, g, "something else").ok());
    EXPECT_FALSE(LearntPolicy::fromFile(path).ok());
    std::filesystem::remove(path);
}

/// V = distance + a wobble in the player's position and body: many actions with distinct,
/// non-tied values, so a different successor is likely to change the choice.
class WobblyValue final : public valuefn::ValueFunction {
public:
    explicit WobblyValue(double scale = 1.0, double offset = 0.0) : scale_(scale), offset_(offset) {}
    std::string kind() const override { return "test"; }
    int inputDim() const override { return 6; }
    double evaluate(std::span<const double> x) const override {
        const auto s = valuefn::denormaliseInterceptState({x[0], x[1], x[2], x[3], x[4], x[5]});
        return offset_ + scale_ * (s.dist + 0.7 * std::sin(7.0 * s.dist + 3.0 * x[1]) + 0.3 * std::cos(11.0 * x[5]));
    }
    valuefn::FitReport fit(const Eigen::MatrixXd&, const Eigen::VectorXd&, const valuefn::FitOptions&) override { return {}; }
    void update(std::span<const double>, double, double) override {}
    void savePayload(valuefn::ByteWriter&) const override {}
    std::size_t parameterCount() const override { return 0; }
    std::string describe() const override { return "wobbly"; }
    std::unique_ptr<ValueFunction> clone() const override { return std::make_unique<WobblyValue>(scale_, offset_); }

private:
    double scale_, offset_;
};

ph::Model noisyModel() { return ph::Model::withDefaultType(params::ServerParams::v19Defaults()); }

std::vector<SimState> someStates() {
    std::vector<SimState> out;
    for (int i = 0; i < 12; ++i) {
        SimState s;
        s.ball.pos = {3.0 + 1.3 * i, -4.0 + 0.9 * i};
        s.ball.vel = {-0.8 + 0.15 * i, 0.6 - 0.1 * i};
        s.self.vel = {0.05 * (i % 4), -0.03 * (i % 3)};
        s.self.body_rad = 0.4 * i - 2.0;
        s.self.pending_body_rad = s.self.body_rad;
        out.push_back(s);
    }
    return out;
}

LearntActionConfig aimedConfig() {
    LearntActionConfig c;
    c.turn_step_deg = 10.0;
    c.aimed_turns = 30;
    return c;
}

TEST(LearntNoise, NoisyLookaheadIsDeterministicForAStateAndSeed) {
    const auto w = noisyModel();
    const auto nf = w.noiseFree();
    const WobblyValue v;
    LearntNoiseConfig n;
    n.samples = 6;
    n.contenders = 8;
    int differs = 0;
    for (const auto& s : someStates()) {
        NoisyLookaheadScratch a, b, c;
        int ia = -1, ib = -1, ic = -1;
        const double qa = noisyLookahead(nf, w, s, v, aimedConfig(), n, a, &ia);
        // A scratch that has seen another state first: no state carried over.
        noisyLookahead(nf, w, someStates()[0], v, aimedConfig(), n, b);
        const double qb = noisyLookahead(nf, w, s, v, aimedConfig(), n, b, &ib);
        EXPECT_EQ(qa, qb);
        EXPECT_EQ(ia, ib);
        LearntNoiseConfig other = n;
        other.seed = 2;
        const double qc = noisyLookahead(nf, w, s, v, aimedConfig(), other, c, &ic);
        differs += qc != qa;
    }
    EXPECT_GT(differs, 0);  // the seed reaches the draws
    // The state itself seeds the streams: two states differing in one bit get other seeds.
    SimState s = someStates()[3], t = s;
    t.ball.pos.x = std::nextafter(t.ball.pos.x, 100.0);
    EXPECT_NE(stateSeed(s), stateSeed(t));
    EXPECT_EQ(stateSeed(s), stateSeed(someStates()[3]));
}

TEST(LearntNoise, NoisyLookaheadEqualsTheNoiseFreeOneWhenTheSuccessorsAreNoiseFree) {
    const auto nf = noisyModel().noiseFree();
    const WobblyValue v;
    for (int contenders : {0, 5}) {
        LearntNoiseConfig n;
        n.samples = 4;
        n.contenders = contenders;
        n.risk = 0.5;  // no spread among identical successors
        for (const auto& s : someStates()) {
            std::vector<LearntAction> acts;
            NoisyLookaheadScratch sc;
            int ig = -1, in = -1;
            const double qg = greedyLookahead(nf, s, v, aimedConfig(), acts, &ig);
            const double qn = noisyLookahead(nf, nf, s, v, aimedConfig(), n, sc, &in);
            EXPECT_EQ(ig, in);
            EXPECT_DOUBLE_EQ(qg, qn);
        }
    }
}

TEST(LearntPolicy, BatchedActionValuesAreTheOneAtATimeValuesOfTheShippedModel) {
    // actionValues (successors valued in batches, shared frames and estimates) against
    // actionValue one action at a time, bit for bit, with the shipped model on states with and
    // without kickable successors; greedyLookahead's argmin is that of the one-at-a-time loop.
    auto loaded = valuefn::loadValue(defaultLearntModelPath());
    ASSERT_TRUE(loaded) << loaded.message();
    const valuefn::ValueFunction& v = *loaded.value().value;
    const auto nf = model();
    auto states = someStates();
    SimState near;  // ball 1.5 m ahead, rolling in: several successors are kickable
    near.ball.pos = {1.5, 0.2};
    near.ball.vel = {-0.3, 0.0};
    states.push_back(near);
    int kickable_seen = 0;
    for (const auto& s : states) {
        for (ActionSet set : {ActionSet::Classic, ActionSet::Modern}) {
            LearntActionConfig cfg = aimedConfig();
            cfg.turn_step_deg = 5.0;  // ~80 actions: more than one batch chunk
            cfg.action_set = set;
            std::vector<LearntAction> acts;
            buildLearntActions(nf, s, cfg, acts);
            std::vector<double> q(acts.size());
            actionValues(nf, s, acts, v, q);
            ph::Rng rng(0);
            double best = std::numeric_limits<double>::infinity();
            int arg = 0;
            for (std::size_t i = 0; i < acts.size(); ++i) {
                const double one = actionValue(nf, s, acts[i], v, rng);
                EXPECT_EQ(q[i], one) << "action " << i;
                kickable_seen += one == acts[i].cost;
                if (one < best) {
                    best = one;
                    arg = static_cast<int>(i);
                }
            }
            int ig = -1;
            std::vector<LearntAction> scratch;
            EXPECT_EQ(greedyLookahead(nf, s, v, cfg, scratch, &ig), best);
            EXPECT_EQ(ig, arg);
        }
    }
    EXPECT_GT(kickable_seen, 0);
}

TEST(LearntNoise, NoisyPathOnlyWhenTheWorldIsNoisy) {
    const auto w = noisyModel();
    const auto nf = w.noiseFree();
    auto v = std::make_shared<WobblyValue>();
    auto vn = std::make_shared<WobblyValue>(-1.0, 40.0);  // the opposite preference: easy to tell apart
    LearntPolicy p(v, aimedConfig());
    LearntNoiseConfig n;
    n.samples = 4;
    n.contenders = 6;
    p.setNoiseConfig(n);
    p.setNoisyValue(vn);
    int noisy_differs = 0;
    for (const auto& s : someStates()) {
        InterceptContext ctx;
        ctx.model = &nf;
        ctx.self = s.self;
        ctx.ball = s.ball;
        std::vector<LearntAction> acts;
        int ig = -1;
        greedyLookahead(nf, s, *v, aimedConfig(), acts, &ig);
        // Noise-free world (none given, or a noise-free one): the noise-free lookahead over v.
        EXPECT_EQ(p.decide(ctx).command, acts[static_cast<std::size_t>(ig)].command);
        ctx.world = &nf;
        EXPECT_EQ(p.decide(ctx).command, acts[static_cast<std::size_t>(ig)].command);
        // A noisy world: the noisy lookahead over the noisy value.
        ctx.world = &w;
        NoisyLookaheadScratch sc;
        int in = -1;
        noisyLookahead(nf, w, s, *vn, aimedConfig(), n, sc, &in);
        const auto d = p.decide(ctx);
        EXPECT_EQ(d.command, sc.actions[static_cast<std::size_t>(in)].command);
        noisy_differs += !(d.command == acts[static_cast<std::size_t>(ig)].command);
        // The player hands over the server's (noisy) model as its planning model: the same.
        InterceptContext player = ctx;
        player.model = &w;
        player.world = nullptr;
        EXPECT_EQ(p.decide(player).command, d.command);
    }
    EXPECT_GT(noisy_differs, 0);
}

TEST(LearntNoise, FactoryOptions) {
    EXPECT_THROW(makeLearntPolicy({{"samples", "65"}}), std::invalid_argument);
    EXPECT_THROW(makeLearntPolicy({{"depth", "3"}}), std::invalid_argument);
    EXPECT_THROW(makeLearntPolicy({{"margin", "-1"}}), std::invalid_argument);
    EXPECT_THROW(makeLearntPolicy({{"noisy_model", "/nonexistent.rc2dv"}}), std::invalid_argument);
    auto p = makeLearntPolicy({{"samples", "3"}, {"contenders", "2"}, {"margin", "0.5"}, {"seed", "9"}});
    const auto* lp = dynamic_cast<const LearntPolicy*>(p.get());
    ASSERT_NE(lp, nullptr);
    EXPECT_EQ(lp->noiseConfig().samples, 3);
    EXPECT_EQ(lp->noiseConfig().contenders, 2);
    EXPECT_DOUBLE_EQ(lp->noiseConfig().margin, 0.5);
    EXPECT_EQ(lp->noiseConfig().seed, 9U);
    // The shipped model comes with its noisy refit; none turns it off, another model has none.
    EXPECT_NE(lp->noisyValue(), nullptr);
    auto q = makeLearntPolicy({{"noisy_model", "none"}});
    const auto* lq = dynamic_cast<const LearntPolicy*>(q.get());
    EXPECT_EQ(lq->noisyValue(), nullptr);
    // Without a noisy value the default lookahead under noise is the noise-free one ...
    EXPECT_EQ(lq->noiseConfig().samples, 0);
    // ... unless samples are asked for; with the shipped noisy value it is the default.
    auto r = makeLearntPolicy({{"noisy_model", "none"}, {"samples", "4"}});
    EXPECT_EQ(dynamic_cast<const LearntPolicy*>(r.get())->noiseConfig().samples, 4);
    auto d = makeLearntPolicy({});
    EXPECT_EQ(dynamic_cast<const LearntPolicy*>(d.get())->noiseConfig().samples,
              defaultLearntNoiseConfig().samples);
    EXPECT_GT(defaultLearntNoiseConfig().samples, 0);
}

}  // namespace
}  // namespace rc2d::skills
