// SPDX-License-Identifier: MIT
// rc2d finetune-noisy: bad inputs give one plain line and write nothing.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, FinetuneNoisyRejectsBadInput) {
    const std::string out = (dir_ / "n.rc2dv").string();
    expectError(runRc2d({"finetune-noisy", "--model", emptyFile("e.rc2dv"), "--out", out}), "finetune-noisy",
                "--model");
    expectError(runRc2d({"finetune-noisy", "--model", binaryFile("b.rc2dv"), "--out", out}), "finetune-noisy",
                "b.rc2dv");
    expectError(runRc2d({"finetune-noisy", "--model", binaryFile("c.rc2dv"), "--out", out, "--rollouts", "0"}),
                "finetune-noisy", "--rollouts");
    expectError(runRc2d({"finetune-noisy", "--model", binaryFile("d.rc2dv"), "--out", out, "--epsilon", "2"}),
                "finetune-noisy", "--epsilon");
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace rc2d::cli_test
