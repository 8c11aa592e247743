// SPDX-License-Identifier: MIT
#include "team/movement.h"

#include <algorithm>
#include <cmath>

#include "sim/params/formulas.h"

namespace rc2d::team {
namespace {

const params::PlayerType& selfType(const physics::Model& m, const SelfView& s) {
    static const params::PlayerType kDefault{};
    if (s.type_index < 0 || s.type_index >= static_cast<int>(m.types.size())) {
        return m.types.empty() ? kDefault : m.types[0];
    }
    return m.types[static_cast<size_t>(s.type_index)];
}

}  // namespace

physics::Turn turnTowards(const physics::Model& m, const SelfView& self, double dir_rad) {
    const auto& t = selfType(m, self);
    const double diff = geom::normalizeRad(dir_rad - self.body_rad);
    // Player::turn: the body turns by moment / (1 + inertia_moment * |v|); the velocity
    // reported is post-decay, and the turn happens in the next step with that velocity.
    const double moment = params::turnMomentFor(t, self.vel.norm(), geom::radToDeg(diff));
    return physics::Turn{std::clamp(moment, m.server.minmoment, m.server.maxmoment)};
}

physics::BodyCommand goTo(const physics::Model& m, const SelfView& self, Vec2 target,
                          double tolerance, double power) {
    const auto& t = selfType(m, self);
    // Where the current velocity carries us anyway (one cycle of drift).
    const Vec2 next = self.pos + self.vel;
    const Vec2 to = target - next;
    const double dist = to.norm();
    if ((target - self.pos).norm() <= tolerance) return physics::NoCommand{};
    const double diff = geom::normalizeRad(to.angleRad() - self.body_rad);
    const double allowed = std::max(geom::degToRad(12.0), std::atan2(tolerance, dist));
    if (std::abs(diff) > allowed) return turnTowards(m, self, to.angleRad());
    // Do not overshoot a near target: one dash moves at most power * dpr * effort.
    const double accel_full = params::dashPowerAccel(t, m.server.max_dash_power, self.effort);
    double p = power;
    if (accel_full > 0.0 && dist < accel_full) p = std::max(20.0, power * dist / accel_full);
    return physics::Dash{std::clamp(p, 0.0, m.server.max_dash_power), 0.0};
}

double staminaAwarePower(const physics::Model& m, const SelfView& self, double wanted) {
    const auto& t = selfType(m, self);
    // Below effort_dec_thr * stamina_max effort and recovery start to drop for good.
    const double low = m.server.effort_dec_thr * m.server.stamina_max + 600.0;
    if (self.stamina < low) return std::min(wanted, t.stamina_inc_max);
    return wanted;
}

}  // namespace rc2d::team
