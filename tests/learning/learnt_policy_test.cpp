// SPDX-License-Identifier: MIT
#include "skills/intercept/learnt_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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
    ASSERT_EQ(valuefn::saveValue(path, g, learntMetadata(c, "unit\ntest")), "");
    auto p = LearntPolicy::fromFile(path);
    ASSERT_TRUE(p.ok()) << p.message();
    EXPECT_EQ(p.value()->config().action_set, ActionSet::Modern);
    EXPECT_DOUBLE_EQ(p.value()->config().turn_step_deg, 7.5);
    EXPECT_EQ(p.value()->config().dash_powers, (std::vector<double>{100, 50}));
    EXPECT_DOUBLE_EQ(p.value()->config().turn_cost_factor, 1.21);
    EXPECT_EQ(p.value()->config().aimed_turns, 12);
    ASSERT_EQ(valuefn::saveValue(path, g, "something else"), "");
    EXPECT_FALSE(LearntPolicy::fromFile(path).ok());
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace rc2d::skills
