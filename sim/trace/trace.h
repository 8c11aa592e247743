// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/params/player_type.h"
#include "sim/params/server_params.h"
#include "sim/physics/command.h"
#include "sim/physics/play_mode.h"
#include "sim/physics/state.h"
#include "sim/result/result.h"

namespace rc2d::trace {

// Readers return the project's Result (sim/result); an Error names the 1-based line of the
// file it happened in (no line: the file as a whole).
using rc2d::Error;
using rc2d::Result;

/// The ball as a trace prints it (fullstate, 6 significant digits, or trainer-set literals).
struct ObservedBall {
    double x = 0, y = 0, vx = 0, vy = 0;
};

/// The player as a trace prints it: body absolute and neck relative, both in degrees.
struct ObservedPlayer {
    double x = 0, y = 0, vx = 0, vy = 0;
    double body_deg = 0, neck_deg = 0;
    double stamina = 0, effort = 0, recovery = 0, capacity = 0;
    int type = 0;
    std::vector<std::string> flags;  ///< fullstate state letters, e.g. "k", "t"
    bool left = true;                ///< side (the recorded player is always l 1)
    int unum = 1;
};

struct Snapshot {
    ObservedBall ball;
    ObservedPlayer player;
    /// Further players (optional "others" list, e.g. tests/sim/physics/data/extra_two_players.jsonl);
    /// they send no commands. Stepped in this order after the recorded player.
    std::vector<ObservedPlayer> others;
};

/// One simulated cycle of a physics trace (fixtures README, "Record format").
struct Record {
    int line = 0;  ///< 1-based line in the file
    std::string scenario;
    std::string case_name;
    int step = 0;
    int cycle = 0;
    Snapshot before;
    Snapshot after;
    std::vector<std::string> trainer;       ///< trainer commands sent this cycle, in order
    bool trainer_moved_ball = false;        ///< (move (ball) ...): also frees a held ball
    bool trainer_moved_player = false;      ///< (move (player ...) ...): collisions run at once
    std::vector<std::string> command_texts; ///< the player's commands, verbatim
    physics::PlayerCommands commands;       ///< what the model acts on (first body command wins)
    /// The fullstate play mode after the cycle (absent: the record names none; Unknown: a
    /// name the play-mode table does not know).
    std::optional<physics::PlayMode> pmode_after;
    /// The last (change_mode MODE) among the trainer commands, if any.
    std::optional<physics::PlayMode> trainer_mode;
    bool goalie = false;                    ///< fullstate shows (p l 1 g T)
    bool left_side = true;
};

struct Trace {
    std::string path;
    std::vector<Record> records;
    /// From the *.meta.json next to the trace: the referees ran (coach_w_referee, or no
    /// coach mode). Without a meta file: true if any record left play_on.
    bool referees = false;
};

/// Parses one JSON line of a trace; `line` is used in the error.
Result<Record> parseRecord(std::string_view json_line, int line);

/// Reads a whole trace (JSON Lines). Empty lines are skipped; any other bad line is an error.
Result<Trace> loadTrace(const std::string& path);

/// Parses player commands as sent ("(dash 80 30)", "(turn_neck 15)", "(dash (l 100 0))" ...)
/// into what the model acts on. The server keeps the first body command and the first
/// turn_neck of a cycle, and a later bipedal dash goes to PlayerCommands::legs; commands the
/// physics ignores (say, change_view, ...) are skipped.
Result<physics::PlayerCommands> parseCommands(const std::vector<std::string>& texts);

/// The parameters a player learns at connection, from a handshake dump (one message a line).
struct Handshake {
    params::ServerParams server = params::ServerParams::v19Defaults();
    std::vector<params::PlayerType> types;  ///< index = id
};

/// Reads (server_param ...) and the (player_type ...) lines by key name; unknown keys are
/// ignored (the full message parser lives in net/protocol).
Result<Handshake> loadHandshake(const std::string& path);

/// The handshake that belongs to a trace: <stem>_player_handshake.txt next to <stem>.jsonl.
std::string handshakePathFor(const std::string& trace_path);

/// Physics states from a printed snapshot (angles to radians, pending = committed).
physics::BallState toBallState(const ObservedBall& b);
physics::PlayerState toPlayerState(const ObservedPlayer& p, bool goalie, bool left_side);

}  // namespace rc2d::trace
