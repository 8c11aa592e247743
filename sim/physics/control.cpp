// SPDX-License-Identifier: MIT
#include "sim/physics/control.h"

#include <algorithm>
#include <cmath>

#include "sim/params/formulas.h"
#include "sim/physics/formulas.h"

namespace rc2d::physics {

double maxTurnRad(const Model& model, const PlayerState& self) {
    return std::max(std::abs(turnDeltaRad(model, self, model.server.maxmoment)),
                    std::abs(turnDeltaRad(model, self, model.server.minmoment)));
}

double turnMomentDegFor(const Model& model, const PlayerState& self, double delta_rad) {
    // Player::turn is linear in the moment at a given speed: invert it through turnDeltaRad.
    const double per_deg = turnDeltaRad(model, self, 1.0);
    const double moment = per_deg > 0.0 ? geom::normalizeRad(delta_rad) / per_deg : 0.0;
    return std::clamp(moment, model.server.minmoment, model.server.maxmoment);
}

double maxDashAccel(const Model& model, const PlayerState& self) {
    const auto& t = model.type(self.type_index);
    return params::maxDashAccel(model.server, t, t.effort_max);
}

}  // namespace rc2d::physics
