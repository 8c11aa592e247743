// SPDX-License-Identifier: MIT
#include "worldmodel/ball_filter.h"

#include <cmath>

#include <Eigen/Dense>

namespace rc2d::wm {

namespace {
using Mat4 = Eigen::Matrix4d;
using Mat2 = Eigen::Matrix2d;
using Vec4 = Eigen::Vector4d;
using Mat24 = Eigen::Matrix<double, 2, 4>;

Mat2 toMat(const Cov2& c) {
    Mat2 m;
    m << c.xx, c.xy, c.xy, c.yy;
    return m;
}
}  // namespace

Cov2 Cov2::fromRadial(double dir_rad, double var_r, double var_t) {
    const double c = std::cos(dir_rad), s = std::sin(dir_rad);
    return {c * c * var_r + s * s * var_t, c * s * (var_r - var_t), s * s * var_r + c * c * var_t};
}

void BallFilter::reset(Vec2 pos, Cov2 pos_cov, Vec2 vel, Cov2 vel_cov) {
    known_ = true;
    x_ = {pos.x, pos.y, vel.x, vel.y};
    p_.fill(0.0);
    p_[0] = pos_cov.xx;
    p_[1] = p_[4] = pos_cov.xy;
    p_[5] = pos_cov.yy;
    p_[10] = vel_cov.xx;
    p_[11] = p_[14] = vel_cov.xy;
    p_[15] = vel_cov.yy;
}

void BallFilter::setMean(Vec2 pos, Vec2 vel) { x_ = {pos.x, pos.y, vel.x, vel.y}; }

void BallFilter::predict(Vec2 new_pos, Vec2 new_vel, double decay, double ball_rand,
                         double extra_var) {
    if (!known_) return;
    Eigen::Map<Mat4> p(p_.data());
    Mat4 f = Mat4::Identity();
    f(0, 2) = f(1, 3) = 1.0;
    f(2, 2) = f(3, 3) = decay;
    // The noise n has |n| ~ U(0, rand·|v|) in a uniform direction: E[n_x²] = (rand|v|)²/6.
    // |v| is the velocity before decay that moved the ball, i.e. new_vel / decay.
    const double speed = decay > 0.0 ? new_vel.norm() / decay : vel().norm();
    const double q = std::pow(ball_rand * speed, 2) / 6.0;
    Mat4 qm = Mat4::Zero();
    qm(0, 0) = qm(1, 1) = q;
    qm(0, 2) = qm(2, 0) = qm(1, 3) = qm(3, 1) = decay * q;
    qm(2, 2) = qm(3, 3) = decay * decay * q + extra_var;
    const Mat4 np = f * p * f.transpose() + qm;
    p = np;
    x_ = {new_pos.x, new_pos.y, new_vel.x, new_vel.y};
}

bool BallFilter::updatePosition(Vec2 z, Cov2 r, double gate) {
    if (!known_) {
        reset(z, r, Vec2{}, Cov2{1.0, 0.0, 1.0});
        return true;
    }
    Eigen::Map<Mat4> p(p_.data());
    Eigen::Map<Vec4> x(x_.data());
    Mat24 h = Mat24::Zero();
    h(0, 0) = h(1, 1) = 1.0;
    const Eigen::Vector2d innov(z.x - x(0), z.y - x(1));
    const Mat2 s = h * p * h.transpose() + toMat(r);
    const Mat2 si = s.inverse();
    if (innov.dot(si * innov) > gate) {
        // Keep the velocity only as a weak guess: whatever moved the ball changed it too.
        reset(z, r, vel(), Cov2{0.5, 0.0, 0.5});
        return false;
    }
    const Eigen::Matrix<double, 4, 2> k = p * h.transpose() * si;
    x += k * innov;
    const Mat4 np = (Mat4::Identity() - k * h) * p;
    p = 0.5 * (np + np.transpose());
    return true;
}

bool BallFilter::updateVelocity(Vec2 z, Cov2 r, double gate) {
    if (!known_) return false;
    Eigen::Map<Mat4> p(p_.data());
    Eigen::Map<Vec4> x(x_.data());
    Mat24 h = Mat24::Zero();
    h(0, 2) = h(1, 3) = 1.0;
    const Eigen::Vector2d innov(z.x - x(2), z.y - x(3));
    const Mat2 s = h * p * h.transpose() + toMat(r);
    const Mat2 si = s.inverse();
    if (innov.dot(si * innov) > gate) {
        x(2) = z.x;
        x(3) = z.y;
        p.block<2, 2>(2, 2) = toMat(r);
        p.block<2, 2>(0, 2).setZero();
        p.block<2, 2>(2, 0).setZero();
        return false;
    }
    const Eigen::Matrix<double, 4, 2> k = p * h.transpose() * si;
    x += k * innov;
    const Mat4 np = (Mat4::Identity() - k * h) * p;
    p = 0.5 * (np + np.transpose());
    return true;
}

}  // namespace rc2d::wm
