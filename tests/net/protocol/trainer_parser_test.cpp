// SPDX-License-Identifier: MIT
// The trainer's messages: every line of the real v16/v19 trainer captures parses, and hand
// values of a see_global, hears and replies.
#include "net/protocol/trainer_parser.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "net/protocol/trainer_commands.h"
#include "transcripts.h"

namespace rc2d::net {
namespace {

template <typename T>
T parseAs(const std::string& text) {
    const auto r = parseTrainerMessage(text);
    EXPECT_TRUE(r.ok()) << text << ": " << (r.ok() ? "" : r.error().describe());
    if (!r.ok() || !std::holds_alternative<T>(*r)) {
        ADD_FAILURE() << "wrong message kind for " << text;
        return T{};
    }
    return std::get<T>(*r);
}

TEST(TrainerParser, EveryCapturedSeeGlobalParses) {
    for (const char* file : {"stream/v19_trainer_see_global.txt", "stream/v16_trainer_see_global.txt"}) {
        int n = 0;
        SeeGlobal g;
        for (const auto& l : testing::readLines(file)) {
            if (l.empty()) continue;
            const auto err = parseSeeGlobalInto(l, g);
            ASSERT_TRUE(err.ok()) << file << ": " << l << ": " << err.error().describe();
            EXPECT_TRUE(g.has_ball);
            EXPECT_FALSE(g.players.empty());
            ++n;
        }
        EXPECT_GT(n, 100) << file;
    }
}

TEST(TrainerParser, SeeGlobalHandValues) {
    const auto g = parseAs<SeeGlobal>(
        "(see_global 7 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -9.48237 0.0680237 -0.453428 "
        "-0.876058) ((p \"TeamA\" 1) -9.1873 1.26191 0.105084 -0.050198 -33 0 k) "
        "((p \"TeamA\" 2) -20 -8 0 0 0 0) ((p \"TeamB\" 1 goalie) 10.4 -4.1 0 0 -131 15 -3 t f))");
    EXPECT_EQ(g.time, 7);
    EXPECT_DOUBLE_EQ(g.ball_x, -9.48237);
    EXPECT_DOUBLE_EQ(g.ball_vy, -0.876058);
    ASSERT_EQ(g.players.size(), 3u);
    const auto* a1 = g.find("TeamA", 1);
    ASSERT_NE(a1, nullptr);
    EXPECT_DOUBLE_EQ(a1->vx, 0.105084);
    EXPECT_DOUBLE_EQ(a1->body_deg, -33);
    EXPECT_TRUE(a1->kicking);
    EXPECT_FALSE(a1->tackling);
    const auto* b1 = g.find("TeamB", 1);
    ASSERT_NE(b1, nullptr);
    EXPECT_TRUE(b1->goalie);
    EXPECT_DOUBLE_EQ(b1->neck_deg, 15);
    EXPECT_DOUBLE_EQ(*b1->pointing_deg, -3);
    EXPECT_TRUE(b1->tackling);
    EXPECT_TRUE(b1->fouled);
    EXPECT_EQ(g.find("TeamB", 2), nullptr);
    EXPECT_EQ(g.find("TeamC", 1), nullptr);
}

TEST(TrainerParser, HandshakeAndEveryCapturedReplyParse) {
    const auto hs = testing::readLines("handshake/trainer_v19.txt");
    ASSERT_FALSE(hs.empty());
    EXPECT_TRUE(parseAs<InitReply>(hs[0]).ok_form);
    int types = 0;
    for (std::size_t i = 1; i < hs.size(); ++i) {
        const auto r = parseTrainerMessage(hs[i]);
        ASSERT_TRUE(r.ok()) << hs[i].substr(0, 80) << ": " << r.error().describe();
        if (std::holds_alternative<PlayerTypeMsg>(*r)) ++types;
        if (std::holds_alternative<ServerParamMsg>(*r)) {
            EXPECT_DOUBLE_EQ(std::get<ServerParamMsg>(*r).params.ball_decay, 0.94);
        }
    }
    EXPECT_EQ(types, 18);
    for (const char* v : {"v15", "v16", "v18", "v19"}) {
        for (const auto& l :
             testing::readLines(std::string("handshake/trainer_") + v + "_commands.jsonl")) {
            const auto j = nlohmann::json::parse(l);
            for (const auto& reply : j["replies"]) {
                const std::string text = reply.get<std::string>();
                const auto r = parseTrainerMessage(text);
                EXPECT_TRUE(r.ok()) << v << ": " << text << ": "
                                    << (r.ok() ? "" : r.error().describe());
            }
        }
    }
}

TEST(TrainerParser, RepliesKeepTheirText) {
    const auto ok = parseAs<Ok>("(ok change_player_type TeamA 1 3)");
    EXPECT_EQ(ok.what, "change_player_type");
    EXPECT_EQ(ok.args, "TeamA 1 3");
    EXPECT_EQ(parseAs<Error>("(error illegal_command_form)").what, "illegal_command_form");
    EXPECT_EQ(parseAs<Warning>("(warning no_such_player)").what, "no_such_player");
    EXPECT_EQ(parseAs<Ok>("(ok look 3 ((g r) 52.5 0) ((b) 1 2 0 0))").what, "look");
    parseAs<Think>("(think)");
}

TEST(TrainerParser, HearsOfTheRefereeAndOfPlayers) {
    const auto ref = parseAs<TrainerHear>("(hear referee 120 goal_l_1)");
    EXPECT_TRUE(ref.referee);
    EXPECT_EQ(ref.time, 120);
    EXPECT_EQ(ref.message, "goal_l_1");
    ASSERT_TRUE(ref.referee_message.has_value());
    EXPECT_EQ(ref.referee_message->kind, RefereeMessage::Kind::Goal);
    const auto pm = parseAs<TrainerHear>("(hear referee 0 play_on)\n");
    EXPECT_EQ(pm.referee_message->play_mode, PlayMode::PlayOn);
    const auto player = parseAs<TrainerHear>("(hear 104 (p \"TeamA\" 2) \"mate103\")");
    EXPECT_FALSE(player.referee);
    EXPECT_EQ(player.time, 104);
    EXPECT_EQ(player.sender, "(p \"TeamA\" 2)");
    EXPECT_EQ(player.message, "mate103");
    const auto coach = parseAs<TrainerHear>("(hear 5 online_coach_left (info))");
    EXPECT_EQ(coach.sender, "online_coach_left");
    EXPECT_EQ(coach.message, "(info)");
}

TEST(TrainerParser, MalformedMessagesAreErrorsWithPositions) {
    for (const char* bad :
         {"", "(see_global)", "(see_global 3 ((b) 1 2 3))", "(see_global 3 ((p \"T\" 1) 1 2 3 4 5))",
          "(see_global 3 ((b) 1 2 0 0) ((b) 1 2 0 0))", "(see_global 3 ((q) 1 2))",
          "(see_global 3 ((p \"T\" 1) 1 2 3 4 5 6 k 7))", "(hear referee x play_on)",
          "(sense_body 3)", "(see_global 3 ((b) 1 2 0 0)", "(think) x"}) {
        const auto r = parseTrainerMessage(bad);
        EXPECT_FALSE(r.ok()) << bad;
    }
}

TEST(TrainerCommands, SerialiseAsTheServerReadsThem) {
    using namespace trainer;
    EXPECT_EQ(toString(Init{19}), "(init (version 19))");
    EXPECT_EQ(toString(Eye{true}), "(eye on)");
    EXPECT_EQ(toString(Ear{false}), "(ear off)");
    EXPECT_EQ(toString(ChangeMode{"play_on"}), "(change_mode play_on)");
    EXPECT_EQ(toString(MoveBall{1.5, -2.25, std::nullopt, std::nullopt}),
              "(move (ball) 1.5000000000 -2.2500000000)");
    // Five numbers with a velocity (X Y DIR VX VY); the four-number form is an illegal form.
    EXPECT_EQ(toString(MoveBall{1.5, -2.25, 0.5, -0.25}),
              "(move (ball) 1.5000000000 -2.2500000000 0 0.5000000000 -0.2500000000)");
    EXPECT_EQ(toString(MovePlayer{"TeamA", 1, -10, 5, 45, 0.1, -0.0}),
              "(move (player TeamA 1) -10.0000000000 5.0000000000 45.0000000000 0.1000000000 "
              "0.0000000000)");
    EXPECT_EQ(toString(trainer::ChangePlayerType{"TeamA", 1, 3}), "(change_player_type TeamA 1 3)");
    EXPECT_EQ(toString(Recover{}), "(recover)");
    EXPECT_EQ(toString(Look{}), "(look)");
    EXPECT_EQ(toString(Done{}), "(done)");
    EXPECT_EQ(toString(MoveBall{1.23456789012345, 0, std::nullopt, std::nullopt}),
              "(move (ball) 1.2345678901 0.0000000000)");
}

}  // namespace
}  // namespace rc2d::net
