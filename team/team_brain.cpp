// SPDX-License-Identifier: MIT
// The team brain's entry point and its play-on decisions. Set plays live in set_plays.cpp,
// the goalie in goalie.cpp; they share detail::Cycle (brain_cycle.h).
#include "team/team_brain.h"

#include <algorithm>
#include <cmath>

#include "team/brain_cycle.h"
#include "team/movement.h"

namespace rc2d::team {
namespace {

Vec2 mirror(Vec2 p) { return {-p.x, -p.y}; }
double mirrorAngle(double a) { return geom::normalizeRad(a + geom::kPi); }

void mirrorPlayer(PlayerView& p) {
    p.pos = mirror(p.pos);
    p.vel = mirror(p.vel);
    if (p.body_rad) p.body_rad = mirrorAngle(*p.body_rad);
}

// After a set-play kick the taker keeps off the ball this long unless someone else touches
// it: a second touch after a dash is a free_kick_fault (FreeKickRef::kickTaken).
constexpr int kSetPlayTouchBan = 15;

}  // namespace

TeamView toOwnFrame(const TeamView& world) {
    if (world.side == Side::Left) return world;
    TeamView v = world;
    v.self.pos = mirror(v.self.pos);
    v.self.vel = mirror(v.self.vel);
    v.self.body_rad = mirrorAngle(v.self.body_rad);
    v.ball.pos = mirror(v.ball.pos);
    v.ball.vel = mirror(v.ball.vel);
    for (auto& p : v.teammates) mirrorPlayer(p);
    for (auto& p : v.opponents) mirrorPlayer(p);
    return v;
}

double offsideLineX(const TeamView& own) {
    // Second-last opponent (the goalie usually is the last one).
    double first = -60.0, second = -60.0;
    for (const auto& o : own.opponents) {
        if (o.pos.x > first) {
            second = first;
            first = o.pos.x;
        } else if (o.pos.x > second) {
            second = o.pos.x;
        }
    }
    if (own.opponents.size() < 2) second = 0.0;  // unseen defenders: be conservative
    return std::max({second, own.ball.pos.x, 0.0});
}

TeamBrain::TeamBrain(const physics::Model& model, Formation formation,
                     std::unique_ptr<skills::InterceptPolicy> intercept, TeamOptions options)
    : model_(&model),
      reach_(model),
      planner_(reach_),
      formation_(std::move(formation)),
      intercept_(std::move(intercept)),
      options_(options) {}

TeamAction TeamBrain::decide(const TeamView& world_view) {
    const TeamView v = toOwnFrame(world_view);
    BrainMemory& mem = memory_;

    // Mode bookkeeping: time stands still in several modes, so count calls as well.
    if (!(v.mode == mem.mode)) {
        mem.mode = v.mode;
        mem.mode_start_time = v.time;
        mem.mode_cycles = 0;
    } else {
        ++mem.mode_cycles;
    }

    // Who touched the ball: a fresh observation whose velocity is not the decayed old one.
    if (v.ball.known && v.ball.age == 0 && mem.have_prev_ball && mem.prev_time == v.time - 1) {
        const Vec2 expected = mem.prev_ball_vel * model_->server.ball_decay;
        if ((v.ball.vel - expected).norm() > 0.2) {
            double best = 2.5;
            std::optional<bool> ours;
            bool self_nearest = false;
            const double dself = (v.self.pos - v.ball.pos).norm();
            if (dself < best) {
                best = dself;
                ours = true;
                self_nearest = true;
            }
            for (const auto& p : v.teammates) {
                const double d = (p.pos - v.ball.pos).norm();
                if (d < best) {
                    best = d;
                    ours = true;
                    self_nearest = false;
                }
            }
            for (const auto& p : v.opponents) {
                const double d = (p.pos - v.ball.pos).norm();
                if (d < best) {
                    best = d;
                    ours = false;
                    self_nearest = false;
                }
            }
            if (ours) mem.last_touch_ours = ours;
            if (ours && !self_nearest && v.time > mem.setplay_kick_time + 1) {
                mem.setplay_kick_time = -1000;  // someone else played it: the ban is over
            }
        }
    }
    if (v.ball.known && v.ball.age == 0) {
        mem.have_prev_ball = true;
        mem.prev_ball_vel = v.ball.vel;
        mem.prev_time = v.time;
    }

    detail::Cycle c{v,        *model_, reach_, planner_, formation_, options_,
                    mem,      intercept_.get(), {},   0.0,       false, false};
    const int ban_until = mem.setplay_kick_time + kSetPlayTouchBan;
    c.race = detail::computeRace(v, reach_, v.time < ban_until ? ban_until : -1);
    c.offside_x = offsideLineX(v);
    const double kickable = reach_.reachRadius(moverOf(v.self));
    const double dist_ball = (v.ball.pos - v.self.pos).norm();
    c.kickable = v.ball.known && v.ball.age <= 1 && dist_ball <= kickable - 0.03;
    if (v.self.goalie && v.ball.known && v.ball.age <= 1) {
        const auto& types = model_->types;
        const params::PlayerType t = (v.self.type_index >= 0 &&
                                      v.self.type_index < static_cast<int>(types.size()))
                                         ? types[static_cast<size_t>(v.self.type_index)]
                                         : params::PlayerType::defaultType(model_->server);
        const auto d = params::deriveType(model_->server, t);
        // Inside l_min the catch succeeds with catch_probability (Player::goalieCatch).
        c.catchable = dist_ball <= 0.5 * (d.catchable_area_l_min + d.catchable_area_l_max);
    }

    const PlayMode m = v.mode.mode;
    if (m == PlayMode::TimeOver) return {physics::NoCommand{}, "time_over"};
    if (m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoal || m == PlayMode::KickOff) {
        return detail::kickOffDecision(c);
    }
    if (isPenaltyMode(m)) return detail::penaltyDecision(c);
    if (v.self.goalie) return detail::goalieDecision(c);
    if (isSetPlay(m)) return detail::setPlayDecision(c);
    return detail::playOnField(c);
}

namespace detail {

bool ourRestart(const Cycle& c) {
    return c.v.mode.favoured && *c.v.mode.favoured == c.v.side;
}

ReachSummary computeRace(const TeamView& v, const ReachModel& reach, int exclude_self_until) {
    ReachSummary r;
    const BallPath path{v.ball.pos, v.ball.vel};
    constexpr int kHorizon = 50;
    if (exclude_self_until < 0) r.self = reach.cyclesToBall(moverOf(v.self), path, kHorizon);
    for (const auto& p : v.teammates) {
        if (p.unum == v.self.unum) continue;
        auto t = reach.cyclesToBall(moverOf(reach, p, false), path, kHorizon);
        if (!t) continue;
        // A stale belief of a teammate is less trustworthy than our own.
        const int tt = *t + std::min(p.age, 10) / 3;
        if (!r.best_mate || tt < *r.best_mate ||
            (tt == *r.best_mate && p.unum < r.best_mate_unum)) {
            r.best_mate = tt;
            r.best_mate_unum = p.unum;
        }
    }
    for (const auto& p : v.opponents) {
        auto t = reach.cyclesToBall(moverOf(reach, p, p.goalie), path, kHorizon);
        if (t && (!r.best_opp || *t < *r.best_opp)) r.best_opp = t;
    }
    if (r.self) {
        r.self_is_fastest_mate =
            !r.best_mate || *r.self < *r.best_mate ||
            (*r.self == *r.best_mate && v.self.unum < r.best_mate_unum);
    } else if (!r.best_mate && exclude_self_until < 0) {
        // Beyond the horizon for everyone: somebody has to go, and nobody is closer.
        r.self_is_fastest_mate = true;
    }
    return r;
}

KickOptions kickOptions(const Cycle& c) {
    KickOptions o;
    o.offside_x = c.offside_x;
    const PlayMode m = c.v.mode.mode;
    const bool ours = ourRestart(c);
    if (ours && (m == PlayMode::IndirectFreeKick || m == PlayMode::KickOff ||
                 m == PlayMode::BackPass || m == PlayMode::FoulCharge ||
                 m == PlayMode::FoulPush)) {
        o.allow_shoot = false;  // the ball must touch another player first
    }
    if (ours && m == PlayMode::GoalKick) {
        o.ball_must_leave_penalty_area = true;
        o.allow_shoot = false;
    }
    if (ours && m == PlayMode::KickOff) o.offside_x = 0.0;
    return o;
}

TeamAction faceBall(const Cycle& c) {
    const auto& v = c.v;
    if (!v.ball.known || v.ball.age > c.options.max_ball_age) {
        return {physics::Turn{60.0}, "search_ball"};
    }
    const double dir = (v.ball.pos - v.self.pos).angleRad();
    if (std::abs(geom::normalizeRad(dir - v.self.body_rad)) > geom::degToRad(20.0)) {
        return {turnTowards(c.model, v.self, dir), "face_ball"};
    }
    return {physics::NoCommand{}, "wait"};
}

TeamAction intercept(const Cycle& c) {
    const auto& v = c.v;
    if (c.intercept) {
        // The post-step state as rc2d eval's episodes hold it (learn::playerStateOf), and the
        // same call (skills::decideIntercept): with an exact view the command is eval's.
        physics::PlayerState self;
        self.pos = v.self.pos;
        self.vel = v.self.vel;
        self.body_rad = self.pending_body_rad = v.self.body_rad;
        self.neck_rad = self.pending_neck_rad = v.self.neck_rad;
        self.stamina = v.self.stamina;
        self.effort = v.self.effort;
        self.type_index = v.self.type_index;
        self.goalie = v.self.goalie;
        self.capacity = c.model.server.stamina_capacity;
        physics::BallState ball;
        ball.pos = v.ball.pos;
        ball.vel = v.ball.vel;
        const auto d = skills::decideIntercept(*c.intercept, c.model, self, ball,
                                               c.options.intercept_actions);
        // No command is a decision too (the ball comes to us): waiting, as in the episode.
        return {d.command, "intercept"};
    }
    // The cheap model's interception point, or the ball itself when out of reach.
    const BallPath path{v.ball.pos, v.ball.vel};
    const int t = c.race.self ? *c.race.self : 10;
    const Vec2 target = path.at(t, c.reach.ballDecay());
    const double tol = c.reach.reachRadius(moverOf(v.self)) * 0.5;
    auto cmd = goTo(c.model, v.self, target, tol, 100.0);
    if (std::holds_alternative<physics::NoCommand>(cmd)) return faceBall(c);
    return {cmd, "chase"};
}

TeamAction position(const Cycle& c, Vec2 target, std::string_view intent) {
    const auto& v = c.v;
    const double dist = (target - v.self.pos).norm();
    if (dist < 1.0) return faceBall(c);
    const double wanted = dist > 8.0 ? 100.0 : (dist > 3.0 ? 70.0 : 40.0);
    const double power = staminaAwarePower(c.model, v.self, wanted);
    auto cmd = goTo(c.model, v.self, target, 1.0, power);
    if (std::holds_alternative<physics::NoCommand>(cmd)) return faceBall(c);
    return {cmd, intent};
}

TeamAction playBall(const Cycle& c, const KickOptions& o) {
    const KickPlan plan = c.planner.choose(c.v, o);
    c.memory.last_touch_ours = true;
    switch (plan.kind) {
        case KickKind::Shoot: return {plan.command, "shoot"};
        case KickKind::Pass: return {plan.command, "pass"};
        case KickKind::Dribble: return {plan.command, "dribble"};
        case KickKind::Clear: return {plan.command, "clear"};
    }
    return {plan.command, "clear"};
}

Vec2 adjustedSlot(const Cycle& c, Vec2 slot) {
    const auto& v = c.v;
    const PlayMode m = v.mode.mode;
    const bool ours = ourRestart(c);
    if (!v.self.goalie && slot.x > c.offside_x - 0.5 && slot.x > 0.0) slot.x = c.offside_x - 0.5;
    if (!ours && (isSetPlay(m) || m == PlayMode::KickOff)) {
        if (m == PlayMode::GoalKick && slot.x > 35.0 && std::abs(slot.y) < 21.0) slot.x = 35.0;
        // offside_kick_margin (9.15) plus a safety metre.
        const double keep = c.model.server.offside_kick_margin + 1.0;
        const Vec2 d = slot - v.ball.pos;
        if (d.norm() < keep) {
            const Vec2 dir = d.norm() > 0.1 ? d / d.norm() : Vec2{-1.0, 0.0};
            slot = v.ball.pos + dir * keep;
            slot.x = std::clamp(slot.x, -52.0, 52.0);
            slot.y = std::clamp(slot.y, -33.5, 33.5);
        }
    }
    return slot;
}

TeamAction playOnField(const Cycle& c) {
    const auto& v = c.v;
    const bool banned = v.time < c.memory.setplay_kick_time + kSetPlayTouchBan;
    if (c.kickable) return playBall(c, kickOptions(c));
    if (!v.ball.known || v.ball.age > c.options.max_ball_age) return faceBall(c);
    if (banned && (v.ball.pos - v.self.pos).norm() < 3.0) return faceBall(c);
    if (c.race.self_is_fastest_mate) return intercept(c);
    // A second man presses when the opponents win the race by far near our goal.
    if (c.race.self && c.race.best_opp && c.race.best_mate && *c.race.best_opp + 3 < *c.race.best_mate &&
        *c.race.self <= *c.race.best_mate + 2 && v.ball.pos.x < -20.0) {
        return intercept(c);
    }
    const Vec2 slot = adjustedSlot(c, c.formation.position(v.self.unum, v.ball.pos));
    return position(c, slot, "formation");
}

}  // namespace detail
}  // namespace rc2d::team
