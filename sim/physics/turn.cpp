// SPDX-License-Identifier: MIT
// Turn and turn_neck on receipt (rcssserver 19 Player::turn, Player::turn_neck), and the
// per-player noise rates set in Player::init / Player::setPlayerType.
#include <algorithm>
#include <cmath>

#include "sim/params/formulas.h"
#include "sim/physics/formulas.h"
#include "sim/physics/internal.h"

namespace rc2d::physics {

double playerRand(const Model& model, const PlayerState& player) {
    const auto& sp = model.server;
    double r = sp.player_rand;
    if (sp.team_actuator_noise) r *= player.side == Side::Left ? sp.prand_factor_l : sp.prand_factor_r;
    return r;
}

double kickRand(const Model& model, const PlayerState& player) {
    const auto& sp = model.server;
    double r = model.type(player.type_index).kick_rand;
    if (sp.team_actuator_noise) {
        r *= player.side == Side::Left ? sp.kick_rand_factor_l : sp.kick_rand_factor_r;
    }
    return r;
}

double turnDeltaRad(const Model& model, const PlayerState& player, double moment_deg) {
    // NormalizeMoment clamps to [minmoment, maxmoment] and converts to radians; the turn is
    // damped by 1 + inertia_moment * |v| with the speed at receipt.
    const auto& sp = model.server;
    const double m = std::clamp(moment_deg, sp.minmoment, sp.maxmoment) * kDeg2Rad;
    const auto& type = model.type(player.type_index);
    return params::turnAngle(type, detail::len(player.vel), m);
}

namespace detail {

void applyTurn(const Model& model, PlayerState& p, const Turn& t, Rng& rng) {
    const auto& sp = model.server;
    const double r = playerRand(model, p);
    const double m = std::clamp(t.moment_deg, sp.minmoment, sp.maxmoment) * kDeg2Rad;
    const auto& type = model.type(p.type_index);
    // Same operation order as Player::turn: (1 + noise) * moment / (1 + I |v|).
    p.pending_body_rad =
        normAngle(p.body_rad + params::turnAngle(type, detail::len(p.vel), (1.0 + rng.uniform(-r, r)) * m));
}

void applyTurnNeck(const Model& model, PlayerState& p, double moment_deg) {
    // NormalizeNeckMoment then NormalizeNeckAngle; relative to the body, no noise.
    const auto& sp = model.server;
    const double m = std::clamp(moment_deg, sp.minneckmoment, sp.maxneckmoment) * kDeg2Rad;
    p.pending_neck_rad = std::clamp(p.neck_rad + m, sp.minneckang * kDeg2Rad, sp.maxneckang * kDeg2Rad);
}

}  // namespace detail
}  // namespace rc2d::physics
