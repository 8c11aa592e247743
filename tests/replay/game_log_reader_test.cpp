// SPDX-License-Identifier: MIT
// The game log reader against a cut-down piece of a real rcssserver 19 match (ULG6) and
// hand-made variants: the same frames in the v5 and v4 layouts of serializermonitor.cpp, and
// broken files. Expected values are read off the log text by eye.
#include <gtest/gtest.h>

#include <string>

#include "replay/game_log.h"

namespace rc2d::replay {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/replay/";
constexpr auto L = physics::Side::Left;
constexpr auto R = physics::Side::Right;

TEST(GameLogReader, ReadsTheCutDownRealMatch) {
    GameLog r_value;
    const auto r = readGameLog(kDir + "match_880_1110.rcg.gz", r_value);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const GameLog& log = r_value;
    EXPECT_EQ(log.version, 6);
    EXPECT_EQ(log.team_l, "HELIOS_A");
    EXPECT_EQ(log.team_r, "HELIOS_B");
    ASSERT_EQ(log.types.size(), 18u);
    EXPECT_TRUE(log.has_server_param);
    EXPECT_EQ(log.player_params.random_seed, 1797060774);
    EXPECT_DOUBLE_EQ(log.server.ball_decay, 0.94);
    // 231 cycles 880..1110, plus 50 frozen shows after the goal at 923 and 30 after each of
    // the two foul_charge calls at 965 and 1084 (uniq -c of the show times): 341 show lines.
    ASSERT_EQ(log.frames.size(), 341u);
    const Frame& f0 = log.frames.front();
    EXPECT_EQ(f0.time, 880);
    EXPECT_EQ(f0.stoppage, 0);
    EXPECT_EQ(f0.mode, PlayMode::PlayOn);
    EXPECT_DOUBLE_EQ(f0.ball.pos.x, 19.0189);
    EXPECT_DOUBLE_EQ(f0.ball.pos.y, -3.5464);
    EXPECT_DOUBLE_EQ(f0.ball.vel.x, 0.6994);
    EXPECT_DOUBLE_EQ(f0.ball.vel.y, 0.1332);
    ASSERT_EQ(f0.players.size(), 22u);
    const PlayerFrame* g = f0.find(L, 1);
    ASSERT_NE(g, nullptr);
    EXPECT_TRUE(g->goalie());
    EXPECT_EQ(g->type, 0);
    EXPECT_EQ(g->state, 0x9u);
    EXPECT_DOUBLE_EQ(g->pos.x, -50.1811);
    EXPECT_DOUBLE_EQ(g->body_deg, -90.081);
    EXPECT_DOUBLE_EQ(g->neck_deg, 90.0);
    EXPECT_DOUBLE_EQ(g->view_width_deg, 180.0);
    EXPECT_EQ(g->capacity, 126039.0);
    const PlayerFrame* p2 = f0.find(L, 2);
    ASSERT_NE(p2, nullptr);
    EXPECT_FALSE(p2->goalie());
    EXPECT_EQ(p2->type, 9);
    EXPECT_DOUBLE_EQ(p2->stamina, 6669.35);
    EXPECT_DOUBLE_EQ(p2->effort, 0.895516);
    EXPECT_EQ(p2->attention_side, L);
    EXPECT_EQ(p2->attention_unum, 11);
    EXPECT_EQ(p2->n_counts, 12);
    EXPECT_EQ(p2->counts[1], 410);  // dash count
    EXPECT_NE(f0.find(R, 11), nullptr);
}

TEST(GameLogReader, NumbersStoppageCyclesAndTracksModeAndScore) {
    GameLog r_value;
    const auto r = readGameLog(kDir + "match_880_1110.rcg.gz", r_value);
    ASSERT_TRUE(r.ok());
    int shows_923 = 0;
    for (std::size_t i = 0; i < r_value.frames.size(); ++i) {
        const Frame& f = r_value.frames[i];
        if (f.time < 923) {
            EXPECT_EQ(f.score_l, 0);
            EXPECT_EQ(f.mode, PlayMode::PlayOn);
        }
        if (f.time == 923) {
            EXPECT_EQ(f.stoppage, shows_923);
            EXPECT_EQ(f.mode, PlayMode::AfterGoalL);
            EXPECT_EQ(f.score_l, 1);
            ++shows_923;
        }
        if (f.time == 924) {
            EXPECT_EQ(f.stoppage, 0);
            EXPECT_EQ(f.mode, PlayMode::KickOffR);
        }
        if (i > 0 && f.time > r_value.frames[i - 1].time) {
            EXPECT_EQ(f.stoppage, 0);
        }
    }
    // after_goal_wait is 50 cycles: the goal step plus 50 frozen steps.
    EXPECT_EQ(shows_923, 51);
}

// The same three frames written in the three text layouts must give the same state, except
// for what a version does not record (v4: no capacity; v4/v5: no focus point, 11 counts).
TEST(GameLogReader, ReadsVersions4And5LikeVersion6) {
    GameLog r6_value;
    const auto r6 = readGameLog(kDir + "v6_short.rcg", r6_value);
    GameLog r5_value;
    const auto r5 = readGameLog(kDir + "v5_short.rcg", r5_value);
    GameLog r4_value;
    const auto r4 = readGameLog(kDir + "v4_short.rcg", r4_value);
    ASSERT_TRUE(r6.ok()) << r6.error().describe();
    ASSERT_TRUE(r5.ok()) << r5.error().describe();
    ASSERT_TRUE(r4.ok()) << r4.error().describe();
    EXPECT_EQ(r6_value.version, 6);
    EXPECT_EQ(r5_value.version, 5);
    EXPECT_EQ(r4_value.version, 4);
    ASSERT_EQ(r6_value.frames.size(), 3u);
    ASSERT_EQ(r5_value.frames.size(), 3u);
    ASSERT_EQ(r4_value.frames.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const Frame& a = r6_value.frames[i];
        for (const GameLog* other : {&r5_value, &r4_value}) {
            const Frame& b = other->frames[i];
            EXPECT_EQ(a.time, b.time);
            EXPECT_EQ(a.ball.pos, b.ball.pos);
            ASSERT_EQ(a.players.size(), b.players.size());
            for (std::size_t k = 0; k < a.players.size(); ++k) {
                EXPECT_EQ(a.players[k].pos, b.players[k].pos);
                EXPECT_EQ(a.players[k].vel, b.players[k].vel);
                EXPECT_EQ(a.players[k].body_deg, b.players[k].body_deg);
                EXPECT_EQ(a.players[k].stamina, b.players[k].stamina);
                EXPECT_EQ(a.players[k].type, b.players[k].type);
                EXPECT_EQ(b.players[k].n_counts, 11);
            }
        }
        EXPECT_TRUE(r5_value.frames[i].players[0].capacity.has_value());
        EXPECT_FALSE(r4_value.frames[i].players[0].capacity.has_value());
    }
    // The hand-made v4 file has l2 pointing at (10.5, -3.25) in its second frame.
    const PlayerFrame* p = r4_value.frames[1].find(L, 2);
    ASSERT_NE(p, nullptr);
    ASSERT_TRUE(p->point_to.has_value());
    EXPECT_EQ(*p->point_to, Vec2(10.5, -3.25));
    EXPECT_FALSE(r4_value.frames[0].find(L, 2)->point_to.has_value());
}

TEST(GameLogReader, BadNumberNamesTheLineAndKeepsEarlierFrames) {
    GameLog r_value;
    const auto r = readGameLog(kDir + "bad_value.rcg", r_value);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().line, 25u);
    EXPECT_NE(r.error().message.find("ball"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().describe().find("bad_value.rcg:25:"), std::string::npos);
    EXPECT_EQ(r_value.frames.size(), 1u);
    EXPECT_EQ(r_value.types.size(), 18u);
}

TEST(GameLogReader, LineCutInTheMiddleIsAnErrorOnThatLine) {
    GameLog r_value;
    const auto r = readGameLog(kDir + "truncated_line.rcg", r_value);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().line, 26u);
    EXPECT_EQ(r_value.frames.size(), 2u);
}

