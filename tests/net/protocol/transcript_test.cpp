// SPDX-License-Identifier: MIT
// Every datagram the real rcssserver 19.0.0 sent in the captures parses without error.
#include <gtest/gtest.h>

#include <map>

#include "net/protocol/parser.h"
#include "transcripts.h"

namespace rc2d::net {
namespace {

const char* kindName(const ServerMessage& m) {
    static const char* names[] = {"init", "server_param", "player_param", "player_type",
                                  "sense_body", "see", "hear", "think", "ok", "error",
                                  "warning", "change_player_type", "score", "fullstate"};
    return names[m.index()];
}

TEST(Transcripts, EveryReceivedLineParses) {
    const auto lines = testing::allReceived();
    ASSERT_GT(lines.size(), 2000u);
    std::map<std::string, int> kinds;
    for (const auto& l : lines) {
        const auto r = parseServerMessage(l.text);
        ASSERT_TRUE(r.ok()) << l.where << ": " << r.error().describe() << "\n  " << l.text;
        kinds[kindName(*r)]++;
        // Parameter messages from every version carry only known keys.
        if (const auto* sp = std::get_if<ServerParamMsg>(&*r)) { EXPECT_TRUE(sp->unknown.empty()); }
        if (const auto* pt = std::get_if<PlayerTypeMsg>(&*r)) { EXPECT_TRUE(pt->unknown.empty()); }
    }
    // Every kind the captures contain was seen (think only occurs in synch mode runs).
    for (const char* k : {"init", "server_param", "player_param", "player_type", "sense_body",
                          "see", "hear", "ok", "error", "warning", "score"})
        EXPECT_GT(kinds[k], 0) << k;
}

TEST(Transcripts, SeeAndSenseBodyFastPathsAgreeWithTheVariantParser) {
    See see;
    SenseBody sb;
    int n = 0;
    for (const auto& l : testing::allReceived()) {
        if (l.text.rfind("(see ", 0) == 0) {
            ASSERT_TRUE(parseSeeInto(l.text, see).ok()) << l.where;
            const auto r = parseServerMessage(l.text);
            ASSERT_TRUE(r.ok());
            const auto& v = std::get<See>(*r);
            EXPECT_EQ(v.landmarks.size(), see.landmarks.size());
            EXPECT_EQ(v.players.size(), see.players.size());
            EXPECT_EQ(v.lines.size(), see.lines.size());
            EXPECT_EQ(v.ball.has_value(), see.ball.has_value());
            ++n;
        } else if (l.text.rfind("(sense_body ", 0) == 0) {
            ASSERT_TRUE(parseSenseBodyInto(l.text, sb).ok()) << l.where;
            ++n;
        }
    }
    EXPECT_GT(n, 1000);
}

TEST(Transcripts, EveryPhysicsFullstateAndRefereeMessageParses) {
    const auto msgs = testing::physicsMessages();
    ASSERT_GT(msgs.size(), 3000u);
    int fullstates = 0;
    for (const auto& m : msgs) {
        const auto r = parseServerMessage(m.text);
        ASSERT_TRUE(r.ok()) << m.where << ": " << r.error().describe() << "\n  " << m.text;
        if (const auto* fs = std::get_if<Fullstate>(&*r)) {
            ++fullstates;
            EXPECT_EQ(fs->players.size(), 1u) << m.where;
            EXPECT_NE(fs->play_mode, PlayMode::Unknown) << m.where << " " << fs->play_mode_name;
        }
    }
    EXPECT_GT(fullstates, 3000);
}

TEST(Transcripts, TrailingNulAndNewlineAreAccepted) {
    // Datagrams end in a NUL; (ok team_names ...) ends in a literal newline (README).
    EXPECT_TRUE(parseServerMessage(std::string("(think)") + '\0').ok());
    EXPECT_TRUE(parseServerMessage("(ok recover)\n").ok());
    EXPECT_TRUE(parseServerMessage(std::string("(ok team_names (team l TeamA))\n") + '\0').ok());
}

}  // namespace
}  // namespace rc2d::net
