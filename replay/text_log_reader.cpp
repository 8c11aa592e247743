// SPDX-License-Identifier: MIT
// Text log (.rcl) reader. Logger::writeTextLog prefixes every line with
// "time,stoppage<TAB>"; received client messages are "Recv NAME: MESSAGE" where NAME is
// TEAM_UNUM for players and TEAM_Coach for online coaches. The client command grammar is
// player_command_parser.ypp (rcssserver 19).
#include <algorithm>
#include <charconv>

#include "replay/text_log.h"
#include "sim/physics/command_parser.h"
#include "sim/sexp/cursor.h"

namespace rc2d::replay {

physics::PlayerCommands PlayerCycleCommands::effective(bool move_allowed) const {
    physics::PlayerCommands pc;
    for (const auto& b : body) {
        // Player::move returns without taking the slot when moving is not allowed.
        if (std::holds_alternative<physics::Move>(b) && !move_allowed) continue;
        pc.body = b;
        break;
    }
    if (!turn_necks.empty()) pc.turn_neck_deg = turn_necks.front();
    return pc;
}

const PlayerCycleCommands* TextLog::find(int time, int stoppage, std::string_view team,
                                         int unum) const {
    const auto it = std::lower_bound(cycles.begin(), cycles.end(), std::pair{time, stoppage},
                                     [](const CycleCommands& c, const std::pair<int, int>& k) {
                                         return std::pair{c.time, c.stoppage} < k;
                                     });
    if (it == cycles.end() || it->time != time || it->stoppage != stoppage) return nullptr;
    for (const auto& p : it->players) {
        if (p.unum == unum && p.team == team) return &p;
    }
    return nullptr;
}

namespace {

// One command, the cursor after "(name": the model's commands through the one command parser
// (sim/physics/command_parser.h), which also reads their ')'; done is noted; any other
// command is skipped whole. False if the command is malformed.
bool parseCommand(std::string_view name, sexp::Cursor& c, PlayerCycleCommands& out) {
    if (physics::isModelCommandHead(name)) {
        physics::ModelCommand m;
        if (!physics::readModelCommand(c, name, m)) return false;
        if (const auto body = physics::bodyCommandOf(m)) {
            out.body.push_back(*body);
        } else {
            out.turn_necks.push_back(std::get<physics::TurnNeck>(m).moment_deg);
        }
        return true;
    }
    if (name == "done") out.done = true;
    // Commands without physical effect (say, change_view, attentionto, ear, pointto, ...).
    while (!c.next(')')) {
        if (!c.skipItem()) return false;
    }
    return c.consume(')');
}

}  // namespace

void parsePlayerMessage(std::string_view msg, PlayerCycleCommands& out) {
    std::string_view rest = msg;
    while (true) {
        sexp::Cursor c(rest);
        if (c.finished()) return;
        if (!c.next('(')) {
            ++out.unparsed;  // garbage between commands: the server's parser rejects it too
            return;
        }
        c.consume('(');
        const auto name = c.tryWord();
        if (name && parseCommand(*name, c, out)) {
            rest = c.rest();
            continue;
        }
        ++out.unparsed;
        // Resynchronise after the balanced group the bad command started.
        sexp::Cursor again(rest);
        if (!again.skipItem()) return;
        rest = again.rest();
    }
}

namespace {

bool parseStamp(std::string_view line, int& time, int& stoppage, std::string_view& body) {
    const auto tab = line.find('\t');
    if (tab == std::string_view::npos) return false;
    const auto comma = line.find(',');
    if (comma == std::string_view::npos || comma > tab) return false;
    const auto r1 = std::from_chars(line.data(), line.data() + comma, time);
    const auto r2 = std::from_chars(line.data() + comma + 1, line.data() + tab, stoppage);
    if (r1.ec != std::errc() || r1.ptr != line.data() + comma || r2.ec != std::errc() ||
        r2.ptr != line.data() + tab || time < 0 || stoppage < 0) {
        return false;
    }
    body = line.substr(tab + 1);
    return true;
}

}  // namespace

Status readTextLog(const std::string& path, TextLog& log) {
    log = TextLog{};
    LineSource src(path);
    if (!src.ok()) return src.error()->inFile(path);
    std::string line;
    while (src.next(line)) {
        if (line.empty()) continue;
        int time = 0, stoppage = 0;
        std::string_view body;
        if (!parseStamp(line, time, stoppage, body)) {
            return Error::atLine(src.lineNumber(), "expected 'TIME,STOPPAGE<TAB>...' at the start of the line").inFile(path);
        }
        if (!log.cycles.empty()) {
            const auto& last = log.cycles.back();
            if (std::pair{time, stoppage} < std::pair{last.time, last.stoppage}) {
                return Error::atLine(src.lineNumber(), "time " + std::to_string(time) + "," +
                                                              std::to_string(stoppage) +
                                                              " goes back").inFile(path);
            }
        }
        constexpr std::string_view kRecv = "Recv ";
        if (body.substr(0, 9) == "(referee ") {
            const auto end = body.rfind(')');
            if (end == std::string_view::npos || end < 9) {
                return Error::atLine(src.lineNumber(), "unterminated (referee ...)").inFile(path);
            }
            log.referee.push_back({time, stoppage, std::string(body.substr(9, end - 9))});
            continue;
        }
        if (body.substr(0, kRecv.size()) != kRecv) {
            ++log.other_lines;
            continue;
        }
        const auto colon = body.find(": ");
        if (colon == std::string_view::npos) {
            return Error::atLine(src.lineNumber(), "expected 'Recv NAME: MESSAGE'").inFile(path);
        }
        const std::string_view name = body.substr(kRecv.size(), colon - kRecv.size());
        const auto us = name.rfind('_');
        int unum = 0;
        const auto r = us == std::string_view::npos
                           ? std::from_chars_result{name.data(), std::errc::invalid_argument}
                           : std::from_chars(name.data() + us + 1, name.data() + name.size(), unum);
        if (us == std::string_view::npos || r.ec != std::errc() ||
            r.ptr != name.data() + name.size() || unum < 1 || unum > 11) {
            ++log.other_lines;  // coach (TEAM_Coach) or a trainer
            continue;
        }
        const std::string_view team = name.substr(0, us);
        if (log.cycles.empty() || log.cycles.back().time != time ||
            log.cycles.back().stoppage != stoppage) {
            log.cycles.push_back({time, stoppage, {}});
        }
        auto& players = log.cycles.back().players;
        auto it = std::find_if(players.begin(), players.end(), [&](const PlayerCycleCommands& p) {
            return p.unum == unum && p.team == team;
        });
        if (it == players.end()) {
            players.push_back({});
            it = players.end() - 1;
            it->team = std::string(team);
            it->unum = unum;
        }
        parsePlayerMessage(body.substr(colon + 2), *it);
        ++log.player_lines;
    }
    if (src.error()) return src.error()->inFile(path);
    if (src.lineNumber() == 0) return Error("empty file").inFile(path);
    return {};
}

}  // namespace rc2d::replay
