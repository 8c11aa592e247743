// SPDX-License-Identifier: MIT
#include "skills/intercept/cmu_policy.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/control.h"

namespace rc2d::skills {

using geom::Vec2;

void CmuPolicy::ensureRunTable(const physics::Model& model, int type_index) {
    const auto& type = model.type(type_index);
    const RunKey key{type.dash_power_rate,     type.player_decay,          type.effort_max,
                     type.player_speed_max,    model.server.max_dash_power,
                     model.server.player_accel_max};
    if (key == run_key_ && !run_.empty()) return;
    // A player of this type at rest, facing +x, far from the ball, dashing at full power.
    SimState s;
    s.self.type_index = type_index;
    s.ball.pos = Vec2(1.0e6, 1.0e6);
    physics::Rng rng(0);
    run_.assign(1, 0.0);
    for (int n = 1; n <= kInterceptHorizon; ++n) {
        s.advance(model, physics::Dash{model.server.max_dash_power, 0.0}, rng);
        run_.push_back(s.self.pos.x);
    }
    run_key_ = key;
}

InterceptDecision CmuPolicy::decide(const InterceptContext& ctx) {
    const physics::Model& model = *ctx.model;
    const double r_kick = kickableArea(model, ctx.self);
    if ((ctx.ball.pos - ctx.self.pos).norm() <= r_kick) return {physics::NoCommand{}, 0};
    ensureRunTable(model, ctx.self.type_index);
    predictBall(model, ctx.ball, kInterceptHorizon, traj_);
    const double max_turn = std::max(1e-9, physics::maxTurnRad(model, ctx.self));
    for (int t = 1; t <= kInterceptHorizon; ++t) {
        const Vec2 to = traj_[static_cast<std::size_t>(t)] - ctx.self.pos;
        const double need = to.norm() - r_kick;
        const double err = std::abs(geom::normalizeRad(to.angleRad() - ctx.self.body_rad));
        const int turns = err > tol_.epsRad(to.norm())
                              ? static_cast<int>(std::ceil(err / max_turn - 1e-12))
                              : 0;
        const auto it = std::lower_bound(run_.begin(), run_.end(), need);
        const int dashes = need <= 0.0 ? 0 : static_cast<int>(it - run_.begin());
        if (it != run_.end() && turns + dashes <= t) {
            return {turnOrDash(model, ctx.self, traj_[static_cast<std::size_t>(t)], tol_), t};
        }
    }
    return {turnOrDash(model, ctx.self, traj_.back(), tol_), std::nullopt};
}

}  // namespace rc2d::skills
