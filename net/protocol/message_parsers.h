// SPDX-License-Identifier: MIT
#pragma once

// Internal: the per-message parsers shared by parser.cpp and see_parser.cpp. Each starts with
// the cursor just after the head word and consumes the message's closing ')'.

#include "net/protocol/messages.h"
#include "net/protocol/text_cursor.h"

namespace rc2d::net::detail {

bool parseSeeBody(TextCursor& c, See& out);
bool parseSenseBodyBody(TextCursor& c, SenseBody& out);
bool parseFullstateBody(TextCursor& c, Fullstate& out);
/// Any player message's body after its head word (parser.cpp); the trainer parser reuses it
/// for the messages both receive (init, parameters, think, ok/error/warning).
bool parseBody(TextCursor& c, std::string_view head, ServerMessage& out);

}  // namespace rc2d::net::detail
