// SPDX-License-Identifier: MIT
// rc2d simcheck on other formats, empty, garbage, binary and truncated traces (issue 14).
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, SimcheckRefusesAnotherFormatWithAClearMessage) {
    const auto o = runRc2d({"simcheck", "--trace", repo("config/benchmark/intercept_1000.jsonl")});
    expectError(o, "simcheck", "intercept_1000.jsonl:1: not a physics trace record: it needs the keys 'before' and 'after'");
}

TEST_F(CliTest, SimcheckRefusesEmptyGarbageBinaryAndTruncatedTraces) {
    expectError(runRc2d({"simcheck", "--trace", emptyFile("e.jsonl")}), "simcheck", "e.jsonl is empty");
    expectError(runRc2d({"simcheck", "--trace", file("blank.jsonl", "\n\n")}), "simcheck", "no records");
    expectError(runRc2d({"simcheck", "--trace", directory("d.jsonl")}), "simcheck", "is a directory");
    expectError(runRc2d({"simcheck", "--trace", file("g.jsonl", "hello\n")}), "simcheck", "g.jsonl:1: not a JSON object");
    expectError(runRc2d({"simcheck", "--trace", binaryFile()}), "simcheck", ":1: not a JSON object");
    const auto hs = data("physics/noisefree_player_handshake.txt").string();
    const auto cut = truncatedCopy(data("physics/noisefree.jsonl"), 5000, "cut.jsonl");
    expectError(runRc2d({"simcheck", "--trace", cut, "--handshake", hs}), "simcheck", "cut.jsonl:");
    expectError(runRc2d({"simcheck", "--trace", data("physics/noisefree.jsonl").string(), "--handshake",
                         binaryFile("hs.txt")}),
                "simcheck", "hs.txt");
    expectError(runRc2d({"simcheck", "--trace", data("physics/noisefree.jsonl").string(), "--seed", "-1"}), "simcheck",
                "--seed");
    // Wrong types inside a record.
    const std::string rec =
        R"({"before":{"ball":{"x":0,"y":0,"vx":0,"vy":0},"player":{"x":0,"y":0,"vx":0,"vy":0,"body":0,"neck":0,)"
        R"("stamina":8000,"effort":1,"recovery":1,"capacity":130600,"type":1e300}},"after":{}})";
    expectError(runRc2d({"simcheck", "--trace", file("t.jsonl", rec + "\n"), "--handshake", hs}), "simcheck", "'type'");
}


TEST_F(CliTest, SimcheckNamesAMissingHandshakeOnce) {
    const auto o = runRc2d({"simcheck", "--trace", data("physics/noisefree.jsonl").string(), "--handshake",
                            (dir_ / "none.txt").string()});
    expectError(o, "simcheck", "none.txt: cannot open");
    EXPECT_EQ(o.err.find("none.txt"), o.err.rfind("none.txt")) << o.err;
}

}  // namespace
}  // namespace rc2d::cli_test
