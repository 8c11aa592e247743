// SPDX-License-Identifier: MIT
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "replay/fidelity.h"
#include "replay/situations.h"

namespace rc2d::replay {

/// The first line of every replay report; bump the number when the layout changes.
inline constexpr const char* kReportFormatLine = "# rc2d replay report, format 1";

/// What the report header names.
struct ReportSource {
    std::string rcg_path;
    std::string rcl_path;        ///< empty: no text log
    std::size_t rcl_player_lines = 0;
    double min_ball_speed = 0.1;
};

/// How a loose-ball phase came about: the first reacher against the last kicker before it.
/// "dribble" (the same player), "pass" (a team-mate), "interception" (an opponent),
/// "free" (nobody had the ball before), "unreached" (nobody reached it).
std::string situationKind(const LooseBallSituation& s);

/// The header: report format, match, game log, text log, situation counts.
void writeReportHeader(std::ostream& os, const GameLog& log, const ReportSource& src,
                       const std::vector<LooseBallSituation>& situations);

/// The fidelity section: transition counts, one row per error kind, the worst outliers.
void writeFidelitySection(std::ostream& os, const FidelityReport& rep);

}  // namespace rc2d::replay
