// SPDX-License-Identifier: MIT
// Command value objects: exact wire text, and the real commands sent in the stream captures
// round-trip; the server's own replies decide which of them are well-formed.
#include "net/protocol/commands.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include "transcripts.h"

namespace rc2d::net {
namespace {

TEST(Commands, ExactWireText) {
    using namespace physics;
    EXPECT_EQ(toString(Dash{80, 0}), "(dash 80)");
    EXPECT_EQ(toString(Dash{70, -45}), "(dash 70 -45)");
    EXPECT_EQ(toString(Dash{100, 12.4}), "(dash 100 12.4)");
    EXPECT_EQ(toString(BipedalDash{Dash{100, 0}, Dash{50, -30}}), "(dash (l 100 0) (r 50 -30))");
    EXPECT_EQ(toString(BipedalDash{Dash{100, 0}, std::nullopt}), "(dash (l 100 0))");
    EXPECT_EQ(toString(BipedalDash{std::nullopt, Dash{20, 90}}), "(dash (r 20 90))");
    EXPECT_EQ(toString(Turn{-33.7}), "(turn -33.7)");
    EXPECT_EQ(toString(Kick{55, -67.4}), "(kick 55 -67.4)");
    EXPECT_EQ(toString(Tackle{40, false}), "(tackle 40)");
    EXPECT_EQ(toString(Tackle{50, true}), "(tackle 50 on)");
    EXPECT_EQ(toString(Catch{0}), "(catch 0)");
    EXPECT_EQ(toString(Move{-12, 3}), "(move -12 3)");
    EXPECT_EQ(toString(TurnNeck{-45}), "(turn_neck -45)");
    EXPECT_EQ(toString(ChangeView{ViewWidth::Narrow, ViewQuality::High}),
              "(change_view narrow high)");
    EXPECT_EQ(toString(ChangeView{ViewWidth::Wide, std::nullopt}), "(change_view wide)");
    EXPECT_EQ(toString(ChangeFocus{2, 5}), "(change_focus 2 5)");
    EXPECT_EQ(toString(Say{"a1_94", false}), "(say a1_94)");
    EXPECT_EQ(toString(Say{"quoted msg"}), "(say \"quoted msg\")");
    EXPECT_EQ(toString(AttentionTo{"our", 2}), "(attentionto our 2)");
    EXPECT_EQ(toString(AttentionToOff{}), "(attentionto off)");
    EXPECT_EQ(toString(PointTo{10, 30}), "(pointto 10 30)");
    EXPECT_EQ(toString(PointToOff{}), "(pointto off)");
    EXPECT_EQ(toString(Done{}), "(done)");
    EXPECT_EQ(toString(Bye{}), "(bye)");
    EXPECT_EQ(toString(Init{"TeamA", 19, false}), "(init TeamA (version 19))");
    EXPECT_EQ(toString(Init{"TeamA", 19, true}), "(init TeamA (version 19) (goalie))");
    EXPECT_EQ(toString(Reconnect{"TeamA", 7}), "(reconnect TeamA 7)");
    EXPECT_EQ(toString(Ear{false, "opp", "partial"}), "(ear (off opp partial))");
    EXPECT_EQ(toString(ClangVersion{7, 8}), "(clang (ver 7 8))");
    EXPECT_EQ(toString(NoCommand{}), "");
    PlayerCommands pc;
    pc.body = Kick{100, 0};
    pc.turn_neck_deg = 30.0;
    EXPECT_EQ(serializeCommands(pc), "(kick 100 0)(turn_neck 30)");
}

TEST(Commands, NumbersAreShortestAndLexable) {
    EXPECT_EQ(formatNumber(-40.0), "-40");
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(-0.0), "-0");
    EXPECT_EQ(formatNumber(1e-5), "1e-05");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "0");
    EXPECT_EQ(formatNumber(std::nan("")), "0");
    // Shortest round-trip: parsing the text gives the same double back.
    for (double v : {0.1 + 0.2, 1.0 / 3.0, -179.99999999, 6.39889e-17}) {
        const auto r = parseCommand("(turn " + formatNumber(v) + ")");
        ASSERT_TRUE(r.ok()) << formatNumber(v);
        EXPECT_EQ(std::get<physics::Turn>(*r).moment_deg, v);
    }
}

