// SPDX-License-Identifier: MIT
// rc2d eval on bad input (issue 14): empty, directory, binary and truncated situation files,
// out-of-range numbers and broken models are errors; options that cannot apply warn.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, EvalRefusesAnEmptySituationsFile) {
    expectError(runRc2d({"eval", "--situations", emptyFile("empty.jsonl")}), "eval", "no situations");
    // --json must not print a mean of 0 over nothing either.
    const auto j = runRc2d({"eval", "--situations", file("blank.jsonl", "\n \n"), "--json"});
    expectError(j, "eval", "no situations");
    EXPECT_EQ(j.out, "");
}

TEST_F(CliTest, EvalRefusesADirectory) {
    expectError(runRc2d({"eval", "--situations", directory()}), "eval", "is a directory");
}

TEST_F(CliTest, EvalRefusesBinaryInputWithoutEchoingIt) {
    expectError(runRc2d({"eval", "--situations", binaryFile()}), "eval", ":1: not a JSON object");
}

TEST_F(CliTest, EvalRefusesATruncatedSituationsFile) {
    // 3 complete lines and half of the 4th.
    const auto path = truncatedCopy(repo(kCanonical), 600, "cut.jsonl");
    expectError(runRc2d({"eval", "--situations", path}), "eval", "cut.jsonl:");
}

TEST_F(CliTest, EvalRefusesAPlayerTypeTheServerDoesNotHave) {
    const std::string line =
        R"({"id":0,"ball_x":5,"ball_y":0,"ball_vx":0,"ball_vy":0,"player_x":0,"player_y":0,)"
        R"("player_vx":0,"player_vy":0,"player_body_dir":0,"player_type":)";
    expectError(runRc2d({"eval", "--situations", file("t.jsonl", line + "99}\n")}), "eval", "player_type");
    expectError(runRc2d({"eval", "--situations", file("n.jsonl", line + "-1}\n")}), "eval", "player_type");
    expectError(runRc2d({"eval", "--situations", file("f.jsonl", line + "1.5}\n")}), "eval", "player_type");
}

TEST_F(CliTest, EvalRangeChecksItsNumbers) {
    for (const char* v : {"0", "-5", "x"}) {
        expectError(runRc2d({"eval", "--situations", kCanonical, "--limit", v}), "eval", "--limit");
        expectError(runRc2d({"eval", "--situations", kCanonical, "--threads", v}), "eval", "must be an integer in 1..256");
        expectError(runRc2d({"eval", "--situations", kCanonical, "--seeds", v, "--noise", "on"}), "eval",
                    "must be an integer in 1..1000");
    }
    expectError(runRc2d({"eval", "--situations", kCanonical, "--noise", "maybe"}), "eval", "--noise");
}

TEST_F(CliTest, EvalWarnsThatSeedsDoNothingWithoutNoise) {
    const auto o = runRc2d({"eval", "--situations", kCanonical, "--limit", "3", "--seeds", "3"});
    ASSERT_EQ(o.status, 0) << o.describe();
    EXPECT_NE(o.err.find("rc2d eval: warning: --seeds 3 has no effect with --noise off"), std::string::npos)
        << o.describe();
}

TEST_F(CliTest, EvalTakesModelWithAnyPolicyAndWarnsWhenUnused) {
    const auto o = runRc2d({"eval", "--situations", kCanonical, "--limit", "3", "--policy", "mb", "--model",
                            repo("models/learnt_intercept.rc2dv")});
    ASSERT_EQ(o.status, 0) << o.describe();
    EXPECT_NE(o.err.find("rc2d eval: warning: --model"), std::string::npos) << o.describe();
    EXPECT_NE(o.err.find("is not used: policy mb"), std::string::npos) << o.describe();
    EXPECT_NE(o.out.find("\nmb "), std::string::npos) << o.describe();
}

TEST_F(CliTest, EvalRefusesABrokenModelInsteadOfDroppingRows) {
    const auto broken = file("broken.rc2dv", "RC2DVAL not really a model");
    expectError(runRc2d({"eval", "--situations", kCanonical, "--limit", "3", "--policy", "all", "--model", broken}),
                "eval", "--model " + broken);
    expectError(runRc2d({"eval", "--situations", kCanonical, "--limit", "3", "--policy", "learnt", "--model", broken}),
                "eval", "learnt");
    // auto would fall back to its base policy: a different row under the same name.
    expectError(runRc2d({"eval", "--situations", kCanonical, "--limit", "3", "--policy", "auto", "--model", broken}),
                "eval", "policy auto");
    expectError(runRc2d({"eval", "--situations", kCanonical, "--limit", "3", "--policy", "all", "--model",
                         (dir_ / "missing.rc2dv").string()}),
                "eval", "missing.rc2dv");
}

TEST_F(CliTest, EvalRefusesBadPolicySpecs) {
    expectError(runRc2d({"eval", "--situations", kCanonical, "--policy", "frob"}), "eval",
                "unknown intercept policy 'frob'");
    expectError(runRc2d({"eval", "--situations", kCanonical, "--policy", "mb:eps_deg=abc"}), "eval", "eps_deg");
    expectError(runRc2d({"eval", "--situations", kCanonical, "--policy", "mb:eps_deg=nan"}), "eval", "eps_deg");
    expectError(runRc2d({"eval", "--situations", kCanonical, "--policy", "auto:horizon=x"}), "eval", "horizon");
    expectError(runRc2d({"eval", "--situations", kCanonical, "--policy", "mb:frob=1"}), "eval", "unknown option");
}

TEST_F(CliTest, EvalSaysWhichModelTheLearntRowsUse) {
    const auto o = runRc2d({"eval", "--situations", kCanonical, "--limit", "2", "--policy", "all", "--action-set",
                            "modern"},
                           {.timeout = std::chrono::milliseconds(240000)});
    ASSERT_EQ(o.status, 0) << o.describe();
    EXPECT_NE(o.out.find("\nlearnt* "), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("\nauto:base=omni* "), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("\nlearnt model (*): "), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("learnt_intercept_modern.rc2dv (run mlp_modern"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("trained with the modern action set, not the default model"), std::string::npos) << o.out;
    // The classic table uses the default model, and says which.
    const auto c = runRc2d({"eval", "--situations", kCanonical, "--limit", "2", "--policy", "learnt"});
    ASSERT_EQ(c.status, 0) << c.describe();
    EXPECT_NE(c.out.find("\nlearnt "), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("\nlearnt model: "), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("learnt_intercept.rc2dv (run api_kinematic5_contenders"), std::string::npos) << c.out;
}


TEST_F(CliTest, EvalRefusesAnUnwritableOutputBeforeRunning) {
    const auto o = runRc2d({"eval", "--situations", kCanonical, "--per-situation", (dir_ / "no/such/dir.jsonl").string()});
    expectError(o, "eval", "cannot write");
    EXPECT_EQ(o.out, "");
}

}  // namespace
}  // namespace rc2d::cli_test
