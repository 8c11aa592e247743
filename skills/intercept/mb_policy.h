// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "skills/intercept/intercept_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// `mb`: the paper's model-based reference (Algorithm 1). For t = 1, 2, ... it simulates its own
/// turn-or-dash rule aimed at the ball's predicted position at t and takes the smallest t for
/// which that simulation makes the ball kickable within t cycles; this cycle's command is the
/// rule's first command towards that point. Classic actions only (turn, forward dash).
class MbPolicy final : public InterceptPolicy {
public:
    explicit MbPolicy(TurnTolerance tol, std::string name = "mb")
        : tol_(tol), name_(std::move(name)) {}
    std::string name() const override { return name_; }
    InterceptDecision decide(const InterceptContext& ctx) override;
    bool isStateless() const override { return true; }  ///< buffers only

private:
    /// Cycles of ball path predicted before the search needs more (most intercepts of the
    /// benchmark take fewer; a prediction of all 100 cycles was most of a decision's time).
    static constexpr int kFirstCycles = 32;
    TurnTolerance tol_;
    std::string name_;
    std::vector<geom::Vec2> traj_;  // reused buffers: no allocation per call after the first
    std::vector<double> reach_;
};

}  // namespace rc2d::skills
