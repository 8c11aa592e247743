// SPDX-License-Identifier: MIT
#include "sim/params/param_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <type_traits>

namespace rc2d::params {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0'; }

/// Parses a number token completely; false if any character is left or it does not fit.
bool toDouble(std::string_view s, double& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    if (*first == '+') ++first;  // from_chars rejects a leading '+'
    const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

bool toInt(std::string_view s, int& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), out);
    if (ec == std::errc() && ptr == s.data() + s.size()) return true;
    // The server prints ints as ints, but accept an integral real ("300.0") too.
    double d = 0.0;
    if (toDouble(s, d) && d == std::floor(d) && std::fabs(d) < 2.0e9) {
        out = static_cast<int>(d);
        return true;
    }
    return false;
}

template <typename Struct>
const ParamEntry<Struct>* findEntry(const std::vector<ParamEntry<Struct>>& table,
                                    std::string_view name) {
    // Tables are short (< 250 rows) and parsed once per connection: a linear scan is enough.
    for (const auto& e : table)
        if (e.name == name) return &e;
    return nullptr;
}

/// Stores `value` into the member; false if the text does not fit the member's type.
template <typename Struct>
bool assign(const ParamEntry<Struct>& e, std::string_view value, Struct& out) {
    return std::visit(
        [&](auto member) -> bool {
            using T = std::remove_reference_t<decltype(out.*member)>;
            if constexpr (std::is_same_v<T, double>) {
                return toDouble(value, out.*member);
            } else if constexpr (std::is_same_v<T, int>) {
                return toInt(value, out.*member);
            } else if constexpr (std::is_same_v<T, bool>) {
                if (value == "1" || value == "true") { out.*member = true; return true; }
                if (value == "0" || value == "false") { out.*member = false; return true; }
                return false;
            } else {
                if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
                    out.*member = std::string(value.substr(1, value.size() - 2));
                } else {
                    out.*member = std::string(value);
                }
                return true;
            }
        },
        e.member);
}

template <typename Struct>
ParamParseReport parseBody(std::string_view text, std::size_t i,
                           const std::vector<ParamEntry<Struct>>& table, Struct& out) {
    ParamParseReport r;
    auto fail = [&](std::size_t pos, std::string msg) {
        r.ok = false;
        r.error_pos = pos;
        r.error = std::move(msg);
        return r;
    };
    const std::size_t n = text.size();
    while (true) {
        while (i < n && isSpace(text[i])) ++i;
        if (i >= n) return fail(i, "expected '(' or ')' but the message ended");
        if (text[i] == ')') { ++i; break; }
        if (text[i] != '(') return fail(i, "expected '(' opening a (key value) group");
        ++i;
        while (i < n && isSpace(text[i])) ++i;
        const std::size_t key_pos = i;
        while (i < n && !isSpace(text[i]) && text[i] != '(' && text[i] != ')' && text[i] != '"')
            ++i;
        const std::string_view key = text.substr(key_pos, i - key_pos);
        if (key.empty()) return fail(key_pos, "expected a parameter name");
        while (i < n && isSpace(text[i])) ++i;
        const std::size_t val_pos = i;
        if (i < n && text[i] == '"') {
            ++i;
            while (i < n && text[i] != '"') ++i;
            if (i >= n) return fail(val_pos, "unterminated string value");
            ++i;
        } else {
            while (i < n && !isSpace(text[i]) && text[i] != '(' && text[i] != ')') ++i;
        }
        const std::string_view value = text.substr(val_pos, i - val_pos);
        if (value.empty()) return fail(val_pos, "expected a value for '" + std::string(key) + "'");
        while (i < n && isSpace(text[i])) ++i;
        if (i >= n || text[i] != ')')
            return fail(i, "expected ')' closing the group of '" + std::string(key) + "'");
        ++i;
        ++r.key_count;
        if (const auto* e = findEntry(table, key)) {
            if (!assign(*e, value, out))
                return fail(val_pos, "value '" + std::string(value) + "' does not fit '" +
                                         std::string(key) + "'");
            r.known_keys.emplace_back(key);
        } else {
            r.unknown.push_back({std::string(key), std::string(value), key_pos});
        }
    }
    while (i < n && isSpace(text[i])) ++i;
    if (i != n) return fail(i, "unexpected text after the closing ')'");
    return r;
}

