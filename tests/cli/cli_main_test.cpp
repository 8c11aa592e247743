// SPDX-License-Identifier: MIT
// rc2d itself (issue 14): an unknown subcommand is named, every command-line error is one
// line "rc2d SUBCOMMAND: message" with status 2, help and version still exit 0.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, UnknownSubcommandIsNamedWithTheListOfSubcommands) {
    const auto o = runRc2d({"frob"});
    expectError(o, "", "unknown subcommand 'frob'");
    EXPECT_NE(o.err.find("; the subcommands are coach, eval, finetune-noisy, learn, params, play, replay, "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("simcheck, situations, solocheck, wm-accuracy (rc2d --help)"), std::string::npos) << o.err;
}

TEST_F(CliTest, NoSubcommandSaysOneIsRequired) { expectError(runRc2d({}), "", "a subcommand is required"); }

TEST_F(CliTest, CommandLineErrorsCarryTheSubcommandPrefix) {
    expectError(runRc2d({"eval", "--situations", kCanonical, "--frobnicate"}), "eval", "--frobnicate");
    expectError(runRc2d({"eval"}), "eval", "--situations is required");
    expectError(runRc2d({"learn"}), "learn", "--config is required");
    expectError(runRc2d({"replay"}), "replay", "match is required");
    expectError(runRc2d({"simcheck"}), "simcheck", "--trace is required");
    expectError(runRc2d({"wm-accuracy"}), "wm-accuracy", "recordings is required");
    expectError(runRc2d({"situations", "--count", "5"}), "situations", "--out is required");
    expectError(runRc2d({"params", "extra"}), "params", "extra");
}

TEST_F(CliTest, HelpAndVersionStillExitZero) {
    const auto help = runRc2d({"--help"});
    EXPECT_EQ(help.status, 0) << help.describe();
    EXPECT_NE(help.out.find("wm-accuracy"), std::string::npos);
    const auto sub = runRc2d({"eval", "--help"});
    EXPECT_EQ(sub.status, 0) << sub.describe();
    EXPECT_NE(sub.out.find("--situations"), std::string::npos);
    const auto v = runRc2d({"--version"});
    EXPECT_EQ(v.status, 0) << v.describe();
    EXPECT_EQ(v.out.rfind("rc2d ", 0), 0u) << v.out;
}

}  // namespace
}  // namespace rc2d::cli_test
