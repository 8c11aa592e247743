// SPDX-License-Identifier: MIT
// rc2d solocheck: bad options and a file that is not a handshake; a small run passes.
#include <string>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, SolocheckRefusesBadOptions) {
    expectError(runRc2d({"solocheck", "--episodes", "0"}), "solocheck", "--episodes: must be an integer in 1..");
    expectError(runRc2d({"solocheck", "--noise", "maybe"}), "solocheck", "--noise");
    expectError(runRc2d({"solocheck", "--handshake", emptyFile("h.txt")}), "solocheck", "h.txt");
}

TEST_F(CliTest, SolocheckRefusesAFileThatIsNotAHandshake) {
    expectError(runRc2d({"solocheck", "--handshake", repo(kCanonical)}), "solocheck", "not a player handshake");
}

TEST_F(CliTest, SolocheckPassesOnASmallRun) {
    const auto o = runRc2d({"solocheck", "--episodes", "200", "--seed", "3"});
    ASSERT_TRUE(o.exited) << o.describe();
    EXPECT_EQ(o.status, 0) << o.describe();
    EXPECT_NE(o.out.find("mismatches 0"), std::string::npos) << o.describe();
}

}  // namespace
}  // namespace rc2d::cli_test
