// SPDX-License-Identifier: MIT
#pragma once

// The one intercept environment (docs/intercept-benchmark.md "An episode"): a start situation,
// one physics step per command, the end at the first cycle whose start has the ball kickable
// or at the cycle limit. The evaluation, the trainer's episodes, the oracle's seeds, auto's
// rollouts, the planners' rollouts and the skill replay all run their episodes through it.

#include <cstdint>
#include <optional>

#include "sim/physics/command.h"
#include "sim/physics/model.h"
#include "sim/physics/rng.h"
#include "sim/physics/state.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// One start situation in the benchmark's format (docs/intercept-benchmark.md): global field
/// coordinates, metres, metres/cycle, degrees; the state at the START of cycle 0.
struct Situation {
    std::int64_t id = 0;
    double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
    double player_x = 0, player_y = 0, player_vx = 0, player_vy = 0;
    double player_body_dir = 0;  ///< degrees
    int player_type = 0;
    double stamina = 8000.0;     ///< defaults to stamina_max
    double effort = 1.0;
    double recovery = 1.0;
};

/// The physical start state of a situation (pending body = body, velocities post-decay, the
/// stamina capacity of the model's server parameters).
physics::PlayerState playerStateOf(const Situation& s, const physics::Model& model);
/// The ball's start state of a situation.
physics::BallState ballStateOf(const Situation& s);
/// Both, as the SimState an episode starts from.
SimState simStateOf(const Situation& s, const physics::Model& model);

/// How an episode stands at the start of cycle k.
enum class EpisodeEnd : std::uint8_t {
    Running,   ///< neither: the player acts in cycle k
    Kickable,  ///< the ball is kickable: over after k cycles, a success
    Limit,     ///< k reached the limit with the ball not kickable: a failure (limit cycles)
};
/// The episode rule at the start of cycle k (the kickable test wins at k == limit).
inline EpisodeEnd episodeEnd(int k, bool kickable, int limit) {
    if (kickable) return EpisodeEnd::Kickable;
    return k >= limit ? EpisodeEnd::Limit : EpisodeEnd::Running;
}

/// One intercept episode: reset(situation), then step(command) while !done(). cycles() counts
/// the steps; once done it is the episode's length (the limit on failure). The model steps the
/// world (noise drawn from rng when it is noisy); both must outlive the environment.
class InterceptEnv {
public:
    /// `limit` cycles at most (the benchmark's kInterceptHorizon; planners and replays pass less).
    InterceptEnv(const physics::Model& model, physics::Rng& rng, int limit = kInterceptHorizon)
        : model_(&model), rng_(&rng), limit_(limit) {}

    /// Starts an episode from a benchmark situation, converted under the environment's model.
    void reset(const Situation& situation) { reset(simStateOf(situation, *model_)); }
    /// Starts an episode from the state at the start of cycle 0.
    void reset(const SimState& start) {
        state_ = start;
        cycles_ = 0;
        judge();
    }
    /// Plays `command` as the player's body command of the current cycle (one physics::step).
    /// Only while !done().
    void step(const physics::BodyCommand& command) {
        state_.advance(*model_, command, *rng_);
        ++cycles_;
        judge();
    }

    bool done() const { return end_ != EpisodeEnd::Running; }
    /// Done with the ball kickable (within the limit).
    bool success() const { return end_ == EpisodeEnd::Kickable; }
    /// Cycles played; when done, the first k at whose start the ball is kickable, or the limit.
    int cycles() const { return cycles_; }
    int limit() const { return limit_; }
    /// The state at the start of the current cycle.
    const SimState& state() const { return state_; }
    const physics::Model& model() const { return *model_; }

    /// The episode's end test: the ball within the kickable area of the player's type, the edge
    /// included (physics::ballKickable, rcssserver Player::ballKickable).
    static bool kickable(const physics::Model& model, const SimState& s) {
        return s.kickable(model);
    }

private:
    void judge() { end_ = episodeEnd(cycles_, kickable(*model_, state_), limit_); }

    const physics::Model* model_;
    physics::Rng* rng_;
    int limit_;
    SimState state_;
    int cycles_ = 0;
    EpisodeEnd end_ = EpisodeEnd::Running;
};

/// Plays the episode in `env` (already reset) to its end with `policy`: each cycle the policy
/// decides from `ctx` (its model, action set and world) with the current state's self and ball.
/// The one loop for a policy's episode where nothing else is recorded (learn::runEpisode also
/// times decisions and enforces the action set); `on_command` sees each command before it is
/// stepped (MB's labels count its turns).
template <class OnCommand>
void playEpisode(InterceptEnv& env, InterceptPolicy& policy, InterceptContext ctx,
                 OnCommand&& on_command) {
    while (!env.done()) {
        ctx.self = env.state().self;
        ctx.ball = env.state().ball;
        const physics::BodyCommand cmd = policy.decide(ctx).command;
        on_command(cmd);
        env.step(cmd);
    }
}
inline void playEpisode(InterceptEnv& env, InterceptPolicy& policy, InterceptContext ctx) {
    playEpisode(env, policy, ctx, [](const physics::BodyCommand&) {});
}

/// An episode of `rule` (a callable (SimState, cycle) -> BodyCommand) from s with at most
/// `cycles` cycles: the first cycle j in [0, cycles] at whose start the ball is kickable; none
/// when it is not kickable within `cycles`.
template <class Rule>
std::optional<int> rollout(const physics::Model& model, const SimState& s, int cycles, Rule&& rule,
                           physics::Rng& rng) {
    InterceptEnv env(model, rng, cycles);
    env.reset(s);
    while (!env.done()) env.step(rule(env.state(), env.cycles()));
    if (!env.success()) return std::nullopt;
    return env.cycles();
}

}  // namespace rc2d::skills
