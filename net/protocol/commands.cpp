// SPDX-License-Identifier: MIT
// Command serialiser and a parser following rcssserver 19.0.0's player command grammar
// (player_command_parser.ypp) and lexer (player_command_tok.lpp).
#include "net/protocol/commands.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "net/protocol/message_parsers.h"
#include "sim/physics/command_parser.h"
#include "sim/result/overloaded.h"

namespace rc2d::net {
namespace {

using physics::readCommandInt;
using physics::readCommandNumber;

void appendNumber(std::string& out, double v) {
    if (!std::isfinite(v)) v = 0.0;
    std::array<char, 32> buf{};
    // Shortest round-trip text; always matches the lexer's INT/REAL/EXP patterns
    // ("-33.7", "100", "1e-05", "1.5e+20").
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    out.append(buf.data(), res.ptr);
}

std::string_view widthName(ViewWidth w) {
    switch (w) {
        case ViewWidth::Narrow: return "narrow";
        case ViewWidth::Normal: return "normal";
        case ViewWidth::Wide: return "wide";
    }
    return "normal";
}

void appendLeg(std::string& out, char leg, const physics::Dash& d) {
    out += " (";
    out += leg;
    out += ' ';
    appendNumber(out, d.power);
    out += ' ';
    appendNumber(out, d.dir_deg);
    out += ')';
}

// --- Command parsing helpers ------------------------------------------------------------------

bool isLexStr(std::string_view s) {
    if (s.empty() || s.size() > 8192) return false;
    for (char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_';
        if (!ok) return false;
    }
    return true;
}

bool isSayChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '(' || c == ')' || c == '.' || c == '+' || c == '-' || c == '*' || c == '/' ||
           c == '?' || c == '<' || c == '>' || c == '_' || c == ' ';
}


bool isTeamSide(std::string_view w) {
    return w == "our" || w == "opp" || w == "l" || w == "r" || w == "left" || w == "right";
}

bool parseSay(sexp::Cursor& c, Command& out, std::size_t open_pos) {
    // The lexer reads "(say " + say chars + ")" as one token (longest match, so it runs to the
    // last ')' reachable through allowed characters), or (say "MSG").
    const std::string_view t = c.text();
    const std::size_t after_head = c.pos();
    c.skipSpace();
    if (c.peek() == '"') {
        std::string_view q;
        if (!c.quoted(q)) return false;
        if (q.empty()) return c.fail(c.pos() - 1, "empty say message");
        for (char ch : q)
            if (!isSayChar(ch)) return c.fail(c.pos() - 1, "character not allowed in say");
        out = Say{std::string(q), true};
        return c.expect(')');
    }
    if (after_head >= t.size() || t[after_head] != ' ' || after_head != open_pos + 4)
        return c.fail(after_head, "expected ' ' and a message after say");
    std::size_t i = after_head + 1;
    std::size_t last_close = std::string_view::npos;
    while (i < t.size() && isSayChar(t[i])) {
        if (t[i] == ')') last_close = i;
        ++i;
    }
    if (last_close == std::string_view::npos || last_close == after_head + 1)
        return c.fail(after_head + 1, "expected a say message and ')'");
    out = Say{std::string(t.substr(after_head + 1, last_close - after_head - 1)), false};
    c.setPos(last_close + 1);
    return true;
}

/// One command with the cursor before its '('.
bool parseOne(sexp::Cursor& c, Command& out, CommandGrammar grammar) {
    c.skipSpace();
    const std::size_t open = c.pos();
    if (!c.expect('(')) return false;
    const std::size_t at = c.tokenPos();
    const std::string_view head = c.word();
    const bool player = grammar == CommandGrammar::Player;
    if (!player) {
        if (head == "init") {
            Init m;
            std::string_view team;
            if (!c.expectWord(team, "team name")) return false;
            if (!isLexStr(team)) return c.fail(c.pos() - team.size(), "bad team name");
            m.team.assign(team);
            m.version = 3;  // the server's default when (version V) is absent
            while (c.next('(')) {
                c.expect('(');
                c.skipSpace();
                const std::size_t gat = c.tokenPos();
                const std::string_view g = c.word();
                if (g == "version") {
                    double v = 0;
                    const std::size_t vat = c.tokenPos();
                    if (!readCommandNumber(c, v, "version")) return false;
                    if (v < 1.0 || v > 1000.0) return c.fail(vat, "version out of range");
                    if (!c.expect(')')) return false;
                    m.version = static_cast<int>(v);
                } else if (g == "goalie") {
                    m.goalie = true;
                    if (!c.expect(')')) return false;
                } else {
                    return c.fail(gat, "expected version or goalie");
                }
            }
            out = m;
            return c.expect(')');
        }
        if (head == "reconnect") {
            Reconnect m;
            std::string_view team;
            if (!c.expectWord(team, "team name")) return false;
            m.team.assign(team);
            if (!readCommandInt(c, m.unum, "uniform number")) return false;
            out = m;
            return c.expect(')');
        }
        return c.fail(at, "only init or reconnect is accepted on the init port");
    }
    if (physics::isModelCommandHead(head)) {
        physics::ModelCommand m;
        if (!physics::readModelCommand(c, head, m)) return false;
        out = std::visit([](const auto& x) -> Command { return x; }, m);
        return true;
    }
    if (head == "change_focus" || head == "pointto") {
        double a = 0, b = 0;
        if (head == "pointto" && c.peekWord() == "off") {
            c.word();
            out = PointToOff{};
            return c.expect(')');
        }
        if (!physics::readNumberPair(c, a, b)) return false;
        if (head == "change_focus") out = ChangeFocus{a, b};
        else out = PointTo{a, b};
        return true;
    }
    if (head == "say") return parseSay(c, out, open);
    if (head == "change_view") {
        ChangeView m;
        c.skipSpace();
        const std::size_t wat = c.tokenPos();
        const std::string_view w = c.word();
        if (w == "narrow") m.width = ViewWidth::Narrow;
        else if (w == "normal") m.width = ViewWidth::Normal;
        else if (w == "wide") m.width = ViewWidth::Wide;
        else return c.fail(wat, "expected narrow/normal/wide");
        if (!c.next(')')) {
            c.skipSpace();
            const std::size_t qat = c.tokenPos();
            const std::string_view q = c.word();
            if (q == "high") m.quality = ViewQuality::High;
            else if (q == "low") m.quality = ViewQuality::Low;
            else return c.fail(qat, "expected high/low");
        }
        out = m;
        return c.expect(')');
    }
    if (head == "attentionto") {
        c.skipSpace();
        const std::size_t tat = c.tokenPos();
        const std::string_view w = c.word();
        if (w == "off") {
            out = AttentionToOff{};
            return c.expect(')');
        }
        if (!isTeamSide(w) && (!isLexStr(w) || w == "on" || w == "true" || w == "false"))
            return c.fail(tat, "expected a team");
        AttentionTo m;
        m.team.assign(w);
        if (!readCommandInt(c, m.unum, "uniform number")) return false;
        out = m;
        return c.expect(')');
    }
    if (head == "ear") {
        Ear m;
        if (!c.expect('(')) return false;
        c.skipSpace();
        const std::size_t oat = c.tokenPos();
        const std::string_view w = c.word();
        if (w == "on") m.on = true;
        else if (w == "off") m.on = false;
        else return c.fail(oat, "expected on/off");
        for (int k = 0; k < 2 && !c.next(')'); ++k) {
            c.skipSpace();
            const std::size_t xat = c.tokenPos();
            const std::string_view x = c.word();
            const bool mode = x == "partial" || x == "complete" || x == "p" || x == "c";
            if (mode && m.mode.empty()) {
                m.mode.assign(x);
            } else if (k == 0 && !mode && (isTeamSide(x) || isLexStr(x))) {
                m.team.assign(x);
            } else {
                return c.fail(xat, "expected a team or partial/complete");
            }
        }
        out = m;
        return c.expect(')') && c.expect(')');
    }
    if (head == "compression") {
        Compression m;
        if (!readCommandInt(c, m.level, "compression level")) return false;
        out = m;
        return c.expect(')');
    }
    if (head == "clang") {
        ClangVersion m;
        if (!c.expect('(') || !c.expectKeyword("ver") ||
            !readCommandInt(c, m.min, "clang min") || !readCommandInt(c, m.max, "clang max") ||
            !c.expect(')'))
            return false;
        out = m;
        return c.expect(')');
    }
    auto bare = [&](auto cmd) {
        out = cmd;
        return c.expect(')');
    };
    if (head == "done") return bare(Done{});
    if (head == "bye") return bare(Bye{});
    if (head == "sense_body") return bare(SenseBodyRequest{});
    if (head == "score") return bare(ScoreRequest{});
    if (head == "synch_see") return bare(SynchSee{});
    if (head == "gaussian_see") return bare(GaussianSee{});
    return c.fail(at, head.empty() ? "expected a command name"
                                   : "unknown command '" + std::string(head) + "'");
}

}  // namespace

