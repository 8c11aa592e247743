// SPDX-License-Identifier: MIT
// rc2d wm-accuracy on empty, garbage, binary and truncated recordings (issue 14).
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, WmAccuracyRefusesEmptyGarbageAndBinaryInput) {
    expectError(runRc2d({"wm-accuracy", emptyFile("e.rec")}), "wm-accuracy", "e.rec is empty");
    expectError(runRc2d({"wm-accuracy", directory("d.rec")}), "wm-accuracy", "is a directory");
    expectError(runRc2d({"wm-accuracy", file("g.rec", "hello\nworld\n")}), "wm-accuracy",
                "2 of 2 lines do not parse; the first: hello: expected 'R DATAGRAM' or 'S DATAGRAM'");
    expectError(runRc2d({"wm-accuracy", binaryFile("b.rec")}), "wm-accuracy", "do not parse");
    // Well-formed lines, but no fullstate to compare with.
    expectError(runRc2d({"wm-accuracy", file("n.rec", "S (init rc2dA (version 19))\nR (init l 7 before_kick_off)\n")}),
                "wm-accuracy", "no cycle to compare");
    // Another subcommand's input.
    expectError(runRc2d({"wm-accuracy", repo("config/benchmark/intercept_1000.jsonl")}), "wm-accuracy",
                "do not parse");
}

TEST_F(CliTest, WmAccuracyRefusesATruncatedRecordingUnlessAllowed) {
    const auto cut = truncatedCopy(data("worldmodel/normal_rc2dA-7.rec"), 200000, "cut.rec");
    const auto o = runRc2d({"wm-accuracy", cut});
    expectError(o, "wm-accuracy", "1 of ");
    EXPECT_NE(o.err.find("--allow-partial"), std::string::npos) << o.describe();
    const auto p = runRc2d({"wm-accuracy", cut, "--allow-partial"});
    EXPECT_EQ(p.status, 0) << p.describe();
    EXPECT_NE(p.err.find("rc2d wm-accuracy: warning: "), std::string::npos) << p.describe();
    EXPECT_NE(p.out.find("self_pos_m"), std::string::npos) << p.describe();
    expectError(runRc2d({"wm-accuracy", cut, "--ball-max-dist", "-3"}), "wm-accuracy", "--ball-max-dist");
}


TEST_F(CliTest, WmAccuracyRefusesAnUnwritableCsv) {
    expectError(runRc2d({"wm-accuracy", data("worldmodel/normal_rc2dA-7.rec").string(), "--csv",
                         (dir_ / "no/such/c.csv").string()}),
                "wm-accuracy", "cannot write");
}

}  // namespace
}  // namespace rc2d::cli_test
