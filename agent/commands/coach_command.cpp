// SPDX-License-Identifier: MIT
// `rc2d coach`: the online coach (helios-style flags -h -p -t): substitutes heterogeneous types
// for the formation's roles before the first kick-off and stays connected for the match.
#include <CLI/CLI.hpp>

#include <memory>
#include <variant>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "agent/cli.h"
#include "agent/coach.h"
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
    std::vector<spdlog::sink_ptr> sinks;
    auto err = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    sinks.push_back(err);
    if (!a.log_file.empty()) {
        err->set_level(spdlog::level::warn);  // the file gets everything, the terminal warnings
        sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(a.log_file, true));
    }
    auto log = std::make_shared<spdlog::logger>(a.opt.team + "-coach", sinks.begin(), sinks.end());
    log->set_level(spdlog::level::from_str(a.log_level));
    log->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
    log->flush_on(spdlog::level::info);
    return log;
}

std::function<int()> setupCoach(CLI::App& app) {
    auto args = std::make_shared<CoachArgs>();
    app.set_help_flag("--help", "Print this help and exit");
    app.add_option("-h,--host", args->opt.host, "rcssserver host")->capture_default_str();
    app.add_option("-p,--port", args->port, "rcssserver online coach port (server::olcoach_port)")
        ->check(rc2d::agent::integerIn(1, 65535))
        ->capture_default_str();
    app.add_option("-t,--team", args->opt.team, "team name ([-_a-zA-Z0-9]{1,15}), as the players'")
        ->check([](const std::string& s) {
            if (s.empty() || s.size() > 15) return std::string("team name must be 1-15 characters");
            for (char c : s)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
                    return std::string("team name may only hold letters, digits, - and _");
            return std::string();
        })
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
            if (auto* err = std::get_if<std::string>(&f)) return rc2d::agent::fail("coach", *err);
            formation = std::get<rc2d::team::Formation>(std::move(f));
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
