// SPDX-License-Identifier: MIT
#include "sim/trace/trace.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/physics/command_parser.h"
#include "sim/physics/formulas.h"
#include "sim/sexp/cursor.h"

namespace rc2d::trace {

namespace {

using nlohmann::json;

// Reads a numeric member; fullstate numbers are always present, so a missing one is an error.
bool num(const json& obj, const char* key, double& out, std::string& err) {
    const auto it = obj.find(key);
    if (it == obj.end() || !it->is_number()) {
        err = std::string("missing number '") + key + "'";
        return false;
    }
    out = it->get<double>();
    return true;
}

bool readPlayer(const json& p, ObservedPlayer& o, std::string& err);

bool readSnapshot(const json& j, Snapshot& s, std::string& err) {
    if (!j.is_object() || !j.contains("ball") || !j.contains("player")) {
        err = "snapshot needs 'ball' and 'player'";
        return false;
    }
    const json& b = j["ball"];
    if (!num(b, "x", s.ball.x, err) || !num(b, "y", s.ball.y, err) || !num(b, "vx", s.ball.vx, err) ||
        !num(b, "vy", s.ball.vy, err))
        return false;
    if (!readPlayer(j["player"], s.player, err)) return false;
    if (j.contains("others")) {
        if (!j["others"].is_array()) {
            err = "'others' must be a list";
            return false;
        }
        for (const auto& oj : j["others"]) {
            ObservedPlayer o;
            if (!readPlayer(oj, o, err)) return false;
            const auto side = oj.find("side");
            const auto unum = oj.find("unum");
            if ((side != oj.end() && !side->is_string()) || (unum != oj.end() && !unum->is_number_integer())) {
                err = "'others': side must be a string and unum an integer";
                return false;
            }
            o.left = oj.value("side", "l") != "r";
            o.unum = oj.value("unum", 0);
            s.others.push_back(std::move(o));
        }
    }
    return true;
}

bool readPlayer(const json& p, ObservedPlayer& o, std::string& err) {
    if (!p.is_object()) {
        err = "a player must be an object";
        return false;
    }
    if (!num(p, "x", o.x, err) || !num(p, "y", o.y, err) || !num(p, "vx", o.vx, err) ||
        !num(p, "vy", o.vy, err) || !num(p, "body", o.body_deg, err) || !num(p, "neck", o.neck_deg, err) ||
        !num(p, "stamina", o.stamina, err) || !num(p, "effort", o.effort, err) ||
        !num(p, "recovery", o.recovery, err) || !num(p, "capacity", o.capacity, err))
        return false;
    double type = 0;
    if (!num(p, "type", type, err)) return false;
    if (type != std::floor(type) || type < 0 || type > 1000) {
        err = "'type' must be a player type id (an integer in 0..1000)";
        return false;
    }
    o.type = static_cast<int>(type);
    if (p.contains("flags") && p["flags"].is_array()) {
        for (const auto& f : p["flags"]) {
            if (f.is_string()) o.flags.push_back(f.get<std::string>());
        }
    }
    return true;
}

}  // namespace

Result<physics::PlayerCommands> parseCommands(const std::vector<std::string>& texts) {
    physics::PlayerCommands out;
    bool body_set = false;
    for (const auto& text : texts) {
        sexp::Cursor c(text);
        const std::string_view head = c.consume('(') ? c.word() : std::string_view{};
        if (head.empty()) return Error("unparsable command '" + text + "'");
        if (!physics::isModelCommandHead(head)) {
            // say, change_view, pointto, ...: nothing the physics model acts on, but the text
            // must still be one balanced command.
            if (!c.skipGroup() || !c.expectEnd()) return Error("unparsable command '" + text + "'");
            continue;
        }
        physics::ModelCommand m;
        if (!physics::readModelCommand(c, head, m) || !c.expectEnd()) {
            const auto& e = c.error();
            return Error("bad arguments in '" + text + "'" +
                                (e ? ": " + e->message + " at byte " + std::to_string(e->pos.value_or(0)) : ""));
        }
        const auto body = physics::bodyCommandOf(m);
        if (!body) {
            if (!out.turn_neck_deg) out.turn_neck_deg = std::get<physics::TurnNeck>(m).moment_deg;
            continue;
        }
        if (!body_set) {
            out.body = *body;
            body_set = true;
        } else if (!out.legs && std::holds_alternative<physics::BipedalDash>(*body)) {
            // A later bipedal dash checks only the legs (fact sheet Q1); step() decides
            // whether the first command left them free.
            out.legs = std::get<physics::BipedalDash>(*body);
        }
    }
    return out;
}

namespace {

/// A play-mode name as a trace writes it; the referee's "goal_l_N" form counts as goal_l.
physics::PlayMode playModeOf(std::string_view name) {
    const physics::PlayMode m = physics::playModeFromString(name);
    if (m != physics::PlayMode::Unknown) return m;
    if (name.substr(0, 7) == "goal_l_") return physics::PlayMode::AfterGoalL;
    if (name.substr(0, 7) == "goal_r_") return physics::PlayMode::AfterGoalR;
    return m;
}

}  // namespace

Result<Record> parseRecord(std::string_view json_line, int line) {
    const json j = json::parse(json_line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return Error::atLine(line, "not a JSON object");
    Record r;
    r.line = line;
    std::string err;
    try {
        r.scenario = j.value("scenario", "");
        r.case_name = j.value("case", "");
        r.step = j.value("step", 0);
        r.cycle = j.value("cycle", 0);
        const std::string pmode = j.value("pmode_after", "");
        if (!pmode.empty()) r.pmode_after = playModeOf(pmode);
    } catch (const json::exception& e) {
        return Error::atLine(line, std::string("bad header field: ") + e.what());
    }
    if (!j.contains("before") || !j.contains("after"))
        return Error::atLine(line, "not a physics trace record: it needs the keys 'before' and 'after' (and "
                           "'command'; the format of tests/data/physics/*.jsonl)");
    if (!readSnapshot(j["before"], r.before, err)) return Error::atLine(line, "before: " + err);
    if (!readSnapshot(j["after"], r.after, err)) return Error::atLine(line, "after: " + err);
    if (j.contains("trainer") && j["trainer"].is_array()) {
        for (const auto& t : j["trainer"]) {
            if (!t.is_string()) return Error::atLine(line, "trainer entries must be strings");
            r.trainer.push_back(t.get<std::string>());
            const std::string& s = r.trainer.back();
            if (s.rfind("(move (ball)", 0) == 0) r.trainer_moved_ball = true;
            if (s.rfind("(move (player", 0) == 0) r.trainer_moved_player = true;
            constexpr std::string_view kChange = "(change_mode ";
            if (std::string_view(s).substr(0, kChange.size()) == kChange) {
                std::string_view m = std::string_view(s).substr(kChange.size());
                if (!m.empty() && m.back() == ')') m.remove_suffix(1);
                r.trainer_mode = playModeOf(m);
            }
        }
    }
    if (j.contains("command")) {
        const json& c = j["command"];
        if (c.is_string()) {
            if (!c.get<std::string>().empty()) r.command_texts.push_back(c.get<std::string>());
        } else if (c.is_array()) {
            for (const auto& x : c) {
                if (!x.is_string()) return Error::atLine(line, "command entries must be strings");
                r.command_texts.push_back(x.get<std::string>());
            }
        } else {
            return Error::atLine(line, "command must be a string or a list");
        }
    }
    auto cmds = parseCommands(r.command_texts);
    if (!cmds) return Error::atLine(line, cmds.message());
    r.commands = *cmds;
    const auto fs_it = j.find("fullstate_after");
    if (fs_it != j.end() && !fs_it->is_string()) return Error::atLine(line, "fullstate_after must be a string");
    const std::string fs = j.value("fullstate_after", "");
    r.goalie = fs.find("((p l 1 g ") != std::string::npos || fs.find("((p r 1 g ") != std::string::npos;
    r.left_side = fs.find("((p r ") == std::string::npos;
    return r;
}

Result<Trace> loadTrace(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return Error(path + " is a directory, not a trace");
    std::ifstream in(path);
    if (!in) return Error("cannot open");
    Trace t;
    t.path = path;
    std::string line;
    int n = 0;
    bool left_play_on = false;
    while (std::getline(in, line)) {
        ++n;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        auto r = parseRecord(line, n);
        if (!r) return r.error();
        auto& rec = *r;
        if (rec.pmode_after != physics::PlayMode::PlayOn) left_play_on = true;
        t.records.push_back(std::move(rec));
    }
    if (t.records.empty()) return Error("no records (the file holds only blank lines)");
    t.referees = left_play_on;
    // The meta file names the server's options: coach mode without coach_w_referee removes
    // the referees (Stadium::init).
    std::string meta = path;
    if (meta.size() > 6 && meta.substr(meta.size() - 6) == ".jsonl") {
        meta = meta.substr(0, meta.size() - 6) + ".meta.json";
        std::ifstream mf(meta);
        if (mf) {
            const json m = json::parse(mf, nullptr, false);
            if (!m.is_discarded() && m.contains("server_cmdline") && m["server_cmdline"].is_string()) {
                const std::string cmd = m["server_cmdline"].get<std::string>();
                const bool coach = cmd.find("server::coach=true") != std::string::npos ||
                                   cmd.find("server::coach=1") != std::string::npos;
                const bool with_ref = cmd.find("server::coach_w_referee=true") != std::string::npos ||
                                      cmd.find("server::coach_w_referee=1") != std::string::npos;
                t.referees = !coach || with_ref;
            }
        }
    }
    return t;
}

std::string handshakePathFor(const std::string& trace_path) {
    std::string stem = trace_path;
    if (stem.size() > 6 && stem.substr(stem.size() - 6) == ".jsonl") stem = stem.substr(0, stem.size() - 6);
    return stem + "_player_handshake.txt";
}

physics::BallState toBallState(const ObservedBall& b) {
    physics::BallState s;
    s.pos = {b.x, b.y};
    s.vel = {b.vx, b.vy};
    return s;
}

physics::PlayerState toPlayerState(const ObservedPlayer& p, bool goalie, bool left_side) {
    physics::PlayerState s;
    s.pos = {p.x, p.y};
    s.vel = {p.vx, p.vy};
    s.body_rad = p.body_deg * physics::kDeg2Rad;
    s.neck_rad = p.neck_deg * physics::kDeg2Rad;
    s.pending_body_rad = s.body_rad;
    s.pending_neck_rad = s.neck_rad;
    s.stamina = p.stamina;
    s.effort = p.effort;
    s.recovery = p.recovery;
    s.capacity = p.capacity;
    s.type_index = p.type;
    s.goalie = goalie;
    s.side = left_side ? physics::Side::Left : physics::Side::Right;
    return s;
}

}  // namespace rc2d::trace