/// Replaces every number token by its canonical form, so "-40.0" compares equal to "-40".
std::string canonicalNumbers(const std::string& s) {
    static const std::regex num(R"((^|[ (])([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)(?=[ )]|$))");
    std::string out;
    auto it = std::sregex_iterator(s.begin(), s.end(), num);
    std::size_t last = 0;
    for (; it != std::sregex_iterator(); ++it) {
        const auto& m = *it;
        out += s.substr(last, m.position(2) - last);
        out += formatNumber(std::stod(m[2].str()));
        last = m.position(2) + m.length(2);
    }
    out += s.substr(last);
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

TEST(Commands, SentCommandsRoundTripAndServerRepliesDecideWellFormedness) {
    for (const std::string v : {"v19", "v16"}) {
        // The texts the server answered with (error illegal_command_form).
        std::set<std::pair<int, std::string>> rejected;  // (cycle, text)
        for (const auto& l : testing::readLines("stream/" + v + "_malformed.jsonl")) {
            const auto j = nlohmann::json::parse(l);
            bool err = false;
            for (const auto& r : j["replies"]) err |= r.get<std::string>() == "(error illegal_command_form)";
            if (err)
                for (const auto& s : j["sent"])
                    rejected.insert({j["cycle"].get<int>(), s.get<std::string>()});
        }
        ASSERT_GE(rejected.size(), 14u);
        int round_trips = 0, refused = 0;
        for (const auto& l : testing::readLines("stream/" + v + "_sent.jsonl")) {
            const auto j = nlohmann::json::parse(l);
            const std::string text = j["text"].get<std::string>();
            const bool on_init_port = j["note"] == "init";
            const auto grammar = on_init_port ? CommandGrammar::InitPort : CommandGrammar::Player;
            const auto r = parseCommands(text, grammar);
            if (text == "(dash 1e400)") {
                // The server lexes it and takes +inf; rc2d refuses non-finite numbers.
                EXPECT_FALSE(r.ok());
                continue;
            }
            const int cycle = j["cycle"].is_null() ? -1 : j["cycle"].get<int>();
            if (rejected.count({cycle, text})) {
                EXPECT_FALSE(r.ok()) << v << ": the server rejected " << text;
                if (!r.ok()) { EXPECT_LE(r.error().pos, text.size()); }
                ++refused;
                continue;
            }
            ASSERT_TRUE(r.ok()) << v << ": " << text << ": " << r.error().describe();
            const std::string again = serializeCommands(*r);
            EXPECT_EQ(again, canonicalNumbers(text)) << text;
            const auto r2 = parseCommands(again, grammar);
            ASSERT_TRUE(r2.ok()) << again;
            EXPECT_EQ(*r2, *r) << again;
            ++round_trips;
        }
        EXPECT_GT(round_trips, 200);
        EXPECT_GE(refused, 14);
    }
}

TEST(Commands, GrammarDetails) {
    // The unquoted say is one lexer token running to the last ')' (player_command_tok.lpp).
    auto r = parseCommands("(say hi)(dash 50)");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->size(), 1u);
    EXPECT_EQ(std::get<Say>((*r)[0]).message, "hi)(dash 50");
    r = parseCommands("(say \"hi\")(dash 50)");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->size(), 2u);
    // Bipedal legs in either order, each at most once.
    EXPECT_TRUE(parseCommand("(dash (r 10 0) (l 20 0))").ok());
    EXPECT_FALSE(parseCommand("(dash (l 10 0) (l 20 0))").ok());
    // REAL needs digits after the point; ".5" is fine.
    EXPECT_FALSE(parseCommand("(turn 1.)").ok());
    EXPECT_TRUE(parseCommand("(turn .5)").ok());
    EXPECT_TRUE(parseCommand("(tackle 30 false)").ok());
    EXPECT_FALSE(parseCommand("(tackle 30 maybe)").ok());
    EXPECT_TRUE(parseCommand("(ear (off opp partial))").ok());
    EXPECT_TRUE(parseCommand("(ear (on))").ok());
    EXPECT_TRUE(parseCommand("(init TeamA (version 19) (goalie))", CommandGrammar::InitPort).ok());
    EXPECT_FALSE(parseCommand("(dash 10)", CommandGrammar::InitPort).ok());
    const auto bad = parseCommand("(kick 10 x)");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().pos, 9u);
}

