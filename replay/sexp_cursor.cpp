// SPDX-License-Identifier: MIT
#include "replay/sexp_cursor.h"

#include <charconv>

namespace rc2d::replay {

namespace {
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool isDelimiter(char c) { return isBlank(c) || c == '(' || c == ')' || c == '"'; }
}  // namespace

void SexpCursor::skipBlanks() {
    while (pos_ < text_.size() && isBlank(text_[pos_])) ++pos_;
}

bool SexpCursor::expect(char c) {
    skipBlanks();
    if (pos_ < text_.size() && text_[pos_] == c) {
        ++pos_;
        return true;
    }
    return false;
}

bool SexpCursor::peek(char c) {
    skipBlanks();
    return pos_ < text_.size() && text_[pos_] == c;
}

std::optional<std::string_view> SexpCursor::word() {
    skipBlanks();
    const std::size_t start = pos_;
    std::size_t end = start;
    while (end < text_.size() && !isDelimiter(text_[end])) ++end;
    if (end == start) return std::nullopt;
    pos_ = end;
    return text_.substr(start, end - start);
}

std::optional<double> SexpCursor::number() {
    skipBlanks();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    double v = 0.0;
    // from_chars does not take a leading '+', which the server never prints anyway.
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || (ptr < last && !isDelimiter(*ptr))) return std::nullopt;
    pos_ += static_cast<std::size_t>(ptr - first);
    return v;
}

std::optional<long long> SexpCursor::integer() {
    skipBlanks();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    int base = 10;
    const char* digits = first;
    // The monitor serializer prints the player state word with std::showbase std::hex: "0x9".
    if (last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X')) {
        base = 16;
        digits = first + 2;
    }
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(digits, last, v, base);
    if (ec != std::errc() || (ptr < last && !isDelimiter(*ptr))) {
        // "0" printed in hex with showbase is just "0", handled by the decimal path above.
        return std::nullopt;
    }
    pos_ += static_cast<std::size_t>(ptr - first);
    return v;
}

std::optional<std::string_view> SexpCursor::quoted() {
    skipBlanks();
    if (pos_ >= text_.size() || text_[pos_] != '"') return std::nullopt;
    std::size_t i = pos_ + 1;
    while (i < text_.size() && text_[i] != '"') {
        if (text_[i] == '\\' && i + 1 < text_.size()) ++i;
        ++i;
    }
    if (i >= text_.size()) return std::nullopt;  // unterminated
    const std::string_view s = text_.substr(pos_ + 1, i - pos_ - 1);
    pos_ = i + 1;
    return s;
}

bool SexpCursor::skipItem() {
    skipBlanks();
    if (pos_ >= text_.size()) return false;
    if (text_[pos_] == '"') return quoted().has_value();
    if (text_[pos_] != '(') return word().has_value();
    int depth = 0;
    std::size_t i = pos_;
    while (i < text_.size()) {
        const char c = text_[i];
        if (c == '"') {
            ++i;
            while (i < text_.size() && text_[i] != '"') {
                if (text_[i] == '\\') ++i;
                ++i;
            }
        } else if (c == '(') {
            ++depth;
        } else if (c == ')') {
            if (--depth == 0) {
                pos_ = i + 1;
                return true;
            }
        }
        ++i;
    }
    return false;  // unbalanced
}

bool SexpCursor::atEnd() {
    skipBlanks();
    return pos_ >= text_.size();
}

}  // namespace rc2d::replay
