// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "learning/episode.h"
#include "sim/params/server_params.h"
#include "sim/physics/model.h"
#include "sim/physics/state.h"
#include "sim/result/result.h"

namespace rc2d::learn {

/// Draws `count` situations from the canonical distribution of docs/intercept-benchmark.md
/// (player at the origin, ball 3-20 m away, speeds up to 0.6 / 3.0 m/cycle, rejected when the
/// noise-free ball leaves the pitch within 60 cycles), ids 0..count-1. Values are rounded to
/// 6 decimals so a set written to JSON Lines and read back is identical. Deterministic in seed.
std::vector<Situation> generateSituations(int count, std::uint64_t seed,
                                          const params::ServerParams& sp);

/// One JSON object on one line, the benchmark's keys (player_type etc. only when not default).
std::string situationToJson(const Situation& s);

/// Puts the nine state keys of the benchmark format (ball_x ... player_body_dir), in its order,
/// into the JSON object j, from any struct with those members (a Situation, the rig's observed
/// start).
template <class Json, class State>
void putSituationState(Json& j, const State& s) {
    j["ball_x"] = s.ball_x;
    j["ball_y"] = s.ball_y;
    j["ball_vx"] = s.ball_vx;
    j["ball_vy"] = s.ball_vy;
    j["player_x"] = s.player_x;
    j["player_y"] = s.player_y;
    j["player_vx"] = s.player_vx;
    j["player_vy"] = s.player_vy;
    j["player_body_dir"] = s.player_body_dir;
}

/// One parsed JSON Lines record: the situation and whether its line named a "player_type".
struct SituationLine {
    Situation situation;
    bool has_player_type = false;  ///< the line named a "player_type"
};
/// Parses one JSON Lines record; the required keys must be numbers (id and player_type
/// integers, player_type one of the 18 server types). The error names the key.
Result<SituationLine> situationFromJson(std::string_view line);

/// A set read from a file.
struct SituationSet {
    std::vector<Situation> situations;
    std::vector<bool> has_player_type;  ///< per situation: its line named a "player_type"
};
/// Reads a JSON Lines situation file (blank lines skipped); a directory, a file without any
/// situation or a bad line is an error naming the file (and the 1-based line).
Result<SituationSet> readSituations(const std::string& path);
/// Writes a JSON Lines situation file; the error names the file.
Status writeSituations(const std::string& path, const std::vector<Situation>& situations);

// The physical start state of a situation: the intercept environment's conversion.
using skills::ballStateOf;
using skills::playerStateOf;

}  // namespace rc2d::learn
