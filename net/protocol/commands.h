// SPDX-License-Identifier: MIT
#pragma once

// Player -> server commands as value objects, serialised exactly as rcssserver 19's command
// grammar (player_command_parser.ypp) expects. Body commands reuse physics/command.h so the
// same value goes to the forward model and onto the wire.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "net/protocol/messages.h"
#include "sim/physics/command.h"

namespace rc2d::net {

/// (turn_neck M), M in degrees relative to the current neck (the model's value object).
using physics::TurnNeck;
/// (change_view W) or (change_view W Q).
struct ChangeView {
    ViewWidth width = ViewWidth::Normal;
    std::optional<ViewQuality> quality;
    bool operator==(const ChangeView&) const = default;
};
/// (change_focus DDIST DDIR): increments of the focus point (m, deg).
struct ChangeFocus {
    double dist = 0.0;
    double dir_deg = 0.0;
    bool operator==(const ChangeFocus&) const = default;
};
/// (say "MSG") or (say MSG). The server allows [0-9A-Za-z().+-*/?<>_ ] and <= say_msg_size.
/// Quoted is the default: the unquoted form is lexed up to the datagram's last ')', so any
/// command after it in the same datagram would be swallowed into the message.
struct Say {
    std::string message;
    bool quoted = true;
    bool operator==(const Say&) const = default;
};
/// (attentionto TEAM UNUM); TEAM is our|opp|l|r|left|right or a team name.
struct AttentionTo {
    std::string team = "our";
    int unum = 0;
    bool operator==(const AttentionTo&) const = default;
};
struct AttentionToOff {
    bool operator==(const AttentionToOff&) const = default;
};
/// (pointto DIST DIR): DIR relative to the head, degrees.
struct PointTo {
    double dist = 0.0;
    double dir_deg = 0.0;
    bool operator==(const PointTo&) const = default;
};
struct PointToOff {
    bool operator==(const PointToOff&) const = default;
};
struct Done {
    bool operator==(const Done&) const = default;
};
struct Bye {
    bool operator==(const Bye&) const = default;
};
/// (init TEAM (version V) [(goalie)]).
struct Init {
    std::string team;
    int version = 19;
    bool goalie = false;
    bool operator==(const Init&) const = default;
};
/// (reconnect TEAM UNUM).
struct Reconnect {
    std::string team;
    int unum = 0;
    bool operator==(const Reconnect&) const = default;
};
struct SenseBodyRequest {
    bool operator==(const SenseBodyRequest&) const = default;
};
struct ScoreRequest {
    bool operator==(const ScoreRequest&) const = default;
};
struct SynchSee {
    bool operator==(const SynchSee&) const = default;
};
struct GaussianSee {
    bool operator==(const GaussianSee&) const = default;
};
/// (ear (on|off [TEAM] [partial|complete])). team/mode empty = all.
struct Ear {
    bool on = true;
    std::string team;
    std::string mode;
    bool operator==(const Ear&) const = default;
};
/// (compression N), N in 0..9.
struct Compression {
    int level = 0;
    bool operator==(const Compression&) const = default;
};
/// (clang (ver MIN MAX)).
struct ClangVersion {
    int min = 7;
    int max = 8;
    bool operator==(const ClangVersion&) const = default;
};

/// Every command a player may send. physics::Dash serialises as (dash P) when dir is 0
/// (the server treats both forms alike) and (dash P D) otherwise; physics::NoCommand
/// serialises to nothing.
using Command =
    std::variant<physics::NoCommand, physics::Dash, physics::BipedalDash, physics::Turn,
                 physics::Kick, physics::Tackle, physics::Catch, physics::Move, TurnNeck,
                 ChangeView, ChangeFocus, Say, AttentionTo, AttentionToOff, PointTo, PointToOff,
                 Done, Bye, Init, Reconnect, SenseBodyRequest, ScoreRequest, SynchSee,
                 GaussianSee, Ear, Compression, ClangVersion>;

/// Formats a number the way rc2d sends it: shortest round-trip decimal ("-33.7", "100",
/// "0.0001"); non-finite values (never accepted by the server) are written as 0.
std::string formatNumber(double value);

/// Appends the command's text (no NUL) to `out`.
void appendCommand(std::string& out, const Command& command);
/// The command's text, e.g. "(dash 80 -45)".
std::string toString(const Command& command);
/// The commands concatenated into one datagram text ("(dash 50)(turn_neck 10)"); an unquoted
/// say that is not the last command is followed by a tab, which ends its message for the server
/// (a space would not), so the text parses back to the same commands.
std::string serializeCommands(std::span<const Command> commands);
/// The physics part of a cycle's commands (body + turn_neck) as wire commands.
std::string serializeCommands(const physics::PlayerCommands& commands);

/// Which grammar a command text is read with: the init port's (init/reconnect only) or the
/// connected player's (everything else; a second init is an illegal_command_form there).
enum class CommandGrammar : std::uint8_t { Player, InitPort };

/// Parses one command text as the server's grammar would (for tests, replay and scripted
/// peers). Returns an error for anything the server answers with (error illegal_command_form),
/// and also for overflowing numbers such as 1e400 (the server takes them as inf).
Result<Command> parseCommand(std::string_view text,
                                  CommandGrammar grammar = CommandGrammar::Player);
/// Parses a whole datagram of commands ("(dash 50)(turn 30)"), in order.
Result<std::vector<Command>> parseCommands(std::string_view text,
                                                CommandGrammar grammar = CommandGrammar::Player);

}  // namespace rc2d::net
