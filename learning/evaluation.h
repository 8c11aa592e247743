// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/episode.h"
#include "learning/episode_runner.h"
#include "skills/intercept/intercept_factory.h"
#include "sim/params/server_params.h"

namespace rc2d::learn {

/// The settings of one evaluation (docs/intercept-benchmark.md "Settings").
struct EvalSettings {
    bool noise = false;        ///< false: noise-free model; true: the server's default noise
    int seeds = 1;             ///< noise seeds 0..seeds-1 (noise-free: always one run)
    skills::ActionSet action_set = skills::ActionSet::Classic;
    int threads = 2;           ///< worker threads; results do not depend on it
    bool time_decisions = true;
    params::ServerParams server = params::ServerParams::v19Defaults();
};

/// Every episode of one policy: cycles[seed][i] and success[seed][i] for situation i.
struct PolicyRun {
    std::string policy;  ///< the spec string
    std::vector<std::int64_t> ids;
    std::vector<std::vector<int>> cycles;
    std::vector<std::vector<bool>> success;
    std::vector<double> decision_us;  ///< every timed decide() call
    int action_violations = 0;
};

/// The figures of docs/intercept-benchmark.md "What a report contains" for one policy.
struct EvalSummary {
    std::string policy;
    std::string action_set;
    bool noise = false;
    int n = 0;
    int seeds = 1;
    double mean = 0, stderr_ = 0, median = 0;
    int failures = 0;                ///< failed episodes over all seeds
    std::vector<double> seed_means;  ///< mean cycles per seed
    double seed_stderr = 0;          ///< standard error of the mean over seeds (seeds > 1)
    bool has_vs_mb = false;
    double vs_mb_mean_diff = 0, vs_mb_stderr = 0;  ///< policy - mb, paired by situation
    double vs_mb_faster = 0, vs_mb_equal = 0, vs_mb_slower = 0;  ///< shares in [0, 1]
    double decision_us_median = 0, decision_us_p99 = 0;
    std::size_t decisions = 0;
    int action_violations = 0;
};

/// The environment model of the settings: type 0 under `server`, noise-free unless noise.
physics::Model environmentModel(const EvalSettings& settings);

/// Runs every situation (and seed) with the policy on `settings.threads` threads. Each episode
/// gets its own Rng(Rng::seedFor(seed, situation id)) and each thread its own policy instance,
/// so the cycles are the same for any thread count.
PolicyRun runPolicy(const skills::PolicySpec& spec, const std::vector<Situation>& situations,
                    const EvalSettings& settings);

/// Per-situation cycles averaged over seeds (failures count max cycles).
std::vector<double> perSituationCycles(const PolicyRun& run);

/// Summary of a run; mb (may be null or the run itself) gives the paired comparison.
EvalSummary summarize(const PolicyRun& run, const PolicyRun* mb, const EvalSettings& settings);

/// The summary as one JSON object (keys: policy, n, mean, stderr, median, failures,
/// vs_mb_mean_diff, vs_mb_stderr, vs_mb_faster/equal/slower, decision_us_median/p99, ...).
nlohmann::ordered_json summaryToJson(const EvalSummary& s);

/// A fixed-width text table of summaries, one row per policy.
std::string formatTable(const std::vector<EvalSummary>& rows);

/// One JSON line per situation: id, cycles (seed mean), success, cycles_per_seed, policy.
std::string perSituationJsonl(const PolicyRun& run);

}  // namespace rc2d::learn
