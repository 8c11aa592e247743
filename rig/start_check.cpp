// SPDX-License-Identifier: MIT
#include "rig/start_check.h"

#include <cmath>

namespace rc2d::rig {

double normalizeDeg180(double deg) {
    if (std::fabs(deg) > 720.0) deg = std::fmod(deg, 360.0);
    while (deg > 180.0) deg -= 360.0;
    while (deg <= -180.0) deg += 360.0;
    return deg;
}

StartState preStepState(const learn::Situation& s, const LaunchModel& m) {
    StartState p;
    p.ball_vx = s.ball_vx / m.ball_decay;
    p.ball_vy = s.ball_vy / m.ball_decay;
    p.ball_x = s.ball_x - p.ball_vx;
    p.ball_y = s.ball_y - p.ball_vy;
    p.player_vx = s.player_vx / m.player_decay;
    p.player_vy = s.player_vy / m.player_decay;
    p.player_x = s.player_x - p.player_vx;
    p.player_y = s.player_y - p.player_vy;
    p.player_body_dir = normalizeDeg180(s.player_body_dir);
    return p;
}

StartDeviation startError(const learn::Situation& s, const StartState& o) {
    StartDeviation e;
    e.ball_pos = std::hypot(o.ball_x - s.ball_x, o.ball_y - s.ball_y);
    e.ball_vel = std::hypot(o.ball_vx - s.ball_vx, o.ball_vy - s.ball_vy);
    e.player_pos = std::hypot(o.player_x - s.player_x, o.player_y - s.player_y);
    e.player_vel = std::hypot(o.player_vx - s.player_vx, o.player_vy - s.player_vy);
    e.body = std::fabs(normalizeDeg180(o.player_body_dir - s.player_body_dir));
    return e;
}

bool exactStartOk(const StartDeviation& e, const StartTolerance& t) {
    return e.ball_pos <= t.pos && e.ball_vel <= t.vel && e.player_pos <= t.pos &&
           e.player_vel <= t.vel && e.body <= t.body;
}

StartDeviation noisyStartBound(const learn::Situation& s, const LaunchModel& m,
                               const StartTolerance& t) {
    const double bv = std::hypot(s.ball_vx, s.ball_vy);
    const double pv = std::hypot(s.player_vx, s.player_vy);
    StartDeviation b;
    b.ball_pos = m.ball_rand * bv / m.ball_decay + t.pos;
    b.ball_vel = m.ball_rand * bv + t.vel;
    b.player_pos = m.player_rand * pv / m.player_decay + t.pos;
    b.player_vel = m.player_rand * pv + t.vel;
    b.body = t.body;  // the launch step puts no noise on the body
    return b;
}

StartConsistency startConsistency(const learn::Situation& s, const StartState& o,
                                  const LaunchModel& m) {
    StartConsistency c;
    c.ball = std::hypot((o.ball_vx - s.ball_vx) - m.ball_decay * (o.ball_x - s.ball_x),
                        (o.ball_vy - s.ball_vy) - m.ball_decay * (o.ball_y - s.ball_y));
    c.player =
        std::hypot((o.player_vx - s.player_vx) - m.player_decay * (o.player_x - s.player_x),
                   (o.player_vy - s.player_vy) - m.player_decay * (o.player_y - s.player_y));
    return c;
}

bool noisyStartOk(const StartDeviation& e, const StartDeviation& b, const StartConsistency& c,
                  const StartTolerance& t) {
    return e.ball_pos <= b.ball_pos && e.ball_vel <= b.ball_vel && e.player_pos <= b.player_pos &&
           e.player_vel <= b.player_vel && e.body <= b.body && c.ball <= t.vel &&
           c.player <= t.vel;
}

}  // namespace rc2d::rig
