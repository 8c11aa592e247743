// SPDX-License-Identifier: MIT
#include "skills/intercept/newton_policy.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/control.h"

namespace rc2d::skills {

using geom::Vec2;

namespace {

// The continuous model's pieces (deliberately not the discrete server step).
struct NewtonModel {
    Vec2 b0, v0, p0;
    double log_d = 0.0, one_minus_d = 1.0;
    double vmax = 1.0, r_kick = 1.0, lag = 0.0;
    Vec2 ball(double t) const { return b0 + v0 * ((1.0 - std::exp(log_d * t)) / one_minus_d); }
    Vec2 ballVel(double t) const { return v0 * (-log_d * std::exp(log_d * t) / one_minus_d); }
};

}  // namespace

InterceptDecision NewtonPolicy::decide(const InterceptContext& ctx) {
    const physics::Model& model = *ctx.model;
    const auto& type = model.type(ctx.self.type_index);
    const auto& derived = model.derivedType(ctx.self.type_index);
    NewtonModel m;
    m.b0 = ctx.ball.pos;
    m.v0 = ctx.ball.vel;
    m.p0 = ctx.self.pos;
    const double d = model.server.ball_decay;
    m.log_d = std::log(std::max(d, 1e-9));
    m.one_minus_d = std::max(1e-9, 1.0 - d);
    m.vmax = std::max(1e-6, derived.real_speed_max);
    m.r_kick = derived.kickable_area;
    // A player starting from rest lags decay / (1 - decay) cycles behind a top-speed runner.
    m.lag = type.player_decay / std::max(1e-9, 1.0 - type.player_decay);
    if ((m.b0 - m.p0).norm() <= m.r_kick) return {physics::NoCommand{}, 0};
    const double max_turn = std::max(1e-9, physics::maxTurnRad(model, ctx.self));

    auto delay = [&](double t) {
        const Vec2 to = m.ball(t) - m.p0;
        const double err = std::abs(geom::normalizeRad(to.angleRad() - ctx.self.body_rad));
        const double turns = err > tol_.epsRad(to.norm()) ? std::ceil(err / max_turn) : 0.0;
        return turns + m.lag;
    };
    // g(t) = distance still to cover minus what the player covers by t; its first root is t*.
    auto g = [&](double t) {
        return (m.ball(t) - m.p0).norm() - m.r_kick - m.vmax * std::max(0.0, t - delay(t));
    };
    const double t_max = kInterceptHorizon;
    double t = 0.0;
    bool found = false;
    for (int it = 0; it < 60 && t <= t_max; ++it) {
        const double gt = g(t);
        if (gt <= 1e-6) {
            found = true;
            break;
        }
        const Vec2 rel = m.ball(t) - m.p0;
        const double moving = t > delay(t) ? m.vmax : 0.0;
        const double slope = rel.dot(m.ballVel(t)) / std::max(1e-9, rel.norm()) - moving;
        // Newton step where g falls; where it does not (player still turning or the ball
        // running away faster) step ahead by one cycle.
        t += slope < -1e-9 ? std::min(-gt / slope, 20.0) : 1.0;
    }
    if (!found) return {turnOrDash(model, ctx.self, m.ball(t_max), tol_), std::nullopt};
    const int cycles = static_cast<int>(std::ceil(t - 1e-9));
    return {turnOrDash(model, ctx.self, m.ball(std::ceil(t - 1e-9)), tol_), cycles};
}

}  // namespace rc2d::skills
