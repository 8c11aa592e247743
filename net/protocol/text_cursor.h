// SPDX-License-Identifier: MIT
#pragma once

// Internal helper of the protocol parsers: a cursor over an S-expression text that records the
// first error with its byte position. Not part of the public API.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "net/protocol/messages.h"

namespace rc2d::net::detail {

inline bool isSpaceChar(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
inline bool isWordChar(char c) {
    return !isSpaceChar(c) && c != '(' && c != ')' && c != '"' && c != '\0';
}

/// Strips trailing NULs and whitespace (datagrams end in NUL; some replies in "\n").
inline std::string_view trimMessage(std::string_view t) {
    while (!t.empty() && (t.back() == '\0' || isSpaceChar(t.back()))) t.remove_suffix(1);
    return t;
}

/// Parses a whole token as a finite double (accepts "-0", "6.39889e-17", a leading '+').
inline bool parseDouble(std::string_view s, double& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;
    if (first == last) return false;
    const auto [ptr, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && ptr == last && std::isfinite(out);
}

/// Parses a whole token as an int; an integral real ("3.0") is accepted too.
inline bool parseInt(std::string_view s, int& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;
    if (first == last) return false;
    const auto [ptr, ec] = std::from_chars(first, last, out);
    if (ec == std::errc() && ptr == last) return true;
    double d = 0.0;
    if (parseDouble(s, d) && d == std::floor(d) && std::fabs(d) < 2.0e9) {
        out = static_cast<int>(d);
        return true;
    }
    return false;
}

class TextCursor {
public:
    explicit TextCursor(std::string_view text) : t_(text) {}

    std::size_t pos() const { return i_; }
    /// Skips spaces and returns the position of the next token (for error messages).
    std::size_t tokenPos() {
        skipSpace();
        return i_;
    }
    void setPos(std::size_t p) { i_ = p; }
    std::string_view text() const { return t_; }
    bool atEnd() const { return i_ >= t_.size(); }
    char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
    bool failed() const { return err_.has_value(); }
    const std::optional<ParseError>& error() const { return err_; }

    void skipSpace() {
        while (i_ < t_.size() && isSpaceChar(t_[i_])) ++i_;
    }
    /// Records the first error; always returns false so callers can `return fail(...)`.
    bool fail(std::size_t at, std::string message) {
        if (!err_) err_ = ParseError{at, std::move(message)};
        return false;
    }
    bool fail(std::string message) { return fail(i_, std::move(message)); }

    /// Skips spaces and consumes `c` if it is next.
    bool consume(char c) {
        skipSpace();
        if (peek() == c) {
            ++i_;
            return true;
        }
        return false;
    }
    bool expect(char c) {
        if (consume(c)) return true;
        return fail(atEnd() ? std::string("expected '") + c + "' but the message ended"
                            : std::string("expected '") + c + "'");
    }
    /// True if, after spaces, the next character is `c` (nothing consumed but spaces).
    bool next(char c) {
        skipSpace();
        return peek() == c;
    }

    /// The next bare word (may be empty if a parenthesis/quote/end is next).
    std::string_view word() {
        skipSpace();
        const std::size_t start = i_;
        while (i_ < t_.size() && isWordChar(t_[i_])) ++i_;
        return t_.substr(start, i_ - start);
    }
    /// The next word without consuming it.
    std::string_view peekWord() {
        const std::size_t save = i_;
        const auto w = word();
        i_ = save;
        return w;
    }
    bool expectWord(std::string_view& out, const char* what) {
        skipSpace();
        const std::size_t at = i_;
        out = word();
        if (out.empty()) return fail(at, std::string("expected ") + what);
        return true;
    }
    bool expectKeyword(std::string_view kw) {
        skipSpace();
        const std::size_t at = i_;
        if (word() != kw) return fail(at, "expected '" + std::string(kw) + "'");
        return true;
    }
    bool number(double& out, const char* what) {
        skipSpace();
        const std::size_t at = i_;
        const auto w = word();
        if (!parseDouble(w, out)) return fail(at, std::string("expected a number (") + what + ")");
        return true;
    }
    bool integer(int& out, const char* what) {
        skipSpace();
        const std::size_t at = i_;
        const auto w = word();
        if (!parseInt(w, out)) return fail(at, std::string("expected an integer (") + what + ")");
        return true;
    }
    /// A double-quoted string; `out` excludes the quotes.
    bool quoted(std::string_view& out) {
        skipSpace();
        const std::size_t at = i_;
        if (peek() != '"') return fail(at, "expected '\"'");
        const std::size_t close = t_.find('"', i_ + 1);
        if (close == std::string_view::npos) return fail(at, "unterminated string");
        out = t_.substr(i_ + 1, close - i_ - 1);
        i_ = close + 1;
        return true;
    }
    /// With the opening '(' already consumed, skips to just after the matching ')'. Quotes
    /// are honoured so a ')' inside a string does not close the group.
    bool skipGroup() {
        const std::size_t at = i_;
        int depth = 1;
        while (i_ < t_.size()) {
            const char c = t_[i_++];
            if (c == '"') {
                const std::size_t close = t_.find('"', i_);
                if (close == std::string_view::npos) return fail(i_ - 1, "unterminated string");
                i_ = close + 1;
            } else if (c == '(') {
                ++depth;
            } else if (c == ')') {
                if (--depth == 0) return true;
            }
        }
        return fail(at, "unbalanced parentheses: missing ')'");
    }
    /// Expects only spaces up to the end.
    bool expectEnd() {
        skipSpace();
        if (!atEnd()) return fail("unexpected text after the message");
        return true;
    }

private:
    std::string_view t_;
    std::size_t i_ = 0;
    std::optional<ParseError> err_;
};

}  // namespace rc2d::net::detail
