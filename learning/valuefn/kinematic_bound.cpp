// SPDX-License-Identifier: MIT
#include "learning/valuefn/kinematic_bound.h"

#include <algorithm>
#include <cmath>

namespace rc2d::valuefn {

KinematicEstimate kinematicEstimate(const InterceptState& s, const KinematicParams& p,
                                    int delay_cycles) {
    // Frame of the state: player at the origin, ball at (dist, 0).
    geom::Vec2 ball{s.dist, 0.0}, ball_vel{s.ball_vx, s.ball_vy};
    geom::Vec2 drift{0.0, 0.0}, drift_vel{s.player_vx, s.player_vy};
    double gap_prev = s.dist - p.kickable_area;
    if (gap_prev <= 0.0) return {0.0, ball};
    // A dash at cycle j adds accel * (1 + decay + ... + decay^(t-j)) of displacement by cycle
    // t; all t dashes together at most accel * sum_{m=1..t} S_m with S_m = sum_{k<m} decay^k,
    // and never more than t cycles at top speed.
    double s_m = 0.0, sum_s = 0.0, decay_pow = 1.0;
    for (int t = 1; t <= 100; ++t) {
        ball = ball + ball_vel;
        ball_vel = ball_vel * p.ball_decay;
        drift = drift + drift_vel;
        drift_vel = drift_vel * p.player_decay;
        if (t > delay_cycles) {  // dashes only from cycle delay_cycles + 1 on
            s_m += decay_pow;
            decay_pow *= p.player_decay;
            sum_s += s_m;
        }
        const double control =
            std::min(p.dash_accel_max * sum_s, p.player_speed_max * std::max(0, t - delay_cycles));
        const double gap = (ball - drift).norm() - p.kickable_area - control;
        if (gap <= 0.0) return {(t - 1) + gap_prev / (gap_prev - gap), ball};
        gap_prev = gap;
    }
    return {100.0, ball};
}

double kinematicCycles(const InterceptState& s, const KinematicParams& p) {
    return kinematicEstimate(s, p).cycles;
}

std::array<double, kKinematicFeatureCount> kinematicFeatures(const InterceptState& s,
                                                             const KinematicEstimate& e,
                                                             const KinematicParams& p, int count) {
    const double turn = e.aim.norm() > 1e-9
                            ? std::abs(geom::normalizeRad(e.aim.angleRad() - s.alpha_rad))
                            : 0.0;
    auto scaled = [](double cycles) { return std::min(cycles, 60.0) / 60.0; };
    std::array<double, kKinematicFeatureCount> f{scaled(e.cycles), turn / geom::kPi,
                                                 std::sqrt(std::min(e.aim.norm(), 60.0) / 60.0), 0.0, 0.0};
    for (int d = 1; d <= 2 && 2 + d < count; ++d)
        f[static_cast<std::size_t>(2 + d)] = scaled(kinematicEstimate(s, p, d).cycles);
    return f;
}

}  // namespace rc2d::valuefn