std::string formatNumber(double value) {
    std::string s;
    appendNumber(s, value);
    return s;
}

void appendCommand(std::string& out, const Command& command) {
    std::visit(
        Overloaded{
            [&](const physics::NoCommand&) {},
            [&](const physics::Dash& d) {
                out += "(dash ";
                appendNumber(out, d.power);
                if (d.dir_deg != 0.0) {
                    out += ' ';
                    appendNumber(out, d.dir_deg);
                }
                out += ')';
            },
            [&](const physics::BipedalDash& b) {
                out += "(dash";
                if (b.left) appendLeg(out, 'l', *b.left);
                if (b.right) appendLeg(out, 'r', *b.right);
                out += ')';
            },
            [&](const physics::Turn& t) {
                out += "(turn ";
                appendNumber(out, t.moment_deg);
                out += ')';
            },
            [&](const physics::Kick& k) {
                out += "(kick ";
                appendNumber(out, k.power);
                out += ' ';
                appendNumber(out, k.dir_deg);
                out += ')';
            },
            [&](const physics::Tackle& t) {
                out += "(tackle ";
                appendNumber(out, t.dir_deg);
                if (t.foul) out += " on";
                out += ')';
            },
            [&](const physics::Catch& k) {
                out += "(catch ";
                appendNumber(out, k.dir_deg);
                out += ')';
            },
            [&](const physics::Move& m) {
                out += "(move ";
                appendNumber(out, m.x);
                out += ' ';
                appendNumber(out, m.y);
                out += ')';
            },
            [&](const TurnNeck& t) {
                out += "(turn_neck ";
                appendNumber(out, t.moment_deg);
                out += ')';
            },
            [&](const ChangeView& v) {
                out += "(change_view ";
                out += widthName(v.width);
                if (v.quality) out += *v.quality == ViewQuality::High ? " high" : " low";
                out += ')';
            },
            [&](const ChangeFocus& f) {
                out += "(change_focus ";
                appendNumber(out, f.dist);
                out += ' ';
                appendNumber(out, f.dir_deg);
                out += ')';
            },
            [&](const Say& s) {
                out += s.quoted ? "(say \"" : "(say ";
                out += s.message;
                out += s.quoted ? "\")" : ")";
            },
            [&](const AttentionTo& a) {
                out += "(attentionto ";
                out += a.team;
                out += ' ';
                out += std::to_string(a.unum);
                out += ')';
            },
            [&](const AttentionToOff&) { out += "(attentionto off)"; },
            [&](const PointTo& p) {
                out += "(pointto ";
                appendNumber(out, p.dist);
                out += ' ';
                appendNumber(out, p.dir_deg);
                out += ')';
            },
            [&](const PointToOff&) { out += "(pointto off)"; },
            [&](const Done&) { out += "(done)"; },
            [&](const Bye&) { out += "(bye)"; },
            [&](const Init& i) {
                out += "(init ";
                out += i.team;
                out += " (version ";
                out += std::to_string(i.version);
                out += ')';
                if (i.goalie) out += " (goalie)";
                out += ')';
            },
            [&](const Reconnect& r) {
                out += "(reconnect ";
                out += r.team;
                out += ' ';
                out += std::to_string(r.unum);
                out += ')';
            },
            [&](const SenseBodyRequest&) { out += "(sense_body)"; },
            [&](const ScoreRequest&) { out += "(score)"; },
            [&](const SynchSee&) { out += "(synch_see)"; },
            [&](const GaussianSee&) { out += "(gaussian_see)"; },
            [&](const Ear& e) {
                out += e.on ? "(ear (on" : "(ear (off";
                if (!e.team.empty()) {
                    out += ' ';
                    out += e.team;
                }
                if (!e.mode.empty()) {
                    out += ' ';
                    out += e.mode;
                }
                out += "))";
            },
            [&](const Compression& c) {
                out += "(compression ";
                out += std::to_string(c.level);
                out += ')';
            },
            [&](const ClangVersion& v) {
                out += "(clang (ver ";
                out += std::to_string(v.min);
                out += ' ';
                out += std::to_string(v.max);
                out += "))";
            },
        },
        command);
}

