// SPDX-License-Identifier: MIT
#include "sim/check/assert.h"

#include <gtest/gtest.h>

#include <string>

namespace rc2d::check {
namespace {

int g_failures = 0;
std::string g_last;

void record(const AssertFailure& f) {
    ++g_failures;
    g_last = std::string(f.condition) + " | " + f.message;
}

TEST(Assert, AReplacedHandlerSeesTheFailure) {
    g_failures = 0;
    const AssertHandler before = setAssertHandler(&record);
    int evaluated = 0;
    RC2D_ASSERT(++evaluated == 1, "holds");
    EXPECT_EQ(g_failures, 0);
    const int n = 3;
    RC2D_ASSERT(n < 2, "n is small");
    EXPECT_EQ(g_failures, 1);
    EXPECT_EQ(g_last, "n < 2 | n is small");
    EXPECT_EQ(evaluated, 1);  // the condition is evaluated once
    EXPECT_EQ(setAssertHandler(before), &record);
}

TEST(AssertDeathTest, TheDefaultHandlerAborts) {
    setAssertHandler(nullptr);
    EXPECT_DEATH(RC2D_ASSERT(1 + 1 == 3, "arithmetic"), "assertion '1 \\+ 1 == 3' failed: arithmetic");
}

}  // namespace
}  // namespace rc2d::check
