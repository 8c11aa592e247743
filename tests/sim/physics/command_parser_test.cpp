// SPDX-License-Identifier: MIT
// The one reader of the model's commands (the protocol, trace and text-log readers all use it).
#include "sim/physics/command_parser.h"

#include <gtest/gtest.h>

#include <string>

namespace rc2d::physics {
namespace {

/// Reads "(head args...)" whole; the error text ("" on success).
std::string read(std::string_view text, ModelCommand& out) {
    sexp::Cursor c(text);
    std::string_view head;
    if (!c.expect('(') || !c.expectWord(head, "a command") ||
        !(isModelCommandHead(head) ? readModelCommand(c, head, out) : c.fail("unknown")) ||
        !c.expectEnd())
        return c.error() ? c.error()->message + " at " + std::to_string(c.error()->pos.value_or(0)) : "?";
    return "";
}

ModelCommand ok(std::string_view text) {
    ModelCommand m;
    const std::string err = read(text, m);
    EXPECT_EQ(err, "") << text;
    return m;
}

TEST(CommandParser, ReadsEveryModelCommand) {
    EXPECT_EQ(ok("(dash 100 30)"), ModelCommand(Dash{100, 30}));
    EXPECT_EQ(ok("(dash -50)"), ModelCommand(Dash{-50, 0}));  // (dash P) == (dash P 0)
    EXPECT_EQ(ok("(dash (r 80 -30) (left 100 0))"),
              ModelCommand(BipedalDash{Dash{100, 0}, Dash{80, -30}}));
    EXPECT_EQ(ok("(turn 30)"), ModelCommand(Turn{30}));
    EXPECT_EQ(ok("(turn_neck -45.5)"), ModelCommand(TurnNeck{-45.5}));
    EXPECT_EQ(ok("(kick 1e2 .5)"), ModelCommand(Kick{100, 0.5}));
    EXPECT_EQ(ok("(tackle 45 on)"), ModelCommand(Tackle{45, true}));
    EXPECT_EQ(ok("(tackle 45 false)"), ModelCommand(Tackle{45, false}));
    EXPECT_EQ(ok("(tackle +10)"), ModelCommand(Tackle{10, false}));
    EXPECT_EQ(ok("(catch -90)"), ModelCommand(Catch{-90}));
    EXPECT_EQ(ok("( move -10 5 )"), ModelCommand(Move{-10, 5}));
    EXPECT_TRUE(isModelCommandHead("turn_neck"));
    EXPECT_FALSE(isModelCommandHead("say"));
    EXPECT_FALSE(bodyCommandOf(TurnNeck{10}).has_value());
    EXPECT_EQ(bodyCommandOf(Turn{10}), std::optional<BodyCommand>(Turn{10}));
}

TEST(CommandParser, MalformedCommandsAreErrorsWithTheirPosition) {
    struct Case {
        std::string_view text;
        std::string_view error;
    };
    const Case cases[] = {
        {"(dash)", "expected a number (dash power) at 5"},
        {"(dash 10 20 30)", "expected ')' at 12"},
        {"(dash 1.)", "expected a number (dash power) at 6"},  // the lexer's REAL needs digits
        {"(dash 0x10)", "expected a number (dash power) at 6"},
        {"(turn 1e400)", "number out of range (turn moment) at 6"},
        {"(turn nan)", "expected a number (turn moment) at 6"},
        {"(kick 10)", "expected a number (second argument) at 8"},
        {"(dash (l 10 0) (l 20 0))", "left leg given twice at 16"},
        {"(dash (x 10 0))", "expected leg l or r at 7"},
        {"(dash (l 10))", "expected a number (leg direction) at 11"},
        {"(tackle 10 maybe)", "expected on/off/true/false at 11"},
        {"(tackle 10 on 3)", "expected ')' at 14"},
        {"(move 1", "expected a number (second argument) at 7"},
        {"(turn_neck 10", "expected ')' but the message ended at 13"},
        {"(turn 10) x", "unexpected text after the message at 10"},
    };
    for (const auto& k : cases) {
        ModelCommand m;
        EXPECT_EQ(read(k.text, m), k.error) << k.text;
    }
}

TEST(CommandParser, NumbersFollowTheCommandLexer) {
    for (const char* good : {"0", "-3", "+3", "3.25", "-.5", "1e5", "1.5E-3", "2e+2"}) {
        sexp::Cursor c(good);
        double v = 0.0;
        EXPECT_TRUE(readCommandNumber(c, v, "x")) << good;
    }
    for (const char* bad : {"", "-", "1.", ".", "1e", "e5", "1.5.2", "inf", "1,5"}) {
        sexp::Cursor c(bad);
        double v = 0.0;
        EXPECT_FALSE(readCommandNumber(c, v, "x")) << bad;
        EXPECT_TRUE(c.failed()) << bad;
    }
    sexp::Cursor i("12 1.0");
    int n = 0;
    EXPECT_TRUE(readCommandInt(i, n, "unum"));
    EXPECT_EQ(n, 12);
    EXPECT_FALSE(readCommandInt(i, n, "unum"));  // an integral real is no INT here
    EXPECT_EQ(i.error()->message, "expected an integer (unum)");
}

}  // namespace
}  // namespace rc2d::physics
