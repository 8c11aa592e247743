// SPDX-License-Identifier: MIT
// Every subcommand that reads a file, on every kind of bad file (issue 14): it ends by itself
// with a non-zero status and "rc2d SUBCOMMAND: ...", and echoes nothing raw.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, NoSubcommandCrashesOrSucceedsOnBadFiles) {
    const std::vector<std::pair<std::string, std::string>> inputs{
        {"empty", emptyFile()},
        {"binary", binaryFile()},
        {"garbage", file("garbage.txt", "((((((\n)))) (show\n\x01\x02\n")},
        {"directory", directory()},
        {"missing", (dir_ / "missing").string()}};
    for (const auto& [kind, path] : inputs) {
        SCOPED_TRACE(kind);
        const std::vector<std::pair<std::string, std::vector<std::string>>> runs{
            {"eval", {"eval", "--situations", path}},
            // The situation file is read before any server is looked for or started.
            {"server-bench", {"server-bench", "--situations", path}},
            {"learn", {"learn", "--config", path, "--out", (dir_ / "out").string()}},
            {"replay", {"replay", path}},
            {"replay", {"replay", replayData("v6_short.rcg"), "--rcl", path}},
            {"simcheck", {"simcheck", "--trace", path}},
            {"wm-accuracy", {"wm-accuracy", path}}};
        for (const auto& [sub, args] : runs) {
            SCOPED_TRACE(args.back());
            const auto o = runRc2d(args);
            ASSERT_TRUE(o.exited) << o.describe();
            EXPECT_NE(o.status, 0) << o.describe();
            EXPECT_EQ(o.err.rfind("rc2d " + sub + ": ", 0), 0u) << o.describe();
            EXPECT_FALSE(hasRawBytes(o.err)) << o.describe();
            EXPECT_FALSE(hasRawBytes(o.out)) << o.describe();
        }
    }
}

}  // namespace
}  // namespace rc2d::cli_test
