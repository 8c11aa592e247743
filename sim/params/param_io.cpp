// SPDX-License-Identifier: MIT
#include "sim/params/param_io.h"

#include <cstdio>
#include <type_traits>

#include "sim/sexp/cursor.h"

namespace rc2d::params {
namespace {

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
                return sexp::parseDouble(value, out.*member);
            } else if constexpr (std::is_same_v<T, int>) {
                return sexp::parseInt(value, out.*member);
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

Error failure(std::size_t pos, std::string message) { return Error::at(pos, std::move(message)); }

template <typename Struct>
ParamParseResult parseBody(std::string_view text, std::size_t offset,
                           const std::vector<ParamEntry<Struct>>& table, Struct& out) {
    ParamKeys r;
    sexp::Cursor c(text);
    c.setPos(offset);
    while (true) {
        if (c.finished()) return failure(c.pos(), "expected '(' or ')' but the message ended");
        if (c.consume(')')) break;
        if (!c.consume('(')) return failure(c.pos(), "expected '(' opening a (key value) group");
        const std::size_t key_pos = c.tokenPos();
        const std::string_view key = c.word();
        if (key.empty()) return failure(key_pos, "expected a parameter name");
        // A string value keeps its quotes here: assign() strips them, the unknown list shows
        // the value as it was written.
        const std::size_t val_pos = c.tokenPos();
        std::string_view value;
        if (c.peek() == '"') {
            std::string_view inner;
            if (!c.quoted(inner)) return failure(val_pos, "unterminated string value");
            value = text.substr(val_pos, c.pos() - val_pos);
        } else {
            value = c.word();
        }
        if (value.empty())
            return failure(val_pos, "expected a value for '" + std::string(key) + "'");
        if (!c.consume(')'))
            return failure(c.pos(), "expected ')' closing the group of '" + std::string(key) + "'");
        ++r.key_count;
        if (const auto* e = findEntry(table, key)) {
            if (!assign(*e, value, out))
                return failure(val_pos, "value '" + std::string(value) + "' does not fit '" +
                                            std::string(key) + "'");
            r.known_keys.emplace_back(key);
        } else {
            r.unknown.push_back({std::string(key), std::string(value), key_pos});
        }
    }
    if (!c.finished()) return failure(c.pos(), "unexpected text after the closing ')'");
    return r;
}

template <typename Struct>
ParamParseResult parseMessage(std::string_view text, std::string_view head,
                              const std::vector<ParamEntry<Struct>>& table, Struct& out) {
    // A datagram's trailing NUL and newline are not part of the message.
    const std::string_view t = sexp::trimMessage(text);
    sexp::Cursor c(t);
    if (!c.consume('(')) return failure(c.pos(), "expected '(' at the start");
    const std::size_t head_pos = c.pos();
    if (c.word() != head) return failure(head_pos, "expected the head '" + std::string(head) + "'");
    return parseBody(t, c.pos(), table, out);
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

ParamParseResult parseServerParamMessage(std::string_view text, ServerParams& out) {
    return parseMessage(text, "server_param", serverParamTable(), out);
}
ParamParseResult parsePlayerParamMessage(std::string_view text, PlayerParams& out) {
    return parseMessage(text, "player_param", playerParamTable(), out);
}
ParamParseResult parsePlayerTypeMessage(std::string_view text, PlayerType& out) {
    return parseMessage(text, "player_type", playerTypeTable(), out);
}
ParamParseResult parseServerParamBody(std::string_view text, std::size_t offset,
                                      ServerParams& out) {
    return parseBody(text, offset, serverParamTable(), out);
}
ParamParseResult parsePlayerParamBody(std::string_view text, std::size_t offset,
                                      PlayerParams& out) {
    return parseBody(text, offset, playerParamTable(), out);
}
ParamParseResult parsePlayerTypeBody(std::string_view text, std::size_t offset,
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
