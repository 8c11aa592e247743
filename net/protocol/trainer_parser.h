// SPDX-License-Identifier: MIT
#pragma once

// Parsing of server -> offline coach (trainer) messages. Pure, no exceptions; same conventions
// as parser.h (trailing NUL/whitespace accepted, errors name the byte position).

#include <optional>
#include <string_view>

#include "net/protocol/trainer_messages.h"

namespace rc2d::net {

/// Parses any message a trainer receives: (init ok), the parameter messages, see_global, hear,
/// think, ok/error/warning replies.
Result<TrainerMessage> parseTrainerMessage(std::string_view text);

/// Parses a (see_global ...) message into `out`, reusing its vector (hot path: one per cycle).
Status parseSeeGlobalInto(std::string_view text, SeeGlobal& out);

}  // namespace rc2d::net
