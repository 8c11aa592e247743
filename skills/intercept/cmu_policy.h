// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "skills/intercept/intercept_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// `cmu`: CMUnited-style interception. Steps the ball forward cycle by cycle and goes for the
/// first predicted position the player can reach in time, where "can reach" is a quick
/// estimate: the turns needed to face the point plus the dashes a player starting from rest
/// needs to cover the distance (a table made once with physics::step). Classic actions only.
class CmuPolicy final : public InterceptPolicy {
public:
    explicit CmuPolicy(TurnTolerance tol) : tol_(tol) {}
    std::string name() const override { return "cmu"; }
    InterceptDecision decide(const InterceptContext& ctx) override;

private:
    void ensureRunTable(const physics::Model& model, int type_index);

    TurnTolerance tol_;
    std::vector<geom::Vec2> traj_;
    std::vector<double> run_;  // run_[n]: distance covered by n full dashes from rest, m
    // What the table depends on; compared by value so a new model at a reused address or
    // changed parameters rebuild it.
    struct RunKey {
        double dash_power_rate = -1, player_decay = -1, effort_max = -1, player_speed_max = -1;
        double max_dash_power = -1, player_accel_max = -1;
        bool operator==(const RunKey&) const = default;
    };
    RunKey run_key_;
};

}  // namespace rc2d::skills
