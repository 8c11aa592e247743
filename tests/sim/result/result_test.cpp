// SPDX-License-Identifier: MIT
#include "sim/result/result.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "sim/result/overloaded.h"

namespace rc2d {
namespace {

TEST(Error, DescribeNamesOnlyThePartsItHas) {
    EXPECT_EQ(Error("no records").describe(), "no records");
    EXPECT_EQ(Error::at(7, "expected ')'").describe(), "at byte 7: expected ')'");
    EXPECT_EQ(Error::atLine(3, "not a JSON object").describe(), "line 3: not a JSON object");
    EXPECT_EQ(Error("cannot open file").inFile("a.rcg").describe(), "a.rcg: cannot open file");
    EXPECT_EQ(Error::atLine(25, "bad ball").inFile("x.rcg").describe(), "x.rcg:25: bad ball");
    Error both = Error::at(4, "bad number").inFile("h.txt");
    both.line = 2;
    EXPECT_EQ(both.describe(), "h.txt:2: at byte 4: bad number");
}

TEST(Result, HoldsAValueOrAnError) {
    const Result<int> v = 42;
    ASSERT_TRUE(v.ok());
    EXPECT_TRUE(static_cast<bool>(v));
    EXPECT_EQ(*v, 42);
    const Result<int> e = Error::atLine(9, "bad line");
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.message(), "bad line");
    EXPECT_EQ(e.error().line, 9u);
    EXPECT_FALSE(e.error().pos.has_value());
    const auto f = Result<std::string>::error("unknown kind");
    ASSERT_FALSE(f.ok());
    EXPECT_EQ(f.error().describe(), "unknown kind");
    // A string value is a value, not an error.
    const Result<std::string> s = std::string("text");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->size(), 4u);
}

TEST(Status, IsSuccessOrAnError) {
    const Status done;
    EXPECT_TRUE(done.ok());
    const Status failed = Error::at(0, "empty command text");
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().pos, 0u);
    EXPECT_EQ(failed.message(), "empty command text");
    EXPECT_FALSE(Status::error("x").ok());
}

TEST(Overloaded, PicksTheMatchingCase) {
    const std::variant<int, std::string> a = 3, b = std::string("ab");
    const auto kind = [](const auto& v) {
        return std::visit(Overloaded{[](int) { return 1; }, [](const std::string&) { return 2; }}, v);
    };
    EXPECT_EQ(kind(a), 1);
    EXPECT_EQ(kind(b), 2);
}

}  // namespace
}  // namespace rc2d
