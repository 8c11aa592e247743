// SPDX-License-Identifier: MIT
// stepSolo() against step() on random states: a bit-for-bit comparison, so a change to either
// that lets them drift apart is caught (tests/sim/physics, `rc2d solocheck`).
#include "sim/physics/solo_check.h"

#include <array>
#include <bit>
#include <cstdio>
#include <numbers>
#include <span>

#include "sim/physics/formulas.h"
#include "sim/physics/solo_step.h"
#include "sim/physics/step.h"

namespace rc2d::physics {

namespace {

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same(Vec2 a, Vec2 b) { return same(a.x, b.x) && same(a.y, b.y); }

// The first field in which two states differ, or nullptr.
const char* differs(const BallState& a, const BallState& b) {
    if (!same(a.pos, b.pos)) return "ball.pos";
    if (!same(a.vel, b.vel)) return "ball.vel";
    if (!same(a.accel, b.accel)) return "ball.accel";
    if (a.holder != b.holder || a.last_touch != b.last_touch) return "ball.holder/last_touch";
    return nullptr;
}

const char* differs(const PlayerState& a, const PlayerState& b) {
    if (!same(a.pos, b.pos)) return "player.pos";
    if (!same(a.vel, b.vel)) return "player.vel";
    if (!same(a.accel, b.accel)) return "player.accel";
    if (!same(a.body_rad, b.body_rad) || !same(a.pending_body_rad, b.pending_body_rad)) return "player.body";
    if (!same(a.neck_rad, b.neck_rad) || !same(a.pending_neck_rad, b.pending_neck_rad)) return "player.neck";
    if (!same(a.stamina, b.stamina) || !same(a.capacity, b.capacity)) return "player.stamina";
    if (!same(a.effort, b.effort) || !same(a.recovery, b.recovery)) return "player.effort";
    if (a.tackle_cycles != b.tackle_cycles || a.catch_ban != b.catch_ban || a.goalie_moves != b.goalie_moves)
        return "player.counters";
    if (a.collided_ball != b.collided_ball || a.collided_player != b.collided_player ||
        a.collided_post != b.collided_post)
        return "player.collided";
    return nullptr;
}

// A start state: mostly anywhere on the pitch, sometimes at a goal mouth (posts), sometimes
// with the ball on top of the player (collisions), sometimes tired.
void randomStart(const Model& model, Rng& g, BallState& ball, PlayerState& p) {
    ball = {};
    p = {};
    p.type_index = static_cast<int>(g.uniform(0.0, static_cast<double>(model.types.size()) - 1e-9));
    p.side = g.bernoulli(0.5) ? Side::Left : Side::Right;
    const double kind = g.uniform(0.0, 1.0);
    if (kind < 0.2) {  // near a post
        const double sx = g.bernoulli(0.5) ? 1.0 : -1.0;
        const double sy = g.bernoulli(0.5) ? 1.0 : -1.0;
        p.pos = {sx * (kPitchHalfLength + g.uniform(-3.0, 3.0)), sy * (model.server.goal_width / 2 + g.uniform(-2.0, 2.0))};
    } else {
        p.pos = {g.uniform(-kPitchHalfLength - 4, kPitchHalfLength + 4), g.uniform(-kPitchHalfWidth - 4, kPitchHalfWidth + 4)};
    }
    const double d = kind < 0.4 ? g.uniform(0.0, 0.5) : g.uniform(0.5, 25.0);
    ball.pos = p.pos + Vec2::polar(d, g.uniform(-std::numbers::pi, std::numbers::pi));
    ball.vel = Vec2::polar(g.uniform(0.0, 3.0), g.uniform(-std::numbers::pi, std::numbers::pi));
    p.vel = Vec2::polar(g.uniform(0.0, 1.0), g.uniform(-std::numbers::pi, std::numbers::pi));
    p.body_rad = p.pending_body_rad = g.uniform(-std::numbers::pi, std::numbers::pi);
    p.neck_rad = p.pending_neck_rad = g.uniform(-1.5, 1.5);
    if (g.bernoulli(0.3)) {
        p.stamina = g.uniform(0.0, model.server.stamina_max);
        p.effort = g.uniform(0.6, 1.0);
        p.recovery = g.uniform(0.5, 1.0);
        p.capacity = g.uniform(0.0, 1000.0);
    }
}

// Dashes (in range, beyond it, backwards, sideways), turns and idle cycles.
BodyCommand randomCommand(Rng& g) {
    const double k = g.uniform(0.0, 1.0);
    if (k < 0.1) return NoCommand{};
    if (k < 0.4) return Turn{g.uniform(-200.0, 200.0)};
    if (k < 0.6) return Dash{100.0, 0.0};
    return Dash{g.uniform(-120.0, 120.0), g.uniform(-200.0, 200.0)};
}

}  // namespace

SoloCheckReport checkSoloStep(const Model& model, std::uint64_t seed, int episodes) {
    SoloCheckReport rep;
    Rng g(Rng::seedFor(seed, 0));
    SoloCache cache;  // one for the whole run, as a thread's episodes share one
    for (int e = 0; e < episodes; ++e) {
        BallState ball_a, ball_b, ball_c;
        PlayerState p_a, p_b, p_c;
        randomStart(model, g, ball_a, p_a);
        ball_b = ball_c = ball_a;
        p_b = p_c = p_a;
        Rng rng_a(Rng::seedFor(seed, static_cast<std::uint64_t>(e) + 1)), rng_b = rng_a, rng_c = rng_a;
        for (int t = 0; t < 30; ++t) {
            const BodyCommand cmd = randomCommand(g);
            if (!soloStepApplies(ball_a, p_a, cmd)) break;
            std::array<PlayerCommands, 1> cmds;
            cmds[0].body = cmd;
            step(model, ball_a, std::span<PlayerState>(&p_a, 1), cmds, rng_a);
            stepSolo(model, ball_b, p_b, cmd, rng_b, &cache);
            stepSolo(model, ball_c, p_c, cmd, rng_c);
            ++rep.steps;
            rep.collisions += p_a.collided_ball ? 1 : 0;
            rep.posts += p_a.collided_post ? 1 : 0;
            const char* what = differs(ball_a, ball_b);
            if (what == nullptr) what = differs(p_a, p_b);
            if (what == nullptr && rng_a.engine() != rng_b.engine()) what = "random generator";
            if (what == nullptr) what = differs(ball_a, ball_c);
            if (what == nullptr) what = differs(p_a, p_c);
            if (what == nullptr && rng_a.engine() != rng_c.engine()) what = "random generator";
            if (what != nullptr) {
                if (rep.mismatches++ == 0) {
                    char buf[160];
                    std::snprintf(buf, sizeof buf, "episode %d step %d: %s differs", e, t, what);
                    rep.first = buf;
                }
                break;
            }
        }
    }
    return rep;
}

}  // namespace rc2d::physics