TEST(GameLogReader, TruncatedGzipKeepsTheCompleteLines) {
    GameLog r_value;
    const auto r = readGameLog(kDir + "truncated.rcg.gz", r_value);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("truncated gzip"), std::string::npos) << r.error().message;
    // zcat of this file yields 23 complete lines: the header, no show.
    EXPECT_EQ(r.error().line, 24u);
    EXPECT_EQ(r_value.types.size(), 18u);
    EXPECT_TRUE(r_value.frames.empty());
}

TEST(GameLogReader, RejectsNonLogsAndMissingFiles) {
    GameLog r_value;
    const auto r = readGameLog(kDir + "not_a_log.rcg", r_value);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().line, 1u);
    GameLog m_value;
    const auto m = readGameLog(kDir + "no_such_file.rcg", m_value);
    ASSERT_FALSE(m.ok());
    EXPECT_FALSE(m.error().line.has_value());
}

TEST(GameLogReader, ShowLineErrorsGiveTheColumn) {
    Frame f;
    const auto err = parseShowLine("(show 5 ((b) 1 2 3 4) ((l 12) 0 0x1 0 0 0 0 0 0", 6, f);
    ASSERT_FALSE(err.ok());
    EXPECT_NE(err.message().find("uniform number"), std::string::npos) << err.message();
    EXPECT_NE(err.message().find("column"), std::string::npos);
    EXPECT_TRUE(parseShowLine("(show 5 ((b) 1 2 3 4))", 6, f).ok());
    EXPECT_EQ(f.time, 5);
    EXPECT_TRUE(f.players.empty());
}

}  // namespace
}  // namespace rc2d::replay
