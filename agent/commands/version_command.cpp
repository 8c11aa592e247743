// SPDX-License-Identifier: MIT
// `rc2d params`: print the built-in rcssserver 19 defaults rc2d assumes, as a quick check of
// what the simulator will use when no server has told us otherwise.
#include <CLI/CLI.hpp>

#include <iostream>

#include "agent/subcommand.h"
#include "sim/params/player_type.h"

namespace {

std::function<int()> setupParams(CLI::App& app) {
    (void)app;
    return [] {
        const auto sp = rc2d::params::ServerParams::v19Defaults();
        const auto t = rc2d::params::PlayerType::defaultType(sp);
        const auto d = rc2d::params::deriveType(sp, t);
        std::cout << "type 0: kickable_area " << d.kickable_area << " m, real_speed_max "
                  << d.real_speed_max << " m/cycle, catchable_area " << d.catchable_area_max
                  << " m\n";
        return 0;
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"params", "Print the rcssserver 19 defaults and type-0 derived values rc2d assumes",
     setupParams});

}  // namespace
