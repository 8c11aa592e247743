// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "skills/intercept/intercept_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// `omni`: a candidate search in the style of modern teams. For t = 1, 2, ... and the ball's
/// predicted position at t it simulates, through physics::step, a handful of candidate ways to
/// get there: turn (tightly or loosely) then dash, omni-directional dashes straight at the point
/// without turning (modern action set only), and staying put. The first t some candidate makes
/// the ball kickable by, and among those the candidate arriving first, gives this cycle's
/// command. With the classic action set the omni-dash candidates are left out and dashes go
/// forwards only.
class OmniPolicy final : public InterceptPolicy {
public:
    std::string name() const override { return "omni"; }
    InterceptDecision decide(const InterceptContext& ctx) override;
    bool isStateless() const override { return true; }  ///< buffers only

private:
    std::vector<geom::Vec2> traj_;
    std::vector<double> reach_;
};

}  // namespace rc2d::skills
