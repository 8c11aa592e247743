// SPDX-License-Identifier: MIT
#include "sim/sexp/cursor.h"

#include <gtest/gtest.h>

namespace rc2d::sexp {
namespace {

TEST(SexpCursor, ReadsAMessageTokenByToken) {
    Cursor c("(sense_body 12 (view_mode high normal) (stamina 8000 1 130600))");
    std::string_view head;
    int time = 0;
    ASSERT_TRUE(c.expect('('));
    ASSERT_TRUE(c.expectWord(head, "a head"));
    EXPECT_EQ(head, "sense_body");
    ASSERT_TRUE(c.integer(time, "time"));
    EXPECT_EQ(time, 12);
    ASSERT_TRUE(c.expect('('));
    EXPECT_TRUE(c.expectKeyword("view_mode"));
    EXPECT_EQ(c.word(), "high");
    EXPECT_EQ(c.peekWord(), "normal");
    EXPECT_EQ(c.word(), "normal");
    ASSERT_TRUE(c.expect(')'));
    ASSERT_TRUE(c.expect('('));
    EXPECT_EQ(c.word(), "stamina");
    double v = 0.0;
    ASSERT_TRUE(c.number(v, "stamina"));
    EXPECT_EQ(v, 8000.0);
    ASSERT_TRUE(c.number(v, "effort"));
    ASSERT_TRUE(c.number(v, "capacity"));
    EXPECT_EQ(v, 130600.0);
    EXPECT_TRUE(c.expect(')'));
    EXPECT_TRUE(c.expect(')'));
    EXPECT_TRUE(c.expectEnd());
    EXPECT_FALSE(c.failed());
}

TEST(SexpCursor, NumbersAreWholeFiniteTokens) {
    double d = 0.0;
    EXPECT_TRUE(parseDouble("-0", d));
    EXPECT_TRUE(parseDouble("6.39889e-17", d));
    EXPECT_DOUBLE_EQ(d, 6.39889e-17);
    EXPECT_TRUE(parseDouble("+3.5", d));
    EXPECT_EQ(d, 3.5);
    EXPECT_FALSE(parseDouble("", d));
    EXPECT_FALSE(parseDouble("+", d));
    EXPECT_FALSE(parseDouble("3.5x", d));
    EXPECT_FALSE(parseDouble("1e400", d));  // overflows to inf
    EXPECT_FALSE(parseDouble("nan", d));
    EXPECT_FALSE(parseDouble("inf", d));
    int i = 0;
    EXPECT_TRUE(parseInt("42", i));
    EXPECT_EQ(i, 42);
    EXPECT_TRUE(parseInt("300.0", i));  // an integral real
    EXPECT_EQ(i, 300);
    EXPECT_FALSE(parseInt("1.5", i));
    EXPECT_FALSE(parseInt("0x10", i));
    EXPECT_FALSE(parseInt("99999999999", i));
}

TEST(SexpCursor, TheFirstErrorIsKeptWithItsPosition) {
    Cursor c("(see 12 abc)");
    ASSERT_TRUE(c.expect('('));
    EXPECT_EQ(c.word(), "see");
    int t = 0;
    ASSERT_TRUE(c.integer(t, "time"));
    EXPECT_FALSE(c.integer(t, "count"));
    ASSERT_TRUE(c.error().has_value());
    EXPECT_EQ(c.error()->pos, 8u);
    EXPECT_EQ(c.error()->message, "expected an integer (count)");
    // A later failure does not overwrite the first.
    EXPECT_FALSE(c.expect('('));
    EXPECT_EQ(c.error()->pos, 8u);
}

TEST(SexpCursor, MalformedInputIsAnErrorNeverSilentSuccess) {
    struct Case {
        std::string_view text;
        std::size_t pos;
        std::string_view message;
    };
    const Case cases[] = {
        {"", 0, "expected '(' but the message ended"},
        {"x", 0, "expected '('"},
        {"(a", 2, "expected ')' but the message ended"},
        {"(a (b c)", 1, "unbalanced parentheses: missing ')'"},
        {"(a \"b)", 3, "unterminated string"},
        {"(a) b", 4, "unexpected text after the message"},
    };
    for (const auto& k : cases) {
        Cursor c(k.text);
        bool ok = c.expect('(');
        if (ok && k.message.starts_with("unbalanced")) {
            ok = c.skipGroup();
        } else if (ok && k.message == "unterminated string") {
            c.word();
            std::string_view q;
            ok = c.quoted(q);
        } else if (ok) {
            c.word();
            ok = c.expect(')') && c.expectEnd();
        }
        EXPECT_FALSE(ok) << k.text;
        ASSERT_TRUE(c.error().has_value()) << k.text;
        EXPECT_EQ(c.error()->pos, k.pos) << k.text;
        EXPECT_EQ(c.error()->message, k.message) << k.text;
    }
}

TEST(SexpCursor, QuotedStringsMayHoldBracketsAndEscapedQuotes) {
    Cursor c(R"~((hear 5 self "a (b) \"c\"") tail)~");
    ASSERT_TRUE(c.expect('('));
    EXPECT_EQ(c.word(), "hear");
    EXPECT_EQ(c.word(), "5");
    EXPECT_EQ(c.word(), "self");
    std::string_view q;
    ASSERT_TRUE(c.quoted(q));
    EXPECT_EQ(q, R"(a (b) \"c\")");
    EXPECT_TRUE(c.expect(')'));
    EXPECT_EQ(c.rest(), " tail");

