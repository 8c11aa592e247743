// SPDX-License-Identifier: MIT
#include "valuefn/kinematic_bound.h"

#include <algorithm>
#include <cmath>

namespace rc2d::valuefn {

namespace {

/// The estimate for the delays first, first + 1, ..., first + n - 1 in one pass: the ball's and
/// the drift's trajectories are the same for all of them, only the controlled part differs.
void estimateDelays(const InterceptState& s, const KinematicParams& p, int first, int n,
                    KinematicEstimate* out) {
    // Frame of the state: player at the origin, ball at (dist, 0).
    geom::Vec2 ball{s.dist, 0.0}, ball_vel{s.ball_vx, s.ball_vy};
    geom::Vec2 drift{0.0, 0.0}, drift_vel{s.player_vx, s.player_vy};
    const double gap0 = s.dist - p.kickable_area;
    if (gap0 <= 0.0) {
        for (int k = 0; k < n; ++k) out[k] = {0.0, ball};
        return;
    }
    // A dash at cycle j adds accel * (1 + decay + ... + decay^(t-j)) of displacement by cycle
    // t; all t dashes together at most accel * sum_{m=1..t} S_m with S_m = sum_{k<m} decay^k,
    // and never more than t cycles at top speed.
    struct Track {
        double s_m = 0.0, sum_s = 0.0, decay_pow = 1.0, gap_prev = 0.0;
        bool done = false;
    };
    std::array<Track, kMaxKinematicDelay + 1> tracks{};
    for (int k = 0; k < n; ++k) tracks[static_cast<std::size_t>(k)].gap_prev = gap0;
    int open = n;
    for (int t = 1; t <= 100 && open > 0; ++t) {
        ball = ball + ball_vel;
        ball_vel = ball_vel * p.ball_decay;
        drift = drift + drift_vel;
        drift_vel = drift_vel * p.player_decay;
        const double dist = (ball - drift).norm();
        for (int k = 0; k < n; ++k) {
            Track& tr = tracks[static_cast<std::size_t>(k)];
            if (tr.done) continue;
            const int delay = first + k;
            if (t > delay) {  // dashes only from cycle delay + 1 on
                tr.s_m += tr.decay_pow;
                tr.decay_pow *= p.player_decay;
                tr.sum_s += tr.s_m;
            }
            const double control =
                std::min(p.dash_accel_max * tr.sum_s, p.player_speed_max * std::max(0, t - delay));
            const double gap = dist - p.kickable_area - control;
            if (gap <= 0.0) {
                out[k] = {(t - 1) + tr.gap_prev / (tr.gap_prev - gap), ball};
                tr.done = true;
                --open;
            } else {
                tr.gap_prev = gap;
            }
        }
    }
    for (int k = 0; k < n; ++k)
        if (!tracks[static_cast<std::size_t>(k)].done) out[k] = {100.0, ball};
}

}  // namespace

KinematicEstimate kinematicEstimate(const InterceptState& s, const KinematicParams& p,
                                    int delay_cycles) {
    KinematicEstimate e;
    estimateDelays(s, p, delay_cycles, 1, &e);
    return e;
}

std::array<KinematicEstimate, kMaxKinematicDelay + 1> kinematicEstimates(const InterceptState& s,
                                                                         const KinematicParams& p,
                                                                         int count) {
    std::array<KinematicEstimate, kMaxKinematicDelay + 1> e{};
    estimateDelays(s, p, 0, std::clamp(count, 1, kMaxKinematicDelay + 1), e.data());
    return e;
}

double kinematicCycles(const InterceptState& s, const KinematicParams& p) {
    return kinematicEstimate(s, p).cycles;
}

std::array<double, kKinematicFeatureCount> kinematicFeatures(
    const InterceptState& s, const std::array<KinematicEstimate, kMaxKinematicDelay + 1>& e, int count) {
    const KinematicEstimate& now = e[0];
    const double turn = now.aim.norm() > 1e-9
                            ? std::abs(geom::normalizeRad(now.aim.angleRad() - s.alpha_rad))
                            : 0.0;
    auto scaled = [](double cycles) { return std::min(cycles, 60.0) / 60.0; };
    std::array<double, kKinematicFeatureCount> f{scaled(now.cycles), turn / geom::kPi,
                                                 std::sqrt(std::min(now.aim.norm(), 60.0) / 60.0), 0.0, 0.0};
    for (int d = 1; d <= kMaxKinematicDelay && 2 + d < count; ++d)
        f[static_cast<std::size_t>(2 + d)] = scaled(e[static_cast<std::size_t>(d)].cycles);
    return f;
}

}  // namespace rc2d::valuefn
