// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include "sim/geom/vec2.h"

namespace rc2d::wm {

using geom::Vec2;

/// A symmetric 2x2 covariance (m² or (m/cycle)²): [xx, xy, yy].
struct Cov2 {
    double xx = 0.0, xy = 0.0, yy = 0.0;
    /// Covariance of independent errors along a direction (radial, var_r) and across it
    /// (tangential, var_t); dir_rad is the radial direction.
    static Cov2 fromRadial(double dir_rad, double var_r, double var_t);
    Cov2 operator+(const Cov2& o) const { return {xx + o.xx, xy + o.xy, yy + o.yy}; }
};

/// The ball belief: a linear Kalman filter on (x, y, vx, vy) in the own frame, with the
/// server's velocity meaning (post-decay, what fullstate prints). The mean is advanced by the
/// caller through the physics model (so kicks and collisions are included); the covariance
/// follows MPObject::_inc: pos += v + n, v = decay (v + n), n = ball_rand noise.
class BallFilter {
public:
    /// true once the ball has been seen.
    bool known() const { return known_; }
    Vec2 pos() const { return {x_[0], x_[1]}; }
    Vec2 vel() const { return {x_[2], x_[3]}; }
    /// Position covariance (m²).
    Cov2 posCov() const { return {p_[0], p_[1], p_[5]}; }
    /// Velocity covariance ((m/cycle)²).
    Cov2 velCov() const { return {p_[10], p_[11], p_[15]}; }

    /// Starts over from a position measurement; the velocity is vel with covariance vel_cov.
    void reset(Vec2 pos, Cov2 pos_cov, Vec2 vel, Cov2 vel_cov);
    /// Advances one cycle: the mean becomes (new_pos, new_vel) as computed by the physics
    /// step; the covariance grows by the motion noise of ball_rand·|v| and extra_var (m²,
    /// e.g. for an uncertain kick) on the velocity.
    void predict(Vec2 new_pos, Vec2 new_vel, double decay, double ball_rand, double extra_var);
    /// Fuses a position measurement. If it is implausible (Mahalanobis² > gate) the filter
    /// restarts from it (someone else moved the ball) and returns false.
    bool updatePosition(Vec2 z, Cov2 r, double gate = 25.0);
    /// Fuses a velocity measurement; an implausible one replaces the velocity belief.
    bool updateVelocity(Vec2 z, Cov2 r, double gate = 25.0);
    /// Overrides the mean without changing the covariance (e.g. the ball is held).
    void setMean(Vec2 pos, Vec2 vel);

private:
    bool known_ = false;
    std::array<double, 4> x_{};
    std::array<double, 16> p_{};  // row-major 4x4
};

}  // namespace rc2d::wm
