// SPDX-License-Identifier: MIT
#include "rig/situation_file.h"

#include <utility>

#include "learning/situations.h"

namespace rc2d::rig {

Result<std::vector<BenchSituation>> readBenchSituations(const std::string& path) {
    // learning's reader and its errors; only the per-line player_type flag is the rig's own.
    auto read = learn::readSituations(path);
    if (!read) return read.error();
    std::vector<BenchSituation> out;
    out.reserve(read->situations.size());
    for (std::size_t i = 0; i < read->situations.size(); ++i)
        out.push_back({read->situations[i], read->has_player_type[i]});
    return out;
}

}  // namespace rc2d::rig
