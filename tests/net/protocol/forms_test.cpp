// SPDX-License-Identifier: MIT
// Message forms that the captures do not contain, written from the server's serializers
// (serializerplayerstdv7/v8.cpp, initsenderplayer.cpp, referee.cpp) and the fact sheet.
#include <gtest/gtest.h>

#include "net/protocol/parser.h"

namespace rc2d::net {
namespace {

template <typename T>
T as(std::string_view text) {
    const auto r = parseServerMessage(text);
    EXPECT_TRUE(r.ok()) << text << ": " << (r.ok() ? "" : r.error().describe());
    if (!r.ok() || !std::holds_alternative<T>(*r)) {
        ADD_FAILURE() << "wrong kind: " << text;
        return T{};
    }
    return std::get<T>(*r);
}

TEST(Forms, HearPartialCoachAndClang) {
    auto h = as<Hear>("(hear 12 our 3)");  // serializeAllyAudioPartial
    EXPECT_EQ(h.sender, HearSender::Teammate);
    EXPECT_TRUE(h.partial);
    EXPECT_EQ(h.unum, 3);
    h = as<Hear>("(hear 12 opp)");
    EXPECT_EQ(h.sender, HearSender::Opponent);
    EXPECT_TRUE(h.partial);
    h = as<Hear>("(hear 40 online_coach_left \"go left\")");
    EXPECT_EQ(h.sender, HearSender::OnlineCoachLeft);
    EXPECT_EQ(h.message, "go left");
    h = as<Hear>("(hear 40 online_coach_right (info (6000 (true) \"MSG\")))");
    EXPECT_EQ(h.sender, HearSender::OnlineCoachRight);
    EXPECT_EQ(h.message, "(info (6000 (true) \"MSG\"))");
    h = as<Hear>("(hear 41 coach \"x(y)\")");
    EXPECT_EQ(h.sender, HearSender::Coach);
    EXPECT_EQ(h.message, "x(y)");
    h = as<Hear>("(hear 7 -12.5 our 4 \"a b\")");
    EXPECT_DOUBLE_EQ(*h.dir_deg, -12.5);
    EXPECT_EQ(h.message, "a b");
}

TEST(Forms, RefereeMessages) {
    struct Case {
        std::string text;
        RefereeMessage::Kind kind;
        PlayMode mode;
        std::optional<Side> side;
        int unum, score;
        Card card;
    };
    using K = RefereeMessage::Kind;
    const std::vector<Case> cases = {
        {"kick_off_l", K::PlayMode, PlayMode::KickOffL, Side::Left, 0, 0, Card::None},
        {"goal_kick_r", K::PlayMode, PlayMode::GoalKickR, Side::Right, 0, 0, Card::None},
        {"drop_ball", K::PlayMode, PlayMode::DropBall, std::nullopt, 0, 0, Card::None},
        {"indirect_free_kick_l", K::PlayMode, PlayMode::IndFreeKickL, Side::Left, 0, 0, Card::None},
        {"illegal_defense_r", K::PlayMode, PlayMode::IllegalDefenseR, Side::Right, 0, 0, Card::None},
        {"goal_l_2", K::Goal, PlayMode::AfterGoalL, Side::Left, 0, 2, Card::None},
        {"goal_r_10", K::Goal, PlayMode::AfterGoalR, Side::Right, 0, 10, Card::None},
        {"yellow_card_l_5", K::Card, PlayMode::Unknown, Side::Left, 5, 0, Card::Yellow},
        {"red_card_r_11", K::Card, PlayMode::Unknown, Side::Right, 11, 0, Card::Red},
        {"foul_r", K::Foul, PlayMode::Unknown, Side::Right, 0, 0, Card::None},
        {"half_time", K::HalfTime, PlayMode::Unknown, std::nullopt, 0, 0, Card::None},
        {"time_up", K::TimeUp, PlayMode::Unknown, std::nullopt, 0, 0, Card::None},
        {"time_extended", K::TimeExtended, PlayMode::Unknown, std::nullopt, 0, 0, Card::None},
        {"penalty_winner_l", K::PenaltyWinner, PlayMode::Unknown, Side::Left, 0, 0, Card::None},
        {"penalty_draw", K::PenaltyDraw, PlayMode::Unknown, std::nullopt, 0, 0, Card::None},
        {"something_new", K::Other, PlayMode::Unknown, std::nullopt, 0, 0, Card::None},
    };
    for (const auto& c : cases) {
        const auto h = as<Hear>("(hear 100 referee " + c.text + ")");
        ASSERT_TRUE(h.referee.has_value()) << c.text;
        EXPECT_EQ(h.referee->kind, c.kind) << c.text;
        EXPECT_EQ(h.referee->play_mode, c.mode) << c.text;
        EXPECT_EQ(h.referee->side, c.side) << c.text;
        EXPECT_EQ(h.referee->unum, c.unum) << c.text;
        EXPECT_EQ(h.referee->score, c.score) << c.text;
        EXPECT_EQ(h.referee->card, c.card) << c.text;
        EXPECT_EQ(h.referee->text, c.text);
    }
}

TEST(Forms, ConnectionReplies) {
    auto i = as<InitReply>("(reconnect r play_on)");
    EXPECT_TRUE(i.reconnect);
    EXPECT_EQ(i.side, Side::Right);
    EXPECT_EQ(i.play_mode, PlayMode::PlayOn);
    i = as<InitReply>("(init r 11 kick_off_l)");
    EXPECT_EQ(i.unum, 11);
    EXPECT_EQ(i.play_mode, PlayMode::KickOffL);
    auto c = as<ChangePlayerType>("(change_player_type 4 12)");
    EXPECT_EQ(c.unum, 4);
    EXPECT_EQ(c.type, 12);
    c = as<ChangePlayerType>("(change_player_type 9)");
    EXPECT_FALSE(c.type.has_value());
    c = as<ChangePlayerType>("(change_player_type r 1 goalie)");
    EXPECT_TRUE(c.goalie);
    EXPECT_EQ(c.side, Side::Right);
    EXPECT_EQ(as<Error>("(error no team with name Foo)").what, "no team with name Foo");
    EXPECT_EQ(as<Warning>("(warning compression_unsupported)").what, "compression_unsupported");
    const auto ok = as<Ok>("(ok compression 0)");
    EXPECT_EQ(ok.what, "compression");
    EXPECT_EQ(ok.args, "0");
    EXPECT_TRUE(std::holds_alternative<Think>(*parseServerMessage("(think)")));
}

}  // namespace
}  // namespace rc2d::net
