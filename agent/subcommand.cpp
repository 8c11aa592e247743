// SPDX-License-Identifier: MIT
#include "agent/subcommand.h"

namespace rc2d::agent {

std::vector<SubcommandInfo>& subcommandRegistry() {
    // Function-local static: safe against the static initialisation order of the command files.
    static std::vector<SubcommandInfo> registry;
    return registry;
}

bool registerSubcommand(SubcommandInfo info) {
    subcommandRegistry().push_back(std::move(info));
    return true;
}

}  // namespace rc2d::agent
