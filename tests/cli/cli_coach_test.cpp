// SPDX-License-Identifier: MIT
// rc2d coach on bad options, and without a server.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, CoachRejectsBadOptions) {
    expectError(runRc2d({"coach", "-p", "0"}), "coach", "1..65535");
    expectError(runRc2d({"coach", "-p", "70000"}), "coach", "1..65535");
    expectError(runRc2d({"coach", "-t", "no spaces"}), "coach", "team name may only hold");
    expectError(runRc2d({"coach", "-t", "a_team_name_too_long"}), "coach", "1-15 characters");
    expectError(runRc2d({"coach", "--timeout-s", "0"}), "coach", "--timeout-s");
    expectError(runRc2d({"coach", "--formation", dir_.string() + "/missing.toml"}), "coach", "--formation");
    expectError(runRc2d({"coach", "--formation", file("bad.toml", "[[role]]\nkind = \"striker\"\n")}), "coach",
                "bad.toml");
    expectError(runRc2d({"coach", "--frobnicate"}), "coach", "--frobnicate");
    const auto help = runRc2d({"coach", "--help"});
    EXPECT_EQ(help.status, 0) << help.describe();
    EXPECT_NE(help.out.find("--no-assign"), std::string::npos) << help.out;
}

TEST_F(CliTest, CoachEndsWhenNoServerAnswers) {
    // Nobody listens on this port: the coach gives up after its timeout with a clear message.
    const auto o = runRc2d({"coach", "-p", "17799", "--timeout-s", "0.5"}, {std::chrono::milliseconds(20000)});
    ASSERT_TRUE(o.exited) << o.describe();
    EXPECT_EQ(o.status, 2) << o.describe();
    EXPECT_NE(o.err.find("no message from the server"), std::string::npos) << o.describe();
}

}  // namespace
}  // namespace rc2d::cli_test
