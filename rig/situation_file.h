// SPDX-License-Identifier: MIT
#pragma once

// A situation set for the real-server benchmark: learning's JSON Lines format, plus whether a
// line names its player type (if not, the benchmark's --player-type applies).

#include <string>
#include <vector>

#include "learning/episode.h"

namespace rc2d::rig {

struct BenchSituation {
    learn::Situation situation;
    bool has_player_type = false;  ///< the line had a "player_type" key
};

struct BenchSituationSet {
    std::vector<BenchSituation> situations;
    std::string error;  ///< empty on success; names the file (and line)
    bool ok() const { return error.empty(); }
};

/// Reads a JSON Lines situation file with learn::readSituations (blank lines skipped). An
/// unreadable file, a bad line or a file without any situation is an error.
BenchSituationSet readBenchSituations(const std::string& path);

}  // namespace rc2d::rig
