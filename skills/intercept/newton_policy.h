// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "skills/intercept/intercept_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// `newton`: a continuous-time model. The ball follows b(t) = b0 + v0 (1 - d^t) / (1 - d), the
/// player runs at its top speed after a turn and acceleration delay; Newton's method solves
/// |b(t) - p| = kickable + reach(t) for the interception time, and the player heads for b(t*)
/// with the turn-or-dash rule. Cheap, and deliberately approximate. Classic actions only.
class NewtonPolicy final : public InterceptPolicy {
public:
    explicit NewtonPolicy(TurnTolerance tol) : tol_(tol) {}
    std::string name() const override { return "newton"; }
    InterceptDecision decide(const InterceptContext& ctx) override;

private:
    TurnTolerance tol_;
};

}  // namespace rc2d::skills
