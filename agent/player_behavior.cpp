// SPDX-License-Identifier: MIT
#include "agent/player_behavior.h"

#include <algorithm>
#include <cmath>

#include "agent/player_formation.h"

namespace rc2d::agent {

namespace {

using geom::kPi;
using geom::normalizeRad;
using geom::radToDeg;
using geom::Vec2;
using net::PlayMode;

constexpr Vec2 kTheirGoal{52.5, 0.0};
constexpr Vec2 kOurGoal{-52.5, 0.0};

bool ourSide(const wm::WorldModel& wm, PlayMode l, PlayMode r, PlayMode m) {
    return (wm.side() == net::Side::Left && m == l) || (wm.side() == net::Side::Right && m == r);
}

/// A restart that we take (the ball is ours to kick).
bool ourRestart(const wm::WorldModel& wm) {
    const PlayMode m = wm.playMode();
    return ourSide(wm, PlayMode::KickOffL, PlayMode::KickOffR, m) ||
           ourSide(wm, PlayMode::KickInL, PlayMode::KickInR, m) ||
           ourSide(wm, PlayMode::FreeKickL, PlayMode::FreeKickR, m) ||
           ourSide(wm, PlayMode::CornerKickL, PlayMode::CornerKickR, m) ||
           ourSide(wm, PlayMode::GoalKickL, PlayMode::GoalKickR, m) ||
           ourSide(wm, PlayMode::IndFreeKickL, PlayMode::IndFreeKickR, m) ||
           ourSide(wm, PlayMode::GoalieCatchBallL, PlayMode::GoalieCatchBallR, m) ||
           // The offence modes name the offender; the other side restarts.
           ourSide(wm, PlayMode::OffsideR, PlayMode::OffsideL, m) ||
           ourSide(wm, PlayMode::FoulChargeR, PlayMode::FoulChargeL, m) ||
           ourSide(wm, PlayMode::FoulPushR, PlayMode::FoulPushL, m) ||
           ourSide(wm, PlayMode::BackPassR, PlayMode::BackPassL, m) ||
           ourSide(wm, PlayMode::FreeKickFaultR, PlayMode::FreeKickFaultL, m) ||
           ourSide(wm, PlayMode::CatchFaultR, PlayMode::CatchFaultL, m);
}

/// Modes in which (move X Y) is legal for every player (Player::move, §11).
bool moveAllowed(PlayMode m) {
    return m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoalL || m == PlayMode::AfterGoalR;
}

/// Nobody can kick: the ball is dead until the referee restarts play.
bool kicksForbidden(PlayMode m) {
    switch (m) {
        case PlayMode::BeforeKickOff: case PlayMode::AfterGoalL: case PlayMode::AfterGoalR:
        case PlayMode::TimeOver: case PlayMode::OffsideL: case PlayMode::OffsideR:
        case PlayMode::FoulChargeL: case PlayMode::FoulChargeR: case PlayMode::FoulPushL:
        case PlayMode::FoulPushR: case PlayMode::BackPassL: case PlayMode::BackPassR:
        case PlayMode::FreeKickFaultL: case PlayMode::FreeKickFaultR: case PlayMode::CatchFaultL:
        case PlayMode::CatchFaultR: case PlayMode::FirstHalfOver: case PlayMode::Pause:
        case PlayMode::IllegalDefenseL: case PlayMode::IllegalDefenseR:
            return true;
        default:
            return false;
    }
}

double clampMoment(double deg) { return std::clamp(deg, -180.0, 180.0); }

/// Where the ball will be after t cycles without a kick (MPObject::_inc without noise).
Vec2 ballAfter(const wm::WorldModel& wm, int t) {
    const double d = wm.serverParams().ball_decay;
    const double f = (1.0 - std::pow(d, t)) / (1.0 - d);
    return wm.ball().pos + wm.ball().vel * f;
}

/// A body command that takes us towards `target`: turn first if we face too far away, else
/// dash (stamina kept above the effort-loss threshold when not urgent).
physics::BodyCommand goTo(const wm::WorldModel& wm, Vec2 target, double tolerance, bool urgent) {
    const auto& me = wm.self();
    const Vec2 rel = target - me.pos;
    const double dist = rel.norm();
    if (dist < tolerance) return physics::NoCommand{};
    const double diff = radToDeg(normalizeRad(rel.angleRad() - me.body_rad));
    const double allowed = std::max(12.0, radToDeg(std::atan2(tolerance, dist)));
    if (std::abs(diff) > allowed) {
        // Player::turn: the actual turn is moment / (1 + inertia_moment * speed).
        const auto t = static_cast<std::size_t>(me.type);
        const double inertia =
            t < wm.model().types.size() ? wm.model().types[t].inertia_moment : 5.0;
        return physics::Turn{std::round(clampMoment(diff * (1.0 + inertia * me.vel.norm())))};
    }
    const auto& sp = wm.serverParams();
    double power = 100.0;
    const double reserve = sp.stamina_max * sp.effort_dec_thr + 600.0;
    if (me.stamina < reserve) power = urgent ? 60.0 : 25.0;
    if (!urgent && dist < 3.0) power = std::min(power, 40.0 * dist);
    return physics::Dash{std::round(std::clamp(power, 0.0, 100.0)), 0.0};
}

/// The kick that sends the ball towards `target` as fast as one kick allows
/// (Player::kick: effective power rate falls with the ball's angle and distance).
physics::BodyCommand kickTowards(const wm::WorldModel& wm, Vec2 target, double speed) {
    const auto& me = wm.self();
    const auto t = static_cast<std::size_t>(me.type);
    const auto& type = wm.model().types.at(std::min(t, wm.model().types.size() - 1));
    const auto& sp = wm.serverParams();
    const Vec2 ball_rel = wm.ball().pos - me.pos;
    const double dir_diff = std::abs(normalizeRad(ball_rel.angleRad() - me.body_rad));
    const double dist_diff = std::max(0.0, ball_rel.norm() - type.player_size - sp.ball_size);
    const double eff = 1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_diff / type.kickable_margin;
    const Vec2 want = Vec2::polar(speed, (target - wm.ball().pos).angleRad());
    const Vec2 accel = want - wm.ball().vel;
    const double rate = type.kick_power_rate * std::max(eff, 0.1);
    const double power = std::clamp(accel.norm() / rate, 0.0, sp.maxpower);
    const double dir = radToDeg(normalizeRad(accel.angleRad() - me.body_rad));
    return physics::Kick{std::round(power), std::round(std::clamp(dir, -180.0, 180.0))};
}

/// Earliest cycle at which we could reach the moving ball, and where it is then.
Vec2 interceptPoint(const wm::WorldModel& wm) {
    const auto& me = wm.self();
    for (int t = 0; t <= 40; ++t) {
        const Vec2 b = ballAfter(wm, t);
        const double need = (b - me.pos).norm() - wm.kickableArea() * 0.8;
        const double turn_cost = std::abs(normalizeRad((b - me.pos).angleRad() - me.body_rad)) > 0.35 ? 1 : 0;
        if (need <= 0.9 * std::max(0, t - static_cast<int>(turn_cost))) return b;
    }
    return ballAfter(wm, 40);
}

/// true if no teammate seen recently is clearly nearer the ball.
bool closestTeammate(const wm::WorldModel& wm) {
    const double mine = (wm.ball().pos - wm.self().pos).norm();
    for (const auto& p : wm.players()) {
        if (!p.teammate || p.goalie || wm.time() - p.time_seen > 10) continue;
        if ((wm.ball().pos - p.pos).norm() + 1.0 < mine) return false;
    }
    return true;
}

/// The neck: keep the ball (or, without a ball belief, the pitch ahead) inside the view
/// cone after this cycle's turn; the neck stays within ±90° of the body.
std::optional<double> neckTowardsBall(const wm::WorldModel& wm, const physics::BodyCommand& body) {
    const auto& me = wm.self();
    double body_next = me.body_rad;
    if (const auto* t = std::get_if<physics::Turn>(&body)) {
        const auto ti = static_cast<std::size_t>(me.type);
        const double inertia =
            ti < wm.model().types.size() ? wm.model().types[ti].inertia_moment : 5.0;
        body_next += geom::degToRad(t->moment_deg) / (1.0 + inertia * me.vel.norm());
    }
    double want_deg = 0.0;
    if (wm.ball().known && wm.ball().cycles_since_seen < 20) {
        const Vec2 rel = ballAfter(wm, 1) - (me.pos + me.vel);
        want_deg = radToDeg(normalizeRad(rel.angleRad() - body_next));
    } else {
        // Sweep: alternate the neck between the two sides to find the ball.
        want_deg = (wm.time() / 4) % 2 == 0 ? 80.0 : -80.0;
    }
    want_deg = std::clamp(std::round(want_deg), -90.0, 90.0);
    const double cur = std::round(radToDeg(me.neck_rad));
    const double moment = std::round(want_deg - cur);  // whole degrees keep the neck exact
    if (std::abs(moment) < 1.0) return std::nullopt;
    return clampMoment(moment);
}

net::ViewWidth chooseView(const wm::WorldModel& wm, ViewPolicy policy) {
    switch (policy) {
        case ViewPolicy::Narrow: return net::ViewWidth::Narrow;
        case ViewPolicy::Normal: return net::ViewWidth::Normal;
        case ViewPolicy::Wide: return net::ViewWidth::Wide;
        case ViewPolicy::Auto: break;
    }
    const bool searching = !wm.ball().known || wm.ball().cycles_since_seen > 6;
    return searching ? net::ViewWidth::Wide : net::ViewWidth::Normal;
}

physics::BodyCommand goalieBody(const wm::WorldModel& wm, BehaviorMemory& mem, bool play_on,
                                const char*& intent) {
    const auto& me = wm.self();
    const auto& sp = wm.serverParams();
    const Vec2 ball = wm.ball().pos;
    const Vec2 rel = ball - me.pos;
    const bool in_box = ball.x < -52.5 + 16.5 && std::abs(ball.y) < 20.16;
    const double reach = sp.catchable_area_l * 0.95;
    if (play_on && wm.ball().known && wm.ball().cycles_since_seen <= 1 && in_box &&
        rel.norm() < reach && wm.time() - mem.last_catch_time > sp.catch_ban_cycle) {
        const double dir = radToDeg(normalizeRad(rel.angleRad() - me.body_rad));
        if (std::abs(dir) <= 90.0) {
            mem.last_catch_time = wm.time();
            intent = "catch";
            return physics::Catch{std::round(dir)};
        }
    }
    if (wm.ball().known && rel.norm() <= wm.kickableArea() * 0.95) {
        intent = "clear";
        const Vec2 target{-20.0, ball.y >= 0 ? 25.0 : -25.0};
        return kickTowards(wm, target, 2.7);
    }
    if (wm.ball().known && in_box && closestTeammate(wm) && play_on) {
        intent = "goalie_intercept";
        return goTo(wm, interceptPoint(wm), 0.5, true);
    }
    // Guard: stand on the line from the goal centre to the ball, 2.5 m out.
    Vec2 guard{-50.0, 0.0};
    if (wm.ball().known) {
        const Vec2 to_ball = ball - kOurGoal;
        const double n = to_ball.norm();
        if (n > 1e-6) guard = kOurGoal + to_ball * (2.5 / n);
        guard.x = std::max(guard.x, -51.5);
        guard.y = std::clamp(guard.y, -6.0, 6.0);
    }
    intent = "guard";
    auto cmd = goTo(wm, guard, 0.8, false);
    if (std::holds_alternative<physics::NoCommand>(cmd) && wm.ball().known) {
        const double diff = radToDeg(normalizeRad(rel.angleRad() - me.body_rad));
        if (std::abs(diff) > 20.0) cmd = physics::Turn{std::round(clampMoment(diff))};
    }
    return cmd;
}

}  // namespace

Decision decide(const wm::WorldModel& wm, int slot, ViewPolicy view, BehaviorMemory& memory) {
    Decision d;
    const auto& me = wm.self();
    const PlayMode mode = wm.playMode();
    physics::BodyCommand body = physics::NoCommand{};

    if (!me.localized) {
        // Nothing is known yet: look around.
        body = physics::Turn{60.0};
        d.intent = "localise";
    } else if (moveAllowed(mode)) {
        const Vec2 home = kickOffPosition(slot);
        if ((me.pos - home).norm() > 1.0 && wm.time() != memory.last_move_time) {
            body = physics::Move{home.x, home.y};
            memory.last_move_time = wm.time();
            d.intent = "move_home";
        } else if (wm.ball().known) {
            const double diff =
                radToDeg(normalizeRad((wm.ball().pos - me.pos).angleRad() - me.body_rad));
            if (std::abs(diff) > 10.0) body = physics::Turn{std::round(clampMoment(diff))};
            d.intent = "face_ball";
        }
    } else if (mode == PlayMode::TimeOver) {
        d.intent = "time_over";
    } else if (!wm.ball().known || wm.ball().cycles_since_seen > 12) {
        body = physics::Turn{60.0};
        d.intent = "search_ball";
    } else if (wm.goalie()) {
        body = goalieBody(wm, memory, mode == PlayMode::PlayOn, d.intent);
    } else {
        const bool kickable = (wm.ball().pos - me.pos).norm() <= wm.kickableArea() * 0.95;
        const bool dead = kicksForbidden(mode);
        const bool play_on = mode == PlayMode::PlayOn || mode == PlayMode::DropBall;
        const bool may_chase = play_on || ourRestart(wm);
        if (kickable && !dead && may_chase) {
            const double to_goal = (kTheirGoal - wm.ball().pos).norm();
            // Shoot hard near the goal; further away a softer kick keeps the ball for us.
            body = kickTowards(wm, kTheirGoal, to_goal < 25.0 ? 3.0 : 1.6);
            d.intent = "kick";
        } else if (may_chase && closestTeammate(wm)) {
            body = goTo(wm, interceptPoint(wm), 0.5, true);
            d.intent = "chase";
        } else {
            body = goTo(wm, holdPosition(slot, wm.ball().pos), 1.5, false);
            d.intent = "hold";
            if (std::holds_alternative<physics::NoCommand>(body)) {
                const double diff =
                    radToDeg(normalizeRad((wm.ball().pos - me.pos).angleRad() - me.body_rad));
                if (std::abs(diff) > 25.0) body = physics::Turn{std::round(clampMoment(diff))};
            }
        }
    }
    d.commands.body = body;
    d.commands.turn_neck_deg = neckTowardsBall(wm, body);
    const net::ViewWidth want = chooseView(wm, view);
    if (want != me.view_width) d.view = net::ChangeView{want, std::nullopt};
    return d;
}

}  // namespace rc2d::agent