    Cursor g(R"~(x (y ")" (z)) w)~");
    EXPECT_EQ(g.word(), "x");
    ASSERT_TRUE(g.consume('('));
    ASSERT_TRUE(g.skipGroup());
    EXPECT_EQ(g.word(), "w");
    EXPECT_TRUE(g.finished());
}

TEST(SexpCursor, TryGettersRecordNothingAndKeepThePosition) {
    Cursor c("(player 0x9 -3 1e-05 \"msg\" (a (b)) word)");
    ASSERT_TRUE(c.consume('('));
    EXPECT_EQ(c.tryWord(), std::optional<std::string_view>("player"));
    EXPECT_EQ(c.tryInteger(), std::optional<long long>(9));
    EXPECT_EQ(c.tryInteger(), std::optional<long long>(-3));
    EXPECT_FALSE(c.tryInteger().has_value());  // 1e-05 is not an integer ...
    EXPECT_EQ(c.tryNumber(), std::optional<double>(1e-05));  // ... but a number
    EXPECT_FALSE(c.tryNumber().has_value());
    EXPECT_FALSE(c.tryWord().has_value());  // a quote is next
    EXPECT_EQ(c.tryQuoted(), std::optional<std::string_view>("msg"));
    EXPECT_TRUE(c.next('('));
    EXPECT_TRUE(c.skipItem());  // the whole group
    EXPECT_TRUE(c.skipItem());  // the word
    EXPECT_FALSE(c.skipItem());  // ')' is no item
    EXPECT_TRUE(c.consume(')'));
    EXPECT_TRUE(c.finished());
    EXPECT_FALSE(c.failed());

    Cursor open("(a (b c)");
    const std::size_t before = open.pos();
    EXPECT_FALSE(open.skipItem());  // unbalanced
    EXPECT_EQ(open.pos(), before);
    EXPECT_FALSE(open.tryQuoted().has_value());
    EXPECT_FALSE(open.failed());
    Cursor hex("0x 0xg 0x1f");
    EXPECT_FALSE(hex.tryInteger().has_value());
    EXPECT_EQ(hex.tryWord(), std::optional<std::string_view>("0x"));
    EXPECT_FALSE(hex.tryInteger().has_value());
    EXPECT_EQ(hex.tryWord(), std::optional<std::string_view>("0xg"));
    EXPECT_EQ(hex.tryInteger(), std::optional<long long>(31));
}

TEST(SexpCursor, TrimMessageDropsTheDatagramTail) {
    EXPECT_EQ(trimMessage(std::string_view("(ok)\n\0\0", 7)), "(ok)");
    EXPECT_EQ(trimMessage("  "), "");
    EXPECT_EQ(trimMessage(" (a) "), " (a)");
}

}  // namespace
}  // namespace rc2d::sexp
