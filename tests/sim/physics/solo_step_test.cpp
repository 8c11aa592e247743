// SPDX-License-Identifier: MIT
// physics::stepSolo (the intercept's one-player step) gives the same doubles and draws the same
// random numbers as physics::step on random states and commands (physics::checkSoloStep).
#include <gtest/gtest.h>

#include <vector>

#include "sim/physics/solo_check.h"
#include "sim/physics/solo_step.h"

namespace rc2d::physics {
namespace {

// The default type and two heterogeneous-like variants, so the check sees other sizes, decays,
// inertia and stamina figures.
Model threeTypes() {
    const auto sp = params::ServerParams::v19Defaults();
    std::vector<params::PlayerType> types(3, params::PlayerType::defaultType(sp));
    // decay, inertia, dash_power_rate, kickable_margin, speed max, extra stamina, effort range
    const double v[2][8] = {{0.47, 6.5, 0.0052, 0.8, 1.05, 90.0, 0.92, 0.52},
                            {0.35, 3.8, 0.0067, 0.62, 1.2, 50.0, 1.0, 0.6}};
    for (int i = 0; i < 2; ++i) {
        auto& t = types[static_cast<std::size_t>(i) + 1];
        t.player_decay = v[i][0];
        t.inertia_moment = v[i][1];
        t.dash_power_rate = v[i][2];
        t.kickable_margin = v[i][3];
        t.player_speed_max = v[i][4];
        t.extra_stamina = v[i][5];
        t.effort_max = v[i][6];
        t.effort_min = v[i][7];
    }
    return Model::withTypes(sp, types);
}

TEST(SoloStep, NoiseFreeEqualsTheGeneralStepBitForBit) {
    const Model m = threeTypes().noiseFree();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const SoloCheckReport r = checkSoloStep(m, seed, 3000);
        EXPECT_TRUE(r.ok()) << "seed " << seed << ": " << r.first;
        EXPECT_GT(r.steps, 50000);
        EXPECT_GT(r.collisions, 100);  // the comparison covers ball-player collisions
        EXPECT_GT(r.posts, 5);         // and the goal posts
    }
}

TEST(SoloStep, NoisyEqualsTheGeneralStepWithTheSameRandomNumbers) {
    const Model m = threeTypes();
    const SoloCheckReport r = checkSoloStep(m, 7, 3000);
    EXPECT_TRUE(r.ok()) << r.first;
    EXPECT_GT(r.steps, 50000);
}

TEST(SoloStep, AppliesToDashTurnAndNothingOnly) {
    BallState b;
    PlayerState p;
    EXPECT_TRUE(soloStepApplies(b, p, Dash{100, 30}));
    EXPECT_TRUE(soloStepApplies(b, p, Turn{40}));
    EXPECT_TRUE(soloStepApplies(b, p, NoCommand{}));
    EXPECT_FALSE(soloStepApplies(b, p, Kick{50, 0}));
    EXPECT_FALSE(soloStepApplies(b, p, BipedalDash{Dash{100, 0}, std::nullopt}));
    p.tackle_cycles = 3;
    EXPECT_FALSE(soloStepApplies(b, p, Dash{100, 0}));
    p.tackle_cycles = 0;
    b.holder = 0;
    EXPECT_FALSE(soloStepApplies(b, p, Dash{100, 0}));
}

TEST(SoloStep, IsNoiseFreeSeesEveryNoiseSource) {
    const Model noisy = threeTypes();
    EXPECT_FALSE(isNoiseFree(noisy));
    EXPECT_TRUE(isNoiseFree(noisy.noiseFree()));
    Model kick = noisy.noiseFree();
    kick.types[2].kick_rand = 0.1;
    EXPECT_FALSE(isNoiseFree(kick));
}

TEST(SoloStep, NoiseFreeStepDrawsNoRandomNumbers) {
    const Model m = threeTypes().noiseFree();
    Rng rng(5), fresh(5);
    BallState b;
    b.vel = {1.0, 0.3};
    PlayerState p;
    p.pos = {-3, 1};
    stepSolo(m, b, p, Dash{100, 30}, rng);
    stepSolo(m, b, p, Turn{40}, rng);
    stepSolo(m, b, p, NoCommand{}, rng);
    EXPECT_EQ(rng.uniform(0.0, 1.0), fresh.uniform(0.0, 1.0));
}

}  // namespace
}  // namespace rc2d::physics
