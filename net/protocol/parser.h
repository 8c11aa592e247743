// SPDX-License-Identifier: MIT
#pragma once

// Parsing of server -> player messages. Pure, no exceptions, no allocation beyond the result.
// Every function accepts the datagram text with or without its trailing NUL and trailing
// whitespace/newlines; anything malformed yields an Error naming the byte position.

#include <string_view>

#include "net/protocol/messages.h"

namespace rc2d::net {

/// Parses any message a v19 (or older, v7+) player/goalie receives; dispatches on the head.
Result<ServerMessage> parseServerMessage(std::string_view text);

/// Parses a (see ...) message into `out`, reusing its vectors' capacity (hot path). Returns
/// an error on malformed input; `out` is then unspecified.
Status parseSeeInto(std::string_view text, See& out);
/// Parses a (sense_body ...) message into `out`.
Status parseSenseBodyInto(std::string_view text, SenseBody& out);

/// Splits a referee message text ("goal_l_1", "yellow_card_r_5", "kick_off_l") into parts.
RefereeMessage parseRefereeMessage(std::string_view text);

}  // namespace rc2d::net
