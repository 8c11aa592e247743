// SPDX-License-Identifier: MIT
#include "valuefn/intercept_state.h"

#include <algorithm>
#include <cmath>

namespace rc2d::valuefn {

InterceptFrame interceptFrame(geom::Vec2 ball_pos, geom::Vec2 ball_vel, geom::Vec2 player_pos,
                              geom::Vec2 player_vel) {
    const geom::Vec2 rel = ball_pos - player_pos;
    InterceptFrame f;
    f.phi = rel.angleRad();  // 0 when the ball sits on the player (no direction)
    f.dist = rel.norm();
    // One cos/sin pair for both velocities (the hot path of every lookahead).
    const double c = std::cos(-f.phi), sn = std::sin(-f.phi);
    f.ball_vel = ball_vel.rotated(c, sn);
    f.player_vel = player_vel.rotated(c, sn);
    return f;
}

InterceptState encodeInFrame(const InterceptFrame& f, double body_rad) {
    const double a = geom::normalizeRad(body_rad - f.phi);
    const double m = a < 0.0 ? -1.0 : 1.0;  // mirror y so alpha >= 0
    InterceptState s;
    s.dist = f.dist;
    s.alpha_rad = std::abs(a);
    s.ball_vx = f.ball_vel.x;
    s.ball_vy = m * f.ball_vel.y;
    s.player_vx = f.player_vel.x;
    s.player_vy = m * f.player_vel.y;
    return s;
}

InterceptState encodeInterceptState(geom::Vec2 ball_pos, geom::Vec2 ball_vel,
                                    geom::Vec2 player_pos, geom::Vec2 player_vel, double body_rad) {
    return encodeInFrame(interceptFrame(ball_pos, ball_vel, player_pos, player_vel), body_rad);
}

std::array<double, 6> normaliseInterceptState(const InterceptState& s, const InterceptStateRanges& r) {
    auto lin = [](double v, double h) { return 0.5 + 0.5 * v / h; };
    return {lin(s.ball_vx, r.ball_speed),
            lin(s.ball_vy, r.ball_speed),
            lin(s.player_vx, r.player_speed),
            lin(s.player_vy, r.player_speed),
            std::sqrt(std::clamp(s.dist / r.dist_max, 0.0, 1.0)),
            s.alpha_rad / geom::kPi};
}

InterceptState denormaliseInterceptState(const std::array<double, 6>& u, const InterceptStateRanges& r) {
    auto lin = [](double x, double h) { return (2.0 * x - 1.0) * h; };
    InterceptState s;
    s.ball_vx = lin(u[0], r.ball_speed);
    s.ball_vy = lin(u[1], r.ball_speed);
    s.player_vx = lin(u[2], r.player_speed);
    s.player_vy = lin(u[3], r.player_speed);
    s.dist = u[4] * u[4] * r.dist_max;
    s.alpha_rad = u[5] * geom::kPi;
    return s;
}

}  // namespace rc2d::valuefn
