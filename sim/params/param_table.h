// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rc2d::params {

struct ServerParams;
struct PlayerParams;
struct PlayerType;

/// One row of a parameter name table: the server's key, the struct member it maps to, and the
/// protocol version that introduced it. Parsing, printing and the completeness tests all read
/// the same rows, so a key can never be known to one and missing from another.
template <typename Struct>
struct ParamEntry {
    using Member = std::variant<double Struct::*, int Struct::*, bool Struct::*,
                                std::string Struct::*>;
    std::string_view name;
    Member member;
    int version = 0;
};

/// The (server_param ...) keys in the order of the table (alphabetical, like the server).
const std::vector<ParamEntry<ServerParams>>& serverParamTable();
/// The (player_param ...) keys.
const std::vector<ParamEntry<PlayerParams>>& playerParamTable();
/// The (player_type ...) keys in the fixed order the server prints them.
const std::vector<ParamEntry<PlayerType>>& playerTypeTable();

}  // namespace rc2d::params
