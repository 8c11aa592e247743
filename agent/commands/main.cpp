// SPDX-License-Identifier: MIT
// rc2d: one program, one subcommand per job. Subcommands register themselves (subcommand.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>

#include "agent/subcommand.h"

int main(int argc, char** argv) {
    CLI::App app{"rc2d - a RoboCup 2D player agent with learnt ball interception (rcssserver 19)"};
    app.set_version_flag("--version", std::string("rc2d ") + RC2D_VERSION);
    app.require_subcommand(1);

    auto& registry = rc2d::agent::subcommandRegistry();
    std::sort(registry.begin(), registry.end(),
              [](const auto& a, const auto& b) { return a.name < b.name; });
    std::function<int()> runner;
    for (auto& info : registry) {
        CLI::App* sub = app.add_subcommand(info.name, info.description);
        auto run = info.setup(*sub);
        sub->callback([&runner, run] { runner = run; });
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        return runner ? runner() : 0;
    } catch (const std::exception& e) {
        // Start-up errors (bad config, unreadable file) end here with a clear message.
        std::cerr << "rc2d: error: " << e.what() << '\n';
        return 2;
    }
}
