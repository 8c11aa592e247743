// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rc2d::agent {

/// Sets up one `rc2d <name>` subcommand: adds its options to `app` and returns the function
/// that runs it once CLI11 has parsed the command line. The runner returns the exit status.
using SubcommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct SubcommandInfo {
    std::string name;
    std::string description;
    SubcommandSetup setup;
};

/// Every registered subcommand, in registration order.
std::vector<SubcommandInfo>& subcommandRegistry();

/// Registers a subcommand; used through a namespace-scope `const bool` in the command's file:
///   const bool kRegistered = registerSubcommand({"eval", "Evaluate...", setupEval});
bool registerSubcommand(SubcommandInfo info);

}  // namespace rc2d::agent
