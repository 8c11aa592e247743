// SPDX-License-Identifier: MIT
#include "skills/intercept/intercept_env.h"

#include "sim/geom/vec2.h"

namespace rc2d::skills {

physics::PlayerState playerStateOf(const Situation& s, const physics::Model& model) {
    physics::PlayerState p;
    p.pos = {s.player_x, s.player_y};
    p.vel = {s.player_vx, s.player_vy};
    p.body_rad = p.pending_body_rad = geom::normalizeRad(geom::degToRad(s.player_body_dir));
    p.type_index = s.player_type;
    // The situation's stamina state; the capacity is the model's (situations carry none).
    p.stamina = s.stamina;
    p.effort = s.effort;
    p.recovery = s.recovery;
    p.capacity = model.server.stamina_capacity;
    return p;
}

physics::BallState ballStateOf(const Situation& s) {
    physics::BallState b;
    b.pos = {s.ball_x, s.ball_y};
    b.vel = {s.ball_vx, s.ball_vy};
    return b;
}

SimState simStateOf(const Situation& s, const physics::Model& model) {
    return SimState{ballStateOf(s), playerStateOf(s, model)};
}

}  // namespace rc2d::skills
