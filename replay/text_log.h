// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "replay/game_log.h"
#include "sim/physics/command.h"

namespace rc2d::replay {

/// Everything one player sent in one (time, stoppage) cycle, as far as physics cares.
struct PlayerCycleCommands {
    std::string team;
    int unum = 0;
    /// Every body command in receive order (dash, turn, kick, tackle, catch, move). The server
    /// acts on the first that takes the slot (a move outside before_kick_off/after_goal is
    /// ignored without taking it), see effective().
    std::vector<physics::BodyCommand> body;
    std::vector<double> turn_necks;  ///< every (turn_neck M); the first one counts
    bool done = false;               ///< sent (done) (synch mode)
    int unparsed = 0;                ///< commands that could not be parsed (the server rejects them too)

    /// The commands the server applies: the first body command that takes the slot (moves
    /// only if move_allowed) and the first turn_neck.
    physics::PlayerCommands effective(bool move_allowed) const;
};

/// All players' commands received while the server was at (time, stoppage).
struct CycleCommands {
    int time = 0;
    int stoppage = 0;
    std::vector<PlayerCycleCommands> players;
};

/// A (referee ...) line of the text log.
struct RefereeEvent {
    int time = 0;
    int stoppage = 0;
    std::string message;
};

/// A whole text log (.rcl): player commands per cycle, referee messages.
struct TextLog {
    std::vector<CycleCommands> cycles;  ///< sorted by (time, stoppage)
    std::vector<RefereeEvent> referee;
    std::size_t player_lines = 0;       ///< Recv lines from players
    std::size_t other_lines = 0;        ///< coach, trainer, other server lines

    /// The commands of player (team, unum) at (time, stoppage), or nullptr if it sent none.
    const PlayerCycleCommands* find(int time, int stoppage, std::string_view team, int unum) const;
};

/// Reads a text log (gzip or plain). A line without the "TIME,STOPPAGE<TAB>" prefix, or whose
/// time goes backwards, stops the reader there with an error naming the line; everything
/// before is kept. Commands a client got wrong are counted in unparsed, not errors. An empty
/// file is an error (line 0).
Status readTextLog(const std::string& path, TextLog& out);

/// Parses one client message "(dash 100)(turn_neck 30)(done)" into out (appending).
void parsePlayerMessage(std::string_view msg, PlayerCycleCommands& out);

}  // namespace rc2d::replay