template <typename Struct>
ParamParseReport parseMessage(std::string_view text, std::string_view head,
                              const std::vector<ParamEntry<Struct>>& table, Struct& out) {
    std::size_t i = 0;
    while (i < text.size() && isSpace(text[i])) ++i;
    if (i >= text.size() || text[i] != '(') {
        ParamParseReport r;
        r.ok = false;
        r.error_pos = i;
        r.error = "expected '(' at the start";
        return r;
    }
    ++i;
    if (text.substr(i, head.size()) != head ||
        (i + head.size() < text.size() && !isSpace(text[i + head.size()]) &&
         text[i + head.size()] != '(')) {
        ParamParseReport r;
        r.ok = false;
        r.error_pos = i;
        r.error = "expected the head '" + std::string(head) + "'";
        return r;
    }
    return parseBody(text, i + head.size(), table, out);
}

template <typename Struct>
std::string printMessage(std::string_view head, const std::vector<ParamEntry<Struct>>& table,
                         const Struct& p, int version) {
    std::string s;
    s.reserve(8192);
    s += '(';
    s += head;
    s += ' ';
    for (const auto& e : table) {
        if (e.version > version) continue;
        s += '(';
        s += e.name;
        s += ' ';
        std::visit(
            [&](auto member) {
                using T = std::remove_cv_t<std::remove_reference_t<decltype(p.*member)>>;
                if constexpr (std::is_same_v<T, double>) {
                    s += formatParamDouble(p.*member);
                } else if constexpr (std::is_same_v<T, int>) {
                    s += std::to_string(p.*member);
                } else if constexpr (std::is_same_v<T, bool>) {
                    s += (p.*member) ? '1' : '0';
                } else {
                    s += '"';
                    s += p.*member;
                    s += '"';
                }
            },
            e.member);
        s += ')';
    }
    s += ')';
    return s;
}

}  // namespace

std::string formatParamDouble(double value) {
    char buf[32];
    // std::ostream's default floatfield is %g with precision 6 (C++ [facet.num.put.virtuals]).
    const int len = std::snprintf(buf, sizeof buf, "%g", value);
    return std::string(buf, len > 0 ? static_cast<std::size_t>(len) : 0);
}

ParamParseReport parseServerParamMessage(std::string_view text, ServerParams& out) {
    return parseMessage(text, "server_param", serverParamTable(), out);
}
ParamParseReport parsePlayerParamMessage(std::string_view text, PlayerParams& out) {
    return parseMessage(text, "player_param", playerParamTable(), out);
}
ParamParseReport parsePlayerTypeMessage(std::string_view text, PlayerType& out) {
    return parseMessage(text, "player_type", playerTypeTable(), out);
}
ParamParseReport parseServerParamBody(std::string_view text, std::size_t offset,
                                      ServerParams& out) {
    return parseBody(text, offset, serverParamTable(), out);
}
ParamParseReport parsePlayerParamBody(std::string_view text, std::size_t offset,
                                      PlayerParams& out) {
    return parseBody(text, offset, playerParamTable(), out);
}
ParamParseReport parsePlayerTypeBody(std::string_view text, std::size_t offset,
                                     PlayerType& out) {
    return parseBody(text, offset, playerTypeTable(), out);
}

std::string printServerParamMessage(const ServerParams& p, int version) {
    return printMessage("server_param", serverParamTable(), p, version);
}
std::string printPlayerParamMessage(const PlayerParams& p, int version) {
    return printMessage("player_param", playerParamTable(), p, version);
}
std::string printPlayerTypeMessage(const PlayerType& t, int version) {
    return printMessage("player_type", playerTypeTable(), t, version);
}

}  // namespace rc2d::params
