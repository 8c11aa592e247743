// SPDX-License-Identifier: MIT
#pragma once

// The start of a trial: the pre-step state the trainer sets so that one noise-free step gives
// the situation exactly, and the checks that the server holds the requested start (exact, or
// within one step of movement noise). Pure. Units: m, m/cycle, degrees.

#include "learning/episode.h"

namespace rc2d::rig {

/// Ball and player as the trainer sees them in one see_global (the situation's keys).
struct StartState {
    double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
    double player_x = 0, player_y = 0, player_vx = 0, player_vy = 0;
    double player_body_dir = 0;  ///< degrees, whole degrees as see_global prints them
};

/// Deviation of an observed start from the situation (or the bound on it): distances of the
/// position/velocity vectors and the absolute body difference.
struct StartDeviation {
    double ball_pos = 0, ball_vel = 0, player_pos = 0, player_vel = 0, body = 0;
};

/// |(vel' - v) - decay (pos' - p)| for ball and player: 0 up to print precision when the
/// deviation is one draw of movement noise (rcssserver MPObject::_inc).
struct StartConsistency {
    double ball = 0, player = 0;
};

/// Tolerances of the exact check: see_global prints 6 significant digits and whole degrees.
struct StartTolerance {
    double pos = 2e-3;   ///< m
    double vel = 2e-3;   ///< m/cycle
    double body = 1.01;  ///< deg
};

/// The server's movement noise and the decays of the launch step.
struct LaunchModel {
    double ball_decay = 0.94;
    double player_decay = 0.4;  ///< of the player's type
    double ball_rand = 0.0;
    double player_rand = 0.0;   ///< times the larger prand_factor if team_actuator_noise
};

/// The state the trainer sets in the launch think: position p - v/decay, velocity v/decay, so
/// that the server's step (pos += vel; vel *= decay) yields the situation.
StartState preStepState(const learn::Situation& s, const LaunchModel& m);

/// Deviation of `observed` from the situation.
StartDeviation startError(const learn::Situation& s, const StartState& observed);
/// Every component within the exact-mode tolerance.
bool exactStartOk(const StartDeviation& err, const StartTolerance& tol);

/// One step of movement noise: |n| <= rand |v| / decay moves the position by n and the
/// velocity by decay n; each bound gets the exact tolerance on top.
StartDeviation noisyStartBound(const learn::Situation& s, const LaunchModel& m,
                               const StartTolerance& tol);
/// The same-noise-vector residuals of `observed`.
StartConsistency startConsistency(const learn::Situation& s, const StartState& observed,
                                  const LaunchModel& m);
/// Every deviation within its bound and both residuals within the velocity tolerance.
bool noisyStartOk(const StartDeviation& err, const StartDeviation& bound,
                  const StartConsistency& cons, const StartTolerance& tol);

/// The angle in (-180, 180] degrees.
double normalizeDeg180(double deg);

}  // namespace rc2d::rig
