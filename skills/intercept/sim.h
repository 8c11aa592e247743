// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "skills/intercept/intercept_policy.h"
#include "sim/physics/command.h"
#include "sim/physics/model.h"
#include "sim/physics/rng.h"
#include "sim/physics/state.h"

namespace rc2d::skills {

/// The episode limit of docs/intercept-benchmark.md, cycles: the one constant for the
/// evaluation, the trainer and the replay (InterceptEnv's default limit) and how far ahead the
/// planners look.
inline constexpr int kInterceptHorizon = 100;

/// The small copyable prediction state every intercept planner steps forward: one ball and the
/// player itself. advance() is physics::step() on exactly these two objects, the same call the
/// episode simulator makes, so a plan's outcome and the simulated outcome agree bit for bit in
/// the noise-free setting.
struct SimState {
    physics::BallState ball;
    physics::PlayerState self;

    /// One server cycle with `cmd` as the player's body command (noise comes from rng; planners
    /// pass a noise-free model, so rng is never drawn from).
    void advance(const physics::Model& model, const physics::BodyCommand& cmd, physics::Rng& rng);
    /// True when the ball is kickable: |ball - self| <= kickable_area of the player's type
    /// (the episode end of docs/intercept-benchmark.md; Player::kick's test, edge included).
    bool kickable(const physics::Model& model) const;
};

/// True when every field of a and b has the same bits (doubles compared as bits: -0.0 and 0.0
/// differ, a NaN equals itself), i.e. any deterministic computation gives the same on both.
bool sameState(const SimState& a, const SimState& b);

/// The state a policy sees, as a SimState.
SimState simStateOf(const InterceptContext& ctx);

/// kickable_area of the player's type, m.
double kickableArea(const physics::Model& model, const physics::PlayerState& self);

/// Fills out[t] with the ball position t cycles ahead, t = 0..horizon, stepping the ball alone
/// through physics::step (no player, so no collisions).
void predictBall(const physics::Model& model, const physics::BallState& ball, int horizon,
                 std::vector<geom::Vec2>& out);

/// Admissible upper bound on the distance the player can move in r cycles from its state:
/// sum over cycles of min(speed_max, decayed speed + geometric sum of the largest dash
/// acceleration). No action sequence moves the player further (MPObject::_inc order).
double reachBound(const physics::Model& model, const physics::PlayerState& self, int r);

/// Table form of reachBound: out[r] for r = 0..horizon.
void reachBoundTable(const physics::Model& model, const physics::PlayerState& self, int horizon,
                     std::vector<double>& out);

/// True when no command sequence can make the ball kickable at any of the next `cycles`
/// cycles from `s`: at every t = 1..cycles the ball's predicted position is farther from the
/// player than the kickable area plus reachBound(t) (MbPolicy's skip test). Admissible, so a
/// rollout from `s` needs more than `cycles` cycles. Scratch buffers reused.
bool outOfReach(const physics::Model& model, const SimState& s, int cycles,
                std::vector<geom::Vec2>& traj, std::vector<double>& reach);

/// How the turn-or-dash rule picks its angle tolerance.
struct TurnTolerance {
    bool brainstormers = true;  ///< eps = max(min_rad, asin(1/d)) (d < 1: pi/2)
    double fixed_rad = 0.3;     ///< used when !brainstormers; also the floor min_rad
    /// The tolerance for a target at distance d metres, radians.
    double epsRad(double d) const;
};

/// The paper's per-cycle rule (Algorithm 1's inner rule): if the angle between the body and the
/// direction to `target` exceeds eps, turn towards it (the largest turn the inertia allows),
/// else dash at full power forwards.
physics::BodyCommand turnOrDash(const physics::Model& model, const physics::PlayerState& self,
                                geom::Vec2 target, const TurnTolerance& tol);

}  // namespace rc2d::skills
