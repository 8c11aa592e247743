// SPDX-License-Identifier: MIT
#pragma once

// The one reader of the commands the forward model acts on, in rcssserver 19's player command
// grammar (player_command_parser.ypp, player_command_tok.lpp): the protocol's command parser
// (net/protocol/commands.cpp) reads these heads through it, and so do the trace reader
// (sim/trace) and the text-log reader (replay/).

#include <optional>
#include <string_view>
#include <variant>

#include "sim/physics/command.h"
#include "sim/sexp/cursor.h"

namespace rc2d::physics {

/// A command read from text that the forward model acts on: a body command or a neck turn.
using ModelCommand = std::variant<Dash, BipedalDash, Turn, Kick, Tackle, Catch, Move, TurnNeck>;

/// True for the heads readModelCommand reads: dash, turn, kick, tackle, catch, move, turn_neck.
bool isModelCommandHead(std::string_view head);
/// With the cursor just after one of those heads, reads the arguments and the closing ')'.
/// False, with the cursor's error set, for anything the server answers with
/// (error illegal_command_form), and for numbers that overflow (1e400).
bool readModelCommand(sexp::Cursor& c, std::string_view head, ModelCommand& out);
/// The BodyCommand of a ModelCommand that is one (nullopt for a TurnNeck).
std::optional<BodyCommand> bodyCommandOf(const ModelCommand& command);

/// A number as the command lexer takes it (INT [+-]?[0-9]+, REAL [+-]?[0-9]*\.[0-9]+, EXP
/// (REAL|INT)[eE]INT) that is finite; `what` names it in the cursor's error.
bool readCommandNumber(sexp::Cursor& c, double& out, const char* what);
/// An integer as the command lexer takes it (INT).
bool readCommandInt(sexp::Cursor& c, int& out, const char* what);
/// Two such numbers and the closing ')' of a two-argument command (kick, move, change_focus,
/// pointto).
bool readNumberPair(sexp::Cursor& c, double& first, double& second);

}  // namespace rc2d::physics
