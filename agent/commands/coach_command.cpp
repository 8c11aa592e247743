// SPDX-License-Identifier: MIT
// `rc2d coach`: the online coach (helios-style flags -h -p -t): substitutes heterogeneous types
// for the formation's roles before the first kick-off and stays connected for the match.
#include <CLI/CLI.hpp>

#include <memory>
#include <variant>

#include <spdlog/spdlog.h>

#include "agent/cli.h"
#include "agent/coach.h"
#include "agent/logging.h"
#include "agent/subcommand.h"
#include "team/formation.h"

namespace {

struct CoachArgs {
    rc2d::agent::CoachOptions opt;
    int port = 6002;
    std::string formation;
    std::string log_level = "info";
    std::string log_file;
    bool no_assign = false;
};

std::shared_ptr<spdlog::logger> coachLogger(const CoachArgs& a) {
    return rc2d::agent::makeProcessLogger(a.opt.team + "-coach", a.log_level, a.log_file);
}

std::function<int()> setupCoach(CLI::App& app) {
    auto args = std::make_shared<CoachArgs>();
    app.set_help_flag("--help", "Print this help and exit");
    app.add_option("-h,--host", args->opt.host, "rcssserver host")->capture_default_str();
    app.add_option("-p,--port", args->port, "rcssserver online coach port (server::olcoach_port)")
        ->check(rc2d::agent::integerIn(1, 65535))
        ->capture_default_str();
    app.add_option("-t,--team", args->opt.team, "team name ([-_a-zA-Z0-9]{1,15}), as the players'")
        ->check(rc2d::agent::teamName())
        ->capture_default_str();
    app.add_option("--formation", args->formation,
                   "formation TOML whose roles get the types (default: the players' built-in 4-3-3)")
        ->check(rc2d::agent::nonEmptyFile());
    app.add_option("--timeout-s", args->opt.timeout_s, "end the coach when the server is silent this long (s)")
        ->check(rc2d::agent::numberIn(0.1, 3600.0))
        ->capture_default_str();
    app.add_flag("--no-assign", args->no_assign, "only watch: send no substitutions");
    app.add_option("--log-level", args->log_level, "trace, debug, info, warn, error, off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
        ->capture_default_str();
    app.add_option("--log-file", args->log_file, "write the log to this file (stderr: warnings only)");
    return [args] {
        args->opt.port = static_cast<std::uint16_t>(args->port);
        args->opt.assign = !args->no_assign;
        rc2d::team::Formation formation = rc2d::team::Formation::defaultFormation();
        if (!args->formation.empty()) {
            auto f = rc2d::team::Formation::load(args->formation);
            if (!f) return rc2d::agent::fail("coach", f.message());
            formation = std::move(*f);
        }
        auto log = coachLogger(*args);
        try {
            return rc2d::agent::runCoach(args->opt, formation, log);
        } catch (const std::exception& e) {
            return rc2d::agent::fail("coach", e.what(), 1);
        }
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"coach", "The online coach: heterogeneous types for the formation's roles before kick-off", setupCoach});

}  // namespace
