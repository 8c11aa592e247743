// SPDX-License-Identifier: MIT
// The one-step fidelity check on the cut-down real match. The server's noise is bounded, so a
// faithful model's noise-free prediction must land within those bounds of every recorded
// outcome; a replay with the commands shifted by one cycle must not (the check can fail).
#include <gtest/gtest.h>

#include <string>

#include "replay/fidelity.h"
#include "replay/situations.h"

namespace rc2d::replay {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/replay/";

class FidelityTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GameLog g_value;
        auto g = readGameLog(kDir + "match_880_1110.rcg.gz", g_value);
        TextLog t_value;
        auto t = readTextLog(kDir + "match_880_1110.rcl.gz", t_value);
        ASSERT_TRUE(g.ok());
        ASSERT_TRUE(t.ok());
        game_ = new GameLog(std::move(g_value));
        text_ = new TextLog(std::move(t_value));
    }
    static void TearDownTestSuite() {
        delete game_;
        delete text_;
    }
    static const FidelityRow& row(const FidelityReport& r, const std::string& name) {
        for (const auto& x : r.rows) {
            if (x.name == name) return x;
        }
        ADD_FAILURE() << "no row " << name;
        return r.rows.front();
    }
    static GameLog* game_;
    static TextLog* text_;
};
GameLog* FidelityTest::game_ = nullptr;
TextLog* FidelityTest::text_ = nullptr;

TEST_F(FidelityTest, RecordedOutcomesLieWithinTheServerNoiseOfThePrediction) {
    const auto rep = measureOneStepFidelity(*game_, *text_, modelFromLog(*game_));
    // 340 frame pairs; the goal, the two foul stoppages and their set plays are left out.
    EXPECT_EQ(rep.transitions_total, 340u);
    EXPECT_GT(rep.transitions_used, 150u);
    EXPECT_EQ(rep.without_commands, 0u);
    ASSERT_EQ(rep.rows.size(), 11u);
    EXPECT_GT(row(rep, "ball pos, free").dist.n, 100u);
    EXPECT_EQ(row(rep, "ball pos, free").dist.within_bound, 1.0);
    EXPECT_EQ(row(rep, "ball vel, free").dist.within_bound, 1.0);
    EXPECT_GE(row(rep, "player pos, no collision").dist.within_bound, 0.999);
    EXPECT_GE(row(rep, "player vel, no collision").dist.within_bound, 0.999);
    EXPECT_GE(row(rep, "player body, turn").dist.within_bound, 0.999);
    // Without a turn the body does not move; the neck and stamina have no noise at all.
    EXPECT_EQ(row(rep, "player body, no turn").dist.within_bound, 1.0);
    EXPECT_EQ(row(rep, "player neck").dist.within_bound, 1.0);
    EXPECT_EQ(row(rep, "player stamina").dist.within_bound, 1.0);
    // Real noise is there: the errors are not zero.
    EXPECT_GT(row(rep, "ball pos, free").dist.mean, 0.005);
    EXPECT_GT(row(rep, "player pos, no collision").dist.mean, 0.005);
}

TEST_F(FidelityTest, CommandsOneCycleLateAreDetected) {
    TextLog shifted = *text_;
    for (auto& c : shifted.cycles) c.time += 1;
    const auto rep = measureOneStepFidelity(*game_, shifted, modelFromLog(*game_));
    // value(): a row without a bound must fail here, not compare as less than anything.
    EXPECT_LT(row(rep, "player stamina").dist.within_bound.value(), 0.9);
    EXPECT_LT(row(rep, "player body, no turn").dist.within_bound.value(), 0.95);
}

TEST_F(FidelityTest, NoisyPredictionIsWorseThanTheNoiseFreeOne) {
    FidelityOptions noisy;
    noisy.noise_free = false;
    const auto a = measureOneStepFidelity(*game_, *text_, modelFromLog(*game_));
    const auto b = measureOneStepFidelity(*game_, *text_, modelFromLog(*game_), noisy);
    // Two independent noise draws differ more than the expectation does from one of them.
    EXPECT_GT(row(b, "ball pos, free").dist.mean, row(a, "ball pos, free").dist.mean);
    EXPECT_GT(row(b, "player pos, no collision").dist.mean,
              row(a, "player pos, no collision").dist.mean);
}

}  // namespace
}  // namespace rc2d::replay
