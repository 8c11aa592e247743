// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include "sim/geom/vec2.h"

namespace rc2d::valuefn {

/// The paper's 6-D intercept state in a normalised frame: origin at the player, rotated so the
/// ball lies on the +x axis, mirrored in y so the body direction alpha is in [0, pi]. These two
/// symmetries (rotation about the player, reflection through the player-ball line) hold exactly
/// in the noise-free server physics (no field bounds within the episode, isotropic dash/turn),
/// so the learner never sees two copies of the same situation.
struct InterceptState {
    double ball_vx = 0.0;    ///< m/cycle, along player->ball
    double ball_vy = 0.0;    ///< m/cycle, perpendicular (mirrored frame)
    double player_vx = 0.0;  ///< m/cycle
    double player_vy = 0.0;  ///< m/cycle
    double dist = 0.0;       ///< m, player to ball
    double alpha_rad = 0.0;  ///< body direction relative to the ball direction, [0, pi]
};

/// Ranges used for normalisation; values outside are clamped by the approximators.
struct InterceptStateRanges {
    double ball_speed = 3.0;    ///< |component| <= this (ball_speed_max)
    double player_speed = 0.6;  ///< |component| <= this (the benchmark's start range)
    double dist_max = 40.0;     ///< m
};

/// The part of the encoding that does not read the body direction: the player-to-ball
/// direction phi, the distance and both velocities rotated by -phi (not yet mirrored).
struct InterceptFrame {
    double phi = 0.0;
    double dist = 0.0;
    geom::Vec2 ball_vel, player_vel;
};
InterceptFrame interceptFrame(geom::Vec2 ball_pos, geom::Vec2 ball_vel, geom::Vec2 player_pos,
                              geom::Vec2 player_vel);
/// The 6-D state of a frame and a body direction (radians): alpha and the mirror in y.
InterceptState encodeInFrame(const InterceptFrame& f, double body_rad);

/// Encodes world-frame positions/velocities (player body in radians) into the 6-D state:
/// encodeInFrame(interceptFrame(...), body_rad).
InterceptState encodeInterceptState(geom::Vec2 ball_pos, geom::Vec2 ball_vel,
                                    geom::Vec2 player_pos, geom::Vec2 player_vel, double body_rad);

/// Maps the state to [0,1]^6: velocities linearly, distance as sqrt(d/dist_max) (finer near the
/// ball, where cycles are decided), alpha/pi. Order: vbx, vby, vpx, vpy, d, alpha.
std::array<double, 6> normaliseInterceptState(const InterceptState& s,
                                              const InterceptStateRanges& r = {});

/// Inverse of normaliseInterceptState (for plots and tests).
InterceptState denormaliseInterceptState(const std::array<double, 6>& u,
                                         const InterceptStateRanges& r = {});

}  // namespace rc2d::valuefn
