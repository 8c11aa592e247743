// SPDX-License-Identifier: MIT
// Field-by-field checks of real captured messages against values read off them by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "net/protocol/parser.h"
#include "transcripts.h"

namespace rc2d::net {
namespace {

/// The first line of a capture file that starts with `prefix`.
std::string lineStarting(const std::string& rel, const std::string& prefix) {
    for (const auto& l : testing::readLines(rel))
        if (l.rfind(prefix, 0) == 0) return l;
    ADD_FAILURE() << "no line starting with " << prefix << " in " << rel;
    return {};
}

template <typename T>
T parseAs(const std::string& text) {
    const auto r = parseServerMessage(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    if (!r.ok() || !std::holds_alternative<T>(*r)) {
        ADD_FAILURE() << "wrong message kind for " << text;
        return T{};
    }
    return std::get<T>(*r);
}

TEST(HandValues, SeeWithAPlayerV19Cycle2) {
    // (see 2 ((f c) 12.4 19 0 0) ((f r t) 74.4 3) ... ((b) 3.7 -1 0 0)
    //  ((p "TeamB" 1) 24.5 15 0 0 33 33) ((l t) 68.7 33))
    const auto s = parseAs<See>(lineStarting("stream/v19_recv.txt", "(see 2 "));
    EXPECT_EQ(s.time, 2);
    ASSERT_EQ(s.landmarks.size(), 13u);
    EXPECT_EQ(s.landmarks[0].name, "f c");
    EXPECT_FALSE(s.landmarks[0].is_goal);
    EXPECT_DOUBLE_EQ(*s.landmarks[0].obs.dist, 12.4);
    EXPECT_DOUBLE_EQ(s.landmarks[0].obs.dir_deg, 19);
    EXPECT_DOUBLE_EQ(*s.landmarks[0].obs.dist_change, 0);
    EXPECT_DOUBLE_EQ(*s.landmarks[0].obs.dir_change, 0);
    EXPECT_EQ(s.landmarks[1].name, "f r t");
    EXPECT_FALSE(s.landmarks[1].obs.dist_change.has_value());
    EXPECT_EQ(s.landmarks[2].name, "f g r t");
    EXPECT_EQ(s.landmarks[5].name, "f t r 10");
    EXPECT_DOUBLE_EQ(*s.landmarks[5].obs.dist, 47.5);
    EXPECT_DOUBLE_EQ(s.landmarks[5].obs.dir_deg, -30);
    EXPECT_EQ(s.landmarks[12].name, "f r t 30");
    ASSERT_TRUE(s.ball.has_value());
    EXPECT_FALSE(s.ball->close);
    EXPECT_DOUBLE_EQ(*s.ball->obs.dist, 3.7);
    EXPECT_DOUBLE_EQ(s.ball->obs.dir_deg, -1);
    EXPECT_DOUBLE_EQ(*s.ball->obs.dist_change, 0);
    ASSERT_EQ(s.players.size(), 1u);
    const auto& p = s.players[0];
    EXPECT_EQ(p.team, "TeamB");
    EXPECT_EQ(p.unum, 1);
    EXPECT_FALSE(p.goalie);
    EXPECT_FALSE(p.close);
    EXPECT_DOUBLE_EQ(*p.obs.dist, 24.5);
    EXPECT_DOUBLE_EQ(p.obs.dir_deg, 15);
    EXPECT_DOUBLE_EQ(*p.obs.dist_change, 0);
    EXPECT_DOUBLE_EQ(*p.obs.dir_change, 0);
    EXPECT_DOUBLE_EQ(*p.body_deg, 33);
    EXPECT_DOUBLE_EQ(*p.head_deg, 33);
    EXPECT_FALSE(p.pointing_deg.has_value());
    EXPECT_FALSE(p.tackling);
    EXPECT_FALSE(p.kicking);
    ASSERT_EQ(s.lines.size(), 1u);
    EXPECT_EQ(s.lines[0].which, 't');
    EXPECT_DOUBLE_EQ(*s.lines[0].obs.dist, 68.7);
    EXPECT_DOUBLE_EQ(s.lines[0].obs.dir_deg, 33);
}

TEST(HandValues, SeeV19Cycle3ChangesAndTeamOnlyPlayer) {
    // ((f c) 11.9 20 -0.238 0.4) ... ((b) 3 -1 -0.18 0) ((p "TeamB") 22.2 15) ((l t) 68 33)
    const auto s = parseAs<See>(lineStarting("stream/v19_recv.txt", "(see 3 "));
    EXPECT_DOUBLE_EQ(*s.landmarks[0].obs.dist_change, -0.238);
    EXPECT_DOUBLE_EQ(*s.landmarks[0].obs.dir_change, 0.4);
    EXPECT_DOUBLE_EQ(*s.ball->obs.dist, 3);
    EXPECT_DOUBLE_EQ(*s.ball->obs.dist_change, -0.18);
    ASSERT_EQ(s.players.size(), 1u);
    EXPECT_EQ(s.players[0].team, "TeamB");
    EXPECT_FALSE(s.players[0].unum.has_value());
    EXPECT_FALSE(s.players[0].body_deg.has_value());
    EXPECT_FALSE(s.players[0].obs.dist_change.has_value());
    EXPECT_DOUBLE_EQ(*s.players[0].obs.dist, 22.2);
    EXPECT_DOUBLE_EQ(*s.lines[0].obs.dist, 68);
}

TEST(HandValues, SeeGaussianNegativeZeroAndCloseForms) {
    // After (gaussian_see): ((f c b) 16.8688 56 -0 -0)
    const auto s = parseAs<See>(lineStarting("stream/v19_recv.txt", "(see 339 "));
    EXPECT_EQ(s.landmarks[0].name, "f c b");
    EXPECT_DOUBLE_EQ(*s.landmarks[0].obs.dist, 16.8688);
    EXPECT_EQ(*s.landmarks[0].obs.dist_change, 0.0);
    EXPECT_TRUE(std::signbit(*s.landmarks[0].obs.dist_change));
    EXPECT_TRUE(std::signbit(*s.landmarks[0].obs.dir_change));
    // v16 low quality: ((P) 3 180) close player and direction-only objects.
    const auto v16 = parseAs<See>(lineStarting("stream/v16_recv.txt", "(see 0 ((f r t) 55.7 3)"));
    bool close_player = false;
    for (const auto& p : v16.players)
        if (p.close) {
            close_player = true;
            EXPECT_DOUBLE_EQ(*p.obs.dist, 3);
            EXPECT_DOUBLE_EQ(p.obs.dir_deg, 180);
            EXPECT_FALSE(p.team.has_value());
        }
    EXPECT_TRUE(close_player);
}

TEST(HandValues, SenseBodyV19Cycle13EveryField) {
    // (sense_body 13 (view_mode high narrow) (stamina 7865 1 130105) (speed 0.26 -30)
    //  (head_angle 29) (kick 1) (dash 8) (turn 3) (say 1) (turn_neck 1) (catch 0) (move 1)
    //  (change_view 1) (change_focus 0) (arm (movable 4) (expires 19) (target 9.7 33) (count 1))
    //  (focus (target l 2) (count 1)) (tackle (expires 0) (count 0)) (collision none)
    //  (foul (charged 0) (card none)) (focus_point 0 0))
    const auto b = parseAs<SenseBody>(lineStarting("stream/v19_recv.txt", "(sense_body 13 "));
    EXPECT_EQ(b.time, 13);
    EXPECT_EQ(b.view_quality, ViewQuality::High);
    EXPECT_EQ(b.view_width, ViewWidth::Narrow);
    EXPECT_DOUBLE_EQ(b.stamina, 7865);
    EXPECT_DOUBLE_EQ(b.effort, 1);
    EXPECT_DOUBLE_EQ(*b.capacity, 130105);
    EXPECT_DOUBLE_EQ(b.speed, 0.26);
    EXPECT_DOUBLE_EQ(b.speed_dir_deg, -30);
    EXPECT_DOUBLE_EQ(b.head_angle_deg, 29);
    EXPECT_EQ(b.kick_count, 1);
    EXPECT_EQ(b.dash_count, 8);
    EXPECT_EQ(b.turn_count, 3);
    EXPECT_EQ(b.say_count, 1);
    EXPECT_EQ(b.turn_neck_count, 1);
    EXPECT_EQ(b.catch_count, 0);
    EXPECT_EQ(b.move_count, 1);
    EXPECT_EQ(b.change_view_count, 1);
    EXPECT_EQ(b.change_focus_count, 0);
    EXPECT_EQ(b.arm.movable, 4);
    EXPECT_EQ(b.arm.expires, 19);
    EXPECT_DOUBLE_EQ(b.arm.target_dist, 9.7);
    EXPECT_DOUBLE_EQ(b.arm.target_dir_deg, 33);
    EXPECT_EQ(b.arm.count, 1);
    EXPECT_EQ(b.focus.side, Side::Left);
    EXPECT_EQ(b.focus.unum, 2);
    EXPECT_EQ(b.focus.count, 1);
    EXPECT_EQ(b.tackle.expires, 0);
    EXPECT_EQ(b.tackle.count, 0);
    ASSERT_TRUE(b.collision.has_value());
    EXPECT_FALSE(b.collision->ball || b.collision->player || b.collision->post);
    ASSERT_TRUE(b.foul.has_value());
    EXPECT_EQ(b.foul->charged, 0);
    EXPECT_EQ(b.foul->card, Card::None);
    ASSERT_TRUE(b.focus_point.has_value());
    EXPECT_DOUBLE_EQ(b.focus_point->dist, 0);
    EXPECT_DOUBLE_EQ(b.focus_point->dir_deg, 0);
}

TEST(HandValues, SenseBodyCollisionTackleAndV16Form) {
    // (sense_body 91 ... (collision (ball)) ... (focus_point 4 10))
    const auto b = parseAs<SenseBody>(lineStarting("stream/v19_recv.txt", "(sense_body 91 "));
    EXPECT_TRUE(b.collision->ball);
    EXPECT_FALSE(b.collision->player);
    EXPECT_DOUBLE_EQ(b.focus_point->dist, 4);
    EXPECT_DOUBLE_EQ(b.focus_point->dir_deg, 10);
    EXPECT_FALSE(b.focus.side.has_value());
    EXPECT_EQ(b.focus.count, 4);
    // v16 has no change_focus and no focus_point.
    const auto v16 = parseAs<SenseBody>(lineStarting("stream/v16_recv.txt", "(sense_body 0 "));
    EXPECT_FALSE(v16.change_focus_count.has_value());
    EXPECT_FALSE(v16.focus_point.has_value());
    EXPECT_TRUE(v16.foul.has_value());
}

TEST(HandValues, HearRefereeSelfTeammateOpponent) {
    auto h = parseAs<Hear>(lineStarting("stream/v19_recv.txt", "(hear 0 referee"));
    EXPECT_EQ(h.time, 0);
    EXPECT_EQ(h.sender, HearSender::Referee);
    EXPECT_EQ(h.message, "play_on");
    ASSERT_TRUE(h.referee.has_value());
    EXPECT_EQ(h.referee->kind, RefereeMessage::Kind::PlayMode);
    EXPECT_EQ(h.referee->play_mode, PlayMode::PlayOn);

    h = parseAs<Hear>(lineStarting("stream/v19_recv.txt", "(hear 4 "));  // -98 our 2 "mate3"
    EXPECT_EQ(h.sender, HearSender::Teammate);
    EXPECT_DOUBLE_EQ(*h.dir_deg, -98);
    EXPECT_EQ(h.unum, 2);
    EXPECT_EQ(h.message, "mate3");
    EXPECT_FALSE(h.partial);

    h = parseAs<Hear>(lineStarting("stream/v19_recv.txt", "(hear 5 "));  // self "a1_4"
    EXPECT_EQ(h.sender, HearSender::Self);
    EXPECT_EQ(h.message, "a1_4");
    EXPECT_FALSE(h.dir_deg.has_value());

    h = parseAs<Hear>(lineStarting("stream/v19_recv.txt", "(hear 6 "));  // 17 opp "opp5"
    EXPECT_EQ(h.sender, HearSender::Opponent);
    EXPECT_DOUBLE_EQ(*h.dir_deg, 17);
    EXPECT_FALSE(h.unum.has_value());
    EXPECT_EQ(h.message, "opp5");
}

TEST(HandValues, RefereeEventsOfTheGoalieCatchRun) {
    bool saw_catch = false;
    for (const auto& m : testing::physicsMessages()) {
        if (m.text != "(hear 9 referee goalie_catch_ball_l)") continue;
        const auto h = parseAs<Hear>(m.text);
        EXPECT_EQ(h.referee->kind, RefereeMessage::Kind::GoalieCatch);
        EXPECT_EQ(h.referee->side, Side::Left);
        saw_catch = true;
        break;
    }
    EXPECT_TRUE(saw_catch);
}

TEST(HandValues, InitParamsAndReplies) {
    auto i = parseAs<InitReply>(lineStarting("handshake/goalie_v19.txt", "(init"));
    EXPECT_EQ(i.side, Side::Left);
    EXPECT_EQ(i.unum, 2);
    EXPECT_EQ(i.play_mode, PlayMode::BeforeKickOff);
    i = parseAs<InitReply>(lineStarting("handshake/online_coach_v19.txt", "(init"));
    EXPECT_TRUE(i.ok_form);
    EXPECT_EQ(i.side, Side::Left);
    i = parseAs<InitReply>(lineStarting("handshake/trainer_v19.txt", "(init"));
    EXPECT_TRUE(i.ok_form);
    EXPECT_FALSE(i.side.has_value());

    const auto sp = parseAs<ServerParamMsg>(lineStarting("handshake/player_v19.txt", "(server_param"));
    EXPECT_EQ(sp.params.port, 27760);
    EXPECT_DOUBLE_EQ(sp.params.ball_decay, 0.94);
    EXPECT_TRUE(sp.unknown.empty());
    const auto pt = parseAs<PlayerTypeMsg>(
        lineStarting("handshake/player_v19.txt", "(player_type (id 17)"));
    EXPECT_EQ(pt.type.id, 17);
    EXPECT_DOUBLE_EQ(pt.type.player_decay, 0.433184);

    const auto ok = parseAs<Ok>(lineStarting("stream/v19_recv.txt", "(ok clang"));
    EXPECT_EQ(ok.what, "clang");
    EXPECT_EQ(ok.args, "(ver 7 8)");
    EXPECT_EQ(parseAs<Error>(lineStarting("stream/v19_recv.txt", "(error")).what,
              "illegal_command_form");
    EXPECT_EQ(parseAs<Warning>(lineStarting("stream/v19_recv.txt", "(warning")).what,
              "message_not_null_terminated");
    const auto sc = parseAs<Score>(lineStarting("stream/v19_recv.txt", "(score"));
    EXPECT_EQ(sc.time, 324);
    EXPECT_EQ(sc.our, 0);
    EXPECT_EQ(sc.opp, 0);
}

TEST(HandValues, FullstateOfAKickRecord) {
    // From physics/noisefree.jsonl (kick, type 0):
    const auto f = parseAs<Fullstate>(
        "(fullstate 1109 (pmode play_on) (vmode high normal) (count 1 585 262 0 0 10 0 0 0) "
        "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) "
        "((b) -7.3263 1.54366 2.14695 1.23954) ((p l 1 0) -10 0 0 0 30 0 (focus_point 0 0) "
        "(stamina 8000 1 1 130600) k))");
    EXPECT_EQ(f.time, 1109);
    EXPECT_EQ(f.play_mode, PlayMode::PlayOn);
    EXPECT_EQ(f.counts.size(), 9u);
    EXPECT_EQ(f.counts[1], 585);
    EXPECT_DOUBLE_EQ(f.ball_x, -7.3263);
    EXPECT_DOUBLE_EQ(f.ball_vy, 1.23954);
    ASSERT_EQ(f.players.size(), 1u);
    EXPECT_EQ(f.players[0].side, Side::Left);
    EXPECT_EQ(f.players[0].unum, 1);
    EXPECT_FALSE(f.players[0].goalie);
    EXPECT_EQ(f.players[0].type, 0);
    EXPECT_DOUBLE_EQ(f.players[0].x, -10);
    EXPECT_DOUBLE_EQ(f.players[0].body_deg, 30);
    EXPECT_DOUBLE_EQ(f.players[0].recovery, 1);
    EXPECT_DOUBLE_EQ(*f.players[0].capacity, 130600);
    EXPECT_TRUE(f.players[0].kicking);
    // The goalie form (p l 1 g 0) and the catch play mode.
    const auto g = parseAs<Fullstate>(
        "(fullstate 10 (pmode goalie_catch_ball_l) (vmode high normal) (count 0 0 0 1 0 0 0 0 0) "
        "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) -44 0 0 0) "
        "((p l 1 g 0) -44.385 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)))");
    EXPECT_EQ(g.play_mode, PlayMode::GoalieCatchBallL);
    EXPECT_TRUE(g.players[0].goalie);
    EXPECT_DOUBLE_EQ(g.players[0].x, -44.385);
}

}  // namespace
}  // namespace rc2d::net
