// SPDX-License-Identifier: MIT
#include "learning/noisy_finetune.h"

#include <gtest/gtest.h>

#include "learning/situations.h"
#include "skills/intercept/intercept_env.h"
#include "skills/intercept/mb_policy.h"
#include "valuefn/grid_value.h"

namespace rc2d::learn {
namespace {

namespace ph = rc2d::physics;

TEST(NoisyFinetune, MbLabelIsTheNoiseFreeEpisodeWithoutNoiseAndVariesWithIt) {
    const auto noisy = ph::Model::withDefaultType(params::ServerParams::v19Defaults());
    const auto nf = noisy.noiseFree();
    const auto sits = generateSituations(20, 5, nf.server);
    int varies = 0;
    for (const auto& sit : sits) {
        const auto s = skills::simStateOf(sit, nf);
        skills::MbPolicy mb(skills::TurnTolerance{});
        skills::InterceptContext ctx;
        ctx.model = &nf;
        ph::Rng rng(0);
        skills::InterceptEnv env(nf, rng);
        env.reset(s);
        skills::playEpisode(env, mb, ctx);
        EXPECT_DOUBLE_EQ(meanNoisyMbCycles(nf, nf, s, 3, 7), env.cycles());
        const double a = meanNoisyMbCycles(noisy, nf, s, 3, 7);
        EXPECT_DOUBLE_EQ(a, meanNoisyMbCycles(noisy, nf, s, 3, 7));  // seeded
        varies += a != env.cycles();
    }
    EXPECT_GT(varies, 0);
}

TEST(NoisyFinetune, RefitIsDeterministicAndIndependentOfThreads) {
    NoisyFinetuneConfig c;
    c.starts = 2;
    c.contenders = 1;
    c.label_rollouts = 1;
    c.epochs = 1;
    skills::LearntActionConfig actions;
    actions.turn_step_deg = 30.0;
    const valuefn::GridValue start({2, 2, 2, 2, 2, 2}, valuefn::GridValue::Mode::Multilinear, 20.0);
    valuefn::GridValue a = start, b = start;
    c.threads = 1;
    const auto ra = fineTuneUnderNoise(a, actions, c);
    c.threads = 2;
    const auto rb = fineTuneUnderNoise(b, actions, c);
    EXPECT_GT(ra.states, 2U);
    EXPECT_EQ(ra.states, rb.states);
    EXPECT_DOUBLE_EQ(ra.label_mean, rb.label_mean);
    int moved = 0;
    for (double t : {0.1, 0.3, 0.5, 0.7}) {
        const double x[6] = {t, 0.5, t, 0.5, 0.5, t};
        EXPECT_DOUBLE_EQ(a.evaluate(x), b.evaluate(x));
        moved += a.evaluate(x) != start.evaluate(x);
    }
    EXPECT_GT(moved, 0);
}

}  // namespace
}  // namespace rc2d::learn
