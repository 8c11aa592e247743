// SPDX-License-Identifier: MIT
// One server cycle: commands on receipt (Player::parseCommand order of effects), then
// Stadium::step() (applyLegsEffect, resetCommandFlags, incMovableObjects or
// turnMovableObjects, the referees' field clamp, updateStamina / updateCapacity).
#include "worldmodel/physics/step.h"

#include <cassert>
#include <type_traits>
#include <variant>

#include "worldmodel/physics/formulas.h"
#include "worldmodel/physics/internal.h"

namespace rc2d::physics {

namespace {

// Receipt of one player's commands. The body slot is busy during a tackle freeze; the
// bipedal dash only checks the legs, which are free every cycle (fact sheet Q1).
void receive(const Model& model, BallState& ball, std::span<PlayerState> players, int i,
             const PlayerCommands& cmd, StepMode& mode, bool referees, Rng& rng, StepEvents& ev) {
    PlayerState& p = players[static_cast<std::size_t>(i)];
    const bool body_free = p.tackle_cycles == 0;
    std::visit(
        [&](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, Turn>) {
                if (body_free) detail::applyTurn(model, p, c, rng);
            } else if constexpr (std::is_same_v<T, Kick>) {
                if (body_free) detail::applyKick(model, ball, i, p, c, mode, rng, ev);
            } else if constexpr (std::is_same_v<T, Tackle>) {
                if (body_free) detail::applyTackle(model, ball, players, i, c, mode, rng, ev);
            } else if constexpr (std::is_same_v<T, Catch>) {
                if (body_free) detail::applyCatch(model, ball, players, i, c, mode, referees, rng, ev);
            } else if constexpr (std::is_same_v<T, Move>) {
                if (body_free) detail::applyMove(model, ball, players, i, c, mode, rng);
            }
            // Dash and BipedalDash are stored and applied in the step (see below).
        },
        cmd.body);
    if (cmd.turn_neck_deg) detail::applyTurnNeck(model, p, *cmd.turn_neck_deg);
}

// The legs a stored dash left for applyDashEffect.
void storedLegs(const Model& model, const PlayerState& p, const BodyCommand& body, LegDash& l, LegDash& r) {
    l = {};
    r = {};
    if (const auto* d = std::get_if<Dash>(&body)) {
        if (p.tackle_cycles > 0) return;  // Player::dash checks the body slot
        l = normalizeLegDash(model.server, d->power, d->dir_deg);
        r = l;
    } else if (const auto* b = std::get_if<BipedalDash>(&body)) {
        if (b->left) l = normalizeLegDash(model.server, b->left->power, b->left->dir_deg);
        if (b->right) r = normalizeLegDash(model.server, b->right->power, b->right->dir_deg);
    }
}

}  // namespace

StepEvents step(const Model& model, BallState& ball, std::span<PlayerState> players,
                std::span<const PlayerCommands> commands, Rng& rng, StepInput input) {
    assert(commands.size() == players.size());
    assert(!model.types.empty() && "build the Model with withDefaultType/withTypes");
    StepEvents ev;
    StepMode mode = input.mode;
    const std::size_t n = players.size();
    // Between steps the pending angles equal the committed ones (updateAngle); this also makes
    // a state written by hand consistent. The collision flags describe this step only.
    for (auto& p : players) {
        p.pending_body_rad = p.body_rad;
        p.pending_neck_rad = p.neck_rad;
        p.collided_ball = p.collided_player = p.collided_post = false;
    }
    // 1. Commands on receipt, in player index order.
    for (std::size_t i = 0; i < n; ++i) {
        receive(model, ball, players, static_cast<int>(i), commands[i], mode, input.referees, rng, ev);
    }
    // 2. applyLegsEffect then resetCommandFlags, in index order.
    for (std::size_t i = 0; i < n; ++i) {
        PlayerState& p = players[i];
        const BodyCommand& body = commands[i].body;
        if (std::holds_alternative<Dash>(body) || std::holds_alternative<BipedalDash>(body)) {
            // Only the player's own tackle changes its freeze, and that command is not a
            // dash, so tackle_cycles here is still the value at receipt.
            LegDash l, r;
            storedLegs(model, p, body, l, r);
            detail::applyDash(model, p, l, r, rng);
        }
        if (p.tackle_cycles > 0) --p.tackle_cycles;
    }
    // 3. Motion.
    if (mode == StepMode::BeforeKickOff) {
        // turnMovableObjects: angles commit, players stop, the ball is left alone.
        for (auto& p : players) {
            p.body_rad = p.pending_body_rad;
            p.neck_rad = p.pending_neck_rad;
            p.vel = {};
            p.accel = {};
        }
    } else {
        // incMovableObjects shuffles the objects first. Objects do not interact inside _inc,
        // so the order only decides which random numbers each one gets; the distribution is
        // the same, and the model keeps index order (ball first) without a shuffle.
        detail::moveBall(model, ball, rng);
        for (auto& p : players) detail::movePlayer(model, p, rng);
        resolveCollisions(model, ball, players, mode, rng);
        if (ball.holder >= 0 && static_cast<std::size_t>(ball.holder) < n) {
            // The held ball sits in front of the goalie.
            const PlayerState& g = players[static_cast<std::size_t>(ball.holder)];
            const double gs = model.types[static_cast<std::size_t>(g.type_index)].player_size;
            ball.pos = g.pos + Vec2::polar(gs + model.server.ball_size, g.body_rad);
        }
    }
    if (input.referees) clampPlayersIntoField(players);
    // 4. Stamina and capacities.
    for (auto& p : players) detail::updateStamina(model, p);
    ev.mode_after = mode;
    return ev;
}

}  // namespace rc2d::physics
