// SPDX-License-Identifier: MIT
// The v14+ stamina model (rcssserver 19 Player::updateStamina) and the catch-ban countdown of
// Player::updateCapacity, both at the end of every step (before_kick_off included).
#include <algorithm>

#include "sim/params/formulas.h"
#include "sim/physics/internal.h"

namespace rc2d::physics::detail {

void updateStamina(const Model& model, PlayerState& p) {
    const auto& sp = model.server;
    const auto& type = model.type(p.type_index);
    // Thresholds are fractions of stamina_max; recovery never rises within a half.
    if (p.stamina <= params::recoveryDropStamina(sp)) {
        if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
        if (p.recovery < sp.recover_min) p.recovery = sp.recover_min;
    }
    if (p.stamina <= params::effortDropStamina(sp)) {
        if (p.effort > type.effort_min) p.effort -= sp.effort_dec;
        if (p.effort < type.effort_min) p.effort = type.effort_min;
    }
    if (p.stamina >= params::effortRiseStamina(sp) && p.effort < type.effort_max) {
        p.effort += sp.effort_inc;
        if (p.effort > type.effort_max) p.effort = type.effort_max;
    }
    double inc = std::min(p.recovery * type.stamina_inc_max, sp.stamina_max - p.stamina);
    const bool limited = sp.stamina_capacity >= 0.0;  // a negative capacity disables the limit
    if (limited && inc > p.capacity) inc = p.capacity;
    p.stamina += inc;
    if (p.stamina > sp.stamina_max) p.stamina = sp.stamina_max;
    if (limited) {
        p.capacity -= inc;
        if (p.capacity < 0.0) p.capacity = 0.0;
    }
    if (p.catch_ban > 0) --p.catch_ban;
}

}  // namespace rc2d::physics::detail
