// SPDX-License-Identifier: MIT
// The team's reach model against physics::step rollouts (issue 13, deliverable 4): its dash
// distance table and its ball path must be what the simulator gives for the same commands.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "sim/physics/step.h"
#include "team/reach_model.h"

namespace rc2d::team {
namespace {

namespace ph = rc2d::physics;

// Type 0 and types at the corners of the heterogeneous ranges (decay, dash rate, effort).
ph::Model typesModel() {
    const auto sp = params::ServerParams::v19Defaults();
    std::vector<params::PlayerType> types;
    for (double decay : {0.3, 0.4, 0.5}) {
        for (double dpr : {0.0048, 0.006, 0.0068}) {
            for (double effort_max : {0.8, 1.0}) {
                auto t = params::PlayerType::defaultType(sp);
                t.player_decay = decay;
                t.dash_power_rate = dpr;
                t.effort_max = effort_max;
                t.inertia_moment = 5.0 + 25.0 * (decay - 0.4);
                types.push_back(t);
            }
        }
    }
    return ph::Model::withTypes(sp, types).noiseFree();
}

TEST(ReachModelPhysics, DashDistanceIsThePhysicsRollout) {
    const ph::Model model = typesModel();
    const ReachModel rm(model);
    for (std::size_t ti = 0; ti < model.types.size(); ++ti) {
        ph::BallState ball;
        ball.pos = {0.0, 30.0};  // far away, at rest
        std::array<ph::PlayerState, 1> p{};
        p[0].pos = {-40.0, 10.0};
        p[0].type_index = static_cast<int>(ti);
        p[0].effort = model.types[ti].effort_max;
        const std::array<ph::PlayerCommands, 1> cmd{ph::PlayerCommands{ph::Dash{100.0, 0.0}, {}, {}}};
        ph::Rng rng(1);
        for (int n = 1; n <= ReachModel::kMaxCycles; ++n) {
            ph::step(model, ball, p, cmd, rng);
            const double rolled = p[0].pos.x + 40.0;
            EXPECT_NEAR(rm.dashDistance(static_cast<int>(ti), n), rolled, 1e-9 * (1.0 + rolled))
                << "type " << ti << " after " << n << " dashes";
        }
    }
}

TEST(ReachModelPhysics, BallPathIsThePhysicsRollout) {
    const ph::Model model = typesModel();
    const ReachModel rm(model);
    for (const geom::Vec2 v0 : {geom::Vec2{2.7, 0.4}, geom::Vec2{-1.2, 1.9}, geom::Vec2{0.3, -0.05}}) {
        const BallPath path{{-10.0, 5.0}, v0};
        ph::BallState b;
        b.pos = path.pos;
        b.vel = path.vel;
        ph::Rng rng(1);
        for (int t = 1; t <= 50; ++t) {
            ph::step(model, b, {}, {}, rng);
            const geom::Vec2 at = path.at(t, rm.ballDecay());
            EXPECT_NEAR(at.x, b.pos.x, 1e-9) << "cycle " << t;
            EXPECT_NEAR(at.y, b.pos.y, 1e-9) << "cycle " << t;
        }
    }
}

}  // namespace
}  // namespace rc2d::team
