// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/physics/state.h"
#include "skills/intercept/sim.h"

namespace rc2d::learn {

/// One start situation in the benchmark's format (docs/intercept-benchmark.md): global field
/// coordinates, metres, metres/cycle, degrees; the state at the START of cycle 0.
struct Situation {
    std::int64_t id = 0;
    double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
    double player_x = 0, player_y = 0, player_vx = 0, player_vy = 0;
    double player_body_dir = 0;  ///< degrees
    int player_type = 0;
    double stamina = 8000.0;     ///< defaults to stamina_max
    double effort = 1.0;
    double recovery = 1.0;
};

/// The result of one intercept episode.
struct EpisodeResult {
    std::int64_t id = 0;
    int cycles = 0;        ///< k at the first kickable start of cycle; 100 (max) on failure
    bool success = false;  ///< false: not kickable within max_cycles
};

/// Episode limits from the benchmark definition.
inline constexpr int kMaxEpisodeCycles = 100;
// The learnt policy clamps its values to the planners' horizon (skills must not see learning/).
static_assert(kMaxEpisodeCycles == skills::kInterceptHorizon);

}  // namespace rc2d::learn
