// SPDX-License-Identifier: MIT
// A deliberately small reader for the handshake dumps that come with the traces: it sets the
// ServerParams / PlayerType fields by key through the shared name tables and nothing else.
#include <fstream>

#include "sim/params/param_table.h"
#include "sim/trace/sexp.h"
#include "sim/trace/trace.h"

namespace rc2d::trace {

namespace {

template <typename Struct>
bool setByName(Struct& s, const std::vector<params::ParamEntry<Struct>>& table, const std::string& key,
               const std::string& value) {
    for (const auto& e : table) {
        if (e.name != key) continue;
        return std::visit(
            [&](auto member) -> bool {
                using M = decltype(member);
                if constexpr (std::is_same_v<M, std::string Struct::*>) {
                    std::string v = value;
                    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
                    s.*member = v;
                    return true;
                } else {
                    const auto d = detail::toNumber(value);
                    if (!d) return false;
                    if constexpr (std::is_same_v<M, double Struct::*>) s.*member = *d;
                    if constexpr (std::is_same_v<M, int Struct::*>) s.*member = static_cast<int>(*d);
                    if constexpr (std::is_same_v<M, bool Struct::*>) s.*member = *d != 0.0;
                    return true;
                }
            },
            e.member);
    }
    return true;  // unknown keys are not this reader's business
}

template <typename Struct>
bool readPairs(const detail::Node& msg, Struct& s, const std::vector<params::ParamEntry<Struct>>& table) {
    for (std::size_t i = 1; i < msg.list.size(); ++i) {
        const auto& pair = msg.list[i];
        if (!pair.is_list || pair.list.size() != 2 || pair.list[0].is_list || pair.list[1].is_list) return false;
        if (!setByName(s, table, pair.list[0].atom, pair.list[1].atom)) return false;
    }
    return true;
}

}  // namespace

Result<Handshake> loadHandshake(const std::string& path) {
    std::ifstream in(path);
    if (!in) return Error{0, "cannot open"};
    Handshake h;
    std::vector<std::string> type_lines;
    std::string line;
    int n = 0;
    bool have_server = false;
    std::vector<std::pair<int, std::string>> types;
    while (std::getline(in, line)) {
        ++n;
        if (line.rfind("(server_param ", 0) == 0) {
            const auto node = detail::parseSexp(line);
            if (!node || !readPairs(*node, h.server, params::serverParamTable())) {
                return Error{n, "bad server_param line"};
            }
            have_server = true;
        } else if (line.rfind("(player_type ", 0) == 0) {
            types.emplace_back(n, line);
        }
    }
    if (!have_server) return Error{0, "no (server_param ...) line: not a player handshake"};
    for (const auto& [ln, text] : types) {
        const auto node = detail::parseSexp(text);
        // Unlisted fields keep the type-0 values under these server parameters.
        params::PlayerType t = params::PlayerType::defaultType(h.server);
        if (!node || !readPairs(*node, t, params::playerTypeTable())) return Error{ln, "bad player_type line"};
        if (t.id < 0 || t.id > 1000) return Error{ln, "player_type id out of range"};
        if (static_cast<std::size_t>(t.id) >= h.types.size()) {
            h.types.resize(static_cast<std::size_t>(t.id) + 1, params::PlayerType::defaultType(h.server));
        }
        h.types[static_cast<std::size_t>(t.id)] = t;
    }
    if (h.types.empty()) h.types.push_back(params::PlayerType::defaultType(h.server));
    return h;
}

}  // namespace rc2d::trace
