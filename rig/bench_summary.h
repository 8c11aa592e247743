// SPDX-License-Identifier: MIT
#pragma once

// Statistics of a benchmark run (pure): the figures docs/intercept-benchmark.md asks for, with
// the same definitions as the shared Python rig's summarize.py so both summaries compare.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rig/trial.h"

namespace rc2d::rig {

struct CycleSummary {
    int n = 0;         ///< trials
    int n_ok = 0;      ///< status ok
    int n_failed = 0;  ///< every other status
    std::optional<double> mean;    ///< cycles over ok trials
    std::optional<double> stddev;  ///< population (ddof 0) over ok trials
    std::optional<double> sem;     ///< stddev / sqrt(n_ok), for n_ok > 1
    std::optional<double> mean_failures_as_limit;  ///< every failure counted as `limit`
    /// Element n_ok/2 of the sorted ok cycles (the upper median for even n_ok, as the shared
    /// rig computes it).
    std::optional<int> median;
    std::optional<int> min, max;
    std::vector<std::pair<std::string, int>> status_counts;  ///< in order of first appearance
    int setup_retries_total = 0;
    int n_playmode = 0;
    /// Timeouts and set-up failures as `limit`, playmode trials (ball out, goal) left out: the
    /// figure the issue compares in noisy runs.
    std::optional<double> mean_playmode_excluded;
    int limit = 100;
};

/// Summary of `results`, failures counted as `limit` cycles where the definition says so.
CycleSummary summarizeTrials(const std::vector<TrialResult>& results, int limit);

/// Noisy mode: how far the accepted starts were from the situations.
struct StartStats {
    struct Component {
        double mean = 0, max = 0, max_frac_of_bound = 0;
    };
    int n = 0;  ///< trials with a start bound
    int n_setup_failed = 0;
    int n_with_retries = 0;
    Component ball_pos, ball_vel, player_pos, player_vel, body;
    double consistency_max_ball = 0, consistency_max_player = 0;
};
StartStats startStats(const std::vector<TrialResult>& results);

/// One line for the terminal: "ok=980/1000 mean=21.755 ... failed=0".
std::string summaryLine(const CycleSummary& s);

}  // namespace rc2d::rig
