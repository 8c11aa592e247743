// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "skills/intercept/auto_policy.h"
#include "skills/intercept/intercept_factory.h"
#include "skills/intercept/intercept_env.h"
#include "skills/intercept/learnt_policy.h"

namespace rc2d::skills {
namespace {

/// A candidate that never gets anywhere (always turns on the spot).
class SpinPolicy final : public InterceptPolicy {
public:
    std::string name() const override { return "spin"; }
    InterceptDecision decide(const InterceptContext&) override { return {physics::Turn{90.0}, {}}; }
};

physics::Model noiseFreeModel() {
    return physics::Model::withDefaultType(params::ServerParams::v19Defaults()).noiseFree();
}

InterceptContext contextFor(const physics::Model& m, geom::Vec2 ball, geom::Vec2 ball_vel,
                            double body_rad) {
    InterceptContext c;
    c.model = &m;
    c.self.body_rad = c.self.pending_body_rad = body_rad;
    c.ball.pos = ball;
    c.ball.vel = ball_vel;
    return c;
}

// Cycles until kickable when `p` drives the player from ctx (noise-free), -1 if never.
int episode(InterceptPolicy& p, const InterceptContext& ctx, int horizon = 100) {
    physics::Rng rng(0);
    p.reset();
    InterceptContext c = ctx;
    return rollout(*ctx.model, simStateOf(ctx), horizon,
                   [&](const SimState& s, int) {
                       c.self = s.self;
                       c.ball = s.ball;
                       return p.decide(c).command;
                   },
                   rng)
        .value_or(-1);
}

TEST(AutoPolicy, FallsBackToTheBasePolicyWithoutALearntModel) {
    const auto m = noiseFreeModel();
    auto a = makeAutoPolicy({{"model", "/nonexistent/model.rc2dv"}});
    auto* ap = dynamic_cast<AutoPolicy*>(a.get());
    ASSERT_NE(ap, nullptr);
    EXPECT_NE(ap->learntStatus(), "ok");
    auto mb = makeInterceptPolicy("mb");
    const auto ctx = contextFor(m, {8.0, 3.0}, {-0.5, 0.2}, 0.4);
    EXPECT_EQ(a->decide(ctx).command, mb->decide(ctx).command);
    EXPECT_EQ(ap->choices().at("fallback_missing"), 1);
}

TEST(AutoPolicy, PicksTheCandidateThatArrivesSooner) {
    const auto m = noiseFreeModel();
    // The "learnt" slot holds a useless policy: auto must act like mb.
    AutoPolicy a(makeInterceptPolicy("mb"), makeInterceptPolicy("mb"), std::make_unique<SpinPolicy>(),
                 std::make_unique<SpinPolicy>());
    auto mb = makeInterceptPolicy("mb");
    const auto ctx = contextFor(m, {10.0, -4.0}, {0.3, 0.6}, 2.0);
    EXPECT_EQ(a.decide(ctx).command, mb->decide(ctx).command);
    EXPECT_EQ(a.choices().at("mb"), 1);
    // Swapped: the useless policy as the base, mb as "learnt": auto picks mb's command.
    AutoPolicy b(std::make_unique<SpinPolicy>(), std::make_unique<SpinPolicy>(),
                 makeInterceptPolicy("mb"), makeInterceptPolicy("mb"));
    EXPECT_EQ(b.decide(ctx).command, mb->decide(ctx).command);
    EXPECT_EQ(b.choices().at("learnt"), 1);
}

TEST(AutoPolicy, OutsideTheLearntDomainUsesTheBase) {
    const auto m = noiseFreeModel();
    AutoPolicy a(makeInterceptPolicy("mb"), makeInterceptPolicy("mb"), makeInterceptPolicy("omni"),
                 makeInterceptPolicy("omni"));
    const auto far = contextFor(m, {45.0, 0.0}, {0.0, 0.0}, 0.0);  // 45 m > 40 m
    EXPECT_FALSE(a.inLearntDomain(far));
    a.decide(far);
    EXPECT_EQ(a.choices().at("fallback_domain"), 1);
}

TEST(AutoPolicy, NeverWorseThanTheBetterCandidateNoiseFree) {
    // With two deterministic, stateless candidates the arbiter's episode is at most the
    // better candidate's: each cycle it follows a plan that already achieves that many cycles.
    const auto m = noiseFreeModel();
    int checked = 0;
    for (double x : {-12.0, 5.0, 15.0}) {
        for (double vy : {-0.8, 0.0, 0.9}) {
            for (double body : {0.0, 2.5}) {
                const auto ctx = contextFor(m, {x, 4.0}, {-0.6, vy}, body);
                auto mb = makeInterceptPolicy("mb");
                auto omni = makeInterceptPolicy("omni");
                const int c_mb = episode(*mb, ctx);
                const int c_omni = episode(*omni, ctx);
                AutoPolicy a(makeInterceptPolicy("mb"), makeInterceptPolicy("mb"),
                             makeInterceptPolicy("omni"), makeInterceptPolicy("omni"));
                const int c_auto = episode(a, ctx);
                const int best = c_mb < 0 ? c_omni : (c_omni < 0 ? c_mb : std::min(c_mb, c_omni));
                if (best < 0) continue;
                ++checked;
                ASSERT_GE(c_auto, 0);
                EXPECT_LE(c_auto, best) << "x=" << x << " vy=" << vy << " body=" << body;
            }
        }
    }
    EXPECT_GT(checked, 10);
}

TEST(AutoPolicy, RolloutMemoAndEarlyStopGiveTheDefinitionsDecisions) {
    // The arbiter keeps its rollouts between cycles and stops the learnt one once it cannot beat
    // the base. The truth here is the rule itself: every cycle both candidates rolled out afresh
    // (up to 60 cycles), the learnt command only when it arrives strictly sooner, the chosen
    // rollout's cycles as the prediction. mb and the shipped model, whole episodes.
    const auto m = noiseFreeModel();
    auto load = [] {
        auto p = LearntPolicy::fromFile(defaultLearntModelPath());
        EXPECT_TRUE(p) << p.message();
        return std::move(p.value());
    };
    AutoPolicy a(makeInterceptPolicy("mb"), makeInterceptPolicy("mb"), load(), load());
    auto mb = makeInterceptPolicy("mb");
    auto learnt = load();
    int cycles = 0, learnt_taken = 0;
    for (double x : {-12.0, 6.0, 15.0}) {
        for (double vy : {-0.8, 0.1, 0.9}) {
            for (double body : {0.0, 2.5}) {
                auto ctx = contextFor(m, {x, 4.0}, {-0.6, vy}, body);
                a.reset();
                physics::Rng rng(0);
                SimState s = simStateOf(ctx);
                for (int k = 0; k < 60 && !s.kickable(m); ++k, ++cycles) {
                    ctx.self = s.self;
                    ctx.ball = s.ball;
                    const int c_mb = episode(*mb, ctx, 60);
                    const int c_l = episode(*learnt, ctx, 60);
                    const bool take = c_l >= 0 && (c_mb < 0 || c_l < c_mb);
                    learnt_taken += take;
                    const auto want = take ? learnt->decide(ctx) : mb->decide(ctx);
                    const auto got = a.decide(ctx);
                    ASSERT_EQ(got.command, want.command) << "x=" << x << " vy=" << vy << " cycle " << k;
                    const int c = take ? c_l : c_mb;
                    if (c >= 0) EXPECT_EQ(got.predicted_cycles, c);
                    s.advance(m, got.command, rng);
                }
            }
        }
    }
    EXPECT_GT(cycles, 100);
    EXPECT_GT(learnt_taken, 0);  // both branches of the rule are exercised
}

// The server's default noise (player_rand 0.1, ball_rand 0.05, kick_rand 0.1).
physics::Model noisyModel() {
    return physics::Model::withDefaultType(params::ServerParams::v19Defaults());
}

std::unique_ptr<AutoPolicy> mbVersusOmni(AutoConfig cfg) {
    return std::make_unique<AutoPolicy>(makeInterceptPolicy("mb"), makeInterceptPolicy("mb"),
                                        makeInterceptPolicy("omni"), makeInterceptPolicy("omni"), cfg);
}

// The choice counted by the arbiter's last decide().
std::string lastChoice(const AutoPolicy& a, const std::map<std::string, std::int64_t>& before) {
    for (const auto& [k, v] : a.choices()) {
        const auto it = before.find(k);
        if (it == before.end() || it->second != v) return k;
    }
    return "";
}

TEST(AutoPolicy, UnderNoiseKeepsTheBaseWhenTheAlternativesAdvantageIsWithinTheMargin) {
    // Hand-made states (modern action set, omni in the learnt slot) where the noise-free
    // arbiter deviates from mb because omni's noise-free rollout is shorter. In a noisy world
    // the arbiter scores both commands by their expected cycles under the noise and keeps to
    // mb unless omni's is lower by more than the margin: in the states where it is not, it
    // must act like mb although the noise-free comparison says otherwise.
    const auto noisy = noisyModel();
    const auto nf = noisy.noiseFree();
    ASSERT_TRUE(hasMotionNoise(noisy));
    ASSERT_FALSE(hasMotionNoise(nf));
    AutoConfig ignore;
    ignore.noise = AutoConfig::Noise::Ignore;
    const AutoConfig aware;  // the defaults: noise-aware, margin noise_margin
    ASSERT_GT(aware.noise_margin, 0.0);
    auto old_arbiter = mbVersusOmni(ignore);
    auto arbiter = mbVersusOmni(aware);
    auto mb = makeInterceptPolicy("mb");
    int deviated = 0, kept = 0;
    for (double x : {-6.0, 3.0, 8.0, 14.0}) {
        for (double vy : {-1.2, -0.5, 0.4, 1.1}) {
            for (double body : {0.0, 1.6, 3.0}) {
              for (double pv : {0.0, 0.4}) {
                auto ctx = contextFor(nf, {x, 3.0}, {-0.8, vy}, body);
                ctx.self.vel = geom::Vec2{0.0, pv};
                ctx.action_set = ActionSet::Modern;
                ctx.world = &noisy;
                auto before = old_arbiter->choices();
                old_arbiter->decide(ctx);  // noise=ignore: the noise-free rollouts only
                auto omni = makeInterceptPolicy("omni");
                const auto cmd_mb = mb->decide(ctx).command;
                const auto cmd_omni = omni->decide(ctx).command;
                if (lastChoice(*old_arbiter, before) != "learnt" || cmd_omni == cmd_mb) continue;
                ++deviated;
                before = arbiter->choices();
                const auto d = arbiter->decide(ctx);
                const std::string choice = lastChoice(*arbiter, before);
                ASSERT_TRUE(choice == "noisy_mb" || choice == "noisy_learnt") << choice;
                // The rule itself: omni only when its expected cycles under noise are lower by
                // more than the margin.
                const double q_mb = arbiter->expectedCyclesUnderNoise(cmd_mb, ctx, noisy);
                const double q_omni = arbiter->expectedCyclesUnderNoise(cmd_omni, ctx, noisy);
                EXPECT_EQ(choice == "noisy_learnt", q_omni < q_mb - aware.noise_margin)
                    << "x=" << x << " vy=" << vy << " body=" << body << " q_mb=" << q_mb
                    << " q_omni=" << q_omni;
                if (choice == "noisy_mb") {
                    ++kept;
                    EXPECT_EQ(d.command, cmd_mb);
                }
              }
            }
        }
    }
    // The grid must contain the case this test is about: the noise-free arbiter deviates
    // and the noise-aware one keeps to mb.
    EXPECT_GT(deviated, 0);
    EXPECT_GT(kept, 0);
}

TEST(AutoPolicy, NoiseFreeWorldKeepsTheNoiseFreeRule) {
    // With a noise-free world the noise-aware arbiter is the noise-free one, command for command.
    const auto nf = noiseFreeModel();
    AutoConfig ignore;
    ignore.noise = AutoConfig::Noise::Ignore;
    auto a = mbVersusOmni({});
    auto b = mbVersusOmni(ignore);
    for (double x : {-6.0, 8.0, 14.0}) {
        for (double vy : {-1.2, 0.4}) {
            auto ctx = contextFor(nf, {x, 3.0}, {-0.8, vy}, 1.6);
            ctx.action_set = ActionSet::Modern;
            ctx.world = &nf;
            EXPECT_EQ(a->decide(ctx).command, b->decide(ctx).command);
        }
    }
    EXPECT_EQ(a->choices(), b->choices());
}

TEST(AutoPolicy, NoiseOptionsAreChecked) {
    EXPECT_THROW(makeAutoPolicy({{"noise", "maybe"}}), std::invalid_argument);
    EXPECT_THROW(makeAutoPolicy({{"samples", "0"}}), std::invalid_argument);
    EXPECT_THROW(makeAutoPolicy({{"margin", "-1"}}), std::invalid_argument);
    EXPECT_THROW(makeAutoPolicy({{"seed", "x"}}), std::invalid_argument);
    EXPECT_NO_THROW(makeAutoPolicy({{"noise", "ignore"}, {"samples", "4"}, {"margin", "0.5"}, {"seed", "7"}}));
}

}  // namespace
}  // namespace rc2d::skills
