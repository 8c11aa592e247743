// SPDX-License-Identifier: MIT
// The handshake dumps that come with the traces: the server_param and player_type lines are
// read by the parameter parser (sim/params/param_io), the one reader of those messages.
#include <fstream>

#include "sim/params/param_io.h"
#include "sim/trace/trace.h"

namespace rc2d::trace {

Result<Handshake> loadHandshake(const std::string& path) {
    std::ifstream in(path);
    if (!in) return Error("cannot open");
    Handshake h;
    std::vector<std::string> type_lines;
    std::string line;
    int n = 0;
    bool have_server = false;
    std::vector<std::pair<int, std::string>> types;
    while (std::getline(in, line)) {
        ++n;
        if (line.rfind("(server_param ", 0) == 0) {
            const auto rep = params::parseServerParamMessage(line, h.server);
            if (!rep) return Error::atLine(n, "bad server_param line: " + rep.message());
            have_server = true;
        } else if (line.rfind("(player_type ", 0) == 0) {
            types.emplace_back(n, line);
        }
    }
    if (!have_server) return Error("no (server_param ...) line: not a player handshake");
    for (const auto& [ln, text] : types) {
        // Unlisted fields keep the type-0 values under these server parameters.
        params::PlayerType t = params::PlayerType::defaultType(h.server);
        if (const auto rep = params::parsePlayerTypeMessage(text, t); !rep)
            return Error::atLine(ln, "bad player_type line: " + rep.message());
        if (t.id < 0 || t.id > 1000) return Error::atLine(ln, "player_type id out of range");
        if (static_cast<std::size_t>(t.id) >= h.types.size()) {
            h.types.resize(static_cast<std::size_t>(t.id) + 1, params::PlayerType::defaultType(h.server));
        }
        h.types[static_cast<std::size_t>(t.id)] = t;
    }
    if (h.types.empty()) h.types.push_back(params::PlayerType::defaultType(h.server));
    return h;
}

}  // namespace rc2d::trace
