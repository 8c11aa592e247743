// SPDX-License-Identifier: MIT
// `rc2d play`: one player process against an rcssserver 19 (helios-style flags -h -p -t -g).
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "agent/cli.h"
#include "agent/logging.h"
#include "agent/player.h"
#include "agent/subcommand.h"

namespace {

struct PlayArgs {
    rc2d::agent::PlayerOptions opt;
    int port = 6000;
    std::string log_level = "info";
    std::string log_file;
    std::string view = "auto";
    bool ignore_fullstate = false;
    std::string search_body = "face";
};

std::shared_ptr<spdlog::logger> playerLogger(const PlayArgs& a) {
    return rc2d::agent::makeProcessLogger(a.opt.team + (a.opt.goalie ? "-g" : ""), a.log_level,
                                          a.log_file);
}

std::function<int()> setupPlay(CLI::App& app) {
    auto args = std::make_shared<PlayArgs>();
    app.set_help_flag("--help", "Print this help and exit");
    app.add_option("-h,--host", args->opt.host, "rcssserver host")->capture_default_str();
    app.add_option("-p,--port", args->port, "rcssserver player port")
        ->check(CLI::Range(1, 65535))
        ->capture_default_str();
    app.add_option("-t,--team", args->opt.team, "team name ([-_a-zA-Z0-9]{1,15})")
        ->check(rc2d::agent::teamName())
        ->capture_default_str();
    app.add_flag("-g,--goalie", args->opt.goalie, "connect as the goalie");
    app.add_option("-n,--unum", args->opt.slot,
                   "formation number to play (default: the uniform number the server gives)")
        ->check(CLI::Range(1, 11));
    app.add_flag("--synch", args->opt.synch,
                 "act on (think) only (switched on anyway when the server says synch_mode 1)");
    app.add_option("--timeout-s", args->opt.timeout_s,
                   "end the player when the server is silent this long (s)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--view", args->view, "view width policy")
        ->check(CLI::IsMember({"auto", "narrow", "normal", "wide"}))
        ->capture_default_str();
    app.add_option("--log-level", args->log_level, "trace, debug, info, warn, error, off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
        ->capture_default_str();
    app.add_option("--log-file", args->log_file, "write the log to this file (stderr: warnings only)");
    app.add_option("--record", args->opt.record_path,
                   "write every datagram received (R) and sent (S) to this file");
    app.add_option("--search-body", args->search_body,
                   "while the ball is searched for: face = turn toward the next look, neck = "
                   "turn only when the neck cannot reach")
        ->check(CLI::IsMember({"face", "neck"}))
        ->capture_default_str();
    app.add_flag("--ignore-fullstate", args->ignore_fullstate,
                 "keep the vision-only belief even when the server sends (fullstate ...)");
    app.add_option("--intercept", args->opt.brain.intercept,
                   "intercept policy spec name[:k=v,...] (mb, omni, learnt, auto, ...)")
        ->capture_default_str();
    app.add_option("--model", args->opt.brain.model,
                   "value-function file for --intercept learnt or auto (default: the shipped model)")
        ->check(CLI::ExistingFile);
    app.add_option("--formation", args->opt.brain.formation_path,
                   "formation TOML (default: config/formation.toml, else the built-in 4-3-3)")
        ->check(CLI::ExistingFile);
    app.add_option("--team-stats", args->opt.brain.stats_dir,
                   "write team_<side>_<unum>.json (decision times, intents) into this directory at exit");
    return [args] {
        using rc2d::agent::ViewPolicy;
        static const std::map<std::string, ViewPolicy> kViews{{"auto", ViewPolicy::Auto},
                                                               {"narrow", ViewPolicy::Narrow},
                                                               {"normal", ViewPolicy::Normal},
                                                               {"wide", ViewPolicy::Wide}};
        args->opt.port = static_cast<std::uint16_t>(args->port);
        args->opt.brain.view = kViews.at(args->view);
        args->opt.use_fullstate = !args->ignore_fullstate;
        args->opt.brain.search_body = args->search_body == "neck" ? rc2d::agent::SearchBody::NeckFirst
                                                                  : rc2d::agent::SearchBody::FaceTheLook;
        try {
            auto log = playerLogger(*args);
            rc2d::agent::Player player(args->opt, log);
            return player.run();
        } catch (const std::exception& e) {
            std::cerr << "rc2d play: " << e.what() << "\n";
            return 1;
        }
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"play", "Play one player (or the goalie) against an rcssserver 19", setupPlay});

}  // namespace
