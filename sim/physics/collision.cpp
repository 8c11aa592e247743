// SPDX-License-Identifier: MIT
// Ball-player and player-player collisions (rcssserver 19 Stadium::collisions,
// calcBallCollisionPos, calcCollisionPos, MPObject::collide/moveToCollisionPos/
// updateCollisionVel) and the field clamp (Stadium::placePlayersInField).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "sim/physics/formulas.h"
#include "sim/physics/internal.h"

namespace rc2d::physics {

namespace {

// MPObject's collision accumulators: proposed positions of one pass and the sticky flag.
struct Accum {
    Vec2 sum;
    int count = 0;
    bool collided = false;

    void propose(Vec2 p) {
        sum += p;
        ++count;
        collided = true;
    }
};

double sizeOf(const Model& model, const PlayerState& p) {
    return model.type(p.type_index).player_size;
}

// calcCollisionPos: both objects placed symmetrically about their midpoint, half the summed
// radii (+EPS) from it; masses play no part.
void separatePair(Vec2 a, double size_a, Vec2 b, double size_b, Accum& acc_a, Accum& acc_b, Rng& rng) {
    const Vec2 mid = (a + b) / 2.0;
    Vec2 mid2a = a - mid;
    Vec2 mid2b = b - mid;
    const double half = (size_a + size_b) / 2.0 + kEps;
    if (a == b || (detail::len(a - mid) < kEps && detail::len(b - mid) < kEps)) {
        const double ang_a = rng.uniform(-std::numbers::pi, std::numbers::pi);
        const double ang_b = detail::normAngle(ang_a + std::numbers::pi);
        mid2a = Vec2::polar(half, ang_a);
        mid2b = Vec2::polar(half, ang_b);
    } else {
        mid2a = detail::withLength(mid2a, half);
        mid2b = detail::withLength(mid2b, half);
    }
    Vec2 pa = mid + mid2a;
    Vec2 pb = mid + mid2b;
    // Rounding can leave them a hair too close: grow by 0.01 % up to 10 times.
    const double min_d = size_a + size_b;
    const double min_d2 = min_d * min_d;
    for (int count = 0; (pa - pb).squaredNorm() < min_d2 && count < 10; ++count) {
        mid2a = detail::withLength(mid2a, detail::len(mid2a) * 1.0001);
        mid2b = detail::withLength(mid2b, detail::len(mid2b) * 1.0001);
        pa = mid + mid2a;
        pb = mid + mid2b;
    }
    acc_a.propose(pa);
    acc_b.propose(pb);
}

bool anyOverlap(const Model& model, const BallState& ball, std::span<const PlayerState> players) {
    const double bs = model.server.ball_size;
    const std::size_t n = players.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double si = sizeOf(model, players[i]);
        if (static_cast<int>(i) != ball.holder) {
            const double r = bs + si;
            if ((ball.pos - players[i].pos).squaredNorm() < r * r) return true;
        }
        for (std::size_t j = i + 1; j < n; ++j) {
            const double r = si + sizeOf(model, players[j]);
            if ((players[i].pos - players[j].pos).squaredNorm() < r * r) return true;
        }
    }
    return false;
}

void resolve(const Model& model, BallState& ball, std::span<PlayerState> players, StepMode mode,
             Rng& rng, std::span<Accum> acc, StepEvents* ev) {
    // acc[0] is the ball, acc[i + 1] player i.
    const double bs = model.server.ball_size;
    const std::size_t n = players.size();
    bool col = false;
    int loops = 10;
    do {
        col = false;
        for (auto& a : acc) {
            a.sum = {};
            a.count = 0;
        }
        for (std::size_t i = 0; i < n; ++i) {
            PlayerState& p = players[i];
            const double ps = sizeOf(model, p);
            const double r = bs + ps;
            if (static_cast<int>(i) == ball.holder || (ball.pos - p.pos).squaredNorm() >= r * r) continue;
            col = true;
            p.collided_ball = true;
            if (ev != nullptr) detail::touchBall(model, ball, static_cast<int>(i), 0.0, *ev);  // TouchRef::ballTouched
            if (mode == StepMode::PlayOn) {
                separatePair(ball.pos, bs, p.pos, ps, acc[0], acc[i + 1], rng);
            } else {
                // Outside play_on the ball stays and only the player is pushed away from it.
                Vec2 b2p;
                if (ball.pos == p.pos) {
                    b2p = Vec2::polar(r + kEps, rng.uniform(-std::numbers::pi, std::numbers::pi));
                } else {
                    b2p = detail::withLength(p.pos - ball.pos, r + kEps);
                }
                acc[0].propose(ball.pos);
                acc[i + 1].propose(ball.pos + b2p);
            }
        }
        for (std::size_t i = 0; i + 1 < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
                const double si = sizeOf(model, players[i]);
                const double sj = sizeOf(model, players[j]);
                const double r = si + sj;
                if ((players[i].pos - players[j].pos).squaredNorm() >= r * r) continue;
                col = true;
                players[i].collided_player = true;
                players[j].collided_player = true;
                separatePair(players[i].pos, si, players[j].pos, sj, acc[i + 1], acc[j + 1], rng);
            }
        }
        // moveToCollisionPos: the mean of this pass's proposals.
        if (acc[0].count > 0) ball.pos = acc[0].sum / static_cast<double>(acc[0].count);
        for (std::size_t i = 0; i < n; ++i) {
            const Accum& a = acc[i + 1];
            if (a.count > 0) players[i].pos = a.sum / static_cast<double>(a.count);
        }
        --loops;
    } while (col && loops > 0);
    // updateCollisionVel: once per object that collided in any pass.
    if (acc[0].collided) ball.vel *= -0.1;
    for (std::size_t i = 0; i < n; ++i) {
        if (acc[i + 1].collided) players[i].vel *= -0.1;
    }
}

}  // namespace

void resolveCollisions(const Model& model, BallState& ball, std::span<PlayerState> players,
                       StepMode mode, Rng& rng, StepEvents* touches) {
    // With nothing overlapping the server's single pass changes nothing: skip the bookkeeping.
    if (!anyOverlap(model, ball, players)) return;
    constexpr std::size_t kInline = 64;
    if (players.size() + 1 <= kInline) {
        std::array<Accum, kInline> acc{};
        resolve(model, ball, players, mode, rng, std::span<Accum>(acc.data(), players.size() + 1), touches);
    } else {
        std::vector<Accum> acc(players.size() + 1);
        resolve(model, ball, players, mode, rng, acc, touches);
    }
}

void clampPlayersIntoField(std::span<PlayerState> players) {
    // RArea(centre 0, size (105 + 10, 68 + 10)) and its nearestEdge().
    const double right = kPitchHalfLength + kPitchMargin;
    const double bottom = kPitchHalfWidth + kPitchMargin;
    const double left = -right;
    const double top = -bottom;
    for (auto& p : players) {
        Vec2& q = p.pos;
        if (q.x >= left && q.x <= right && q.y >= top && q.y <= bottom) continue;
        if (std::min(std::fabs(q.x - left), std::fabs(q.x - right)) <
            std::min(std::fabs(q.y - top), std::fabs(q.y - bottom))) {
            q = {std::fabs(q.x - left) < std::fabs(q.x - right) ? left : right, std::min(std::max(q.y, top), bottom)};
        } else {
            q = {std::min(std::max(q.x, left), right), std::fabs(q.y - top) < std::fabs(q.y - bottom) ? top : bottom};
        }
    }
}

}  // namespace rc2d::physics
