// SPDX-License-Identifier: MIT
// The intercept environment: hand-computed episodes (kickable at once, out of reach, a ball
// rolling onto a still player), the limit, the situation conversion, and its cycle count
// against the episode loop it replaced.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "skills/intercept/intercept_env.h"
#include "skills/intercept/intercept_factory.h"

namespace rc2d::skills {
namespace {

namespace ph = rc2d::physics;

/// Player of type 0 at the origin, at rest, facing +x; the ball at (x, 0) with velocity (vx, 0).
Situation ballOnTheXAxis(double x, double vx) {
    Situation s;
    s.ball_x = x;
    s.ball_vx = vx;
    return s;
}

ph::Model noiseFreeModel() {
    return ph::Model::withDefaultType(params::ServerParams::v19Defaults()).noiseFree();
}

/// Steps the environment with no command until it is done; returns the number of steps.
int idleUntilDone(InterceptEnv& env) {
    int steps = 0;
    while (!env.done()) {
        env.step(ph::NoCommand{});
        ++steps;
    }
    return steps;
}

TEST(InterceptEnv, BallAlreadyKickableIsDoneAtZeroCycles) {
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(0);
    InterceptEnv env(m, rng);
    env.reset(ballOnTheXAxis(1.0, 0.0));
    EXPECT_TRUE(env.done());
    EXPECT_TRUE(env.success());
    EXPECT_EQ(env.cycles(), 0);
    // The edge counts: 1.085 m = player_size 0.3 + kickable_margin 0.7 + ball_size 0.085.
    env.reset(ballOnTheXAxis(1.085, 0.0));
    EXPECT_TRUE(env.done());
    EXPECT_EQ(env.cycles(), 0);
    env.reset(ballOnTheXAxis(1.086, 0.0));
    EXPECT_FALSE(env.done());
}

TEST(InterceptEnv, UnreachableBallFailsAtTheLimit) {
    // The ball 30 m away rolling away at 3 m/cycle; the player stands: never kickable.
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(0);
    InterceptEnv env(m, rng);
    env.reset(ballOnTheXAxis(30.0, 3.0));
    EXPECT_EQ(idleUntilDone(env), kInterceptHorizon);
    EXPECT_TRUE(env.done());
    EXPECT_FALSE(env.success());
    EXPECT_EQ(env.cycles(), 100);
    // A shorter limit ends there.
    InterceptEnv short_env(m, rng, 7);
    short_env.reset(ballOnTheXAxis(30.0, 3.0));
    EXPECT_EQ(idleUntilDone(short_env), 7);
    EXPECT_FALSE(short_env.success());
    EXPECT_EQ(short_env.cycles(), 7);
}

// Ball at 5 m rolling at 1 m/cycle onto the still player (ball_decay 0.94): it has covered
// (1 - 0.94^t) / 0.06 m after t cycles and must cover 5 - 1.085 = 3.915 m; t = 4 gives
// 3.654184, t = 5 gives 4.434933 (ball at 0.565067 m), so kickable first at the start of
// cycle 5. Standing at 10 m (the policies test's case) it is cycle 13.
TEST(InterceptEnv, BallRollingOntoAStillPlayerCountsTheCyclesByHand) {
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(0);
    InterceptEnv env(m, rng);
    env.reset(ballOnTheXAxis(5.0, -1.0));
    for (int k = 0; k < 5; ++k) {
        EXPECT_FALSE(env.done()) << k;
        EXPECT_EQ(env.cycles(), k);
        env.step(ph::NoCommand{});
    }
    EXPECT_TRUE(env.done());
    EXPECT_TRUE(env.success());
    EXPECT_EQ(env.cycles(), 5);
    EXPECT_NEAR(env.state().ball.pos.x, 0.565067, 1e-6);
    env.reset(ballOnTheXAxis(10.0, -1.0));
    EXPECT_EQ(idleUntilDone(env), 13);
    EXPECT_EQ(env.cycles(), 13);
    // Kickable exactly at the limit is a success (the kickable test comes first) ...
    InterceptEnv at_limit(m, rng, 5);
    at_limit.reset(ballOnTheXAxis(5.0, -1.0));
    idleUntilDone(at_limit);
    EXPECT_TRUE(at_limit.success());
    EXPECT_EQ(at_limit.cycles(), 5);
    // ... one cycle short of it a failure counted as the limit.
    InterceptEnv below(m, rng, 4);
    below.reset(ballOnTheXAxis(5.0, -1.0));
    idleUntilDone(below);
    EXPECT_FALSE(below.success());
    EXPECT_EQ(below.cycles(), 4);
}

TEST(InterceptEnv, TheRuleAtTheStartOfACycle) {
    EXPECT_EQ(episodeEnd(0, true, 100), EpisodeEnd::Kickable);
    EXPECT_EQ(episodeEnd(100, true, 100), EpisodeEnd::Kickable);
    EXPECT_EQ(episodeEnd(99, false, 100), EpisodeEnd::Running);
    EXPECT_EQ(episodeEnd(100, false, 100), EpisodeEnd::Limit);
    EXPECT_EQ(episodeEnd(0, false, 0), EpisodeEnd::Limit);
}

TEST(InterceptEnv, ConvertsASituationUnderItsModel) {
    params::ServerParams sp = params::ServerParams::v19Defaults();
    sp.stamina_capacity = 1234.0;
    const ph::Model m = ph::Model::withDefaultType(sp).noiseFree();
    const Situation s{.id = 3, .ball_x = 7, .ball_y = -2, .ball_vx = 0.5, .ball_vy = 0.25,
                      .player_x = 1, .player_y = 2, .player_vx = 0.1, .player_vy = -0.2,
                      .player_body_dir = 270.0, .player_type = 0, .stamina = 5000,
                      .effort = 0.9, .recovery = 0.8};
    ph::Rng rng(0);
    InterceptEnv env(m, rng);
    env.reset(s);
    const SimState& st = env.state();
    EXPECT_EQ(st.ball.pos, geom::Vec2(7, -2));
    EXPECT_EQ(st.ball.vel, geom::Vec2(0.5, 0.25));
    EXPECT_EQ(st.self.pos, geom::Vec2(1, 2));
    EXPECT_EQ(st.self.vel, geom::Vec2(0.1, -0.2));
    EXPECT_NEAR(st.self.body_rad, -geom::kPi / 2.0, 1e-12);
    EXPECT_EQ(st.self.pending_body_rad, st.self.body_rad);
    EXPECT_EQ(st.self.stamina, 5000);
    EXPECT_EQ(st.self.effort, 0.9);
    EXPECT_EQ(st.self.recovery, 0.8);
    EXPECT_EQ(st.self.capacity, 1234.0);
}

/// The episode loop of the evaluation before the environment (learn::runEpisode as it was).
std::pair<int, bool> oldEpisode(InterceptPolicy& p, const ph::Model& m, const ph::Model& plan,
                                SimState s, int max_cycles, ph::Rng& rng) {
    p.reset();
    for (int k = 0;; ++k) {
        if (s.kickable(m)) return {k, true};
        if (k >= max_cycles) return {max_cycles, false};
        s.advance(m, p.decide({&plan, s.self, s.ball, ActionSet::Classic}).command, rng);
    }
}

TEST(InterceptEnv, CountsLikeTheLoopItReplaced) {
    // Noisy and noise-free, several limits, mb from assorted starts: the same cycles, the same
    // outcome and the same final rng state.
    const ph::Model noisy = ph::Model::withDefaultType(params::ServerParams::v19Defaults());
    const ph::Model quiet = noisy.noiseFree();
    auto mb = makeInterceptPolicy("mb");
    int compared = 0, successes = 0;
    for (const ph::Model* m : {&quiet, &noisy}) {
        for (int limit : {3, 20, kInterceptHorizon}) {
            for (int i = 0; i < 12; ++i) {
                const double a = 0.5 * i;
                Situation s;
                s.ball_x = 4.0 + 3.0 * i * std::cos(a);
                s.ball_y = 3.0 * i * std::sin(a) - 2.0;
                s.ball_vx = 1.5 * std::cos(2.0 * a);
                s.ball_vy = 1.5 * std::sin(2.0 * a);
                s.player_body_dir = 30.0 * i;
                ph::Rng r1(ph::Rng::seedFor(7, static_cast<std::uint64_t>(i)));
                ph::Rng r2(ph::Rng::seedFor(7, static_cast<std::uint64_t>(i)));
                const auto [old_cycles, old_ok] =
                    oldEpisode(*mb, *m, quiet, simStateOf(s, *m), limit, r1);
                InterceptEnv env(*m, r2, limit);
                env.reset(s);
                mb->reset();
                while (!env.done()) {
                    const SimState& st = env.state();
                    env.step(mb->decide({&quiet, st.self, st.ball, ActionSet::Classic}).command);
                }
                EXPECT_EQ(env.cycles(), old_cycles) << i << " limit " << limit;
                EXPECT_EQ(env.success(), old_ok) << i << " limit " << limit;
                EXPECT_EQ(r1.engine()(), r2.engine()()) << i;
                ++compared;
                successes += old_ok;
            }
        }
    }
    EXPECT_EQ(compared, 72);
    EXPECT_GT(successes, 20);  // both outcomes are exercised
    EXPECT_LT(successes, 72);
}

TEST(InterceptEnv, RolloutIsAnEpisodeOfARule) {
    const ph::Model m = noiseFreeModel();
    ph::Rng rng(0);
    const SimState s = simStateOf(ballOnTheXAxis(5.0, -1.0), m);
    auto idle = [](const SimState&, int) -> ph::BodyCommand { return ph::NoCommand{}; };
    EXPECT_EQ(rollout(m, s, 100, idle, rng), std::optional<int>(5));
    EXPECT_EQ(rollout(m, s, 5, idle, rng), std::optional<int>(5));
    EXPECT_EQ(rollout(m, s, 4, idle, rng), std::nullopt);
    // The rule sees the cycle index of the state it is asked in.
    int last = -1;
    rollout(m, s, 100, [&](const SimState&, int j) -> ph::BodyCommand {
        EXPECT_EQ(j, last + 1);
        last = j;
        return ph::NoCommand{};
    }, rng);
    EXPECT_EQ(last, 4);
}

}  // namespace
}  // namespace rc2d::skills
