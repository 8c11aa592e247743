// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "skills/intercept/auto_policy.h"
#include "skills/intercept/intercept_factory.h"
#include "skills/intercept/sim.h"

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
                   rng);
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

}  // namespace
}  // namespace rc2d::skills
