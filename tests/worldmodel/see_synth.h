// SPDX-License-Identifier: MIT
#pragma once
// Test helper: a see message as rcssserver 19 would build it for a known pose, written from
// the formulas of rcssserver-model.md §9.2-9.3 (default quantisation, no gaussian see).

#include <cmath>
#include <string>
#include <vector>

#include "net/protocol/messages.h"
#include "sim/geom/vec2.h"
#include "sim/pitch/landmarks.h"
#include "tests/sim/pitch/landmark_names.h"

namespace rc2d::wm::test {

inline double quant(double v, double q) { return std::rint(v / q) * q; }
/// D = Q(exp(Q(ln(d + EPS), qs)), 0.1)
inline double seenDist(double d, double qs) {
    return quant(std::exp(quant(std::log(d + 1e-10), qs)), 0.1);
}

/// The flags of a see for a player at world `pos` with absolute head direction `head_rad`
/// and view half-angle `half_deg` (right_side: the player is on the right team, so `pos` and
/// `head_rad` are world values and the names stay absolute).
inline net::See synthSee(geom::Vec2 pos, double head_rad, double half_deg, double qs_l = 0.01) {
    net::See see;
    for (const auto& name : allLandmarkNames()) {
        const auto p = worldLandmarkPosition(name);
        const geom::Vec2 rel = *p - pos;
        const double d = rel.norm();
        const double a = geom::radToDeg(geom::normalizeRad(rel.angleRad() - head_rad));
        if (std::abs(a) >= half_deg) continue;
        net::SeenLandmark lm;
        lm.name = name;
        lm.is_goal = name[0] == 'g';
        lm.obs.dist = seenDist(d, qs_l);
        lm.obs.dir_deg = std::rint(a);
        see.landmarks.push_back(lm);
    }
    return see;
}

}  // namespace rc2d::wm::test
