// SPDX-License-Identifier: MIT
// The online coach's protocol logic (agent/coach.*): recorded handshake messages and
// hand-written replies in, the commands it would send out.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <spdlog/sinks/null_sink.h>

#include "agent/coach.h"
#include "team/formation.h"

namespace rc2d::agent {
namespace {

std::shared_ptr<spdlog::logger> quiet() {
    return std::make_shared<spdlog::logger>("coach-test", std::make_shared<spdlog::sinks::null_sink_mt>());
}

// The parameter and type messages a real rcssserver 19 sent in a recorded session (a player's
// handshake; the online coach gets the same three kinds of message).
std::vector<std::string> recordedHandshake() {
    std::ifstream in(std::string(RC2D_SOURCE_DIR) + "/tests/data/agent/fullstate_session.rec");
    std::vector<std::string> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("R (server_param", 0) == 0 || line.rfind("R (player_param", 0) == 0 ||
            line.rfind("R (player_type", 0) == 0)
            out.push_back(line.substr(2));
    }
    return out;
}

CoachSession makeSession(bool assign = true) {
    return CoachSession("rc2d", team::rolesOf(team::Formation::defaultFormation()), assign, quiet());
}

// Feeds the init reply and the handshake; returns everything the coach sent in reply.
std::vector<std::string> connect(CoachSession& s) {
    std::vector<std::string> sent;
    for (const auto& c : s.handle(std::string("(init l ok)") + '\0')) sent.push_back(c);
    for (const auto& m : recordedHandshake())
        for (const auto& c : s.handle(m)) sent.push_back(c);
    return sent;
}

std::vector<std::string> substitutions(const std::vector<std::string>& sent) {
    std::vector<std::string> out;
    for (const auto& c : sent)
        if (c.rfind("(change_player_type ", 0) == 0) out.push_back(c);
    return out;
}

TEST(CoachSession, SubstitutesEveryRoleOnceAllTypesAreKnown) {
    auto s = makeSession();
    EXPECT_EQ(s.initCommand(), "(init rc2d (version 19))");
    const auto hs = recordedHandshake();
    ASSERT_EQ(hs.size(), 20u);  // server_param, player_param, 18 player_type
    // Nothing before the last type has arrived.
    EXPECT_EQ(s.handle("(init l ok)"), std::vector<std::string>{"(eye on)"});
    for (std::size_t i = 0; i + 1 < hs.size(); ++i) EXPECT_TRUE(s.handle(hs[i]).empty()) << hs[i].substr(0, 40);
    const auto subs = s.handle(hs.back());
    ASSERT_EQ(subs.size(), 11u);
    std::set<int> units, types;
    for (const auto& c : subs) {
        int u = 0, t = 0;
        ASSERT_EQ(std::sscanf(c.c_str(), "(change_player_type %d %d)", &u, &t), 2) << c;
        units.insert(u);
        types.insert(t);
        if (u == 1) EXPECT_EQ(t, 0) << "the goalie keeps type 0";
        else EXPECT_NE(t, 0);
    }
    EXPECT_EQ(units.size(), 11u);
    EXPECT_EQ(types.size(), 11u);  // pt_max 1 in the recorded player_param
    // Forwards first (the default formation's forwards are 9-11), the goalie last.
    EXPECT_EQ(team::Formation::defaultFormation().role(std::stoi(subs.front().substr(20))).kind,
              team::RoleKind::Forward);
    EXPECT_EQ(subs.back().rfind("(change_player_type 1 0)", 0), 0u);
    EXPECT_TRUE(s.assignmentDone());
    // Later messages do not repeat it.
    EXPECT_TRUE(substitutions(s.handle(hs.back())).empty());
}

TEST(CoachSession, RepliesAreMatchedAndMissingPlayersRetried) {
    auto s = makeSession();
    const auto subs = substitutions(connect(s));
    ASSERT_EQ(subs.size(), 11u);
    // The first is accepted, the second finds no player (not connected yet).
    EXPECT_TRUE(s.handle("(ok change_player_type " + subs[0].substr(20)).empty());
    EXPECT_EQ(s.stats().substitutions_ok, 1u);
    EXPECT_TRUE(s.handle("(warning no_such_player)").empty());
    // The broadcast notice sets the type the coach knows.
    int u = 0, t = 0;
    ASSERT_EQ(std::sscanf(subs[0].c_str(), "(change_player_type %d %d)", &u, &t), 2);
    s.handle("(change_player_type " + std::to_string(u) + " " + std::to_string(t) + ")");
    EXPECT_EQ(s.types()[static_cast<std::size_t>(u - 1)], t);
    // After 10 cycles of see_global before kick-off the missing one is sent again.
    std::vector<std::string> again;
    for (int i = 0; i < 10; ++i)
        for (const auto& c : s.handle("(see_global 0 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 0 0 0 0))"))
            again.push_back(c);
    EXPECT_EQ(again, std::vector<std::string>{subs[1]});
    // (think) in synch mode is answered with (done); errors are counted, not fatal.
    EXPECT_EQ(s.handle("(think)"), std::vector<std::string>{"(done)"});
    EXPECT_TRUE(s.handle("(error illegal_command_form)").empty());
    EXPECT_EQ(s.stats().errors, 1u);
    EXPECT_FALSE(s.initRefused());
    EXPECT_FALSE(s.finished());
    s.handle("(hear 6000 referee time_over)");
    EXPECT_TRUE(s.finished());
}

TEST(CoachSession, NoSubstitutionsOnceTheMatchIsUnderWay) {
    auto s = makeSession();
    EXPECT_EQ(s.handle("(init r ok)"), std::vector<std::string>{"(eye on)"});
    EXPECT_TRUE(s.handle("(hear 0 referee kick_off_l)").empty());
    std::vector<std::string> sent;
    for (const auto& m : recordedHandshake())
        for (const auto& c : s.handle(m)) sent.push_back(c);
    EXPECT_TRUE(substitutions(sent).empty());
    // A coach that is told to only watch never substitutes either.
    auto w = makeSession(false);
    EXPECT_TRUE(substitutions(connect(w)).empty());
    // An error before the init reply means the server refused us.
    auto r = makeSession();
    r.handle("(error no_more_team_or_player)");
    EXPECT_TRUE(r.initRefused());
}

}  // namespace
}  // namespace rc2d::agent
