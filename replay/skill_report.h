// SPDX-License-Identifier: MIT
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "replay/report.h"
#include "replay/skill_replay.h"

namespace rc2d::replay {

/// One summary row: the recorded first reacher against our policy from the same player's
/// recorded start state, over the situations of one group (a team or a player type).
struct SkillSummaryRow {
    std::string group;
    int n = 0;
    double recorded_mean = 0.0;  ///< cycles the player needed in the match
    double policy_mean = 0.0;    ///< cycles our policy needs from the same state
    double diff_mean = 0.0;      ///< policy - recorded
    double diff_se = 0.0;        ///< standard error of diff_mean
    int faster = 0, equal = 0, slower = 0;  ///< policy vs recorded, per situation
    int failures = 0;            ///< policy episodes that hit max_cycles
};

/// The fastest player of a team under our policy against the recorded first reach.
struct TeamBestRow {
    std::string team;
    int n = 0;                    ///< reached situations
    double best_mean = 0.0;       ///< mean over situations of the team's fastest policy episode
    double recorded_mean = 0.0;   ///< mean recorded first-reach cycles (either team)
    double no_later_share = 0.0;  ///< share of situations with best <= recorded
};

/// The summary tables of a skill replay.
struct SkillSummary {
    std::vector<SkillSummaryRow> by_team;  ///< "l", "r" (teams that were replayed)
    std::vector<SkillSummaryRow> by_type;  ///< "type 0".. (types of the first reachers)
    SkillSummaryRow all;                   ///< every replayed first reacher
    std::vector<TeamBestRow> team_best;
};

/// Summarises results (from replaySkill over situations). Only reached situations count.
SkillSummary summarizeSkill(const std::vector<LooseBallSituation>& situations,
                            const std::vector<SituationResult>& results);

/// The skill section: settings line, per-situation lines, the summary tables.
void writeSkillSection(std::ostream& os, const GameLog& log,
                       const std::vector<LooseBallSituation>& situations,
                       const std::vector<SituationResult>& results,
                       const SkillReplayOptions& opts, double seconds);

}  // namespace rc2d::replay
