// SPDX-License-Identifier: MIT
#include "sim/trace/replay.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/formulas.h"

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
    for (const auto& o : r.before.others) s.others.push_back(toPlayerState(o, false, o.left));
    if (r.trainer_moved_player) {
        // Stadium::movePlayer runs collisions() at once; `before` holds the requested spot.
        std::vector<physics::PlayerState> all = gather(s);
        physics::resolveCollisions(model_, s.ball, all, s.input.mode, rng_);
        scatter(all, s);
    }
    return s;
}

std::vector<physics::PlayerState> Replayer::gather(const PreparedStep& s) {
    std::vector<physics::PlayerState> all{s.player};
    all.insert(all.end(), s.others.begin(), s.others.end());
    return all;
}

void Replayer::scatter(const std::vector<physics::PlayerState>& all, PreparedStep& s) {
    s.player = all[0];
    for (std::size_t i = 0; i < s.others.size(); ++i) s.others[i] = all[i + 1];
}

PreparedStep Replayer::predict(const Record& r) {
    PreparedStep s = prepare(r);
    std::vector<physics::PlayerState> all = gather(s);
    std::vector<physics::PlayerCommands> cmds(all.size());
    cmds[0] = r.commands;  // the other players send nothing
    const physics::StepEvents ev = physics::step(model_, s.ball, all, cmds, rng_, s.input);
    scatter(all, s);
    s.input.mode = ev.mode_after;
    have_prev_ = true;
    prev_pmode_ = r.pmode_after;
    prev_after_cycle_ = r.cycle + 1;
    prev_ball_ = s.ball;
    prev_player_ = s.player;
    return s;
}

namespace {

void comparePlayer(const ObservedPlayer& b, const ObservedPlayer& a, const physics::PlayerState& pred,
                   ReplayReport& rep, int line) {
    const double ppb = hyp(b.x, b.y), pvb = hyp(b.vx, b.vy);
    const double ppa = hyp(a.x, a.y), pva = hyp(a.vx, a.vy);
    add(rep, Quantity::PlayerPos, hyp(pred.pos.x - a.x, pred.pos.y - a.y), ppb + ppa + pvb + pva, line);
    add(rep, Quantity::PlayerVel, hyp(pred.vel.x - a.vx, pred.vel.y - a.vy), pvb + pva, line);
    const double body = pred.body_rad * physics::kRad2Deg;
    const double neck = pred.neck_rad * physics::kRad2Deg;
    add(rep, Quantity::Body, std::fabs(wrapDeg(body - a.body_deg)), std::fabs(b.body_deg) + std::fabs(a.body_deg),
        line);
    add(rep, Quantity::Neck, std::fabs(wrapDeg(neck - a.neck_deg)), std::fabs(b.neck_deg) + std::fabs(a.neck_deg),
        line);
    add(rep, Quantity::Stamina, std::fabs(pred.stamina - a.stamina), std::fabs(b.stamina) + std::fabs(a.stamina),
        line);
    add(rep, Quantity::Effort, std::fabs(pred.effort - a.effort), std::fabs(b.effort) + std::fabs(a.effort), line);
    add(rep, Quantity::Recovery, std::fabs(pred.recovery - a.recovery), std::fabs(b.recovery) + std::fabs(a.recovery),
        line);
    add(rep, Quantity::Capacity, std::fabs(pred.capacity - a.capacity), std::fabs(b.capacity) + std::fabs(a.capacity),
        line);
}

}  // namespace

void compareRecord(const Record& r, const PreparedStep& pred, ReplayReport& rep) {
    const auto& b = r.before;
    const auto& a = r.after;
    const double bpb = hyp(b.ball.x, b.ball.y), bvb = hyp(b.ball.vx, b.ball.vy);
    const double bpa = hyp(a.ball.x, a.ball.y), bva = hyp(a.ball.vx, a.ball.vy);

    // Positions inherit from the previous position and from the velocity that moved them.
    add(rep, Quantity::BallPos, hyp(pred.ball.pos.x - a.ball.x, pred.ball.pos.y - a.ball.y),
        bpb + bpa + bvb + bva, r.line);
    add(rep, Quantity::BallVel, hyp(pred.ball.vel.x - a.ball.vx, pred.ball.vel.y - a.ball.vy), bvb + bva, r.line);
    comparePlayer(b.player, a.player, pred.player, rep, r.line);
    // Further players are compared into the same player quantities (matched by order).
    for (std::size_t i = 0; i < pred.others.size() && i < b.others.size() && i < a.others.size(); ++i) {
        comparePlayer(b.others[i], a.others[i], pred.others[i], rep, r.line);
    }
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
