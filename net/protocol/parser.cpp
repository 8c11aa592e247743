// SPDX-License-Identifier: MIT
// Dispatch and the small server -> player messages (initsenderplayer.cpp, bodysender.cpp,
// audio.cpp, serializerplayerstd*.cpp for the formats).
#include "net/protocol/parser.h"

#include "net/protocol/message_parsers.h"
#include "sim/params/param_io.h"

namespace rc2d::net {
namespace detail {
namespace {

std::optional<Side> sideWord(std::string_view w) {
    if (w == "l") return Side::Left;
    if (w == "r") return Side::Right;
    return std::nullopt;
}

/// The raw text from the cursor up to the message's final ')' (which must close the message),
/// trimmed. Nested groups and strings must be balanced.
bool restOfMessage(sexp::Cursor& c, std::string& out) {
    c.skipSpace();
    const std::size_t start = c.pos();
    if (!c.skipGroup()) return false;  // the message's own '(' was consumed by the caller
    std::size_t end = c.pos() - 1;     // index of the closing ')'
    std::string_view raw = c.text().substr(start, end - start);
    while (!raw.empty() && sexp::isSpaceChar(raw.back())) raw.remove_suffix(1);
    out.assign(raw);
    return true;
}

bool parseInit(sexp::Cursor& c, InitReply& m, bool reconnect) {
    m.reconnect = reconnect;
    std::string_view w;
    if (!c.expectWord(w, "side 'l'/'r' or 'ok'")) return false;
    if (w == "ok" && !reconnect) {
        m.ok_form = true;  // trainer: (init ok)
        return c.expect(')');
    }
    m.side = sideWord(w);
    if (!m.side) return c.fail(c.pos() - w.size(), "expected side 'l' or 'r'");
    if (!reconnect) {
        if (c.peekWord() == "ok") {  // online coach: (init l ok)
            c.word();
            m.ok_form = true;
            return c.expect(')');
        }
        if (!c.integer(m.unum, "uniform number")) return false;
        if (m.unum < 1 || m.unum > 11) return c.fail(c.pos(), "uniform number out of 1..11");
    }
    std::string_view pm;
    if (!c.expectWord(pm, "play mode")) return false;
    m.play_mode_name.assign(pm);
    m.play_mode = playModeFromString(pm);
    return c.expect(')');
}

bool parseChangePlayerType(sexp::Cursor& c, ChangePlayerType& m) {
    const std::string_view w = c.peekWord();
    if (auto s = sideWord(w)) {  // (change_player_type l|r UNUM goalie)
        c.word();
        m.side = s;
        if (!c.integer(m.unum, "uniform number")) return false;
        if (!c.expectKeyword("goalie")) return false;
        m.goalie = true;
        return c.expect(')');
    }
    if (!c.integer(m.unum, "uniform number")) return false;
    if (!c.next(')')) {
        int t = 0;
        if (!c.integer(t, "player type")) return false;
        m.type = t;
    }
    return c.expect(')');
}

bool parseHear(sexp::Cursor& c, Hear& m) {
    if (!c.integer(m.time, "time")) return false;
    c.skipSpace();
    const std::size_t at = c.tokenPos();
    const std::string_view w = c.word();
    if (w.empty()) return c.fail(at, "expected the sender");
    auto message = [&](bool allow_clang) -> bool {
        c.skipSpace();
        if (c.peek() == '"') {
            std::string_view q;
            if (!c.quoted(q)) return false;
            m.message.assign(q);
            return c.expect(')');
        }
        if (allow_clang && c.peek() == '(') return restOfMessage(c, m.message);
        return restOfMessage(c, m.message);  // old unquoted form
    };
    if (w == "referee") {
        std::string_view txt;
        if (!c.expectWord(txt, "referee message")) return false;
        m.sender = HearSender::Referee;
        m.message.assign(txt);
        m.referee = parseRefereeMessage(txt);
        return c.expect(')');
    }
    if (w == "self") {
        m.sender = HearSender::Self;
        return message(false);
    }
    if (w == "online_coach_left" || w == "online_coach_right" || w == "coach") {
        m.sender = w == "coach"                ? HearSender::Coach
                   : w == "online_coach_left" ? HearSender::OnlineCoachLeft
                                               : HearSender::OnlineCoachRight;
        return message(true);
    }
    if (w == "our" || w == "opp") {  // partial message: (hear T our UNUM) / (hear T opp)
        m.sender = w == "our" ? HearSender::Teammate : HearSender::Opponent;
        m.partial = true;
        if (w == "our") {
            int u = 0;
            if (!c.integer(u, "teammate uniform number")) return false;
            m.unum = u;
        }
        return c.expect(')');
    }
    double dir = 0.0;
    if (!sexp::parseDouble(w, dir)) return c.fail(at, "expected a sender or a direction");
    m.dir_deg = dir;
    c.skipSpace();
    const std::size_t at2 = c.pos();
    const std::string_view who = c.word();
    if (who == "our") {
        m.sender = HearSender::Teammate;
        int u = 0;
        if (!c.integer(u, "teammate uniform number")) return false;
        m.unum = u;
        if (c.next(')')) {  // v18+ partial form with a direction is not sent; accept anyway
            m.partial = true;
            return c.expect(')');
        }
        return message(false);
    }
    if (who == "opp") {
        m.sender = HearSender::Opponent;
        if (c.next(')')) {
            m.partial = true;
            return c.expect(')');
        }
        return message(false);
    }
    if (who.empty() && c.peek() == '"') {  // pre-v8 form (hear T DIR "MSG")
        m.sender = HearSender::Player;
        return message(false);
    }
    return c.fail(at2, "expected 'our' or 'opp' after the direction");
}

}  // namespace

bool parseParamsMessage(sexp::Cursor& c, std::string_view head, ServerMessage& out) {
    params::ParamParseResult r = params::ParamKeys{};
    auto take = [&](auto& msg) {
        if (!r) return;
        msg.key_count = r->key_count;
        for (auto& u : r->unknown) msg.unknown.emplace_back(std::move(u.name), std::move(u.value));
    };
    if (head == "server_param") {
        ServerParamMsg m;
        r = params::parseServerParamBody(c.text(), c.pos(), m.params);
        take(m);
        out = std::move(m);
    } else if (head == "player_param") {
        PlayerParamMsg m;
        r = params::parsePlayerParamBody(c.text(), c.pos(), m.params);
        take(m);
        out = std::move(m);
    } else {
        PlayerTypeMsg m;
        r = params::parsePlayerTypeBody(c.text(), c.pos(), m.type);
        take(m);
        out = std::move(m);
    }
    if (!r) return c.fail(r.error().pos.value_or(c.pos()), r.message());
    c.setPos(c.text().size());
    return true;
}

bool parseBody(sexp::Cursor& c, std::string_view head, ServerMessage& out) {
    if (head == "see") {
        out.emplace<See>();
        return parseSeeBody(c, std::get<See>(out));
    }
    if (head == "sense_body") {
        out.emplace<SenseBody>();
        return parseSenseBodyBody(c, std::get<SenseBody>(out));
    }
    if (head == "hear") return parseHear(c, out.emplace<Hear>());
    if (head == "init") return parseInit(c, out.emplace<InitReply>(), false);
    if (head == "reconnect") return parseInit(c, out.emplace<InitReply>(), true);
    if (head == "server_param" || head == "player_param" || head == "player_type")
        return parseParamsMessage(c, head, out);
    if (head == "think") {
        out.emplace<Think>();
        return c.expect(')');
    }
    if (head == "ok") {
        auto& m = out.emplace<Ok>();
        std::string_view w;
        if (!c.expectWord(w, "what the ok answers")) return false;
        m.what.assign(w);
        return restOfMessage(c, m.args);
    }
    if (head == "error") {
        auto& m = out.emplace<Error>();
        if (!restOfMessage(c, m.what)) return false;
        return !m.what.empty() || c.fail(c.pos() - 1, "expected the error text");
    }
    if (head == "warning") {
        auto& m = out.emplace<Warning>();
        if (!restOfMessage(c, m.what)) return false;
        return !m.what.empty() || c.fail(c.pos() - 1, "expected the warning text");
    }
    if (head == "change_player_type")
        return parseChangePlayerType(c, out.emplace<ChangePlayerType>());
    if (head == "score") {
        auto& m = out.emplace<Score>();
        return c.integer(m.time, "time") && c.integer(m.our, "our score") &&
               c.integer(m.opp, "their score") && c.expect(')');
    }
    if (head == "fullstate") {
        out.emplace<Fullstate>();
        return parseFullstateBody(c, std::get<Fullstate>(out));
    }
    return c.fail(c.pos() - head.size(), "unknown message head '" + std::string(head) + "'");
}

}  // namespace detail

Result<ServerMessage> parseServerMessage(std::string_view text) {
    return detail::parseMessageFrame<ServerMessage>(
        text, [](sexp::Cursor& c, std::string_view head, ServerMessage& out) {
            return detail::parseBody(c, head, out);
        });
}

Status parseSeeInto(std::string_view text, See& out) {
    sexp::Cursor c(sexp::trimMessage(text));
    out.landmarks.clear();
    out.players.clear();
    out.lines.clear();
    out.ball.reset();
    if (c.expect('(') && c.expectKeyword("see") && detail::parseSeeBody(c, out) && c.expectEnd())
        return {};
    return detail::errorOf(c, "malformed message");
}

Status parseSenseBodyInto(std::string_view text, SenseBody& out) {
    sexp::Cursor c(sexp::trimMessage(text));
    out = SenseBody{};
    if (c.expect('(') && c.expectKeyword("sense_body") && detail::parseSenseBodyBody(c, out) &&
        c.expectEnd())
        return {};
    return detail::errorOf(c, "malformed message");
}

}  // namespace rc2d::net
