// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "sim/geom/vec2.h"
#include "sim/physics/model.h"

namespace rc2d::team {

using geom::Vec2;

/// A player as the cheap reach model sees it.
struct Mover {
    Vec2 pos;                        ///< m
    Vec2 vel;                        ///< m/cycle, post-decay
    std::optional<double> body_rad;  ///< unknown body: one turn is assumed when needed
    int type_index = 0;              ///< index into Model::types (clamped when out of range)
    double reach_radius = 0.0;       ///< m; 0 = the type's kickable area
    int frozen = 0;                  ///< cycles he stands still first (a tackle's freeze)
};

/// Straight-line ball prediction with the server's decay (MPObject::_inc without noise).
struct BallPath {
    Vec2 pos;  ///< m, now
    Vec2 vel;  ///< m/cycle, post-decay
    /// Position after t cycles: pos + vel (1 - d^t) / (1 - d).
    Vec2 at(int t, double decay) const;
};

/// A cheap estimate of when players can reach points and the ball. Per type it precomputes
/// how far a player gets from rest by dashing at full power for n cycles (Player::dash with
/// effort_max, the type's decay and speed cap), and charges one or two turn cycles when the
/// body does not point at the target. It ignores stamina and noise on purpose: it ranks
/// players, it does not steer them (the intercept policies do that).
class ReachModel {
public:
    static constexpr int kMaxCycles = 60;

    explicit ReachModel(const physics::Model& model);

    /// Metres covered from rest after n full-power dashes straight ahead (n <= kMaxCycles).
    double dashDistance(int type_index, int n) const;
    /// Cycles until the mover is within `tolerance` (m) of target; kMaxCycles + 1 if not
    /// within the horizon.
    int cyclesToPoint(const Mover& m, Vec2 target, double tolerance) const;
    /// First cycle t in [first, horizon] at which the mover can be at the predicted ball;
    /// nullopt when never within the horizon or the ball leaves the pitch first.
    std::optional<int> cyclesToBall(const Mover& m, const BallPath& ball, int horizon,
                                    int first = 0) const;
    /// The mover's reach radius (its reach_radius, else the type's kickable area).
    double reachRadius(const Mover& m) const;

    double ballDecay() const { return ball_decay_; }
    const physics::Model& model() const { return *model_; }

private:
    int typeIndex(int t) const;

    const physics::Model* model_;
    double ball_decay_;
    std::vector<std::vector<double>> dash_dist_;  ///< [type][n]
    std::vector<double> kickable_;                ///< [type]
    std::vector<double> decay_;                   ///< [type]
    std::vector<params::PlayerType> types_;       ///< [type]
};

}  // namespace rc2d::team
