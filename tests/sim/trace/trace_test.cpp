// SPDX-License-Identifier: MIT
// The trace reader: commands as the server keeps them, errors with line numbers, handshakes.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "sim/trace/trace.h"

namespace rc2d::trace {
namespace {

physics::PlayerCommands cmds(std::vector<std::string> t) {
    auto r = parseCommands(t);
    if (!r) {
        ADD_FAILURE() << r.message();
        return {};
    }
    return *r;
}

TEST(TraceReader, CommandsFirstBodyCommandAndFirstTurnNeckWin) {
    auto c = cmds({"(dash 50)", "(turn 30)", "(turn_neck 15)", "(turn_neck 40)"});
    ASSERT_TRUE(std::holds_alternative<physics::Dash>(c.body));
    EXPECT_EQ(std::get<physics::Dash>(c.body), (physics::Dash{50, 0}));  // (dash P) == (dash P 0)
    ASSERT_TRUE(c.turn_neck_deg);
    EXPECT_DOUBLE_EQ(*c.turn_neck_deg, 15.0);
    auto b = cmds({"(dash (r 80 -30) (l 100 0))"});
    ASSERT_TRUE(std::holds_alternative<physics::BipedalDash>(b.body));
    const auto& bd = std::get<physics::BipedalDash>(b.body);
    EXPECT_EQ(bd.left, (physics::Dash{100, 0}));
    EXPECT_EQ(bd.right, (physics::Dash{80, -30}));
    auto t = cmds({"(tackle 45 on)"});
    EXPECT_EQ(std::get<physics::Tackle>(t.body), (physics::Tackle{45, true}));
    EXPECT_FALSE(parseCommands({"(kick 10)"}).ok());
}

TEST(TraceReader, MalformedCommandsAreErrors) {
    // Commands the model ignores are skipped, but only when they are one balanced command.
    EXPECT_TRUE(parseCommands({"(say \"a)b\")", "(change_view wide high)"}).ok());
    for (const char* bad : {"", "dash 10", "(dash 10", "(dash 10) (turn 5)", "(turn x)",
                            "(turn 1e400)", "(kick 10 (20))", "(dash (l 10 0) (l 20 0))",
                            "(dash (x 10 0))", "(dash (l 10))", "(say \"a)", "(change_view (wide)",
                            "(turn_neck 10 20)", "(tackle 10 on 3)", "(move 1)"}) {
        const auto r = parseCommands({bad});
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_NE(r.message().find(bad), std::string::npos) << bad;
    }
}

TEST(TraceReader, BadLineIsReportedWithItsNumber) {
    const std::string path = ::testing::TempDir() + "/rc2d_bad_trace.jsonl";
    {
        std::ifstream good(std::string(RC2D_TEST_DATA_DIR) + "/physics/noisefree.jsonl");
        std::ofstream out(path);
        std::string line;
        for (int i = 0; i < 2 && std::getline(good, line); ++i) out << line << "\n";
        out << "{\"scenario\": \"x\", \"before\": {}}\n";
    }
    auto r = loadTrace(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().line, 3u);
    std::remove(path.c_str());
}

TEST(TraceReader, HandshakeGivesTheEighteenTypesAndTheNoiseFreeSettings) {
    auto h = loadHandshake(std::string(RC2D_TEST_DATA_DIR) + "/physics/noisefree_player_handshake.txt");
    ASSERT_TRUE(h.ok());
    const auto& hs = *h;
    ASSERT_EQ(hs.types.size(), 18u);
    EXPECT_DOUBLE_EQ(hs.server.ball_rand, 0.0);
    EXPECT_TRUE(hs.server.team_actuator_noise);
    EXPECT_DOUBLE_EQ(hs.server.prand_factor_l, 0.0);
    // Verbatim from the handshake: (player_type (id 1)(player_speed_max 1.05)(stamina_inc_max 49.9988)
    // (player_decay 0.459309)(inertia_moment 6.48271)(dash_power_rate 0.00516687) ...
    EXPECT_DOUBLE_EQ(hs.types[1].stamina_inc_max, 49.9988);
    EXPECT_DOUBLE_EQ(hs.types[1].player_decay, 0.459309);
    EXPECT_DOUBLE_EQ(hs.types[1].dash_power_rate, 0.00516687);
    EXPECT_DOUBLE_EQ(hs.types[17].kickable_margin, 0.654944);
}

}  // namespace
}  // namespace rc2d::trace
