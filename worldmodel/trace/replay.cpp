// SPDX-License-Identifier: MIT
#include "worldmodel/trace/replay.h"

#include <algorithm>
#include <cmath>

#include "worldmodel/physics/formulas.h"

namespace rc2d::trace {

namespace {

constexpr std::array<std::string_view, kQuantityCount> kNames = {
    "ball_pos", "ball_vel", "player_pos", "player_vel", "body", "neck",
    "stamina", "effort", "recovery", "capacity"};
constexpr std::array<std::string_view, kQuantityCount> kUnits = {
    "m", "m/cycle", "m", "m/cycle", "deg", "deg", "", "", "", ""};

double wrapDeg(double d) {
    d = std::fmod(d, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d < -180.0) d += 360.0;
    return d;
}

double hyp(double x, double y) { return std::hypot(x, y); }

void add(ReplayReport& rep, Quantity q, double err, double scale, int line) {
    auto& s = rep.stats[static_cast<std::size_t>(q)];
    const Tolerance t = toleranceFor(q);
    const double allowed = t.abs + t.rel * scale;
    s.max_abs = std::max(s.max_abs, err);
    s.sum_abs += err;
    ++s.count;
    const double ratio = err / allowed;
    if (!(ratio <= 1.0)) ++s.violations;  // NaN counts as a violation
    if (!(ratio <= s.worst_ratio)) {
        s.worst_ratio = ratio;
        s.worst_line = line;
    }
}

}  // namespace

std::string_view quantityName(Quantity q) { return kNames[static_cast<std::size_t>(q)]; }
std::string_view quantityUnit(Quantity q) { return kUnits[static_cast<std::size_t>(q)]; }

Tolerance toleranceFor(Quantity q) {
    // Every number in a trace is printed with 6 significant digits, i.e. it is off by at most
    // 5e-6 of its own magnitude. A prediction inherits that from the `before` values it is
    // computed from and is compared with an `after` value rounded the same way, so the error
    // bound is 5e-6 * (sum of the magnitudes involved); rel = 1e-5 allows twice that. The
    // absolute floors only cover values printed as exact zeros or 1e-16 residues
    // (e.g. neck -7.95139e-16) and are far below any physical effect.
    switch (q) {
        case Quantity::Body:
        case Quantity::Neck:
            return {1e-9, 1e-5};  // deg
        default:
            return {1e-12, 1e-5};
    }
}

Replayer::Replayer(const physics::Model& model, bool referees, std::uint64_t seed)
    : model_(model), referees_(referees), rng_(seed) {}

PreparedStep Replayer::prepare(const Record& r) {
    PreparedStep s;
    s.ball = toBallState(r.before.ball);
    s.player = toPlayerState(r.before.player, r.goalie, r.left_side);
    s.input.referees = referees_;
    s.input.mode = physics::StepMode::PlayOn;
    if (have_prev_) {
        // Hidden state that fullstate does not print; a trainer ball move frees a held ball.
        // Cycles the trace skipped (trainer setup) still counted the freezes down.
        const int gap = std::max(0, r.cycle - prev_after_cycle_);
        s.player.tackle_cycles = std::max(0, prev_player_.tackle_cycles - gap);
        s.player.catch_ban = std::max(0, prev_player_.catch_ban - gap);
        s.player.goalie_moves = prev_player_.goalie_moves;
        s.ball.holder = r.trainer_moved_ball ? -1 : prev_ball_.holder;
        // The capture tool switches to play_on whenever it sets a case up (fixtures README;
        // e.g. goalie_catch.jsonl line 5 hears play_on in its setup cycle), so only chained
        // records keep a goalie_catch_ball (free kick) mode.
        if (r.trainer.empty() && !prev_pmode_.empty() && prev_pmode_ != "play_on") {
            s.input.mode = physics::StepMode::SetPlay;
        }
    }
    if (r.trainer_moved_player) {
        // Stadium::movePlayer runs collisions() at once; `before` holds the requested spot.
        physics::resolveCollisions(model_, s.ball, std::span<physics::PlayerState>(&s.player, 1), s.input.mode,
                                   rng_);
    }
    return s;
}

PreparedStep Replayer::predict(const Record& r) {
    PreparedStep s = prepare(r);
    const physics::StepEvents ev =
        physics::step(model_, s.ball, std::span<physics::PlayerState>(&s.player, 1),
                      std::span<const physics::PlayerCommands>(&r.commands, 1), rng_, s.input);
    s.input.mode = ev.mode_after;
    have_prev_ = true;
    prev_pmode_ = r.pmode_after;
    prev_after_cycle_ = r.cycle + 1;
    prev_ball_ = s.ball;
    prev_player_ = s.player;
    return s;
}

void compareRecord(const Record& r, const PreparedStep& pred, ReplayReport& rep) {
    const auto& b = r.before;
    const auto& a = r.after;
    const double bpb = hyp(b.ball.x, b.ball.y), bvb = hyp(b.ball.vx, b.ball.vy);
    const double bpa = hyp(a.ball.x, a.ball.y), bva = hyp(a.ball.vx, a.ball.vy);
    const double ppb = hyp(b.player.x, b.player.y), pvb = hyp(b.player.vx, b.player.vy);
    const double ppa = hyp(a.player.x, a.player.y), pva = hyp(a.player.vx, a.player.vy);
    // Positions inherit from the previous position and from the velocity that moved them.
    add(rep, Quantity::BallPos, hyp(pred.ball.pos.x - a.ball.x, pred.ball.pos.y - a.ball.y),
        bpb + bpa + bvb + bva, r.line);
    add(rep, Quantity::BallVel, hyp(pred.ball.vel.x - a.ball.vx, pred.ball.vel.y - a.ball.vy), bvb + bva, r.line);
    add(rep, Quantity::PlayerPos, hyp(pred.player.pos.x - a.player.x, pred.player.pos.y - a.player.y),
        ppb + ppa + pvb + pva, r.line);
    add(rep, Quantity::PlayerVel, hyp(pred.player.vel.x - a.player.vx, pred.player.vel.y - a.player.vy),
        pvb + pva, r.line);
    const double body = pred.player.body_rad * physics::kRad2Deg;
    const double neck = pred.player.neck_rad * physics::kRad2Deg;
    add(rep, Quantity::Body, std::fabs(wrapDeg(body - a.player.body_deg)),
        std::fabs(b.player.body_deg) + std::fabs(a.player.body_deg), r.line);
    add(rep, Quantity::Neck, std::fabs(wrapDeg(neck - a.player.neck_deg)),
        std::fabs(b.player.neck_deg) + std::fabs(a.player.neck_deg), r.line);
    add(rep, Quantity::Stamina, std::fabs(pred.player.stamina - a.player.stamina),
        std::fabs(b.player.stamina) + std::fabs(a.player.stamina), r.line);
    add(rep, Quantity::Effort, std::fabs(pred.player.effort - a.player.effort),
        std::fabs(b.player.effort) + std::fabs(a.player.effort), r.line);
    add(rep, Quantity::Recovery, std::fabs(pred.player.recovery - a.player.recovery),
        std::fabs(b.player.recovery) + std::fabs(a.player.recovery), r.line);
    add(rep, Quantity::Capacity, std::fabs(pred.player.capacity - a.player.capacity),
        std::fabs(b.player.capacity) + std::fabs(a.player.capacity), r.line);
    ++rep.records;
}

ReplayReport replayTrace(const Trace& trace, const physics::Model& model, std::uint64_t seed) {
    ReplayReport rep;
    Replayer replayer(model, trace.referees, seed);
    for (const auto& r : trace.records) {
        compareRecord(r, replayer.predict(r), rep);
    }
    return rep;
}

}  // namespace rc2d::trace
