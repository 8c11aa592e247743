// SPDX-License-Identifier: MIT
#pragma once

// A whole real-server intercept benchmark session: optionally starts rcssserver with the
// benchmark settings, connects as the offline trainer, starts the player command(s), runs the
// trials (rig/trial.h) and stops everything it started, also on SIGINT/SIGTERM and on errors.

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/logger.h>

#include "rig/bench_summary.h"
#include "rig/situation_file.h"
#include "rig/trial.h"

namespace rc2d::rig {

struct BenchOptions {
    // The tested player.
    std::string team = "RC2D";
    int unum = 2;
    /// Forced with change_player_type; none keeps the player's (assumed type 0).
    std::optional<int> player_type = 0;
    std::vector<std::string> player_cmds;  ///< /bin/sh -c templates with {port} and {team}
    int release_first = 0;  ///< SIGTERM the first N started players (e.g. a goalie role)
    // The server.
    bool start_server = true;        ///< false: connect to a running server at host:port
    std::string server_program;      ///< rcssserver binary (start_server)
    std::string host = "127.0.0.1";
    int port = 6000;                 ///< player port; the trainer uses trainer_port or port+1
    std::optional<int> trainer_port;
    bool fullstate = false;
    bool noisy = false;              ///< server default noise + the noisy start check
    std::string server_logs;         ///< directory for rcg/rcl; empty: logs off
    std::vector<std::string> server_args;  ///< extra server::key=value
    // The protocol.
    int horizon = skills::kInterceptHorizon;
    int park_cycles = 1;
    int max_retries = 3;
    double cmd_delay_ms = 20.0;
    double think_timeout_s = 10.0;
    double player_connect_timeout_s = 30.0;
    double warmup_s = 1.0;  ///< cycles answered after the players connected, before the trials
    // Files.
    std::string situations_name;     ///< recorded in the summary
    std::string workdir;             ///< server/player output and HOME; empty: a temp dir
    std::string protocol_log;        ///< every trainer datagram but see_global; empty: none
};

struct BenchProgress {
    int done = 0, total = 0;
    double elapsed_s = 0;
    const CycleSummary* summary = nullptr;  ///< over the trials done so far
};

struct BenchSinks {
    std::ostream* results = nullptr;  ///< one JSON line per trial, flushed per line
    std::function<void(const BenchProgress&)> progress;
    std::shared_ptr<spdlog::logger> log;  ///< set-up and error messages; required
};

struct BenchOutcome {
    /// 0 measured; 1 an error (server died, player missing, ...); 3 no trial could be measured;
    /// 128+signal after SIGINT/SIGTERM.
    int exit_code = 1;
    std::string error;  ///< empty unless exit_code is 1
    std::vector<TrialResult> results;
    nlohmann::ordered_json summary;  ///< also written after errors (with "error")
};

/// Runs the session. Never throws; every started process is stopped before it returns.
BenchOutcome runServerBench(const BenchOptions& options,
                            const std::vector<BenchSituation>& situations, BenchSinks& sinks);

}  // namespace rc2d::rig
