// SPDX-License-Identifier: MIT
// rc2d learn on bad configs and options (issue 14): a misspelled key, a wrong type, a value out
// of range or an empty file never starts a default run.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, LearnNamesAMisspelledKeyWithItsLineAndTheAcceptedKeys) {
    const auto cfg = file("typo.toml", "name = \"x\"\n[schedule]\nepisodez = 120\n");
    const auto o = runRc2d({"learn", "--config", cfg, "--out", (dir_ / "run").string()});
    expectError(o, "learn", cfg + ":3: unknown key 'episodez' in [schedule]; accepted keys: episodes, "
                                  "episodes_per_iteration, eval_count, eval_every, eval_seed, large_buffer_states, "
                                  "large_episodes_per_iteration, large_from");
    EXPECT_FALSE(fs::exists(dir_ / "run"));
    expectError(runRc2d({"learn", "--config", file("sec.toml", "[schedul]\nepisodes = 5\n"), "--out", "x"}), "learn",
                ":1: unknown section [schedul]; accepted sections: [actions], [active], [algorithm]");
    expectError(runRc2d({"learn", "--config", file("top.toml", "episodes = 5\n"), "--out", "x"}), "learn",
                ":1: unknown key 'episodes'; accepted top-level keys: name, noisy, seed, threads");
}

TEST_F(CliTest, LearnNamesAWrongType) {
    const auto cfg = file("type.toml", "name = \"x\"\nseed = \"three\"\n");
    expectError(runRc2d({"learn", "--config", cfg, "--out", "x"}), "learn",
                cfg + ":2: seed: expected a non-negative integer, got a string (\"three\")");
    expectError(runRc2d({"learn", "--config", file("t2.toml", "[value]\nlayers = [6, \"a\", 1]\n"), "--out", "x"}),
                "learn", ":2: [value] layers: array elements must be integers, got a string");
    expectError(runRc2d({"learn", "--config", file("t3.toml", "[shaping]\nenabled = 1\n"), "--out", "x"}), "learn",
                ":2: [shaping] enabled: expected a boolean (true or false), got an integer");
}

TEST_F(CliTest, LearnRangeChecksTheConfig) {
    expectError(runRc2d({"learn", "--config", file("r1.toml", "[schedule]\nepisodes = -5\n"), "--out", "x"}),
                "learn", ":2: [schedule] episodes: must be at least 1, got -5");
    expectError(runRc2d({"learn", "--config", file("r2.toml", "threads = 0\n"), "--out", "x"}), "learn",
                ":1: threads: must be in 1..256, got 0");
    expectError(runRc2d({"learn", "--config", file("r3.toml", "seed = -1\n"), "--out", "x"}), "learn",
                ":1: seed: must be at least 0, got -1");
    expectError(runRc2d({"learn", "--config", file("r4.toml", "[algorithm]\nepsilon = 1.5\n"), "--out", "x"}),
                "learn", ":2: [algorithm] epsilon: must be in 0..1, got 1.5");
    expectError(runRc2d({"learn", "--config", file("r5.toml", "[algorithm]\nkind = \"sarsa\"\n"), "--out", "x"}),
                "learn", ":2: [algorithm] kind: must be one of td1, fvi, api, got \"sarsa\"");
}

TEST_F(CliTest, LearnRefusesAnEmptyBinaryOrMissingConfig) {
    expectError(runRc2d({"learn", "--config", emptyFile("e.toml"), "--out", "x"}), "learn", "the config is empty");
    expectError(runRc2d({"learn", "--config", file("c.toml", "# only a comment\n\n"), "--out", "x"}), "learn",
                "the config is empty");
    expectError(runRc2d({"learn", "--config", binaryFile("b.toml"), "--out", "x"}), "learn", "b.toml:1:");
    expectError(runRc2d({"learn", "--config", directory("d.toml"), "--out", "x"}), "learn", "is a directory");
    expectError(runRc2d({"learn", "--config", (dir_ / "none.toml").string(), "--out", "x"}), "learn",
                "none.toml: cannot open");
    // A config cut in the middle of a line.
    expectError(runRc2d({"learn", "--config", truncatedCopy(repo("config/learn/tiny.toml"), 80, "cut.toml"), "--out",
                         "x"}),
                "learn", "cut.toml:");
}

TEST_F(CliTest, LearnRangeChecksItsOptions) {
    const auto cfg = repo("config/learn/tiny.toml");
    for (const char* v : {"0", "-3"})
        expectError(runRc2d({"learn", "--config", cfg, "--out", "x", "--threads", v}), "learn",
                    "--threads: must be an integer in 1..256");
    expectError(runRc2d({"learn", "--config", cfg, "--out", "x", "--stop-after-episodes", "-1"}), "learn",
                "--stop-after-episodes");
    expectError(runRc2d({"learn", "--config", cfg, "--sample-starts", "10"}), "learn", "--starts-out");
    expectError(runRc2d({"learn", "--config", cfg}), "learn", "--out DIR is required to train");
}

}  // namespace
}  // namespace rc2d::cli_test
