// SPDX-License-Identifier: MIT
// Game log reader for the text formats ULG4, ULG5 and ULG6. The layouts follow rcssserver's
// monitor serializers (serializermonitor.cpp): log version N uses SerializerMonitorStdv(N-1)
// (Logger::open), and DispSenderLoggerV4::sendShow writes, per player,
//   ((side unum) type state x y vx vy body neck [px py] (v h|l width) [(fp dist dir)]
//    (s stamina effort recovery [capacity]) [(f side unum)] (c counts...))
// where (fp ...) and the 12th count exist from v6 and capacity from v5.
#include <string>
#include <string_view>

#include "replay/game_log.h"
#include "sim/params/param_io.h"
#include "sim/sexp/cursor.h"

namespace rc2d::replay {

const PlayerFrame* Frame::find(physics::Side side, int unum) const {
    for (const auto& p : players) {
        if (p.side == side && p.unum == unum) return &p;
    }
    return nullptr;
}

namespace {

Error at(const sexp::Cursor& c, std::string_view what) {
    return Error(std::string(what) + " at column " + std::to_string(c.pos() + 1));
}

std::optional<physics::Side> sideOf(std::string_view s) {
    if (s == "l") return physics::Side::Left;
    if (s == "r") return physics::Side::Right;
    return {};
}

// Reads n numbers into out[0..n).
bool numbers(sexp::Cursor& c, double* out, int n) {
    for (int i = 0; i < n; ++i) {
        const auto v = c.tryNumber();
        if (!v) return false;
        out[i] = *v;
    }
    return true;
}

Status parsePlayer(sexp::Cursor& c, int version, PlayerFrame& p) {
    // "(" already consumed by the caller; next is "(l 1)".
    if (!c.consume('(')) return at(c, "expected '(' before the player id");
    const auto side = c.tryWord();
    const auto s = side ? sideOf(*side) : std::nullopt;
    if (!s) return at(c, "expected player side l or r");
    p.side = *s;
    const auto unum = c.tryInteger();
    if (!unum || *unum < 1 || *unum > 11) return at(c, "expected a uniform number 1..11");
    p.unum = static_cast<int>(*unum);
    if (!c.consume(')')) return at(c, "expected ')' after the player id");
    const auto type = c.tryInteger();
    if (!type || *type < 0) return at(c, "expected the player type");
    p.type = static_cast<int>(*type);
    const auto state = c.tryInteger();
    if (!state || *state < 0) return at(c, "expected the player state word");
    p.state = static_cast<std::uint32_t>(*state);
    double v[6];
    if (!numbers(c, v, 6)) return at(c, "expected x y vx vy body neck");
    p.pos = {v[0], v[1]};
    p.vel = {v[2], v[3]};
    p.body_deg = v[4];
    p.neck_deg = v[5];
    if (!c.next('(')) {  // the arm target, printed only while pointing
        double a[2];
        if (!numbers(c, a, 2)) return at(c, "expected the pointing target or '('");
        p.point_to = Vec2{a[0], a[1]};
    }
    bool seen_stamina = false;
    bool seen_counts = false;
    while (c.consume('(')) {
        const auto tag = c.tryWord();
        if (!tag) return at(c, "expected a player sub-item tag");
        if (*tag == "v") {
            const auto q = c.tryWord();
            const auto w = c.tryNumber();
            if (!q || (*q != "h" && *q != "l") || !w) return at(c, "bad view mode (v h|l width)");
            p.high_quality = *q == "h";
            p.view_width_deg = *w;
        } else if (*tag == "fp") {
            double f[2];
            if (!numbers(c, f, 2)) return at(c, "bad focus point (fp dist dir)");
            p.focus_dist = f[0];
            p.focus_dir_deg = f[1];
        } else if (*tag == "s") {
            double st[4];
            const int n = version >= 5 ? 4 : 3;
            if (!numbers(c, st, n)) {
                return at(c, version >= 5 ? "bad stamina (s stamina effort recovery capacity)"
                                          : "bad stamina (s stamina effort recovery)");
            }
            p.stamina = st[0];
            p.effort = st[1];
            p.recovery = st[2];
            if (n == 4) p.capacity = st[3];
            seen_stamina = true;
        } else if (*tag == "f") {
            const auto fs = c.tryWord();
            const auto fsd = fs ? sideOf(*fs) : std::nullopt;
            const auto fu = c.tryInteger();
            if (!fsd || !fu) return at(c, "bad attention target (f side unum)");
            p.attention_side = *fsd;
            p.attention_unum = static_cast<int>(*fu);
        } else if (*tag == "c") {
            const int n = version >= 6 ? 12 : 11;
            for (int i = 0; i < n; ++i) {
                const auto k = c.tryInteger();
                if (!k) return at(c, "expected " + std::to_string(n) + " command counts");
                p.counts[static_cast<std::size_t>(i)] = static_cast<int>(*k);
            }
            p.n_counts = n;
            seen_counts = true;
        } else {
            return at(c, "unknown player sub-item '" + std::string(*tag) + "'");
        }
        if (!c.consume(')')) return at(c, "expected ')' closing (" + std::string(*tag) + " ...)");
    }
    if (!seen_stamina) return at(c, "player without (s ...) stamina");
    if (!seen_counts) return at(c, "player without (c ...) counts");
    if (!c.consume(')')) return at(c, "expected ')' closing the player");
    return {};
}

}  // namespace

Status parseShowLine(std::string_view line, int version, Frame& frame) {
    sexp::Cursor c(line);
    if (!c.consume('(')) return at(c, "expected '('");
    const auto tag = c.tryWord();
    if (!tag || *tag != "show") return at(c, "expected 'show'");
    const auto t = c.tryInteger();
    if (!t) return at(c, "expected the show time");
    frame.time = static_cast<int>(*t);
    // ((b) x y vx vy)
    if (!c.consume('(') || !c.consume('(') || c.tryWord() != std::optional<std::string_view>("b") ||
        !c.consume(')')) {
        return at(c, "expected the ball ((b) x y vx vy)");
    }
    double b[4];
    if (!numbers(c, b, 4)) return at(c, "expected ball x y vx vy");
    frame.ball.pos = {b[0], b[1]};
    frame.ball.vel = {b[2], b[3]};
    if (!c.consume(')')) return at(c, "expected ')' closing the ball");
    frame.players.clear();
    while (c.consume('(')) {
        PlayerFrame p;
        if (auto st = parsePlayer(c, version, p); !st) return st;
        frame.players.push_back(p);
    }
    if (!c.consume(')')) return at(c, "expected ')' closing the show");
    if (!c.finished()) return at(c, "unexpected text after the show");
    return {};
}

namespace {

// Handles one non-show line.
Status parseOtherLine(std::string_view line, GameLog& log, PlayMode& mode, int& score_l,
                      int& score_r) {
    sexp::Cursor c(line);
    if (!c.consume('(')) return at(c, "expected '('");
    const auto tag = c.tryWord();
    if (!tag) return at(c, "expected a line tag");
    if (*tag == "playmode") {
        const auto t = c.tryInteger();
        const auto m = c.tryWord();
        const PlayMode pm = m ? physics::playModeFromString(*m) : PlayMode::Unknown;
        if (!t || pm == PlayMode::Unknown) return at(c, "bad (playmode T mode)");
        mode = pm;
    } else if (*tag == "team") {
        const auto t = c.tryInteger();
        const auto l = c.tryWord();
        const auto r = c.tryWord();
        const auto sl = c.tryInteger();
        const auto sr = c.tryInteger();
        if (!t || !l || !r || !sl || !sr) return at(c, "bad (team T left right score_l score_r)");
        log.team_l = *l;
        log.team_r = *r;
        score_l = static_cast<int>(*sl);
        score_r = static_cast<int>(*sr);
        // Penalty shoot-out counts may follow; they are not needed for replay.
        while (c.tryInteger()) {
        }
    } else if (*tag == "msg") {
        const auto t = c.tryInteger();
        const auto board = c.tryInteger();
        const auto text = c.tryQuoted();
        if (!t || !board || !text) return at(c, "bad (msg T board \"text\")");
        log.messages.push_back({static_cast<int>(*t), static_cast<int>(*board), std::string(*text)});
    } else if (*tag == "server_param") {
        const auto rep = params::parseServerParamMessage(line, log.server);
        if (!rep) return Error(rep.message() + " at column " + std::to_string(rep.error().pos.value_or(0) + 1));
        log.has_server_param = true;
        return {};
    } else if (*tag == "player_param") {
        const auto rep = params::parsePlayerParamMessage(line, log.player_params);
        if (!rep) return Error(rep.message() + " at column " + std::to_string(rep.error().pos.value_or(0) + 1));
        return {};
    } else if (*tag == "player_type") {
        params::PlayerType type;
        const auto rep = params::parsePlayerTypeMessage(line, type);
        if (!rep) return Error(rep.message() + " at column " + std::to_string(rep.error().pos.value_or(0) + 1));
        if (type.id < 0 || type.id > 63) return Error("player_type id out of range");
        if (log.types.size() <= static_cast<std::size_t>(type.id)) {
            log.types.resize(static_cast<std::size_t>(type.id) + 1);
        }
        log.types[static_cast<std::size_t>(type.id)] = type;
        return {};
    } else {
        // Lines a newer server might add (e.g. team_graphic): skip, but they must be balanced.
        sexp::Cursor whole(line);
        if (!whole.skipItem() || !whole.finished()) return at(whole, "unbalanced brackets");
        return {};
    }
    if (!c.consume(')')) return at(c, "expected ')' closing the line");
    if (!c.finished()) return at(c, "unexpected text after the line");
    return {};
}

}  // namespace

Status readGameLog(const std::string& path, GameLog& log) {
    log = GameLog{};
    LineSource src(path);
    if (!src.ok()) return src.error()->inFile(path);
    std::string line;
    if (!src.next(line)) return (src.error() ? *src.error() : Error("empty file")).inFile(path);
    if (line.size() != 4 || line.compare(0, 3, "ULG") != 0 || line[3] < '4' || line[3] > '6') {
        // v1-v3 are binary; JSON logs (version -1) are not supported either.
        return Error::atLine(1, "not a text game log of version 4, 5 or 6 (first line '" +
                                    line.substr(0, 16) + "')")
            .inFile(path);
    }
    log.version = line[3] - '0';
    PlayMode mode = PlayMode::Unknown;
    int score_l = 0, score_r = 0;
    while (src.next(line)) {
        if (line.empty()) continue;
        if (line.compare(0, 6, "(show ") == 0) {
            Frame f;
            if (auto st = parseShowLine(line, log.version, f); !st)
                return Error::atLine(src.lineNumber(), st.message()).inFile(path);
            f.line = src.lineNumber();
            f.mode = mode;
            f.score_l = score_l;
            f.score_r = score_r;
            if (!log.frames.empty()) {
                const Frame& prev = log.frames.back();
                if (f.time < prev.time) {
                    return Error::atLine(src.lineNumber(), "show time " + std::to_string(f.time) +
                                                               " goes back from " +
                                                               std::to_string(prev.time))
                        .inFile(path);
                }
                // Shows are written every step except before_kick_off; during stoppages the
                // time stands still, so the k-th show of a time is stoppage cycle k.
                f.stoppage = f.time == prev.time ? prev.stoppage + 1 : 0;
            }
            log.frames.push_back(std::move(f));
        } else if (auto st = parseOtherLine(line, log, mode, score_l, score_r); !st) {
            return Error::atLine(src.lineNumber(), st.message()).inFile(path);
        }
    }
    if (src.error()) return src.error()->inFile(path);
    return {};
}

}  // namespace rc2d::replay