// The fuzzer's round-trip invariant (fuzz/protocol_fuzzer.cpp): parse, serialise, parse again
// gives the same commands.
void expectRoundTrip(std::string_view text) {
    const auto first = parseCommands(text);
    if (!first.ok()) return;  // refused input has nothing to round-trip
    const std::string again = serializeCommands(*first);
    const auto back = parseCommands(again);
    ASSERT_TRUE(back.ok()) << again << ": " << back.error().describe();
    EXPECT_EQ(*back, *first) << "re-serialised as: " << again;
}

TEST(Commands, UnquotedSayWithParenthesesBeforeMoreCommandsRoundTrips) {
    // The fuzzer's finding (issue 14): each unquoted say ends at the last ')' before a '\r',
    // which is not a say character; re-serialised with no separator, the first say swallowed
    // every command after it.
    const std::string text =
        "(say 1 ((f t) 71.5 2) ((f p 28) (kick 70 -13\r\r\r)(kick -40 134130) (kick 70 -13\r\r\r)"
        "(kick -70 1\r\r)(say 2 ((f r t) 71.5 2)";
    const auto r = parseCommands(text);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const std::vector<Command> expected{Say{"1 ((f t) 71.5 2) ((f p 28", false},
                                        physics::Kick{70, -13},
                                        physics::Kick{-40, 134130},
                                        physics::Kick{70, -13},
                                        physics::Kick{-70, 1},
                                        Say{"2 ((f r t) 71.5 2", false}};
    EXPECT_EQ(*r, expected);
    EXPECT_EQ(serializeCommands(*r),
              "(say 1 ((f t) 71.5 2) ((f p 28)\t(kick 70 -13)(kick -40 134130)(kick 70 -13)"
              "(kick -70 1)(say 2 ((f r t) 71.5 2)");
    expectRoundTrip(text);
    // The short form of the same thing, and a quoted say (no separator needed).
    const std::vector<Command> two{Say{"a) (b", false}, physics::Dash{50, 0}};
    EXPECT_EQ(serializeCommands(two), "(say a) (b)\t(dash 50)");
    const auto back = parseCommands(serializeCommands(two));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, two);
    EXPECT_EQ(serializeCommands(std::vector<Command>{Say{"x"}, physics::Dash{50, 0}}), "(say \"x\")(dash 50)");
}

TEST(Commands, EveryFuzzCorpusFileRoundTrips) {
    // fuzz/corpus holds the fuzzer's past findings; scripts/fuzz_protocol.sh adds them to the
    // seed corpus, and here each one must satisfy the invariant in the plain build.
    const std::filesystem::path dir = std::filesystem::path(RC2D_SOURCE_DIR) / "fuzz" / "corpus";
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        std::ifstream f(e.path(), std::ios::binary);
        const std::string text{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
        SCOPED_TRACE(e.path().filename().string());
        expectRoundTrip(text);
        ++files;
    }
    EXPECT_GE(files, 1);
}

}  // namespace
}  // namespace rc2d::net
