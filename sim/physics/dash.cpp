// SPDX-License-Identifier: MIT
// Dash: Leg::dash (normalisation on receipt), Leg::calcDashAccel and Player::applyDashEffect
// (rcssserver 19 leg.cpp / player.cpp). Written from the formulas, not copied.
#include <algorithm>
#include <cmath>

#include "sim/params/formulas.h"
#include "sim/physics/formulas.h"
#include "sim/physics/internal.h"

namespace rc2d::physics {

LegDash normalizeLegDash(const params::ServerParams& sp, double power, double dir_deg) {
    LegDash leg;
    leg.active = true;
    // Leg.cpp normalize_dash_power / normalize_dash_angle: clamp, then rint to the step.
    leg.power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
    double dir = std::clamp(dir_deg, sp.min_dash_angle, sp.max_dash_angle);
    if (sp.dash_angle_step >= kEps) dir = sp.dash_angle_step * std::rint(dir / sp.dash_angle_step);
    leg.dir_deg = dir;
    return leg;
}

double dashDirRate(const params::ServerParams& sp, double dir_deg) {
    // Leg::calcDashAccel: side rate at 90 deg, interpolated to 1 (front) and back_dash_rate.
    const double a = std::fabs(dir_deg);
    const double rate =
        a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                 : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
    return std::clamp(rate, 0.0, 1.0);
}

double slownessFactor(const Model& model, const PlayerState& player) {
    if (player.pos.y >= 0.0) return 1.0;
    return player.side == Side::Left ? model.server.slowness_on_top_for_left_team
                                     : model.server.slowness_on_top_for_right_team;
}

namespace {

// Leg::calcDashAccel for a leg that gets `consumed` stamina units. An idle leg has power 0 and
// direction 0, exactly as the server's reset leg.
Vec2 legAccel(const Model& model, const PlayerState& p, const LegDash& leg, double consumed) {
    const auto& sp = model.server;
    const double raw = leg.power < 0.0 ? -consumed : consumed * 2.0;
    const double power = std::clamp(raw, sp.min_dash_power, sp.max_dash_power);
    const auto& type = model.type(p.type_index);
    double mag = std::fabs(params::dashAccelMagnitude(type, p.effort, power, dashDirRate(sp, leg.dir_deg)));
    if (p.pos.y < 0.0) mag /= slownessFactor(model, p);
    Vec2 a = Vec2::polar(mag, detail::normAngle(p.body_rad + leg.dir_deg * kDeg2Rad));
    if (power < 0.0) a = -a;
    return a;
}

}  // namespace

namespace detail {

DashShares dashShares(const Model& model, const PlayerState& p, const LegDash& l, const LegDash& r) {
    DashShares s;
    // Stamina need per leg: half the power forward, twice |power| backwards (both legs at P
    // cost P in total).
    s.need_l = l.power < 0.0 ? -l.power : l.power * 0.5;
    s.need_r = r.power < 0.0 ? -r.power : r.power * 0.5;
    s.total = s.need_l + s.need_r;
    if (s.total < 1.0e-5) return s;
    s.any = true;
    const auto& type = model.type(p.type_index);
    s.total = std::min(s.total, p.stamina + type.extra_stamina);
    return s;
}

LegAccels legAccels(const Model& model, const PlayerState& p, const LegDash& l, const LegDash& r,
                    const DashShares& shares) {
    // The server's split reuses the already-scaled left share in the right leg's denominator,
    // so with too little stamina the right leg gets more than its share (fact sheet Q3).
    double need_l = shares.need_l;
    double need_r = shares.need_r;
    need_l = shares.total * need_l / (need_l + need_r);
    need_r = shares.total * need_r / (need_l + need_r);
    // A normal (dash P D) fills both legs alike; when the shares are also bit-identical the
    // two accelerations are too, so one evaluation and omega = 0 give the same doubles.
    LegAccels a;
    a.same = l.power == r.power && l.dir_deg == r.dir_deg && need_l == need_r;
    a.left = legAccel(model, p, l, need_l);
    a.right = a.same ? a.left : legAccel(model, p, r, need_r);
    return a;
}

DashEffect dashOf(const Model& model, const PlayerState& p, bool left_active, const DashShares& shares,
                  const LegAccels& acc) {
    DashEffect e;
    e.counted = true;
    if (!shares.any) return e;
    const Vec2 vel_l = p.vel + acc.left;
    const Vec2 vel_r = p.vel + acc.right;
    const Vec2 mean = (vel_r + vel_l) / 2.0;
    e.accel = mean - p.vel;
    // Only the left leg is tested for the rotation (the source checks it twice).
    if (left_active) {
        e.rotates = true;
        if (!acc.same) {
            const auto& type = model.type(p.type_index);
            const Vec2 unit = Vec2::polar(1.0, p.body_rad);
            e.omega_rad = (unit.dot(vel_l) - unit.dot(vel_r)) / (type.player_size * 2.0);
        }
    }
    e.stamina_cost = shares.total;
    return e;
}

}  // namespace detail

DashEffect dashEffect(const Model& model, const PlayerState& p, const LegDash& left,
                      const LegDash& right) {
    if (!left.active && !right.active) return {};
    const LegDash idle{};
    const LegDash& l = left.active ? left : idle;
    const LegDash& r = right.active ? right : idle;
    const detail::DashShares shares = detail::dashShares(model, p, l, r);
    const detail::LegAccels acc = shares.any ? detail::legAccels(model, p, l, r, shares) : detail::LegAccels{};
    return detail::dashOf(model, p, left.active, shares, acc);
}

Vec2 dashAccel(const Model& model, const PlayerState& player, double power, double dir_deg) {
    const LegDash leg = normalizeLegDash(model.server, power, dir_deg);
    return dashEffect(model, player, leg, leg).accel;
}

namespace detail {

void applyDash(const Model& model, PlayerState& p, const LegDash& left, const LegDash& right,
               Rng& rng) {
    applyDashEffect(model, p, dashEffect(model, p, left, right), rng);
}

void applyDashEffect(const Model& model, PlayerState& p, const DashEffect& e, Rng& rng) {
    if (!e.counted) return;
    p.accel += e.accel;
    if (e.rotates) {
        // A symmetric dash has omega exactly 0; the server still draws its noise factor then,
        // but the result is the same, so no random number is spent.
        const double r = e.omega_rad != 0.0 ? playerRand(model, p) : 0.0;
        p.pending_body_rad = normAngle(p.body_rad + (1.0 + rng.uniform(-r, r)) * e.omega_rad);
    }
    p.stamina = std::max(0.0, p.stamina - e.stamina_cost);
}

}  // namespace detail
}  // namespace rc2d::physics
