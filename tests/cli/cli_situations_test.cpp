// SPDX-License-Identifier: MIT
// rc2d situations (issue 14): numbers range-checked with plain messages.
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, SituationsRangeChecksWithPlainMessages) {
    const std::string out = (dir_ / "s.jsonl").string();
    const auto neg = runRc2d({"situations", "--count", "-5", "--out", out});
    expectError(neg, "situations", "--count: must be an integer in 1..10000000, got '-5'");
    EXPECT_LT(neg.err.size(), 200u) << neg.err;  // no 309-digit range
    expectError(runRc2d({"situations", "--count", "0", "--out", out}), "situations", "--count");
    // -1 would wrap around to 18446744073709551615 in the unsigned seed.
    expectError(runRc2d({"situations", "--seed", "-1", "--out", out}), "situations",
                "--seed: must be an integer >= 0, got '-1'");
    EXPECT_FALSE(fs::exists(out));
    expectError(runRc2d({"situations", "--count", "3", "--out", directory()}), "situations", "cannot open", 1);
}

TEST_F(CliTest, SituationsWritesWhatEvalReads) {
    const std::string out = (dir_ / "s.jsonl").string();
    const auto w = runRc2d({"situations", "--count", "4", "--seed", "7", "--out", out});
    ASSERT_EQ(w.status, 0) << w.describe();
    const auto e = runRc2d({"eval", "--situations", out, "--json"});
    ASSERT_EQ(e.status, 0) << e.describe();
    EXPECT_NE(e.out.find("\"n\":4"), std::string::npos) << e.out;
}

}  // namespace
}  // namespace rc2d::cli_test
