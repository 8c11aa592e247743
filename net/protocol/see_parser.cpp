// SPDX-License-Identifier: MIT
// (see ...), (sense_body ...) and (fullstate ...) parsers. Formats from rcssserver 19.0.0
// visualsenderplayer.cpp + serializerplayerstdv8/v13/v18.cpp (see), bodysender.cpp +
// serializerplayerstd*.cpp serializeBody* (sense_body), fullstatesender.cpp (fullstate).
#include <array>

#include "net/protocol/message_parsers.h"

namespace rc2d::net::detail {
namespace {

enum class ObjKind : std::uint8_t { Landmark, Ball, Player, Line };

struct ObjName {
    ObjKind kind = ObjKind::Landmark;
    bool close = false;
    bool goal = false;
    char line = 'l';
    std::string name;  // landmarks
    std::optional<std::string_view> team;
    std::optional<int> unum;
    bool goalie = false;
};

bool isShortToken(std::string_view w) {
    if (w.empty() || w.size() > 2) return false;
    for (char ch : w)
        if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9'))) return false;
    return true;
}

/// Parses the "(f c t)" / "(p "T" 3 goalie)" / "(B)" name group, with the '(' consumed.
bool parseObjName(sexp::Cursor& c, ObjName& n) {
    c.skipSpace();
    const std::size_t at = c.tokenPos();
    const std::string_view first = c.word();
    if (first == "f" || first == "flag" || first == "g" || first == "goal") {
        n.kind = ObjKind::Landmark;
        n.goal = first[0] == 'g';
        n.name.assign(1, first[0]);
        int tokens = 0;
        while (!c.next(')')) {
            const std::size_t tat = c.tokenPos();
            const std::string_view w = c.word();
            if (!isShortToken(w)) return c.fail(tat, "expected a landmark name part");
            n.name += ' ';
            n.name.append(w);
            if (++tokens > 4) return c.fail(tat, "landmark name too long");
        }
        if (tokens == 0) return c.fail(at, "landmark name without parts");
        if (n.goal && tokens != 1) return c.fail(at, "goal name must be (g l) or (g r)");
        return c.expect(')');
    }
    if (first == "l" || first == "line") {
        n.kind = ObjKind::Line;
        c.skipSpace();
        const std::size_t tat = c.tokenPos();
        const std::string_view w = c.word();
        if (w != "l" && w != "r" && w != "t" && w != "b") return c.fail(tat, "expected l/r/t/b");
        n.line = w[0];
        return c.expect(')');
    }
    if (first == "b" || first == "ball") {
        n.kind = ObjKind::Ball;
        return c.expect(')');
    }
    if (first == "p" || first == "player") {
        n.kind = ObjKind::Player;
        c.skipSpace();
        if (c.peek() == '"') {
            std::string_view team;
            if (!c.quoted(team)) return false;
            n.team = team;
        } else if (!c.next(')')) {
            n.team = c.word();  // pre-v7 unquoted team
            if (n.team->empty()) return c.fail("expected a team name");
        }
        if (n.team && !c.next(')')) {
            int u = 0;
            if (!c.integer(u, "uniform number")) return false;
            n.unum = u;
            if (!c.next(')')) {
                if (!c.expectKeyword("goalie")) return false;
                n.goalie = true;
            }
        }
        return c.expect(')');
    }
    if (first == "F" || first == "G" || first == "B" || first == "P") {
        n.close = true;
        n.kind = first == "B" ? ObjKind::Ball : first == "P" ? ObjKind::Player : ObjKind::Landmark;
        n.goal = first == "G";
        n.name.assign(first);
        return c.expect(')');
    }
    return c.fail(at, "unknown object name");
}

bool assignCommon(sexp::Cursor& c, std::size_t at, const double* v, int count, SeenCommon& o) {
    switch (count) {
        case 1: o.dir_deg = v[0]; return true;
        case 2: o.dist = v[0]; o.dir_deg = v[1]; return true;
        case 4:
            o.dist = v[0];
            o.dir_deg = v[1];
            o.dist_change = v[2];
            o.dir_change = v[3];
            return true;
        default: return c.fail(at, "wrong number of values for this object");
    }
}

/// One "(NAME values...)" object of a see, with the outer '(' consumed.
bool parseSeenObject(sexp::Cursor& c, See& out) {
    ObjName n;
    if (!c.expect('(') || !parseObjName(c, n)) return false;
    std::array<double, 7> v{};
    int count = 0;
    bool tackle = false, kick = false, foul = false;
    Card card = Card::None;
    c.skipSpace();
    const std::size_t values_at = c.pos();
    while (!c.next(')')) {
        const std::size_t at = c.tokenPos();
        const std::string_view w = c.word();
        double d = 0.0;
        if (!w.empty() && sexp::parseDouble(w, d)) {
            if (tackle || kick || foul || card != Card::None)
                return c.fail(at, "number after a state flag");
            if (count == 7) return c.fail(at, "too many values");
            v[count++] = d;
        } else if (n.kind == ObjKind::Player && w.size() == 1 &&
                   (w[0] == 't' || w[0] == 'k' || w[0] == 'f' || w[0] == 'y' || w[0] == 'r')) {
            if (w[0] == 't') tackle = true;
            if (w[0] == 'k') kick = true;
            if (w[0] == 'f') foul = true;
            if (w[0] == 'y') card = Card::Yellow;
            if (w[0] == 'r') card = Card::Red;
        } else {
            return c.fail(at, w.empty() ? "expected a value or ')'" : "expected a number");
        }
    }
    if (!c.expect(')')) return false;
    if (count == 0) return c.fail(values_at, "object without values");
    switch (n.kind) {
        case ObjKind::Landmark: {
            auto& l = out.landmarks.emplace_back();
            l.name = std::move(n.name);
            l.is_goal = n.goal;
            l.close = n.close;
            return assignCommon(c, values_at, v.data(), count, l.obs);
        }
        case ObjKind::Ball: {
            if (out.ball) return c.fail(values_at, "second ball in one see");
            auto& b = out.ball.emplace();
            b.close = n.close;
            return assignCommon(c, values_at, v.data(), count, b.obs);
        }
        case ObjKind::Line: {
            auto& l = out.lines.emplace_back();
            l.which = n.line;
            if (count > 2) return c.fail(values_at, "a line has at most 2 values");
            return assignCommon(c, values_at, v.data(), count, l.obs);
        }
        case ObjKind::Player: {
            auto& p = out.players.emplace_back();
            if (n.team) p.team.emplace(*n.team);
            p.unum = n.unum;
            p.goalie = n.goalie;
            p.close = n.close;
            p.tackling = tackle;
            p.kicking = kick;
            p.fouled = foul;
            p.card = card;
            // Counts (serializeVisualPlayer): 1 dir (low quality), 2 D DIR, 3 D DIR POINT,
            // 4 + DCHG DIRCHG (old), 5 + BODY (v6/7), 6 + HEAD, 7 + POINT.
            if (count == 3) {
                p.obs.dist = v[0];
                p.obs.dir_deg = v[1];
                p.pointing_deg = v[2];
                return true;
            }
            if (count <= 4) return assignCommon(c, values_at, v.data(), count, p.obs);
            assignCommon(c, values_at, v.data(), 4, p.obs);
            p.body_deg = v[4];
            if (count >= 6) p.head_deg = v[5];
            if (count == 7) p.pointing_deg = v[6];
            return true;
        }
    }
    return false;
}

std::optional<Side> sideWord(std::string_view w) {
    if (w == "l") return Side::Left;
    if (w == "r") return Side::Right;
    return std::nullopt;
}

/// "(name value)" with '(' consumed and name already read: one int then ')'.
bool intGroup(sexp::Cursor& c, int& v, const char* what) {
    return c.integer(v, what) && c.expect(')');
}

/// Parses "(movable M) (expires X) (target D A) (count n))" of an arm group.
bool parseArm(sexp::Cursor& c, SenseBody::Arm& a) {
    while (!c.next(')')) {
        if (!c.expect('(')) return false;
        const std::size_t at = c.tokenPos();
        const std::string_view w = c.word();
        if (w == "movable") {
            if (!intGroup(c, a.movable, "arm movable")) return false;
        } else if (w == "expires") {
            if (!intGroup(c, a.expires, "arm expires")) return false;
        } else if (w == "target") {
            if (!c.number(a.target_dist, "arm target distance") ||
                !c.number(a.target_dir_deg, "arm target direction") || !c.expect(')'))
                return false;
        } else if (w == "count") {
            if (!intGroup(c, a.count, "arm count")) return false;
        } else {
            return c.fail(at, "unknown arm field");
        }
    }
    return c.expect(')');
}

bool parseViewMode(sexp::Cursor& c, ViewQuality& q, ViewWidth& w) {
    const std::size_t at = c.tokenPos();
    const std::string_view qs = c.word();
    if (qs == "high") q = ViewQuality::High;
    else if (qs == "low") q = ViewQuality::Low;
    else return c.fail(at, "expected high/low");
    c.skipSpace();
    const std::size_t at2 = c.pos();
    const std::string_view ws = c.word();
    if (ws == "narrow") w = ViewWidth::Narrow;
    else if (ws == "normal") w = ViewWidth::Normal;
    else if (ws == "wide") w = ViewWidth::Wide;
    else return c.fail(at2, "expected narrow/normal/wide");
    return c.expect(')');
}

}  // namespace

bool parseSeeBody(sexp::Cursor& c, See& out) {
    if (!c.integer(out.time, "time")) return false;
    while (!c.next(')')) {
        if (c.atEnd()) return c.fail("expected ')' but the message ended");
        if (!c.expect('(') || !parseSeenObject(c, out)) return false;
    }
    return c.expect(')');
}

bool parseSenseBodyBody(sexp::Cursor& c, SenseBody& s) {
    if (!c.integer(s.time, "time")) return false;
    while (!c.next(')')) {
        if (!c.expect('(')) return false;
        c.skipSpace();
        const std::size_t at = c.tokenPos();
        const std::string_view g = c.word();
        bool ok = true;
        if (g == "view_mode") {
            ok = parseViewMode(c, s.view_quality, s.view_width);
        } else if (g == "stamina") {
            ok = c.number(s.stamina, "stamina") && c.number(s.effort, "effort");
            if (ok && !c.next(')')) {
                double cap = 0.0;
                ok = c.number(cap, "capacity");
                s.capacity = cap;
            }
            ok = ok && c.expect(')');
        } else if (g == "speed") {
            ok = c.number(s.speed, "speed") && c.number(s.speed_dir_deg, "speed direction") &&
                 c.expect(')');
        } else if (g == "head_angle") {
            ok = c.number(s.head_angle_deg, "head angle") && c.expect(')');
        } else if (g == "kick") {
            ok = intGroup(c, s.kick_count, "kick count");
        } else if (g == "dash") {
            ok = intGroup(c, s.dash_count, "dash count");
        } else if (g == "turn") {
            ok = intGroup(c, s.turn_count, "turn count");
        } else if (g == "say") {
            ok = intGroup(c, s.say_count, "say count");
        } else if (g == "turn_neck") {
            ok = intGroup(c, s.turn_neck_count, "turn_neck count");
        } else if (g == "catch") {
            ok = intGroup(c, s.catch_count, "catch count");
        } else if (g == "move") {
            ok = intGroup(c, s.move_count, "move count");
        } else if (g == "change_view") {
            ok = intGroup(c, s.change_view_count, "change_view count");
        } else if (g == "change_focus") {
            int n = 0;
            ok = intGroup(c, n, "change_focus count");
            s.change_focus_count = n;
        } else if (g == "arm") {
            ok = parseArm(c, s.arm);
        } else if (g == "focus") {
            while (ok && !c.next(')')) {
                ok = c.expect('(');
                const std::size_t fat = c.tokenPos();
                const std::string_view f = ok ? c.word() : std::string_view{};
                if (!ok) break;
                if (f == "target") {
                    c.skipSpace();
                    const std::size_t tat = c.tokenPos();
                    const std::string_view t = c.word();
                    if (t == "none") {
                        s.focus.side.reset();
                        s.focus.unum = 0;
                    } else if (auto side = sideWord(t)) {
                        s.focus.side = side;
                        ok = c.integer(s.focus.unum, "focus uniform number");
                    } else {
                        ok = c.fail(tat, "expected none, l or r");
                    }
                    ok = ok && c.expect(')');
                } else if (f == "count") {
                    ok = intGroup(c, s.focus.count, "focus count");
                } else {
                    ok = c.fail(fat, "unknown focus field");
                }
            }
            ok = ok && c.expect(')');
        } else if (g == "tackle") {
            while (ok && !c.next(')')) {
                ok = c.expect('(');
                const std::size_t tat = c.tokenPos();
                const std::string_view f = ok ? c.word() : std::string_view{};
                if (!ok) break;
                if (f == "expires") ok = intGroup(c, s.tackle.expires, "tackle expires");
                else if (f == "count") ok = intGroup(c, s.tackle.count, "tackle count");
                else ok = c.fail(tat, "unknown tackle field");
            }
            ok = ok && c.expect(')');
        } else if (g == "collision") {
            auto& col = s.collision.emplace();
            if (c.peekWord() == "none") {
                c.word();
            } else {
                int n = 0;
                while (ok && !c.next(')')) {
                    ok = c.expect('(');
                    const std::size_t cat = c.tokenPos();
                    const std::string_view f = ok ? c.word() : std::string_view{};
                    if (!ok) break;
                    if (f == "ball") col.ball = true;
                    else if (f == "player") col.player = true;
                    else if (f == "post") col.post = true;
                    else ok = c.fail(cat, "unknown collision kind");
                    ok = ok && c.expect(')');
                    ++n;
                }
                if (ok && n == 0) ok = c.fail("expected none or collision kinds");
            }
            ok = ok && c.expect(')');
        } else if (g == "foul") {
            auto& foul = s.foul.emplace();
            while (ok && !c.next(')')) {
                ok = c.expect('(');
                const std::size_t fat = c.tokenPos();
                const std::string_view f = ok ? c.word() : std::string_view{};
                if (!ok) break;
                if (f == "charged") {
                    ok = intGroup(c, foul.charged, "foul charged");
                } else if (f == "card") {
                    c.skipSpace();
                    const std::size_t kat = c.tokenPos();
                    const std::string_view k = c.word();
                    if (k == "none") foul.card = Card::None;
                    else if (k == "yellow") foul.card = Card::Yellow;
                    else if (k == "red") foul.card = Card::Red;
                    else ok = c.fail(kat, "expected none/yellow/red");
                    ok = ok && c.expect(')');
                } else {
                    ok = c.fail(fat, "unknown foul field");
                }
            }
            ok = ok && c.expect(')');
        } else if (g == "focus_point") {
            auto& fp = s.focus_point.emplace();
            ok = c.number(fp.dist, "focus distance") && c.number(fp.dir_deg, "focus direction") &&
                 c.expect(')');
        } else {
            // A group from a newer server: skip it, balanced (robust to additions).
            if (g.empty()) return c.fail(at, "expected a sense_body group name");
            ok = c.skipGroup();
        }
        if (!ok) return false;
    }
    return c.expect(')');
}

bool parseFullstateBody(sexp::Cursor& c, Fullstate& f) {
    if (!c.integer(f.time, "time")) return false;
    while (!c.next(')')) {
        if (!c.expect('(')) return false;
        if (c.next('(')) {  // an object: ((b) ...) or ((p s u [g] type) ...)
            c.expect('(');
            c.skipSpace();
            const std::size_t at = c.tokenPos();
            const std::string_view k = c.word();
            if (k == "b") {
                if (!c.expect(')') || !c.number(f.ball_x, "ball x") ||
                    !c.number(f.ball_y, "ball y") || !c.number(f.ball_vx, "ball vx") ||
                    !c.number(f.ball_vy, "ball vy") || !c.expect(')'))
                    return false;
                continue;
            }
            if (k != "p") return c.fail(at, "expected (b) or (p ...)");
            auto& p = f.players.emplace_back();
            std::string_view sw;
            if (!c.expectWord(sw, "side")) return false;
            auto side = sideWord(sw);
            if (!side) return c.fail(c.pos() - sw.size(), "expected side l/r");
            p.side = *side;
            if (!c.integer(p.unum, "uniform number")) return false;
            if (c.peekWord() == "g") {
                c.word();
                p.goalie = true;
            }
            if (!c.next(')') && !c.integer(p.type, "player type")) return false;
            if (!c.expect(')')) return false;
            double v[8];
            int n = 0;
            while (!c.next(')') && !c.next('(')) {
                const std::size_t vat = c.tokenPos();
                const std::string_view w = c.peekWord();
                double d = 0.0;
                if (!sexp::parseDouble(w, d)) break;  // state flags are handled below
                if (n == 8) return c.fail(vat, "too many player values");
                c.word();
                v[n++] = d;
            }
            if (n != 6 && n != 8) return c.fail("expected 6 or 8 player values");
            p.x = v[0]; p.y = v[1]; p.vx = v[2]; p.vy = v[3]; p.body_deg = v[4]; p.neck_deg = v[5];
            if (n == 8) { p.point_dist = v[6]; p.point_dir_deg = v[7]; }
            while (!c.next(')')) {
                if (c.next('(')) {
                    c.expect('(');
                    c.skipSpace();
                    const std::size_t gat = c.tokenPos();
                    const std::string_view g = c.word();
                    if (g == "focus_point") {
                        if (!c.number(p.focus_dist, "focus distance") ||
                            !c.number(p.focus_dir_deg, "focus direction") || !c.expect(')'))
                            return false;
                    } else if (g == "stamina") {
                        if (!c.number(p.stamina, "stamina") || !c.number(p.effort, "effort") ||
                            !c.number(p.recovery, "recovery"))
                            return false;
                        if (!c.next(')')) {
                            double cap = 0;
                            if (!c.number(cap, "capacity")) return false;
                            p.capacity = cap;
                        }
                        if (!c.expect(')')) return false;
                    } else {
                        return c.fail(gat, "unknown player group");
                    }
                } else {
                    const std::size_t fat = c.tokenPos();
                    const std::string_view w = c.word();
                    if (w == "t") p.tackling = true;
                    else if (w == "k") p.kicking = true;
                    else if (w == "f") p.fouled = true;
                    else if (w == "y") p.card = Card::Yellow;
                    else if (w == "r") p.card = Card::Red;
                    else return c.fail(fat, "expected a player state flag");
                }
            }
            if (!c.expect(')')) return false;
            continue;
        }
        c.skipSpace();
        const std::size_t at = c.tokenPos();
        const std::string_view g = c.word();
        bool ok = true;
        if (g == "pmode") {
            std::string_view pm;
            ok = c.expectWord(pm, "play mode") && c.expect(')');
            f.play_mode_name.assign(pm);
            f.play_mode = playModeFromString(pm);
        } else if (g == "vmode") {
            ok = parseViewMode(c, f.view_quality, f.view_width);
        } else if (g == "count") {
            while (ok && !c.next(')')) {
                int n = 0;
                ok = c.integer(n, "count");
                f.counts.push_back(n);
                if (f.counts.size() > 16) ok = c.fail("too many counts");
            }
            ok = ok && c.expect(')');
        } else if (g == "arm") {
            ok = parseArm(c, f.arm);
        } else if (g == "score") {
            ok = c.integer(f.score_left, "left score") && c.integer(f.score_right, "right score") &&
                 c.expect(')');
        } else {
            if (g.empty()) return c.fail(at, "expected a fullstate group name");
            ok = c.skipGroup();
        }
        if (!ok) return false;
    }
    return c.expect(')');
}

}  // namespace rc2d::net::detail
