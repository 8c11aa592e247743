// SPDX-License-Identifier: MIT
#pragma once

// Internal: the per-message parsers shared by parser.cpp and see_parser.cpp. Each starts with
// the cursor just after the head word and consumes the message's closing ')'.

#include "net/protocol/messages.h"
#include "sim/sexp/cursor.h"

namespace rc2d::net::detail {

/// The cursor's first recorded error as a ParseError; `fallback` at its position if none.
inline ParseError errorOf(const sexp::Cursor& c, const char* fallback) {
    if (c.error()) return ParseError{c.error()->pos, c.error()->message};
    return ParseError{c.pos(), fallback};
}

bool parseSeeBody(sexp::Cursor& c, See& out);
bool parseSenseBodyBody(sexp::Cursor& c, SenseBody& out);
bool parseFullstateBody(sexp::Cursor& c, Fullstate& out);
/// Any player message's body after its head word (parser.cpp); the trainer parser reuses it
/// for the messages both receive (init, parameters, think, ok/error/warning).
bool parseBody(sexp::Cursor& c, std::string_view head, ServerMessage& out);

}  // namespace rc2d::net::detail
