// SPDX-License-Identifier: MIT
#include "rig/situation_file.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "learning/situations.h"

namespace rc2d::rig {

BenchSituationSet readBenchSituations(const std::string& path) {
    BenchSituationSet set;
    std::ifstream in(path);
    if (!in) {
        set.error = path + ": cannot open";
        return set;
    }
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const learn::SituationParse p = learn::situationFromJson(line);
        if (!p.ok()) {
            set.error = path + ":" + std::to_string(n) + ": " + p.error;
            set.situations.clear();
            return set;
        }
        const auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
        set.situations.push_back({p.situation, j.is_object() && j.contains("player_type")});
    }
    if (in.bad()) {
        set.error = path + ": read error";
        set.situations.clear();
    } else if (set.situations.empty()) {
        set.error = path + ": no situations in the file";
    }
    return set;
}

}  // namespace rc2d::rig
