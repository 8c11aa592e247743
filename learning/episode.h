// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skills/intercept/intercept_env.h"

namespace rc2d::learn {

/// One start situation in the benchmark's format: defined with the intercept environment that
/// turns it into a state (skills/intercept/intercept_env.h).
using skills::Situation;

/// The result of one intercept episode.
struct EpisodeResult {
    std::int64_t id = 0;
    int cycles = 0;        ///< InterceptEnv::cycles(): k when kickable, the limit on failure
    bool success = false;  ///< false: not kickable within the limit
};

}  // namespace rc2d::learn
