// SPDX-License-Identifier: MIT
#pragma once

// Internal: the per-message parsers shared by parser.cpp and see_parser.cpp. Each starts with
// the cursor just after the head word and consumes the message's closing ')'.

#include "net/protocol/messages.h"
#include "sim/sexp/cursor.h"

namespace rc2d::net::detail {

/// The cursor's first recorded error; `fallback` at its position if none.
inline rc2d::Error errorOf(const sexp::Cursor& c, const char* fallback) {
    if (c.error()) return *c.error();
    return rc2d::Error::at(c.pos(), fallback);
}

/// The one top-level frame of the player's and the trainer's message parsers: "(HEAD ...)" with
/// `body(cursor, head, out)` reading what follows the head word and the closing ')'.
template <class Message, class Body>
Result<Message> parseMessageFrame(std::string_view text, Body&& body) {
    sexp::Cursor c(sexp::trimMessage(text));
    Message out;
    if (!c.expect('(')) return errorOf(c, "malformed message");
    c.skipSpace();
    const std::size_t at = c.tokenPos();
    const std::string_view head = c.word();
    if (head.empty()) {
        c.fail(at, "expected a message head");
        return errorOf(c, "malformed message");
    }
    if (!body(c, head, out) || !c.expectEnd()) return errorOf(c, "malformed message");
    return out;
}

bool parseSeeBody(sexp::Cursor& c, See& out);
bool parseSenseBodyBody(sexp::Cursor& c, SenseBody& out);
bool parseFullstateBody(sexp::Cursor& c, Fullstate& out);
/// Any player message's body after its head word (parser.cpp); the trainer parser reuses it
/// for the messages both receive (init, parameters, think, ok/error/warning).
bool parseBody(sexp::Cursor& c, std::string_view head, ServerMessage& out);

}  // namespace rc2d::net::detail
