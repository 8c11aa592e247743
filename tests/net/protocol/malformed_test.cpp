// SPDX-License-Identifier: MIT
// Malformed server messages give an error value naming the position; never a crash.
#include <gtest/gtest.h>

#include <random>

#include "net/protocol/parser.h"
#include "transcripts.h"

namespace rc2d::net {
namespace {

struct Case {
    std::string text;
    std::size_t pos;
};

TEST(Malformed, ErrorsNameTheBytePosition) {
    const std::vector<Case> cases = {
        {"", 0},
        {"see 0", 0},
        {"(", 1},
        {"()", 1},
        {"(foo 1 2)", 1},
        {"(see)", 4},
        {"(see x)", 5},
        {"(see 3 ((f c) 12.4 19)", 22},           // missing final ')'
        {"(see 3 ((f c) 12.4 abc))", 19},
        {"(see 3 ((x y) 1 2))", 9},               // unknown object
        {"(see 3 ((b) 1 2 3))", 12},              // 3 values for a ball
        {"(see 3 ((b)))", 11},                    // no values
        {"(see 3 ((p \"T\" 1 goalie x) 1 2))", 24},
        {"(see 3 ((p \"T) 1 2))", 11},            // unterminated team string
        {"(see 3 ((l q) 1 2))", 11},
        {"(sense_body 1 (view_mode high huge))", 30},
        {"(sense_body 1 (stamina 8000))", 27},
        {"(sense_body 1 (kick 1.5))", 20},
        {"(sense_body 1 (arm (movable 0) (bogus 1)))", 32},
        {"(hear 5 referee)", 15},
        {"(hear 5 12 them \"x\")", 11},
        {"(hear 5 self \"x)", 13},
        {"(init x 1 play_on)", 6},
        {"(init l 12 play_on)", 10},
        {"(server_param (ball_decay x))", 26},
        {"(score 1 2)", 10},
        {"(think) extra", 8},
        {"(see 1 ((f c) 1e400 0))", 14},          // out of range
        {"(see 1 ((f c) nan 0))", 14},
    };
    for (const auto& c : cases) {
        const auto r = parseServerMessage(c.text);
        ASSERT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(r.error().pos, c.pos) << c.text << " -> " << r.error().describe();
        EXPECT_FALSE(r.error().message.empty());
    }
}

TEST(Malformed, NumbersTheServerPrintsParse) {
    const auto r = parseServerMessage("(see 7 ((b) 6.39889e-17 -0 -0 1.78558e-17) ((f c) -0 0))");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const auto& s = std::get<See>(*r);
    EXPECT_DOUBLE_EQ(*s.ball->obs.dist, 6.39889e-17);
    EXPECT_TRUE(std::signbit(s.ball->obs.dir_deg));
    EXPECT_DOUBLE_EQ(*s.ball->obs.dir_change, 1.78558e-17);
    EXPECT_TRUE(std::signbit(*s.landmarks[0].obs.dist));
}

TEST(Malformed, PlayerFormsFromTheSerializer) {
    // serializeVisualPlayer: D DIR POINT, and the full form with POINT and the t flag.
    const auto r = parseServerMessage(
        "(see 9 ((p \"Opp\") 20.1 -5 45 t) ((p \"Our\" 7 goalie) 5.5 10 0.1 -0.2 30 40 -60 k)"
        " ((P) 1.2 170) ((F) 2 90) ((G) 2.5 -100) ((B) 0.5 33))");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const auto& s = std::get<See>(*r);
    ASSERT_EQ(s.players.size(), 3u);
    EXPECT_DOUBLE_EQ(*s.players[0].pointing_deg, 45);
    EXPECT_TRUE(s.players[0].tackling);
    EXPECT_FALSE(s.players[0].body_deg.has_value());
    EXPECT_TRUE(s.players[1].goalie);
    EXPECT_EQ(s.players[1].unum, 7);
    EXPECT_DOUBLE_EQ(*s.players[1].body_deg, 30);
    EXPECT_DOUBLE_EQ(*s.players[1].head_deg, 40);
    EXPECT_DOUBLE_EQ(*s.players[1].pointing_deg, -60);
    EXPECT_TRUE(s.players[1].kicking);
    EXPECT_TRUE(s.players[2].close);
    ASSERT_EQ(s.landmarks.size(), 2u);
    EXPECT_TRUE(s.landmarks[0].close);
    EXPECT_TRUE(s.landmarks[1].is_goal);
    EXPECT_TRUE(s.ball->close);
    // Long (pre-v7 style) names normalise to the short ones.
    const auto l = parseServerMessage("(see 1 ((flag c t) 1 2) ((goal r) 3 4) ((ball) 1 2) ((line b) 5 6))");
    ASSERT_TRUE(l.ok()) << l.error().describe();
    EXPECT_EQ(std::get<See>(*l).landmarks[0].name, "f c t");
    EXPECT_EQ(std::get<See>(*l).landmarks[1].name, "g r");
    const auto p = parseServerMessage("(see 1 ((player Opp 3) 1 2) ((player \"Our\" 1 goalie) 3 4))");
    ASSERT_TRUE(p.ok()) << p.error().describe();
    EXPECT_EQ(std::get<See>(*p).players[0].team, "Opp");
    EXPECT_EQ(std::get<See>(*p).players[0].unum, 3);
    EXPECT_TRUE(std::get<See>(*p).players[1].goalie);
    const auto h = parseServerMessage("(hear 3 -20 \"hello\")");
    ASSERT_TRUE(h.ok());
    EXPECT_EQ(std::get<Hear>(*h).sender, HearSender::Player);
}

TEST(Malformed, EveryPrefixAndRandomByteFlipsOfRealLinesNeverCrash) {
    // Truncations and random corruptions of real datagrams: each either parses or reports a
    // position inside the text. (The libFuzzer target in fuzz/ explores far more.)
    const auto lines = testing::allReceived();
    std::mt19937 rng(12345);
    std::size_t errors = 0, parsed = 0;
    for (std::size_t i = 0; i < lines.size(); i += 7) {
        const std::string& t = lines[i].text;
        for (std::size_t n = 0; n < t.size(); n += 1 + t.size() / 64) {
            const auto r = parseServerMessage(std::string_view(t).substr(0, n));
            if (r.ok()) {
                ++parsed;
            } else {
                ++errors;
                EXPECT_LE(r.error().pos, n);
            }
        }
        for (int k = 0; k < 8; ++k) {
            std::string m = t;
            if (m.empty()) break;
            const std::size_t at = rng() % m.size();
            m[at] = static_cast<char>("()\" 0-.e\x01xz"[rng() % 12]);
            const auto r = parseServerMessage(m);
            if (!r.ok()) { EXPECT_LE(r.error().pos, m.size()); }
        }
    }
    EXPECT_GT(errors, 1000u);
}

}  // namespace
}  // namespace rc2d::net