std::string toString(const Command& command) {
    std::string s;
    appendCommand(s, command);
    return s;
}

std::string serializeCommands(std::span<const Command> commands) {
    std::string s;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        appendCommand(s, commands[i]);
        // An unquoted say runs to the last ')' reachable through say characters, and those
        // include ' ' and '(': "(say a)(kick 1 2)" is one say. A tab is whitespace to the
        // server's lexer ([ \t\n]+) but not a say character, so it ends the message where
        // it ended when parsed.
        const auto* say = std::get_if<Say>(&commands[i]);
        if (say != nullptr && !say->quoted && i + 1 < commands.size()) s += '\t';
    }
    return s;
}

std::string serializeCommands(const physics::PlayerCommands& commands) {
    std::string s;
    std::visit([&](const auto& body) { appendCommand(s, Command{body}); }, commands.body);
    if (commands.turn_neck_deg) appendCommand(s, TurnNeck{*commands.turn_neck_deg});
    return s;
}

Result<std::vector<Command>> parseCommands(std::string_view text, CommandGrammar grammar) {
    sexp::Cursor c(sexp::trimMessage(text));
    std::vector<Command> out;
    c.skipSpace();
    if (c.atEnd()) {
        return rc2d::Error::at(0, "empty command text");
    }
    while (!c.atEnd()) {
        Command cmd;
        if (!parseOne(c, cmd, grammar)) return detail::errorOf(c, "malformed command");
        out.push_back(std::move(cmd));
        c.skipSpace();
    }
    return out;
}

Result<Command> parseCommand(std::string_view text, CommandGrammar grammar) {
    sexp::Cursor c(sexp::trimMessage(text));
    Command cmd;
    if (!parseOne(c, cmd, grammar) || !c.expectEnd()) return detail::errorOf(c, "malformed command");
    return cmd;
}

}  // namespace rc2d::net
