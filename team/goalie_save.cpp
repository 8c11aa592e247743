// SPDX-License-Identifier: MIT
// Why physics and not the reach model: the reach model charges a turn and then runs forward,
// but the goalie's old save run was side dashes (side_dash_rate 0.4: about 0.3 m per cycle),
// so a save the estimate called possible was lost (on a grid of shots on target, closed loop:
// 415 of 525 held with that run, 485 with this planner). Simulating the candidates makes the
// estimate and the run the same thing.
#include "team/goalie_save.h"

#include <cmath>
#include <vector>

#include "sim/geom/vec2.h"
#include "sim/physics/rng.h"
#include "skills/intercept/sim.h"

namespace rc2d::team {
namespace {

namespace ph = rc2d::physics;
using geom::Vec2;

enum class Way { DashAt, TurnThenDash, Stand };

double relDeg(const ph::PlayerState& p, Vec2 target) {
    return geom::radToDeg(geom::normalizeRad((target - p.pos).angleRad() - p.body_rad));
}

// The command of `way` towards `aim` in state s; `turned` says the turn phase is over.
ph::BodyCommand wayCommand(const ph::Model& model, Way way, const skills::SimState& s, Vec2 aim,
                           bool& turned, double power) {
    switch (way) {
        case Way::DashAt: return ph::Dash{power, relDeg(s.self, aim)};
        case Way::TurnThenDash: {
            if (!turned) {
                const skills::TurnTolerance tight{false, geom::degToRad(3.0)};
                const ph::BodyCommand cmd = skills::turnOrDash(model, s.self, aim, tight);
                if (std::holds_alternative<ph::Turn>(cmd)) return cmd;
                turned = true;
            }
            return ph::Dash{power, 0.0};
        }
        case Way::Stand: return ph::NoCommand{};
    }
    return ph::NoCommand{};
}

}  // namespace

bool ballCatchable(const ph::PlayerState& goalie, const ph::BallState& ball, double catch_radius) {
    const Vec2 d = ball.pos - goalie.pos;
    if (d.norm() > catch_radius) return false;
    return std::abs(geom::normalizeRad(d.angleRad() - goalie.body_rad)) <= geom::kPi / 2.0;
}

std::optional<SavePlan> planSave(const ph::Model& model, const ph::PlayerState& goalie,
                                 const ph::BallState& ball, double catch_radius,
                                 int last_cycle) {
    if (last_cycle < 1) return std::nullopt;
    std::vector<Vec2> traj;
    skills::predictBall(model, ball, last_cycle, traj);
    ph::Rng rng(0);  // a noise-free model draws nothing
    const skills::SimState start{ball, goalie};
    std::optional<SavePlan> best;
    for (int t = 1; t <= last_cycle; ++t) {
        const Vec2 aim = traj[static_cast<std::size_t>(t)];
        for (Way way : {Way::DashAt, Way::TurnThenDash, Way::Stand}) {
            // Standing does not depend on the aim: judged once, where t = 1 put it (a later t
            // only asks it to beat a better catch).
            if (way == Way::Stand && t > 1) continue;
            skills::SimState s = start;
            bool turned = false;
            ph::BodyCommand first = ph::NoCommand{};
            const int limit = best ? best->cycle - 1 : last_cycle;
            for (int j = 1; j <= limit; ++j) {
                const ph::BodyCommand cmd =
                    wayCommand(model, way, s, aim, turned, model.server.max_dash_power);
                if (j == 1) first = cmd;
                s.advance(model, cmd, rng);
                if (ballCatchable(s.self, s.ball, catch_radius)) {
                    best = SavePlan{first, j};
                    break;
                }
            }
        }
        // An aim later than the best catch cannot beat it: every way is judged on all cycles.
        if (best && best->cycle <= t) break;
    }
    return best;
}

SavePlan fastestMove(const ph::Model& model, const ph::PlayerState& self, Vec2 target,
                     double tolerance, double power, int horizon) {
    ph::Rng rng(0);
    skills::SimState start;
    start.self = self;
    start.ball.pos = self.pos + Vec2{1000.0, 0.0};  // out of the way: no collision
    SavePlan best{ph::NoCommand{}, horizon + 1};
    double best_left = (target - self.pos).norm();
    for (Way way : {Way::DashAt, Way::TurnThenDash}) {
        skills::SimState s = start;
        bool turned = false;
        ph::BodyCommand first = ph::NoCommand{};
        for (int j = 1; j <= std::min(horizon, best.cycle - 1); ++j) {
            const ph::BodyCommand cmd = wayCommand(model, way, s, target, turned, power);
            if (j == 1) first = cmd;
            s.advance(model, cmd, rng);
            const double left = (target - s.self.pos).norm();
            if (left <= tolerance) {
                best = SavePlan{first, j};
                break;
            }
            if (best.cycle > horizon && j == horizon && left < best_left) {
                best_left = left;
                best.command = first;
            }
        }
    }
    return best;
}

}  // namespace rc2d::team
