// SPDX-License-Identifier: MIT
#pragma once
// Test helper: a see message as rcssserver 19 would build it for a known pose, written from
// the formulas of rcssserver-model.md §9.2-9.3 (default quantisation, no gaussian see).

#include <cmath>
#include <string>
#include <vector>

#include "net/protocol/messages.h"
#include "worldmodel/geom/vec2.h"
#include "worldmodel/landmarks.h"

namespace rc2d::wm::test {

inline double quant(double v, double q) { return std::rint(v / q) * q; }
/// D = Q(exp(Q(ln(d + EPS), qs)), 0.1)
inline double seenDist(double d, double qs) {
    return quant(std::exp(quant(std::log(d + 1e-10), qs)), 0.1);
}

/// Every flag/goal name of the default landmark file.
inline std::vector<std::string> allLandmarkNames() {
    std::vector<std::string> n = {"f c", "f c t", "f c b", "f l t", "f l b", "f r t", "f r b",
                                  "g l", "g r", "f g l t", "f g l b", "f g r t", "f g r b",
                                  "f p l t", "f p l c", "f p l b", "f p r t", "f p r c", "f p r b",
                                  "f t 0", "f b 0", "f l 0", "f r 0"};
    for (const char* side : {"t", "b"})
        for (const char* lr : {"l", "r"})
            for (int k = 10; k <= 50; k += 10)
                n.push_back(std::string("f ") + side + " " + lr + " " + std::to_string(k));
    for (const char* lr : {"l", "r"})
        for (const char* tb : {"t", "b"})
            for (int k = 10; k <= 30; k += 10)
                n.push_back(std::string("f ") + lr + " " + tb + " " + std::to_string(k));
    return n;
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
