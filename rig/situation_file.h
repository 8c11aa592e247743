// SPDX-License-Identifier: MIT
#pragma once

// A situation set for the real-server benchmark: learning's JSON Lines format, plus whether a
// line names its player type (if not, the benchmark's --player-type applies).

#include <string>
#include <vector>

#include "learning/episode.h"
#include "sim/result/result.h"

namespace rc2d::rig {

struct BenchSituation {
    learn::Situation situation;
    bool has_player_type = false;  ///< the line had a "player_type" key
};

/// Reads a JSON Lines situation file with learn::readSituations (blank lines skipped). An
/// unreadable file, a bad line or a file without any situation is an error naming the file
/// (and line).
Result<std::vector<BenchSituation>> readBenchSituations(const std::string& path);

}  // namespace rc2d::rig
