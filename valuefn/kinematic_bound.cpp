// SPDX-License-Identifier: MIT
#include "valuefn/kinematic_bound.h"

#include <algorithm>
#include <cmath>

namespace rc2d::valuefn {

KinematicTable kinematicTable(const KinematicParams& p) {
    // A dash at cycle j adds accel * (1 + decay + ... + decay^(t-j)) of displacement by cycle
    // t; m dashes together at most accel * sum_{i=1..m} S_i with S_i = sum_{k<i} decay^k, and
    // never more than m cycles at top speed.
    KinematicTable tab;
    double s_m = 0.0, sum_s = 0.0, decay_pow = 1.0;
    tab.control[0] = std::min(p.dash_accel_max * sum_s, p.player_speed_max * 0);
    for (int m = 1; m <= kKinematicSteps; ++m) {
        s_m += decay_pow;
        decay_pow *= p.player_decay;
        sum_s += s_m;
        tab.control[static_cast<std::size_t>(m)] = std::min(p.dash_accel_max * sum_s, p.player_speed_max * m);
    }
    return tab;
}

namespace {

/// The estimate for the delays first, first + 1, ..., first + n - 1 in one pass: the ball's and
/// the drift's trajectories are the same for all of them, only the controlled part differs
/// (tab.control[t - delay] after t cycles).
void estimateDelays(const InterceptState& s, const KinematicParams& p, const KinematicTable& tab,
                    int first, int n, KinematicEstimate* out) {
    // Frame of the state: player at the origin, ball at (dist, 0).
    geom::Vec2 ball{s.dist, 0.0}, ball_vel{s.ball_vx, s.ball_vy};
    geom::Vec2 drift{0.0, 0.0}, drift_vel{s.player_vx, s.player_vy};
    const double gap0 = s.dist - p.kickable_area;
    if (gap0 <= 0.0) {
        for (int k = 0; k < n; ++k) out[k] = {0.0, ball};
        return;
    }
    struct Track {
        double gap_prev = 0.0;
        double control = 0.0;
        bool prev_lazy = false;  ///< gap_prev is the last cycle's gap, not yet computed
        bool done = false;
    };
    std::array<Track, kMaxKinematicDelay + 1> tracks{};
    for (int k = 0; k < n; ++k) tracks[static_cast<std::size_t>(k)].gap_prev = gap0;
    // The distance (a hypot) is needed only in a cycle where some gap may be <= 0 and for the
    // cycle before it: a cycle whose squared distance clearly exceeds (kickable + the largest
    // control)^2 has every gap > 0 (the relative margin 1e-9 is far above the few ulp of
    // rounding in the squares and in hypot), so it only keeps its offset for a later crossing,
    // where that gap is computed from it with the same expression. The values are exactly those
    // of computing every gap.
    geom::Vec2 prev_off{};
    int open = n;
    int first_open = 0;  // tracks close in order of delay or together: less control, later
    for (int t = 1; t <= kKinematicSteps && open > 0; ++t) {
        ball = ball + ball_vel;
        ball_vel = ball_vel * p.ball_decay;
        drift = drift + drift_vel;
        drift_vel = drift_vel * p.player_decay;
        const geom::Vec2 off = ball - drift;
        while (tracks[static_cast<std::size_t>(first_open)].done) ++first_open;
        const double reach = tab.control[static_cast<std::size_t>(std::max(0, t - first - first_open))];
        const double d2 = off.x * off.x + off.y * off.y;
        const double thr = p.kickable_area + reach;
        if (d2 > thr * thr * (1.0 + 1e-9)) {
            prev_off = off;
            for (int k = first_open; k < n; ++k) tracks[static_cast<std::size_t>(k)].prev_lazy = true;
            continue;
        }
        const double dist = off.norm();
        for (int k = first_open; k < n; ++k) {
            Track& tr = tracks[static_cast<std::size_t>(k)];
            if (tr.done) continue;
            const double control = tab.control[static_cast<std::size_t>(std::max(0, t - (first + k)))];
            const double gap = dist - p.kickable_area - control;
            if (gap <= 0.0) {
                const double control_prev =
                    tab.control[static_cast<std::size_t>(std::max(0, t - 1 - (first + k)))];
                const double gap_prev =
                    tr.prev_lazy ? prev_off.norm() - p.kickable_area - control_prev : tr.gap_prev;
                out[k] = {(t - 1) + gap_prev / (gap_prev - gap), ball};
                tr.done = true;
                --open;
            } else {
                tr.gap_prev = gap;
                tr.prev_lazy = false;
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
    estimateDelays(s, p, kinematicTable(p), delay_cycles, 1, &e);
    return e;
}

std::array<KinematicEstimate, kMaxKinematicDelay + 1> kinematicEstimates(const InterceptState& s,
                                                                         const KinematicParams& p,
                                                                         int count) {
    return kinematicEstimates(s, p, kinematicTable(p), count);
}

std::array<KinematicEstimate, kMaxKinematicDelay + 1> kinematicEstimates(const InterceptState& s,
                                                                         const KinematicParams& p,
                                                                         const KinematicTable& tab,
                                                                         int count) {
    std::array<KinematicEstimate, kMaxKinematicDelay + 1> e{};
    estimateDelays(s, p, tab, 0, std::clamp(count, 1, kMaxKinematicDelay + 1), e.data());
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
