// SPDX-License-Identifier: MIT
#pragma once

// Parsing and printing of the (server_param ...), (player_param ...) and (player_type ...)
// messages, driven by the name tables in param_table.h. No exceptions: the result carries the
// byte position of the first syntax error. Unknown keys are reported, never fatal.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/params/param_table.h"
#include "sim/params/player_params.h"
#include "sim/params/player_type.h"
#include "sim/params/server_params.h"
#include "sim/result/result.h"

namespace rc2d::params {

/// A (key value) group whose key is not in the name table.
struct UnknownParam {
    std::string name;
    std::string value;    ///< raw value text (quotes kept for strings)
    std::size_t pos = 0;  ///< byte offset of the key
};

/// What a parameter message held. A syntax error is the Result's Error instead, with the byte
/// offset of the problem and what was expected there.
struct ParamKeys {
    std::size_t key_count = 0;         ///< (key value) groups seen
    std::vector<UnknownParam> unknown;  ///< keys not in the table (not fatal)
    std::vector<std::string> known_keys;  ///< known keys in message order
};
using ParamParseResult = Result<ParamKeys>;

/// Parses "(server_param (k v)...)" into `out` (keys absent from the message keep their value).
ParamParseResult parseServerParamMessage(std::string_view text, ServerParams& out);
/// Parses "(player_param (k v)...)" into `out`.
ParamParseResult parsePlayerParamMessage(std::string_view text, PlayerParams& out);
/// Parses "(player_type (k v)...)" into `out`.
ParamParseResult parsePlayerTypeMessage(std::string_view text, PlayerType& out);

/// Parses only the "(k v)(k v)..." body (after the head word), starting at byte `offset` of
/// `text` so error positions refer to the whole message. Used by the net protocol parser.
ParamParseResult parseServerParamBody(std::string_view text, std::size_t offset, ServerParams& out);
ParamParseResult parsePlayerParamBody(std::string_view text, std::size_t offset, PlayerParams& out);
ParamParseResult parsePlayerTypeBody(std::string_view text, std::size_t offset, PlayerType& out);

/// Prints the message as rcssserver does: keys of the table with version <= `version` in table
/// order, no spaces between groups, doubles with 6 significant digits (C++ ostream default),
/// bools 0/1, strings quoted.
std::string printServerParamMessage(const ServerParams& p, int version = 19);
std::string printPlayerParamMessage(const PlayerParams& p, int version = 19);
std::string printPlayerTypeMessage(const PlayerType& t, int version = 19);

/// A double formatted like the server's std::ostream default (%g, 6 significant digits).
std::string formatParamDouble(double value);

}  // namespace rc2d::params
