// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include "valuefn/intercept_state.h"
#include "sim/geom/vec2.h"

namespace rc2d::valuefn {

/// The few physics constants the kinematic estimate needs (filled from a physics::Model by
/// the skills layer, kinematicParamsOf; stored in model files so a file is self-contained).
struct KinematicParams {
    double ball_decay = 0.94;
    double player_decay = 0.4;
    double dash_accel_max = 0.6;  ///< m/cycle^2: the largest acceleration one dash gives
    double player_speed_max = 1.05;
    double kickable_area = 1.085;  ///< m
};

/// A cheap, continuous estimate of the cycles to interception from the 6-D state alone.
struct KinematicEstimate {
    /// The first time t at which the freely rolling ball comes within kickable_area plus the
    /// player's best-case controlled displacement of where the player's current velocity would
    /// carry it, interpolated linearly between whole cycles; 100 when no t <= 100 qualifies.
    /// Turning is free and every dash points the right way, so it is optimistic; what it
    /// misses (turns, acceleration lag) is left for a learnt residual (BaselinedValue). The
    /// player's drift is part of it, so running away from the ball raises it, unlike a bound
    /// on speed alone.
    double cycles = 0.0;
    /// The ball's position at the first whole cycle the estimate reaches (at t = 100 when
    /// unreachable), in the state's frame (player at the origin, ball on +x).
    geom::Vec2 aim;
};

/// The cycles the estimate looks ahead (100 = the episode limit).
inline constexpr int kKinematicSteps = 100;

/// The player's best-case controlled displacement after m cycles of dashing, m = 0..100: the
/// part of the estimate that depends on the constants alone (a value function computes it once).
struct KinematicTable {
    std::array<double, kKinematicSteps + 1> control{};
};
KinematicTable kinematicTable(const KinematicParams& p);

/// delay_cycles > 0: the same with the first dash `delay_cycles` cycles late (the player spends
/// them turning; its drift goes on): where one or two turns cost the chance of an early catch.
KinematicEstimate kinematicEstimate(const InterceptState& s, const KinematicParams& p,
                                    int delay_cycles = 0);
/// The longest first-dash delay kinematicFeatures uses.
inline constexpr int kMaxKinematicDelay = 2;

/// The estimates for the delays 0, 1, ..., count - 1 (count in 1..kMaxKinematicDelay + 1), in one
/// pass over the ball's path; entries past count are left default. Each equals
/// kinematicEstimate(s, p, delay) exactly.
std::array<KinematicEstimate, kMaxKinematicDelay + 1> kinematicEstimates(const InterceptState& s,
                                                                         const KinematicParams& p,
                                                                         int count);

/// The same with the table of p precomputed (tab == kinematicTable(p)).
std::array<KinematicEstimate, kMaxKinematicDelay + 1> kinematicEstimates(const InterceptState& s,
                                                                         const KinematicParams& p,
                                                                         const KinematicTable& tab,
                                                                         int count);

/// kinematicEstimate(s, p).cycles.
double kinematicCycles(const InterceptState& s, const KinematicParams& p);

/// The most derived inputs kinematicFeatures gives (models use the first 3 or all 5).
inline constexpr int kKinematicFeatureCount = 5;

/// Derived inputs for a residual learner, each in [0, 1]: (0) the estimate's cycles / 60
/// (clamped), (1) the angle between the body and the direction to the aim point / pi, (2)
/// sqrt(aim distance / 60 m) (clamped), (3, 4) the cycles / 60 of the estimates with the first
/// dash one and two cycles late. They are functions of the 6-D state; they spare a small network
/// from having to work out where the ball will be met, which decides whether a turn is due, and
/// whether a turn loses the early chance (a ball passing close by). `e` holds the estimates for
/// the delays 0, 1, 2 (kinematicEstimates; only those the count needs are read); only the first
/// `count` entries are computed, the rest are 0.
std::array<double, kKinematicFeatureCount> kinematicFeatures(
    const InterceptState& s, const std::array<KinematicEstimate, kMaxKinematicDelay + 1>& e,
    int count = kKinematicFeatureCount);

}  // namespace rc2d::valuefn
