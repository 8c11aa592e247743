// SPDX-License-Identifier: MIT
#include "replay/report.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace rc2d::replay {

std::string situationKind(const LooseBallSituation& s) {
    if (!s.first) return "unreached";
    if (!s.last_kicker) return "free";
    if (*s.first == *s.last_kicker) return "dribble";
    return s.first->side == s.last_kicker->side ? "pass" : "interception";
}

void writeReportHeader(std::ostream& os, const GameLog& log, const ReportSource& src,
                       const std::vector<LooseBallSituation>& situations) {
    int reached = 0, mode_change = 0, log_end = 0;
    for (const auto& s : situations) {
        if (s.end == PhaseEnd::Reached) ++reached;
        else if (s.end == PhaseEnd::ModeChange) ++mode_change;
        else ++log_end;
    }
    const Frame* last = log.frames.empty() ? nullptr : &log.frames.back();
    fmt::print(os, "{}\n", kReportFormatLine);
    fmt::print(os, "match       {}\n", src.rcg_path);
    fmt::print(os, "game log    version {}, {} frames (time {}..{}), {} (l) {} - {} {} (r)\n",
               log.version, log.frames.size(), log.frames.empty() ? 0 : log.frames.front().time,
               last ? last->time : 0, log.team_l, last ? last->score_l : 0,
               last ? last->score_r : 0, log.team_r);
    if (src.rcl_path.empty()) {
        fmt::print(os, "text log    none\n");
    } else {
        fmt::print(os, "text log    {}, {} player command lines\n", src.rcl_path,
                   src.rcl_player_lines);
    }
    fmt::print(os,
               "situations  {} loose-ball phases in play_on ({} reached, {} ended by a mode "
               "change, {} by the end of the log); ball speed at the start >= {} m/cycle\n",
               situations.size(), reached, mode_change, log_end, src.min_ball_speed);
}

void writeFidelitySection(std::ostream& os, const FidelityReport& rep) {
    fmt::print(os, "\n## physics one-step fidelity\n");
    fmt::print(os,
               "method      every recorded play_on state, all players' recorded commands, one "
               "physics::step ({} prediction), compared with the next recorded state\n",
               rep.noise_free_prediction ? "noise-free" : "noisy");
    fmt::print(os,
               "transitions {} in the log, {} play_on -> play_on used, {} left out for a referee "
               "call inside the step; {} player steps ({} without a recorded command)\n",
               rep.transitions_total, rep.transitions_used, rep.transitions_referee,
               rep.player_steps, rep.without_commands);
    fmt::print(os, "{:<30} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}  {}\n", "error", "n", "mean",
               "median", "p90", "p99", "max", "in bound", "bound (unit)");
    for (const auto& r : rep.rows) {
        const auto& d = r.dist;
        const std::string within =
            d.within_bound ? fmt::format("{:.2f}%", 100.0 * *d.within_bound) : std::string("-");
        fmt::print(os, "{:<30} {:>7} {:>9.5f} {:>9.5f} {:>9.5f} {:>9.5f} {:>9.5f} {:>9}  {} ({})\n",
                   r.name, d.n, d.mean, d.median, d.p90, d.p99, d.max, within,
                   r.bound.empty() ? "none" : r.bound, r.unit);
    }
    fmt::print(os, "outliers    {} shown (largest excess over the bound first)\n",
               rep.outliers.size());
    for (const auto& o : rep.outliers) {
        fmt::print(os, "  time {:>5} {:<5} {:<26} error {:.5f} bound {:.5f}\n", o.time, o.object,
                   o.row, o.error, o.bound);
    }
}

}  // namespace rc2d::replay
