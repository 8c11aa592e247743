// SPDX-License-Identifier: MIT
#include "rig/situation_file.h"

#include <utility>

#include "learning/situations.h"

namespace rc2d::rig {

BenchSituationSet readBenchSituations(const std::string& path) {
    // learning's reader and its errors; only the per-line player_type flag is the rig's own.
    learn::SituationSet read = learn::readSituations(path);
    BenchSituationSet set;
    set.error = std::move(read.error);
    for (std::size_t i = 0; i < read.situations.size(); ++i)
        set.situations.push_back({read.situations[i], read.has_player_type[i]});
    return set;
}

}  // namespace rc2d::rig
