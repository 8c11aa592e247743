// SPDX-License-Identifier: MIT
// rc2d replay on empty, garbage, binary and truncated logs (issue 14): a clear message and
// status 2, a partial read only with --allow-partial, never raw input bytes on the terminal.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, ReplayRefusesEmptyGarbageAndBinaryGameLogs) {
    expectError(runRc2d({"replay", emptyFile("e.rcg")}), "replay", "e.rcg is empty");
    expectError(runRc2d({"replay", directory("d.rcg")}), "replay", "is a directory");
    expectError(runRc2d({"replay", (dir_ / "none.rcg").string()}), "replay", "no such file");
    expectError(runRc2d({"replay", replayData("not_a_log.rcg")}), "replay", "not a text game log");
    const auto bin = runRc2d({"replay", binaryFile("b.rcg")});
    expectError(bin, "replay", "not a text game log");
    EXPECT_NE(bin.err.find("\\x1b"), std::string::npos) << "the bytes are shown escaped: " << bin.err;
    // A header and nothing else.
    expectError(runRc2d({"replay", file("h.rcg", "ULG6\n")}), "replay", "no (show ...) frames");
}

TEST_F(CliTest, ReplayRefusesAPartialReadUnlessAllowed) {
    for (const char* name : {"bad_value.rcg", "truncated_line.rcg"}) {
        SCOPED_TRACE(name);
        expectError(runRc2d({"replay", replayData(name)}), "replay", "--allow-partial");
        const auto o = runRc2d({"replay", replayData(name), "--allow-partial"});
        EXPECT_EQ(o.status, 0) << o.describe();
        EXPECT_NE(o.err.find("rc2d replay: warning: "), std::string::npos) << o.describe();
        EXPECT_NE(o.err.find("--allow-partial: continuing with the "), std::string::npos) << o.describe();
    }
    // A game log cut at an arbitrary byte (inside the third show line).
    const auto cut = truncatedCopy(replayData("v6_short.rcg"), 27000, "cut.rcg");
    expectError(runRc2d({"replay", cut}), "replay", "cut.rcg:26: ");
    expectError(runRc2d({"replay", cut}), "replay", "only 2 frames could be read (--allow-partial to replay them)");
    // A gzip stream that ends before the first show: nothing to replay, with or without the flag.
    for (const bool allow : {false, true}) {
        std::vector<std::string> args{"replay", replayData("truncated.rcg.gz")};
        if (allow) args.push_back("--allow-partial");
        expectError(runRc2d(args), "replay", "truncated.rcg.gz:24: truncated gzip stream");
    }
}

TEST_F(CliTest, ReplayRefusesABadTextLog) {
    const auto rcg = replayData("v6_short.rcg");
    expectError(runRc2d({"replay", rcg, "--rcl", file("garbage.rcl", "hello\nworld\n")}), "replay",
                "garbage.rcl:1: expected 'TIME,STOPPAGE<TAB>...'");
    expectError(runRc2d({"replay", rcg, "--rcl", binaryFile("b.rcl")}), "replay", "b.rcl:1:");
    expectError(runRc2d({"replay", rcg, "--rcl", emptyFile("e.rcl")}), "replay", "e.rcl is empty");
    expectError(runRc2d({"replay", rcg, "--rcl", file("blank.rcl", "\n\n")}), "replay", "no player commands");
    expectError(runRc2d({"replay", rcg, "--rcl", replayData("bad_stamp.rcl")}), "replay", "--allow-partial");
    expectError(runRc2d({"replay", rcg, "--rcl", replayData("truncated.rcl.gz")}), "replay", "truncated gzip stream");
    // Only referee lines: nothing for the fidelity check.
    expectError(runRc2d({"replay", rcg, "--rcl", file("ref.rcl", "0,0\t(referee kick_off_l)\n")}), "replay",
                "no player commands");
}

TEST_F(CliTest, ReplaySkillOptionsNeedSkill) {
    const auto rcg = replayData("v6_short.rcg");
    expectError(runRc2d({"replay", rcg, "--policy", "omni"}), "replay", "--policy requires --skill");
    expectError(runRc2d({"replay", rcg, "--team", "l"}), "replay", "--team requires --skill");
    expectError(runRc2d({"replay", rcg, "--max-cycles", "20"}), "replay", "--max-cycles requires --skill");
    expectError(runRc2d({"replay", rcg, "--skill", "intercept", "--max-cycles", "0"}), "replay", "--max-cycles");
    expectError(runRc2d({"replay", rcg, "--threads", "0"}), "replay", "--threads");
    expectError(runRc2d({"replay", rcg, "--min-ball-speed", "-1"}), "replay", "--min-ball-speed");
    expectError(runRc2d({"replay", rcg, "--skill", "intercept", "--policy", "frob"}), "replay",
                "unknown intercept policy 'frob'");
    const auto ok = runRc2d({"replay", rcg, "--skill", "intercept", "--policy", "mb"});
    EXPECT_EQ(ok.status, 0) << ok.describe();
    EXPECT_NE(ok.out.find("## skill intercept, policy mb"), std::string::npos) << ok.describe();
}


TEST_F(CliTest, ReplayRefusesAnUnwritableReportBeforeReading) {
    expectError(runRc2d({"replay", replayData("v6_short.rcg"), "--report", (dir_ / "no/such/r.txt").string()}), "replay",
                "cannot write");
}

}  // namespace
}  // namespace rc2d::cli_test
