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

}  // namespace rc2d::net::detail
