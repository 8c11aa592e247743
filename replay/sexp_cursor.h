// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rc2d::replay {

/// A forward-only reader over one line of rcssserver's s-expression text ("(show 1 ((b) 0 0 0
/// 0) ...)"). Every getter skips leading blanks and returns nullopt/false without consuming
/// anything useful on a mismatch, so the caller can report the column (pos()) of the failure.
class SexpCursor {
public:
    explicit SexpCursor(std::string_view text) : text_(text) {}

    /// Consumes the character c (after blanks); false if the next character is another.
    bool expect(char c);
    /// True if the next non-blank character is c (nothing consumed but blanks).
    bool peek(char c);
    /// A bare word: letters, digits, '_', '-', '.', '+', ':' ... up to a blank or bracket.
    std::optional<std::string_view> word();
    /// A number in any form the server prints (-0, 8000, 1e-05, 0x1f for hex state words).
    std::optional<double> number();
    /// An integer (decimal, or hexadecimal with a 0x prefix).
    std::optional<long long> integer();
    /// A double-quoted string; the quotes are removed, backslash escapes kept verbatim.
    std::optional<std::string_view> quoted();
    /// Skips one balanced group "( ... )" (quoted strings may hold brackets) or one token.
    bool skipItem();
    /// True when only blanks are left.
    bool atEnd();
    /// Byte offset of the next unread character (1-based column = pos() + 1).
    std::size_t pos() const { return pos_; }
    /// The unread rest of the line.
    std::string_view rest() const { return text_.substr(pos_); }

private:
    void skipBlanks();
    std::string_view text_;
    std::size_t pos_ = 0;
};

}  // namespace rc2d::replay
