// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include "sim/physics/model.h"

namespace rc2d::physics {

/// What checkSoloStep() found.
struct SoloCheckReport {
    int steps = 0;        ///< steps compared (every one qualified for stepSolo)
    int collisions = 0;   ///< of them, steps where the ball and the player collided
    int posts = 0;        ///< of them, steps where the player touched a goal post
    int mismatches = 0;   ///< steps whose states or random streams differ in any bit
    std::string first;    ///< the first mismatch, described (empty if none)
    bool ok() const { return mismatches == 0 && steps > 0; }
};

/// Steps `episodes` random starts (seeded from `seed`; ball and player anywhere on the pitch,
/// near the goal posts or overlapping, any type of the model, any stamina) for up to 30 cycles
/// each with random dashes, turns and idle cycles, once through step() with one player and
/// twice through stepSolo() (with one SoloCache for the whole run, and without), and compares
/// the ball states, player states and random generators bit for bit after every step.
/// Deterministic for a given seed and model.
SoloCheckReport checkSoloStep(const Model& model, std::uint64_t seed, int episodes);

}  // namespace rc2d::physics
