// SPDX-License-Identifier: MIT
// Trainer (offline coach) messages: see_global (serializercoachstdv7.cpp serializeVisualObject),
// hear (serializercoachstdv1/v7.cpp), and everything the player parser already knows.
#include "net/protocol/trainer_parser.h"

#include <array>
#include <type_traits>
#include <variant>

#include "net/protocol/message_parsers.h"
#include "net/protocol/parser.h"

namespace rc2d::net {

const GlobalPlayer* SeeGlobal::find(std::string_view team, int unum) const {
    for (const auto& p : players)
        if (p.unum == unum && p.team == team) return &p;
    return nullptr;
}

namespace detail {
namespace {

/// Values of a goal or flag object up to its ')' (positions only; not kept).
bool skipNumbers(sexp::Cursor& c) {
    while (!c.next(')')) {
        double d = 0.0;
        if (!c.number(d, "object coordinate")) return false;
    }
    return c.expect(')');
}

/// ((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK [POINT] [t k f y r]) with "((p" consumed.
bool parseGlobalPlayer(sexp::Cursor& c, GlobalPlayer& p) {
    std::string_view team;
    if (!c.quoted(team)) return false;
    p.team.assign(team);
    if (!c.integer(p.unum, "uniform number")) return false;
    if (!c.next(')')) {
        if (!c.expectKeyword("goalie")) return false;
        p.goalie = true;
    }
    if (!c.expect(')')) return false;
    std::array<double, 7> v{};
    int n = 0;
    bool flags = false;
    while (!c.next(')')) {
        const std::size_t at = c.tokenPos();
        const std::string_view w = c.word();
        double d = 0.0;
        if (!w.empty() && sexp::parseDouble(w, d)) {
            if (flags) return c.fail(at, "number after a state flag");
            if (n == 7) return c.fail(at, "too many player values");
            v[static_cast<std::size_t>(n++)] = d;
        } else if (w == "t" || w == "k" || w == "f" || w == "y" || w == "r") {
            flags = true;
            if (w == "t") p.tackling = true;
            if (w == "k") p.kicking = true;
            if (w == "f") p.fouled = true;
            if (w == "y") p.card = Card::Yellow;
            if (w == "r") p.card = Card::Red;
        } else {
            return c.fail(at, w.empty() ? "expected a value or ')'" : "expected a number or flag");
        }
    }
    if (n != 6 && n != 7) return c.fail("expected 6 or 7 player values");
    p.x = v[0];
    p.y = v[1];
    p.vx = v[2];
    p.vy = v[3];
    p.body_deg = v[4];
    p.neck_deg = v[5];
    if (n == 7) p.pointing_deg = v[6];
    return c.expect(')');
}

/// The objects after the time, up to and including the message's ')'.
bool parseSeeGlobalObjects(sexp::Cursor& c, SeeGlobal& out) {
    while (!c.next(')')) {
        if (c.atEnd()) return c.fail("expected ')' but the message ended");
        if (!c.expect('(') || !c.expect('(')) return false;
        c.skipSpace();
        const std::size_t at = c.tokenPos();
        const std::string_view k = c.word();
        if (k == "b" || k == "ball") {
            if (out.has_ball) return c.fail(at, "second ball in one see_global");
            out.has_ball = true;
            if (!c.expect(')') || !c.number(out.ball_x, "ball x") ||
                !c.number(out.ball_y, "ball y") || !c.number(out.ball_vx, "ball vx") ||
                !c.number(out.ball_vy, "ball vy") || !c.expect(')'))
                return false;
        } else if (k == "p" || k == "player") {
            if (!parseGlobalPlayer(c, out.players.emplace_back())) return false;
        } else if (k == "g" || k == "goal" || k == "f" || k == "flag") {
            while (!c.next(')')) {
                if (c.word().empty()) return c.fail("expected a landmark name part");
            }
            if (!c.expect(')') || !skipNumbers(c)) return false;
        } else {
            return c.fail(at, "unknown see_global object");
        }
    }
    return c.expect(')');
}

/// From after "hear": (hear referee T MSG), (hear T SENDER "MSG"), (hear SENDER T MSG).
bool parseTrainerHear(sexp::Cursor& c, TrainerHear& h) {
    auto rest = [&](std::string& out) {
        c.skipSpace();
        if (c.peek() == '"') {
            std::string_view q;
            if (!c.quoted(q)) return false;
            out.assign(q);
            return c.expect(')');
        }
        const std::size_t start = c.pos();
        if (!c.skipGroup()) return false;  // runs to the message's own ')'
        std::string_view raw = c.text().substr(start, c.pos() - 1 - start);
        while (!raw.empty() && sexp::isSpaceChar(raw.back())) raw.remove_suffix(1);
        out.assign(raw);
        return true;
    };
    const std::string_view first = c.peekWord();
    int t = 0;
    if (first == "referee") {
        c.word();
        h.referee = true;
        h.sender = "referee";
        std::string_view msg;
        if (!c.integer(h.time, "time") || !c.expectWord(msg, "referee message")) return false;
        h.message.assign(msg);
        h.referee_message = parseRefereeMessage(msg);
        return c.expect(')');
    }
    if (sexp::parseInt(first, t)) {
        c.word();
        h.time = t;
        c.skipSpace();
        if (c.peek() == '(') {
            const std::size_t start = c.pos();
            c.consume('(');
            if (!c.skipGroup()) return false;
            h.sender.assign(c.text().substr(start, c.pos() - start));
        } else {
            std::string_view s;
            if (!c.expectWord(s, "sender")) return false;
            h.sender.assign(s);
        }
        if (h.sender == "referee") {
            h.referee = true;
            if (!rest(h.message)) return false;
            h.referee_message = parseRefereeMessage(h.message);
            return true;
        }
        return rest(h.message);
    }
    std::string_view s;
    if (!c.expectWord(s, "sender or time")) return false;
    h.sender.assign(s);
    return c.integer(h.time, "time") && rest(h.message);
}

bool parseTrainerBody(sexp::Cursor& c, std::string_view head, TrainerMessage& out) {
    if (head == "see_global") {
        auto& g = out.emplace<SeeGlobal>();
        return c.integer(g.time, "time") && parseSeeGlobalObjects(c, g);
    }
    if (head == "hear") return parseTrainerHear(c, out.emplace<TrainerHear>());
    if (head == "init" || head == "server_param" || head == "player_param" ||
        head == "player_type" || head == "think" || head == "ok" || head == "error" ||
        head == "warning") {
        ServerMessage m;
        if (!parseBody(c, head, m)) return false;
        return std::visit(
            [&](auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, InitReply> || std::is_same_v<T, ServerParamMsg> ||
                              std::is_same_v<T, PlayerParamMsg> ||
                              std::is_same_v<T, PlayerTypeMsg> || std::is_same_v<T, Think> ||
                              std::is_same_v<T, Ok> || std::is_same_v<T, Error> ||
                              std::is_same_v<T, Warning>) {
                    out = std::move(v);
                    return true;
                } else {
                    return c.fail(0, "not a trainer message");
                }
            },
            m);
    }
    return c.fail(c.pos() - head.size(), "unknown trainer message head '" + std::string(head) + "'");
}

}  // namespace
}  // namespace detail

Result<TrainerMessage> parseTrainerMessage(std::string_view text) {
    return detail::parseMessageFrame<TrainerMessage>(
        text, [](sexp::Cursor& c, std::string_view head, TrainerMessage& out) {
            return detail::parseTrainerBody(c, head, out);
        });
}

Status parseSeeGlobalInto(std::string_view text, SeeGlobal& out) {
    sexp::Cursor c(sexp::trimMessage(text));
    out.players.clear();
    out.has_ball = false;
    if (c.expect('(') && c.expectKeyword("see_global") && c.integer(out.time, "time") &&
        detail::parseSeeGlobalObjects(c, out) && c.expectEnd())
        return {};
    return detail::errorOf(c, "malformed message");
}

}  // namespace rc2d::net
