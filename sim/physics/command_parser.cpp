// SPDX-License-Identifier: MIT
// The model's commands in rcssserver 19.0.0's player command grammar
// (player_command_parser.ypp) and lexer (player_command_tok.lpp).
#include "sim/physics/command_parser.h"

#include <string>
#include <type_traits>

namespace rc2d::physics {
namespace {

bool digits(std::string_view s, std::size_t& i) {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > start;
}

/// The lexer's number patterns: INT [+-]?[0-9]+, REAL [+-]?[0-9]*\.[0-9]+, EXP (REAL|INT)[eE]INT.
bool isLexNumber(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const bool int_part = digits(s, i);
    if (i < s.size() && s[i] == '.') {
        ++i;
        if (!digits(s, i)) return false;
    } else if (!int_part) {
        return false;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!digits(s, i)) return false;
    }
    return i == s.size();
}

bool isLexInt(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    return digits(s, i) && i == s.size();
}

bool readDash(sexp::Cursor& c, ModelCommand& out) {
    if (c.next('(')) {  // bipedal: (dash (l P D) (r P D)), either order, each leg at most once
        BipedalDash b;
        while (c.next('(')) {
            c.expect('(');
            const std::size_t at = c.tokenPos();
            const std::string_view leg = c.word();
            Dash d;
            if (!readCommandNumber(c, d.power, "leg power") ||
                !readCommandNumber(c, d.dir_deg, "leg direction") || !c.expect(')'))
                return false;
            if (leg == "l" || leg == "left") {
                if (b.left) return c.fail(at, "left leg given twice");
                b.left = d;
            } else if (leg == "r" || leg == "right") {
                if (b.right) return c.fail(at, "right leg given twice");
                b.right = d;
            } else {
                return c.fail(at, "expected leg l or r");
            }
        }
        out = b;
        return c.expect(')');
    }
    Dash d;
    if (!readCommandNumber(c, d.power, "dash power")) return false;
    if (!c.next(')') && !readCommandNumber(c, d.dir_deg, "dash direction")) return false;
    out = d;
    return c.expect(')');
}

bool readTackle(sexp::Cursor& c, ModelCommand& out) {
    Tackle m;
    if (!readCommandNumber(c, m.dir_deg, "tackle direction")) return false;
    if (!c.next(')')) {
        const std::size_t at = c.tokenPos();
        const std::string_view w = c.word();
        if (w == "on" || w == "true") m.foul = true;
        else if (w == "off" || w == "false") m.foul = false;
        else return c.fail(at, "expected on/off/true/false");
    }
    out = m;
    return c.expect(')');
}

}  // namespace

bool readCommandNumber(sexp::Cursor& c, double& out, const char* what) {
    const std::size_t at = c.tokenPos();
    const std::string_view w = c.word();
    if (!isLexNumber(w)) return c.fail(at, std::string("expected a number (") + what + ")");
    // Values the lexer accepts but that overflow (1e400) are refused here: rc2d never sends
    // a non-finite value (the server would take it as +-inf).
    if (!sexp::parseDouble(w, out))
        return c.fail(at, std::string("number out of range (") + what + ")");
    return true;
}

bool readCommandInt(sexp::Cursor& c, int& out, const char* what) {
    const std::size_t at = c.tokenPos();
    const std::string_view w = c.word();
    if (!isLexInt(w) || !sexp::parseInt(w, out))
        return c.fail(at, std::string("expected an integer (") + what + ")");
    return true;
}

bool readNumberPair(sexp::Cursor& c, double& first, double& second) {
    return readCommandNumber(c, first, "first argument") &&
           readCommandNumber(c, second, "second argument") && c.expect(')');
}

bool isModelCommandHead(std::string_view h) {
    return h == "dash" || h == "turn" || h == "kick" || h == "tackle" || h == "catch" ||
           h == "move" || h == "turn_neck";
}

bool readModelCommand(sexp::Cursor& c, std::string_view head, ModelCommand& out) {
    if (head == "dash") return readDash(c, out);
    if (head == "tackle") return readTackle(c, out);
    double a = 0.0;
    double b = 0.0;
    if (head == "turn" || head == "turn_neck" || head == "catch") {
        const char* what = head == "turn" ? "turn moment" : head == "catch" ? "catch direction"
                                                                              : "neck moment";
        if (!readCommandNumber(c, a, what) || !c.expect(')')) return false;
        if (head == "turn") out = Turn{a};
        else if (head == "catch") out = Catch{a};
        else out = TurnNeck{a};
        return true;
    }
    if (head == "kick" || head == "move") {
        if (!readNumberPair(c, a, b)) return false;
        if (head == "kick") out = Kick{a, b};
        else out = Move{a, b};
        return true;
    }
    return c.fail("not a command of the model: '" + std::string(head) + "'");
}

std::optional<BodyCommand> bodyCommandOf(const ModelCommand& command) {
    return std::visit(
        [](const auto& m) -> std::optional<BodyCommand> {
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, TurnNeck>) {
                return std::nullopt;
            } else {
                return BodyCommand{m};
            }
        },
        command);
}

}  // namespace rc2d::physics
