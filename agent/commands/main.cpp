// SPDX-License-Identifier: MIT
// rc2d: one program, one subcommand per job. Subcommands register themselves (subcommand.h).
// Every error, from the command line or from a subcommand, is one line "rc2d SUBCOMMAND:
// message" on stderr (agent/cli.h) with exit status 2 for usage and input errors.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <string>

#include "agent/cli.h"
#include "agent/subcommand.h"

namespace {

/// The subcommand CLI11 had reached when it threw (for the error prefix), or "" for none.
std::string reachedSubcommand(CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->count() > 0) return sub->get_name();
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"rc2d - a RoboCup 2D player agent with learnt ball interception (rcssserver 19)"};
    app.set_version_flag("--version", std::string("rc2d ") + RC2D_VERSION);
    app.require_subcommand(1);

    auto& registry = rc2d::agent::subcommandRegistry();
    std::sort(registry.begin(), registry.end(),
              [](const auto& a, const auto& b) { return a.name < b.name; });
    std::string names;
    for (const auto& info : registry) names += (names.empty() ? "" : ", ") + info.name;
    std::function<int()> runner;
    std::string selected;
    for (auto& info : registry) {
        CLI::App* sub = app.add_subcommand(info.name, info.description);
        auto run = info.setup(*sub);
        sub->callback([&runner, &selected, run, name = info.name] {
            runner = run;
            selected = name;
        });
    }
    // A first word that is no subcommand and no option: say so plainly (CLI11 would only say
    // that a subcommand is required, or that the word was not expected).
    if (argc < 2)
        return rc2d::agent::fail("", "a subcommand is required: " + names + " (rc2d --help)");
    if (const std::string first = argv[1]; !first.empty() && first[0] != '-' &&
                                           std::none_of(registry.begin(), registry.end(),
                                                        [&](const auto& i) { return i.name == first; }))
        return rc2d::agent::fail("", "unknown subcommand '" + first + "'; the subcommands are " + names +
                                         " (rc2d --help)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);  // --help, --help-all, --version
    } catch (const CLI::ParseError& e) {
        const std::string sub = reachedSubcommand(app);
        return rc2d::agent::fail(sub, std::string(e.what()) + " (rc2d " + (sub.empty() ? "" : sub + " ") +
                                          "--help)");
    }
    try {
        return runner ? runner() : 0;
    } catch (const std::exception& e) {
        // Start-up errors (bad config, unreadable file) end here with a clear message.
        return rc2d::agent::fail(selected, e.what());
    }
}
