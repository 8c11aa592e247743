// SPDX-License-Identifier: MIT
// `rc2d server-bench`: the intercept benchmark on a real rcssserver, for any agent (the
// session is rig/bench_session.h; this file is options, environment and terminal output).
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "rig/bench_session.h"
#include "rig/server_config.h"
#include "rig/situation_file.h"

namespace {

struct BenchArgs {
    rc2d::rig::BenchOptions opt;
    std::string situations;
    std::string out;
    std::string summary;
    bool json = false;
    int limit = 0;
    std::string connect;
    std::string server;
    int trainer_port = 0;
    int player_type = 0;  ///< --player-type; -1 (keep the player's) becomes opt.player_type none
    int progress_every = 100;
    bool quiet = false;
};

std::string hms(double s) {
    if (!(s >= 0) || s > 1e7) return "?";
    const long t = static_cast<long>(s + 0.5);
    return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                     : fmt::format("{}:{:02}", t / 60, t % 60);
}

/// The rcssserver binary: --server, else $RCSSSERVER, else rcssserver on PATH.
std::optional<std::string> findServer(const std::string& flag, std::string& tried) {
    const char* path = std::getenv("PATH");
    const std::string path_list = path ? path : "";
    if (!flag.empty()) {
        tried = "--server " + flag;
        return rc2d::rig::findExecutable(flag, path_list);
    }
    if (const char* env = std::getenv("RCSSSERVER"); env && *env) {
        tried = std::string("RCSSSERVER=") + env;
        return rc2d::rig::findExecutable(env, path_list);
    }
    tried = "rcssserver on PATH";
    return rc2d::rig::findExecutable("rcssserver", path_list);
}

int runBench(BenchArgs& a) {
    auto log = std::make_shared<spdlog::logger>(
        "server-bench", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
    log->set_pattern("[server-bench] %^%l%$: %v");
    log->set_level(a.quiet ? spdlog::level::warn : spdlog::level::info);

    auto read = rc2d::rig::readBenchSituations(a.situations);
    if (!read) return rc2d::agent::fail("server-bench", read.error().describe());
    std::vector<rc2d::rig::BenchSituation> situations = std::move(*read);
    if (a.limit > 0 && static_cast<std::size_t>(a.limit) < situations.size())
        situations.resize(static_cast<std::size_t>(a.limit));
    a.opt.situations_name = a.situations;
    a.opt.player_type = a.player_type >= 0 ? std::optional<int>(a.player_type) : std::nullopt;

    if (!a.connect.empty()) {
        const auto colon = a.connect.rfind(':');
        int port = 0;
        if (colon == std::string::npos || colon == 0 ||
            !(std::istringstream(a.connect.substr(colon + 1)) >> port) || port < 1 ||
            port > 65535) {
            std::cerr << "rc2d server-bench: --connect wants HOST:PORT (the player port)\n";
            return 2;
        }
        a.opt.host = a.connect.substr(0, colon);
        a.opt.port = port;
        a.opt.start_server = false;
    } else {
        std::string tried;
        const auto server = findServer(a.server, tried);
        if (!server) {
            std::cerr << "rc2d server-bench: rcssserver not found (" << tried
                      << " is not an executable). Give --server PATH, set RCSSSERVER, put "
                         "rcssserver on PATH, or use --connect HOST:PORT.\n";
            return 2;
        }
        a.opt.server_program = *server;
    }
    if (a.trainer_port > 0) a.opt.trainer_port = a.trainer_port;

    std::ofstream out;
    if (!a.out.empty()) {
        out.open(a.out);
        if (!out) {
            std::cerr << "rc2d server-bench: cannot write " << a.out << "\n";
            return 2;
        }
    }
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    rc2d::rig::BenchSinks sinks;
    sinks.log = log;
    sinks.results = a.out.empty() ? nullptr : &out;
    sinks.progress = [&a, tty](const rc2d::rig::BenchProgress& p) {
        const double eta = p.done > 0 ? p.elapsed_s / p.done * (p.total - p.done) : -1.0;
        const auto& s = *p.summary;
        const std::string line = fmt::format(
            "{}/{} mean {} failed {} retries {}  elapsed {} ETA {}", p.done, p.total,
            s.mean ? fmt::format("{:.3f}", *s.mean) : std::string("n/a"), s.n_failed,
            s.setup_retries_total, hms(p.elapsed_s), hms(eta));
        if (tty && !a.quiet) {
            std::cerr << "\r" << line << "\033[K" << (p.done == p.total ? "\n" : "") << std::flush;
        } else if (!a.quiet && a.progress_every > 0 &&
                   (p.done % a.progress_every == 0 || p.done == p.total)) {
            std::cerr << "[server-bench] " << line << "\n" << std::flush;
        }
    };

    const auto outcome = rc2d::rig::runServerBench(a.opt, situations, sinks);
    if (!a.summary.empty()) {
        std::ofstream sf(a.summary);
        sf << outcome.summary.dump(1) << "\n";
        if (!sf) std::cerr << "rc2d server-bench: cannot write " << a.summary << "\n";
    }
    if (a.json) std::cout << outcome.summary.dump(1) << std::endl;
    const auto s = rc2d::rig::summarizeTrials(outcome.results, a.opt.horizon);
    if (!outcome.results.empty()) std::cerr << "[server-bench] " << rc2d::rig::summaryLine(s) << "\n";
    if (outcome.exit_code >= 128) {
        std::cerr << "rc2d server-bench: interrupted after " << outcome.results.size() << " of "
                  << situations.size() << " situations; every started process stopped\n";
    } else if (!outcome.error.empty()) {
        std::cerr << "rc2d server-bench: " << outcome.error << "\n";
    }
    return outcome.exit_code;
}

std::function<int()> setupServerBench(CLI::App& app) {
    auto a = std::make_shared<BenchArgs>();
    auto& o = a->opt;
    app.add_option("--situations", a->situations, "situation set (JSON Lines)")->required();
    app.add_option("--out", a->out, "per-situation results (JSON Lines)");
    app.add_option("--summary", a->summary, "write the summary (JSON) here");
    app.add_flag("--json", a->json, "print the summary as JSON on stdout");
    app.add_option("--player-cmd", o.player_cmds,
                   "shell command starting one player ({port} and {team} filled in); repeat "
                   "for more players, started in order (unums 1, 2, ...)");
    app.add_option("--release-first", o.release_first,
                   "stop the first N started players before the trials (e.g. a goalie role)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--team", o.team, "team name of the tested player")->capture_default_str();
    app.add_option("--unum", o.unum, "uniform number of the tested player")
        ->check(CLI::Range(1, 11))
        ->capture_default_str();
    app.add_option("--player-type", a->player_type,
                   "force this player type with change_player_type; -1 keeps the player's")
        ->check(CLI::Range(-1, 17))
        ->capture_default_str();
    app.add_flag("--fullstate", o.fullstate, "server::fullstate_l=true for the tested (left) team");
    app.add_flag("--noisy", o.noisy,
                 "keep the server's default noise; accept a start within one step of noise");
    app.add_option("--limit", a->limit, "only the first N situations")->check(CLI::NonNegativeNumber);
    auto* port = app.add_option("--port", o.port, "player port of the started server (trainer: +1)")
                     ->check(CLI::Range(1, 65533))
                     ->capture_default_str();
    app.add_option("--connect", a->connect,
                   "use a running server: HOST:PORT of its player port (trainer at PORT+1)")
        ->excludes(port);
    app.add_option("--trainer-port", a->trainer_port, "coach (trainer) port if not PORT+1")
        ->check(CLI::Range(1, 65535));
    app.add_option("--server", a->server,
                   "rcssserver binary (default: $RCSSSERVER, else rcssserver on PATH)");
    app.add_option("--server-arg", o.server_args, "extra server option, e.g. server::foo=1");
    app.add_option("--server-logs", o.server_logs, "write the server's rcg/rcl logs here");
    app.add_option("--max-retries", o.max_retries, "set-up retries per situation")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--cmd-delay-ms", o.cmd_delay_ms,
                   "wait after (think) before set-up commands (ms)")
        ->check(CLI::Range(0.0, 1000.0))
        ->capture_default_str();
    app.add_option("--park-cycles", o.park_cycles, "cycles between PARK and LAUNCH")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    app.add_option("--horizon", o.horizon, "cycles before a trial is a timeout")
        ->check(CLI::Range(1, 10000))
        ->capture_default_str();
    app.add_option("--think-timeout-s", o.think_timeout_s, "give up when the server is silent (s)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--player-timeout-s", o.player_connect_timeout_s,
                   "wait this long for each player to appear (s)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--workdir", o.workdir,
                   "server/player output and the server's HOME (default: a temp dir, removed "
                   "after a successful run)");
    app.add_option("--protocol-log", o.protocol_log, "log the trainer's datagrams (not see_global)");
    app.add_option("--progress-every", a->progress_every,
                   "without a terminal: a progress line every N situations")
        ->capture_default_str();
    app.add_flag("-q,--quiet", a->quiet, "no progress or set-up messages");
    return [a] { return runBench(*a); };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"server-bench",
     "Intercept benchmark on a real rcssserver (offline trainer) for any agent's player",
     setupServerBench});

}  // namespace
