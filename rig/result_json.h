// SPDX-License-Identifier: MIT
#pragma once

// JSON of results and summaries. The per-situation line has the shared Python rig's fields,
// key order and rounding (distances 5 decimals, start errors/bounds 6), so that runs of both
// compare line by line.

#include <string>

#include <nlohmann/json.hpp>

#include "rig/bench_summary.h"
#include "rig/trial.h"

namespace rc2d::rig {

/// `value` rounded to `decimals` decimals, correctly (as the decimal text "%.Nf" reads back).
double roundDecimals(double value, int decimals);

/// The result as one JSON object (ordered keys).
nlohmann::ordered_json trialToJson(const TrialResult& r);
/// The result as one compact JSON line, without the newline, numbers as Python prints them.
std::string trialToJsonLine(const TrialResult& r);

/// A double as Python's repr (and json.dumps) writes it: the shortest round-trip digits,
/// fixed notation for 1e-4 <= |v| < 1e16 ("0.195479", "100.0"), else "6e-05", "1e+16".
std::string pythonFloatText(double v);
/// Compact JSON (no spaces) with floats as pythonFloatText, keys in their order.
std::string dumpCompact(const nlohmann::ordered_json& j);

/// n, n_ok, n_failed, mean_cycles, std_cycles, sem_cycles, mean_cycles_failures_as_limit,
/// mean_cycles_playmode_excluded, median_cycles, min/max, status_counts, setup_retries_total.
/// Undefined figures (no ok trial) are null.
nlohmann::ordered_json summaryToJson(const CycleSummary& s);
nlohmann::ordered_json startStatsToJson(const StartStats& s);

}  // namespace rc2d::rig
