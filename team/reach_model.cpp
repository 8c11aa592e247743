// SPDX-License-Identifier: MIT
#include "team/reach_model.h"

#include <algorithm>
#include <cmath>

#include "sim/params/formulas.h"
#include "sim/physics/formulas.h"
#include "sim/pitch/dimensions.h"

namespace rc2d::team {
namespace {

// The ball is out when it leaves the pitch by more than its radius (TouchRef, model §1.6).
// Out once the whole ball (0.085 m) is beyond a line.
bool outOfPitch(Vec2 p) {
    return std::abs(p.x) > pitch::kHalfLength + 0.085 || std::abs(p.y) > pitch::kHalfWidth + 0.085;
}

// A body within this of the target direction dashes without turning first: agents re-aim
// with small dash directions and the loss is a fraction of a cycle.
constexpr double kFreeAngleRad = geom::degToRad(15.0);

}  // namespace

Vec2 BallPath::at(int t, double decay) const {
    return pos + vel * physics::decayedTravel(decay, t);
}

ReachModel::ReachModel(const physics::Model& model)
    : model_(&model), ball_decay_(model.server.ball_decay) {
    const auto& sp = model.server;
    std::vector<params::PlayerType> types = model.types;
    if (types.empty()) types.push_back(params::PlayerType::defaultType(sp));
    for (const auto& t : types) {
        const auto d = params::deriveType(sp, t);
        std::vector<double> dist(kMaxCycles + 1, 0.0);
        // Player::dash + MPObject::_inc: v += a (clamped to speed max), pos += v, v *= decay.
        const double accel = params::maxDashAccel(sp, t, t.effort_max);
        double v = 0.0, x = 0.0;
        for (int n = 1; n <= kMaxCycles; ++n) {
            v = std::min(v + accel, t.player_speed_max);
            x += v;
            v *= t.player_decay;
            dist[n] = x;
        }
        dash_dist_.push_back(std::move(dist));
        kickable_.push_back(d.kickable_area);
        decay_.push_back(t.player_decay);
        types_.push_back(t);
    }
}

int ReachModel::typeIndex(int t) const {
    if (t < 0 || t >= static_cast<int>(dash_dist_.size())) return 0;
    return t;
}

double ReachModel::dashDistance(int type_index, int n) const {
    n = std::clamp(n, 0, kMaxCycles);
    return dash_dist_[typeIndex(type_index)][n];
}

double ReachModel::reachRadius(const Mover& m) const {
    return m.reach_radius > 0.0 ? m.reach_radius : kickable_[typeIndex(m.type_index)];
}

namespace {

// Whether mover m can be within tol of target after n cycles (turns first, then dashes).
bool canReach(const ReachModel& rm, const Mover& m, int ti, double decay, const params::PlayerType& type,
              Vec2 target, double tol, int n) {
    // Frozen: he can neither move nor play the ball before the freeze ends (his velocity
    // drifts on, as below).
    if (n < m.frozen) return false;
    // Drift of the current velocity over n cycles.
    const double drift = physics::decayedTravel(decay, n);
    const Vec2 start = m.pos + m.vel * drift;
    const Vec2 to = target - start;
    const double dist = to.norm() - tol;
    if (dist <= 0.0) return true;
    int turns = 0;
    if (dist > 0.5) {
        if (m.body_rad) {
            const double diff = std::abs(geom::normalizeRad(to.angleRad() - *m.body_rad));
            const double free = kFreeAngleRad + std::atan2(tol, to.norm());
            if (diff > free) {
                // Player::turn: the largest turn at this speed.
                const double max_turn = params::turnAngle(type, m.vel.norm(), geom::kPi);
                turns = diff - free <= max_turn ? 1 : 2;
            }
        } else {
            turns = 1;
        }
    }
    const int busy = turns + m.frozen;
    if (n - busy <= 0) return false;
    return rm.dashDistance(ti, n - busy) >= dist;
}

}  // namespace

int ReachModel::cyclesToPoint(const Mover& m, Vec2 target, double tolerance) const {
    const int ti = typeIndex(m.type_index);
    for (int n = 0; n <= kMaxCycles; ++n) {
        if (canReach(*this, m, ti, decay_[ti], types_[ti], target, tolerance, n)) return n;
    }
    return kMaxCycles + 1;
}

std::optional<int> ReachModel::cyclesToBall(const Mover& m, const BallPath& ball,
                                            int horizon, int first) const {
    const int ti = typeIndex(m.type_index);
    const double r = reachRadius(m);
    horizon = std::min(horizon, kMaxCycles);
    for (int t = 0; t <= horizon; ++t) {
        const Vec2 b = ball.at(t, ball_decay_);
        if (outOfPitch(b)) return std::nullopt;
        if (t >= first && canReach(*this, m, ti, decay_[ti], types_[ti], b, r, t)) return t;
    }
    return std::nullopt;
}

}  // namespace rc2d::team
