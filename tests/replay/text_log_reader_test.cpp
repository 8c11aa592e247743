// SPDX-License-Identifier: MIT
// The text log reader against the cut-down real match (.rcl) and hand-made broken files.
#include <gtest/gtest.h>

#include <string>

#include "replay/text_log.h"

namespace rc2d::replay {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/replay/";

template <typename T>
const T* as(const physics::PlayerCommands& c) {
    return std::get_if<T>(&c.body);
}

TEST(TextLogReader, ReadsTheCutDownRealMatch) {
    TextLog r_value;
    const auto r = readTextLog(kDir + "match_880_1110.rcl.gz", r_value);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const TextLog& log = r_value;
    ASSERT_FALSE(log.cycles.empty());
    EXPECT_EQ(log.cycles.front().time, 880);
    EXPECT_EQ(log.cycles.back().time, 1110);
    // 880,0: all 22 players sent a command line (grep -c).
    EXPECT_EQ(log.cycles.front().players.size(), 22u);
    // "880,0  Recv HELIOS_A_5: (dash 82.242)(turn_neck 52)(attentionto our 11)(done)"
    const auto* a5 = log.find(880, 0, "HELIOS_A", 5);
    ASSERT_NE(a5, nullptr);
    const auto e5 = a5->effective(false);
    ASSERT_NE(as<physics::Dash>(e5), nullptr);
    EXPECT_DOUBLE_EQ(as<physics::Dash>(e5)->power, 82.242);
    EXPECT_DOUBLE_EQ(as<physics::Dash>(e5)->dir_deg, 0.0);
    EXPECT_EQ(e5.turn_neck_deg, 52.0);
    EXPECT_TRUE(a5->done);
    // A say message with a ')' inside the quotes must not break the parse:
    // "880,0  Recv HELIOS_A_2: (turn -0.111)(turn_neck 39)(...)(done)(say "ReZebUc)h8")"
    const auto* a2 = log.find(880, 0, "HELIOS_A", 2);
    ASSERT_NE(a2, nullptr);
    EXPECT_EQ(a2->unparsed, 0);
    ASSERT_NE(as<physics::Turn>(a2->effective(false)), nullptr);
    EXPECT_DOUBLE_EQ(as<physics::Turn>(a2->effective(false))->moment_deg, -0.111);
    // "923,1  Recv HELIOS_A_11: (move -15 0)(turn_neck 0)(change_view wide)(done)"
    const auto* m = log.find(923, 1, "HELIOS_A", 11);
    ASSERT_NE(m, nullptr);
    ASSERT_NE(as<physics::Move>(m->effective(true)), nullptr);
    EXPECT_EQ(as<physics::Move>(m->effective(true))->x, -15.0);
    // Outside the modes that allow moving, the move neither acts nor takes the body slot.
    EXPECT_NE(as<physics::NoCommand>(m->effective(false)), nullptr);
    EXPECT_EQ(log.find(923, 1, "HELIOS_A", 12), nullptr);
    EXPECT_EQ(log.find(5000, 0, "HELIOS_A", 1), nullptr);
    // (referee goal_l_1) is announced at 923,0.
    bool goal = false;
    for (const auto& e : log.referee) goal |= e.time == 923 && e.message == "goal_l_1";
    EXPECT_TRUE(goal);
    EXPECT_GT(log.other_lines, 0u);  // coach lines
}

TEST(TextLogReader, ParsesEveryBodyCommandForm) {
    PlayerCycleCommands c;
    parsePlayerMessage("(kick 100 17.9636)(tackle -9 on)(catch -10.6199)(dash 50 -90)"
                       "(dash (l 100 0) (r 80 45))(turn_neck -0)(turn_neck 20)"
                       "(pointto 3 4)(say \"a(b\")(done)",
                       c);
    EXPECT_EQ(c.unparsed, 0);
    ASSERT_EQ(c.body.size(), 5u);
    EXPECT_EQ(std::get<physics::Kick>(c.body[0]), (physics::Kick{100, 17.9636}));
    EXPECT_EQ(std::get<physics::Tackle>(c.body[1]), (physics::Tackle{-9, true}));
    EXPECT_EQ(std::get<physics::Catch>(c.body[2]), (physics::Catch{-10.6199}));
    EXPECT_EQ(std::get<physics::Dash>(c.body[3]), (physics::Dash{50, -90}));
    const auto& bd = std::get<physics::BipedalDash>(c.body[4]);
    EXPECT_EQ(bd.left, (physics::Dash{100, 0}));
    EXPECT_EQ(bd.right, (physics::Dash{80, 45}));
    ASSERT_EQ(c.turn_necks.size(), 2u);
    EXPECT_EQ(c.effective(false).turn_neck_deg, 0.0);  // the first turn_neck counts
    EXPECT_TRUE(c.done);
    // The first body command takes the slot.
    const auto eff = c.effective(false);
    EXPECT_NE(std::get_if<physics::Kick>(&eff.body), nullptr);
}

TEST(TextLogReader, CountsBadCommandsAndResynchronises) {
    PlayerCycleCommands c;
    parsePlayerMessage("(dash)(turn abc)(kick 10 20)", c);
    EXPECT_EQ(c.unparsed, 2);
    ASSERT_EQ(c.body.size(), 1u);
    EXPECT_EQ(std::get<physics::Kick>(c.body[0]), (physics::Kick{10, 20}));
}

TEST(TextLogReader, MissingStampNamesTheLineAndKeepsEarlierCycles) {
    TextLog r_value;
    const auto r = readTextLog(kDir + "bad_stamp.rcl", r_value);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().line, 41u);
    EXPECT_NE(r.error().message.find("TIME,STOPPAGE"), std::string::npos);
    EXPECT_FALSE(r_value.cycles.empty());
    EXPECT_EQ(r_value.cycles.front().time, 880);
}

TEST(TextLogReader, TruncatedGzipKeepsTheCompleteLines) {
    TextLog r_value;
    const auto r = readTextLog(kDir + "truncated.rcl.gz", r_value);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("truncated gzip"), std::string::npos);
    EXPECT_GT(r.error().line, 1000u);
    EXPECT_GT(r_value.player_lines, 1000u);
    EXPECT_EQ(r_value.player_lines + r_value.other_lines + r_value.referee.size(),
              r.error().line.value_or(0) - 1);
}

}  // namespace
}  // namespace rc2d::replay
