// SPDX-License-Identifier: MIT
#include "skills/intercept/mb_policy.h"

#include "skills/intercept/intercept_env.h"

#include <algorithm>

namespace rc2d::skills {

InterceptDecision MbPolicy::decide(const InterceptContext& ctx) {
    const physics::Model& model = *ctx.model;
    const SimState s0 = simStateOf(ctx);
    if (s0.kickable(model)) return {physics::NoCommand{}, 0};
    const int horizon = kInterceptHorizon;
    // The ball's path and the reach bound first only for the cycles most intercepts need, all
    // `horizon` when the search goes on (the same iterations, so the same doubles).
    int known = std::min(horizon, kFirstCycles);
    predictBall(model, ctx.ball, known, traj_);
    reachBoundTable(model, ctx.self, known, reach_);
    const double r_kick = kickableArea(model, ctx.self);
    physics::Rng rng(0);  // the planning model is noise-free: never drawn from

    bool reachable_so_far = false;
    for (int t = 1; t <= horizon; ++t) {
        if (t > known) {
            known = horizon;
            predictBall(model, ctx.ball, known, traj_);
            reachBoundTable(model, ctx.self, known, reach_);
        }
        // Skip t while the ball is out of reach at every cycle up to t (admissible bound):
        // no rule, however aimed, can make it kickable that early.
        const auto tt = static_cast<std::size_t>(t);
        if (!reachable_so_far) {
            if ((traj_[tt] - ctx.self.pos).norm() - r_kick > reach_[tt]) continue;
            reachable_so_far = true;
        }
        const geom::Vec2 target = traj_[tt];
        const std::optional<int> n = rollout(model, s0, t,
                                             [&](const SimState& s, int) {
                                                 return turnOrDash(model, s.self, target, tol_);
                                             },
                                             rng);
        if (n) return {turnOrDash(model, ctx.self, target, tol_), n};
    }
    // Nothing reachable within the horizon (known == horizon here): run for the ball's last
    // predicted position.
    return {turnOrDash(model, ctx.self, traj_.back(), tol_), std::nullopt};
}

}  // namespace rc2d::skills
