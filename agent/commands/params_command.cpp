// SPDX-License-Identifier: MIT
// `rc2d params [--messages]`: print the built-in rcssserver 19 defaults rc2d assumes (every
// server_param and player_param key, the default player type) and the type-0 derived values,
// as a check of what the simulator uses when no server has told it otherwise.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <variant>

#include "agent/subcommand.h"
#include "sim/params/param_io.h"
#include "sim/params/param_table.h"
#include "sim/params/player_type.h"

namespace {

namespace params = rc2d::params;

/// One "key value" line per table row, values formatted as the server prints them.
template <typename Struct>
void printTable(const char* title, const std::vector<params::ParamEntry<Struct>>& table, const Struct& s) {
    std::cout << "[" << title << "]\n";
    for (const auto& e : table) {
        std::cout << e.name << ' ';
        std::visit(
            [&](auto member) {
                using T = std::decay_t<decltype(s.*member)>;
                if constexpr (std::is_same_v<T, double>) std::cout << params::formatParamDouble(s.*member);
                else if constexpr (std::is_same_v<T, bool>) std::cout << (s.*member ? 1 : 0);
                else if constexpr (std::is_same_v<T, std::string>) std::cout << '"' << s.*member << '"';
                else std::cout << s.*member;
            },
            e.member);
        std::cout << '\n';
    }
}

struct ParamsArgs {
    bool messages = false;
};

std::function<int()> setupParams(CLI::App& app) {
    auto a = std::make_shared<ParamsArgs>();
    app.add_flag("--messages", a->messages,
                 "print (server_param ...), (player_param ...) and (player_type ...) as the server sends them");
    return [a] {
        const auto sp = params::ServerParams::v19Defaults();
        const params::PlayerParams pp;
        const auto t = params::PlayerType::defaultType(sp);
        if (a->messages) {
            std::cout << params::printServerParamMessage(sp) << '\n'
                      << params::printPlayerParamMessage(pp) << '\n'
                      << params::printPlayerTypeMessage(t) << '\n';
            return 0;
        }
        std::cout << "# rcssserver 19.0.0 defaults rc2d assumes until a server sends its own\n";
        printTable("server_param", params::serverParamTable(), sp);
        printTable("player_param", params::playerParamTable(), pp);
        printTable("player_type 0 (the default type)", params::playerTypeTable(), t);
        const auto d = params::deriveType(sp, t);
        std::cout << "[derived, type 0]\n"
                  << "kickable_area " << d.kickable_area << " m\n"
                  << "real_speed_max " << d.real_speed_max << " m/cycle\n"
                  << "catchable_area_max " << d.catchable_area_max << " m\n"
                  << "catchable_area_l_max " << d.catchable_area_l_max << " m\n"
                  << "catchable_area_l_min " << d.catchable_area_l_min << " m\n"
                  << "max_accel_per_dash " << d.max_accel_per_dash << " m/cycle^2\n"
                  << "speed_max_reached " << d.speed_max_reached << "\n";
        return 0;
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"params", "Print the rcssserver 19 defaults and type-0 derived values rc2d assumes",
     setupParams});

}  // namespace
