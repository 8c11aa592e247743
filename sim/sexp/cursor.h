// SPDX-License-Identifier: MIT
#pragma once

// The one reader of rcssserver's s-expression text (server messages, commands, parameter
// messages, game and text logs): a zero-copy cursor over a string_view. It has two kinds of
// getters. The checked ones (expect, expectWord, number, integer, quoted, skipGroup, expectEnd)
// record the first failure with its byte position and return false, so a parser can
// `return c.fail(...)` and report error() once. The try ones (tryWord, tryNumber, tryInteger,
// tryQuoted, skipItem) return nullopt/false and record nothing, for readers that word their
// own messages. Everything is inline: the server-message parser runs it every cycle.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "sim/result/result.h"

namespace rc2d::sexp {

/// Blanks between tokens: space, tab, newline, carriage return.
inline bool isSpaceChar(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
/// A character of a bare word: anything but a blank, a bracket, a quote or NUL.
inline bool isWordChar(char c) {
    return !isSpaceChar(c) && c != '(' && c != ')' && c != '"' && c != '\0';
}

/// Strips trailing NULs and blanks (datagrams end in NUL; some replies in "\n").
inline std::string_view trimMessage(std::string_view t) {
    while (!t.empty() && (t.back() == '\0' || isSpaceChar(t.back()))) t.remove_suffix(1);
    return t;
}

/// Parses a whole token (an optional leading '+', then nothing left over) with from_chars.
template <class T>
inline bool parseWholeToken(std::string_view s, T& out) {
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (first != last && *first == '+') ++first;
    if (first == last) return false;
    const auto [ptr, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && ptr == last;
}

/// Parses a whole token as a finite double (accepts "-0", "6.39889e-17", a leading '+').
inline bool parseDouble(std::string_view s, double& out) {
    return parseWholeToken(s, out) && std::isfinite(out);
}

/// Parses a whole token as an int; an integral real ("3.0") is accepted too.
inline bool parseInt(std::string_view s, int& out) {
    if (parseWholeToken(s, out)) return true;
    double d = 0.0;
    if (parseDouble(s, d) && d == std::floor(d) && std::fabs(d) < 2.0e9) {
        out = static_cast<int>(d);
        return true;
    }
    return false;
}

/// Where a parse stopped: the project's Error with the byte offset (0-based) into the text and
/// what was expected there.
using rc2d::Error;

class Cursor {
public:
    explicit Cursor(std::string_view text) : t_(text) {}

    /// Byte offset of the next unread character.
    std::size_t pos() const { return i_; }
    /// Skips blanks and returns the position of the next token (for error messages).
    std::size_t tokenPos() {
        skipSpace();
        return i_;
    }
    void setPos(std::size_t p) { i_ = p; }
    std::string_view text() const { return t_; }
    /// The unread rest of the text.
    std::string_view rest() const { return t_.substr(i_); }
    /// True at the end of the text (blanks are not skipped; see finished()).
    bool atEnd() const { return i_ >= t_.size(); }
    /// Skips blanks; true if nothing else is left.
    bool finished() {
        skipSpace();
        return atEnd();
    }
    char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
    bool failed() const { return err_.has_value(); }
    const std::optional<Error>& error() const { return err_; }

    void skipSpace() {
        while (i_ < t_.size() && isSpaceChar(t_[i_])) ++i_;
    }
    /// Records the first error; always returns false so callers can `return fail(...)`.
    bool fail(std::size_t at, std::string message) {
        if (!err_) err_ = Error::at(at, std::move(message));
        return false;
    }
    bool fail(std::string message) { return fail(i_, std::move(message)); }

    /// The next word through `parse` into `out`; on failure records "expected KIND (WHAT)" at the
    /// word's start.
    template <class T, class Parse>
    bool parsedWord(T& out, const char* kind, const char* what, Parse parse) {
        skipSpace();
        const std::size_t at = i_;
        if (!parse(word(), out)) return fail(at, std::string("expected ") + kind + " (" + what + ")");
        return true;
    }

    /// Skips blanks and consumes `c` if it is next (records nothing otherwise).
    bool consume(char c) {
        skipSpace();
        if (peek() == c) {
            ++i_;
            return true;
        }
        return false;
    }
    /// consume(c), recording an error if `c` is not next.
    bool expect(char c) {
        if (consume(c)) return true;
        return fail(atEnd() ? std::string("expected '") + c + "' but the message ended"
                            : std::string("expected '") + c + "'");
    }
    /// True if, after blanks, the next character is `c` (nothing consumed but blanks).
    bool next(char c) {
        skipSpace();
        return peek() == c;
    }

    /// The next bare word (empty if a bracket, quote or the end is next).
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
    /// A word that is a finite number (parseDouble); `what` names it in the error.
    bool number(double& out, const char* what) {
        return parsedWord(out, "a number", what, [](std::string_view w, double& x) { return parseDouble(w, x); });
    }
    /// A word that is an int (parseInt); `what` names it in the error.
    bool integer(int& out, const char* what) {
        return parsedWord(out, "an integer", what, [](std::string_view w, int& x) { return parseInt(w, x); });
    }
    /// A double-quoted string; `out` excludes the quotes. A backslash keeps the next character
    /// inside the string (escapes are returned verbatim).
    bool quoted(std::string_view& out) {
        skipSpace();
        const std::size_t at = i_;
        if (peek() != '"') return fail(at, "expected '\"'");
        const std::size_t close = closingQuote(i_ + 1);
        if (close == std::string_view::npos) return fail(at, "unterminated string");
        out = t_.substr(i_ + 1, close - i_ - 1);
        i_ = close + 1;
        return true;
    }
    /// With the opening '(' already consumed, skips to just after the matching ')'. Quotes
    /// are honoured so a ')' inside a string does not close the group.
    bool skipGroup() {
        const std::size_t at = i_;
        std::size_t bad = 0;
        const std::size_t end = groupEnd(i_, bad);
        if (end == std::string_view::npos) {
            return bad == std::string_view::npos
                       ? fail(at, "unbalanced parentheses: missing ')'")
                       : fail(bad, "unterminated string");
        }
        i_ = end;
        return true;
    }
    /// Expects only blanks up to the end.
    bool expectEnd() {
        skipSpace();
        if (!atEnd()) return fail("unexpected text after the message");
        return true;
    }

    // --- try getters: nothing recorded, nothing consumed but blanks on a mismatch -----------

    /// The next bare word; nullopt if there is none.
    std::optional<std::string_view> tryWord() {
        const std::size_t save = i_;
        const auto w = word();
        if (w.empty()) {
            i_ = save;
            return std::nullopt;
        }
        return w;
    }
    /// The next word as a finite number (parseDouble).
    std::optional<double> tryNumber() {
        const std::size_t save = i_;
        double v = 0.0;
        if (parseDouble(word(), v)) return v;
        i_ = save;
        return std::nullopt;
    }
    /// The next word as an integer: decimal, or hexadecimal with a 0x prefix (the monitor log
    /// prints the player state word with std::showbase std::hex, "0x9").
    std::optional<long long> tryInteger() {
        const std::size_t save = i_;
        const auto w = word();
        std::string_view digits = w;
        int base = 10;
        if (w.size() > 2 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X')) {
            digits.remove_prefix(2);
            base = 16;
        }
        long long v = 0;
        const char* last = digits.data() + digits.size();
        const auto [ptr, ec] = std::from_chars(digits.data(), last, v, base);
        if (!digits.empty() && ec == std::errc() && ptr == last) return v;
        i_ = save;
        return std::nullopt;
    }
    /// A double-quoted string without the quotes (escapes kept verbatim).
    std::optional<std::string_view> tryQuoted() {
        skipSpace();
        if (peek() != '"') return std::nullopt;
        const std::size_t close = closingQuote(i_ + 1);
        if (close == std::string_view::npos) return std::nullopt;
        const std::string_view s = t_.substr(i_ + 1, close - i_ - 1);
        i_ = close + 1;
        return s;
    }
    /// Skips one item: a balanced group "( ... )", a quoted string or a word; false (nothing
    /// recorded, position restored) if there is none or the group is not closed.
    bool skipItem() {
        skipSpace();
        if (atEnd()) return false;
        if (peek() == '"') return tryQuoted().has_value();
        if (peek() != '(') return tryWord().has_value();
        std::size_t bad = 0;
        const std::size_t end = groupEnd(i_ + 1, bad);
        if (end == std::string_view::npos) return false;
        i_ = end;
        return true;
    }

private:
    /// The index of the '"' closing a string whose text starts at `from`; npos if none.
    std::size_t closingQuote(std::size_t from) const {
        for (std::size_t k = from; k < t_.size(); ++k) {
            if (t_[k] == '\\') {
                ++k;
            } else if (t_[k] == '"') {
                return k;
            }
        }
        return std::string_view::npos;
    }

    /// Just after the ')' closing a group whose inside starts at `from`; npos if the text ends
    /// first, with `bad` = the opening quote of an unterminated string or npos for a missing ')'.
    std::size_t groupEnd(std::size_t from, std::size_t& bad) const {
        int depth = 1;
        std::size_t k = from;
        while (k < t_.size()) {
            const char c = t_[k++];
            if (c == '"') {
                const std::size_t close = closingQuote(k);
                if (close == std::string_view::npos) {
                    bad = k - 1;
                    return std::string_view::npos;
                }
                k = close + 1;
            } else if (c == '(') {
                ++depth;
            } else if (c == ')') {
                if (--depth == 0) return k;
            }
        }
        bad = std::string_view::npos;
        return std::string_view::npos;
    }

    std::string_view t_;
    std::size_t i_ = 0;
    std::optional<Error> err_;
};

}  // namespace rc2d::sexp
