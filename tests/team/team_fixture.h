// SPDX-License-Identifier: MIT
#pragma once
// Hand-made views for the team tests.

#include <memory>
#include <vector>

#include "team/team_brain.h"
#include "team/team_view.h"
#include "sim/physics/model.h"

namespace rc2d::team::test {

/// A model with only type 0 (v19 defaults), built without the physics library.
inline physics::Model defaultModel() {
    physics::Model m;
    m.server = params::ServerParams::v19Defaults();
    m.types = {params::PlayerType::defaultType(m.server)};
    m.derived = {params::deriveType(m.server, m.types[0])};
    return m;
}

inline PlayerView player(int unum, Vec2 pos, bool goalie = false) {
    PlayerView p;
    p.unum = unum;
    p.pos = pos;
    p.goalie = goalie;
    p.type_index = 0;
    return p;
}

/// `n` opponents evenly on a circle of `radius` m round `centre`, unums from `first_unum`,
/// the first one on the +x side.
inline std::vector<PlayerView> ring(int first_unum, Vec2 centre, double radius, int n = 8) {
    std::vector<PlayerView> out;
    for (int i = 0; i < n; ++i) {
        out.push_back(player(first_unum + i, centre + Vec2::polar(radius, i * 2.0 * geom::kPi / n)));
    }
    return out;
}

/// A play_on view for the left team: self `unum` at `self_pos`, ball at `ball`.
inline TeamView playOnView(const physics::Model& m, int unum, Vec2 self_pos, Vec2 ball,
                           Vec2 ball_vel = {}) {
    TeamView v;
    v.model = &m;
    v.time = 100;
    v.side = Side::Left;
    v.mode = {ModeKind::PlayOn, std::nullopt};
    v.self.unum = unum;
    v.self.pos = self_pos;
    v.self.goalie = unum == 1;
    v.ball.pos = ball;
    v.ball.vel = ball_vel;
    v.ball.known = true;
    return v;
}

inline TeamBrain makeBrain(const physics::Model& m) {
    return TeamBrain(m, Formation::defaultFormation(), nullptr);
}

}  // namespace rc2d::team::test
