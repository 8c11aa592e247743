// SPDX-License-Identifier: MIT
#pragma once

// Online coach -> server commands as value objects, serialised as rcssserver 19's coach.cpp
// (OnlineCoach::parse_command) reads them.

#include <string>
#include <variant>

namespace rc2d::net::olcoach {

/// (init TEAM (version V)) to the online coach port.
struct Init {
    std::string team;
    int version = 19;
};
/// (change_player_type UNUM TYPE): a substitution of one of our players.
struct ChangePlayerType {
    int unum = 0;
    int type = 0;
};
/// (eye on|off): see_global every cycle (our heartbeat and the cycle number).
struct Eye {
    bool on = true;
};
/// (done): ends the coach's think phase in synch mode.
struct Done {};
/// (bye): leave the server.
struct Bye {};

using Command = std::variant<Init, ChangePlayerType, Eye, Done, Bye>;

/// The command's text without NUL, e.g. "(change_player_type 9 4)".
std::string toString(const Command& command);

}  // namespace rc2d::net::olcoach
