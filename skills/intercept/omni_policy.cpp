// SPDX-License-Identifier: MIT
#include "skills/intercept/omni_policy.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/control.h"
#include "skills/intercept/intercept_env.h"

namespace rc2d::skills {

using geom::Vec2;
namespace ph = rc2d::physics;

namespace {

enum class Candidate { TurnTightDash, TurnLooseDash, OmniDash, Stay };

/// Relative direction of `target` from the body, degrees.
double relDirDeg(const ph::PlayerState& self, Vec2 target) {
    return geom::radToDeg(geom::normalizeRad((target - self.pos).angleRad() - self.body_rad));
}

/// A dash straight at target: forward with the classic set, in its direction with the modern.
ph::BodyCommand dashAt(const ph::Model& model, const ph::PlayerState& self, Vec2 target,
                       ActionSet set) {
    const double dir = set == ActionSet::Modern ? relDirDeg(self, target) : 0.0;
    return ph::Dash{model.server.max_dash_power, dir};
}

}  // namespace

InterceptDecision OmniPolicy::decide(const InterceptContext& ctx) {
    const ph::Model& model = *ctx.model;
    const SimState s0 = simStateOf(ctx);
    if (s0.kickable(model)) return {ph::NoCommand{}, 0};
    predictBall(model, ctx.ball, kInterceptHorizon, traj_);
    reachBoundTable(model, ctx.self, kInterceptHorizon, reach_);
    const double r_kick = kickableArea(model, ctx.self);
    ph::Rng rng(0);
    const bool modern = ctx.action_set == ActionSet::Modern;
    const TurnTolerance loose{};  // the Brainstormers tolerance
    const TurnTolerance tight{false, geom::degToRad(1.0)};

    // Each candidate is a rule over the simulated state; the turn candidates turn only until
    // their first dash, then keep dashing at the target.
    auto candidateRule = [&](Candidate c, Vec2 target) {
        return [&, c, target, dashing = false](const SimState& s, int) mutable -> ph::BodyCommand {
            switch (c) {
                case Candidate::TurnTightDash:
                case Candidate::TurnLooseDash: {
                    const TurnTolerance& tol = c == Candidate::TurnTightDash ? tight : loose;
                    if (!dashing) {
                        const ph::BodyCommand cmd = turnOrDash(model, s.self, target, tol);
                        if (std::holds_alternative<ph::Turn>(cmd)) return cmd;
                        dashing = true;
                    }
                    return dashAt(model, s.self, target, ctx.action_set);
                }
                case Candidate::OmniDash: return dashAt(model, s.self, target, ActionSet::Modern);
                case Candidate::Stay: return ph::NoCommand{};
            }
            return ph::NoCommand{};
        };
    };
    const Candidate all[] = {Candidate::TurnTightDash, Candidate::TurnLooseDash,
                             Candidate::OmniDash, Candidate::Stay};

    bool reachable_so_far = false;
    for (int t = 1; t <= kInterceptHorizon; ++t) {
        const auto tt = static_cast<std::size_t>(t);
        if (!reachable_so_far) {
            if ((traj_[tt] - ctx.self.pos).norm() - r_kick > reach_[tt]) continue;
            reachable_so_far = true;
        }
        const Vec2 target = traj_[tt];
        std::optional<int> best_n;  // the fewest cycles of a candidate so far
        ph::BodyCommand best_cmd = ph::NoCommand{};
        for (Candidate c : all) {
            if (c == Candidate::OmniDash && !modern) continue;
            const int limit = best_n ? *best_n - 1 : t;
            if (limit < 1) break;
            if (const auto n = rollout(model, s0, limit, candidateRule(c, target), rng)) {
                best_n = n;
                best_cmd = candidateRule(c, target)(s0, 0);
            }
        }
        if (best_n) return {best_cmd, best_n};
    }
    return {turnOrDash(model, ctx.self, traj_.back(), loose), std::nullopt};
}

}  // namespace rc2d::skills
