// SPDX-License-Identifier: MIT
#pragma once

// Trainer (offline coach) -> server commands as value objects, serialised as rcssserver 19's
// coach.cpp reads them. Numbers go out in fixed notation with 10 decimals (the same text the
// shared Python rig sends, so both put identical states on the field).

#include <optional>
#include <string>
#include <variant>

namespace rc2d::net {

namespace trainer {

/// (init (version V)) to the coach port.
struct Init {
    int version = 19;
};
/// (eye on|off): see_global every cycle; in synch mode the server then waits for (done).
struct Eye {
    bool on = true;
};
/// (ear on|off): referee and player messages as (hear ...).
struct Ear {
    bool on = true;
};
/// (change_mode MODE), MODE a server play-mode name ("play_on", "before_kick_off").
struct ChangeMode {
    std::string mode;
};
/// (move (ball) X Y) without velocity (velocity becomes 0), or (move (ball) X Y 0 VX VY):
/// the server reads five numbers X Y DIR VX VY with DIR ignored (four is an illegal form).
struct MoveBall {
    double x = 0, y = 0;  ///< m, global
    std::optional<double> vx, vy;  ///< m/cycle; both or neither
};
/// (move (player TEAM UNUM) X Y BODY VX VY): global coordinates for either side.
struct MovePlayer {
    std::string team;
    int unum = 0;
    double x = 0, y = 0;   ///< m
    double body_deg = 0;   ///< absolute body direction
    double vx = 0, vy = 0; ///< m/cycle
};
/// (recover): stamina, effort, recovery of every player back to full.
struct Recover {};
/// (change_player_type TEAM UNUM TYPE).
struct ChangePlayerType {
    std::string team;
    int unum = 0;
    int type = 0;
};
/// (look): one (ok look T ...) with the current global state.
struct Look {};
/// (done): ends the trainer's think phase in synch mode.
struct Done {};

using Command = std::variant<Init, Eye, Ear, ChangeMode, MoveBall, MovePlayer, Recover,
                             ChangePlayerType, Look, Done>;

/// The command's text without NUL, e.g. "(move (ball) 1.0000000000 -2.0000000000)".
std::string toString(const Command& command);

}  // namespace trainer

}  // namespace rc2d::net
