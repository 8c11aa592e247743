#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Match statistics for scripts/series.sh, read from the server's game log (match.rcg, ULG5/6).

  series_stats.py match DIR --us NAME   one match directory: prints the block, writes DIR/summary.json
  series_stats.py total DIR --us NAME   every DIR/m*/summary.json: prints the totals, writes DIR/series.json
  series_stats.py table DIR             DIR/series.json as a Markdown table, one row per match and the total

Definitions (all from the game log; "us" is the team called NAME, "them" the other):
  touch        a successful kick (the server's kick counter went up), a successful tackle (the
               tackle counter went up and the player's state has TACKLE without TACKLE_FAULT,
               i.e. the server accelerated the ball) or a successful catch (CATCH without
               CATCH_FAULT).
  shot         a kick from within 35 m of the goal the kicker attacks whose free path (the ball's
               velocity after the kick, ball_decay, no other player) reaches that goal line with
               |y| <= 10 m (goal mouth plus 3 m each side). On target: |y| <= goal_width/2 on
               that path, or the ball went in.
  pass         a kick that is not a shot and after which the ball leaves the kicker: the next
               touch is by another player, or play stops first (ball out, offside, foul...).
               Completed: the next touch is by a teammate of the kicker. A kick whose next touch
               is the kicker's own is a dribble (or a hold), not a pass.
  tackle       a tackle command the server executed (the counter went up). Succeeded: the ball was
               accelerated (TACKLE without TACKLE_FAULT). Won: it succeeded and the next touch is
               by the tackler's team, or play stops with a restart for the tackler's team.
  fouls        foul_charge / foul_push play modes against a team, and yellow / red cards.
  offside      offside play modes against a team.
  set plays    restarts awarded to a team: kick_in, corner_kick, free_kick, goal_kick,
               indirect_free_kick, kick_off (the first kick-off of each half included).
  possession   share of play_on cycles in which the team had the ball: the nearest player with the
               ball in his kickable area, else the team of the last touch.
  territory    share of play_on cycles with the ball in our defensive / middle / attacking third.
  stamina      every player's stamina (and capacity) in the last show of the first half; "!" marks
               stamina below effort_dec_thr * stamina_max, where effort starts to drop.
  goals against: the cycle, the touches of the last 50 cycles, and every 10 cycles the ball, who
               had it, the scorer's position and our two players nearest to the ball.
"""
import glob
import json
import math
import os
import re
import sys

NUM = r"-?\d+(?:\.\d+)?(?:[eE]-?\d+)?"
BALL_RE = re.compile(r"\(\(b\) (" + NUM + r") (" + NUM + r") (" + NUM + r") (" + NUM + r")\)")
PLAYER_RE = re.compile(
    r"\(\((l|r) (\d+)\) (\d+) (0x[0-9a-fA-F]+|\d+) ([^()]*)\(v [hl] [^)]*\)"
    r"(?: \(fp [^)]*\))? \(s ([^)]*)\)(?: \(f [lr] \d+\))? \(c ([^)]*)\)\)")
SHOW_RE = re.compile(r"^\(show (\d+) ")
PMODE_RE = re.compile(r"^\(playmode (\d+) (\S+)\)")
TEAM_RE = re.compile(r"^\(team (\d+) (\S+) (\S+) (\d+) (\d+)")

KICK, TACKLE, TACKLE_FAULT, CATCH, CATCH_FAULT = 0x2, 0x1000, 0x2000, 0x10, 0x20
YELLOW, RED = 0x40000, 0x80000
GOAL_X = 52.5
RESTARTS = ("kick_in", "corner_kick", "free_kick", "goal_kick", "indirect_free_kick", "kick_off")
OFFENCES = ("foul_charge", "foul_push", "offside", "back_pass", "free_kick_fault", "catch_fault",
            "illegal_defense", "foul_multiple_attack", "foul_ballout")


class Player:
    __slots__ = ("side", "unum", "type", "state", "x", "y", "vx", "vy", "stamina", "capacity",
                 "counts")


class Show:
    __slots__ = ("time", "mode", "ball", "players")


def param(line, name, default):
    m = re.search(r"\(" + name + r" (" + NUM + r")\)", line)
    return float(m.group(1)) if m else default


def read_rcg(path):
    """Returns (server params dict, kickable radius per type, shows, team names, final score)."""
    sp = {"ball_size": 0.085, "ball_decay": 0.94, "goal_width": 14.02, "half_time": 300.0,
          "stamina_max": 8000.0, "effort_dec_thr": 0.3}
    kickable = {}
    shows = []
    changes = []  # (time, mode) of every playmode line
    mode = "before_kick_off"
    names, score = ("?", "?"), (0, 0)
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("(server_param "):
                for k in list(sp):
                    sp[k] = param(line, k, sp[k])
                continue
            if line.startswith("(player_type "):
                m = re.match(r"\(player_type \(id (\d+)\)", line)
                if m:
                    kickable[int(m.group(1))] = (param(line, "player_size", 0.3) +
                                                 param(line, "kickable_margin", 0.7))
                continue
            m = PMODE_RE.match(line)
            if m:
                mode = m.group(2)
                changes.append((int(m.group(1)), mode))
                continue
            m = TEAM_RE.match(line)
            if m:
                names = (m.group(2), m.group(3))
                score = (int(m.group(4)), int(m.group(5)))
                continue
            m = SHOW_RE.match(line)
            if not m:
                continue
            b = BALL_RE.search(line)
            if not b:
                continue
            s = Show()
            s.time = int(m.group(1))
            s.mode = mode
            s.ball = tuple(float(b.group(i)) for i in range(1, 5))
            s.players = {}
            for pm in PLAYER_RE.finditer(line):
                p = Player()
                p.side, p.unum, p.type = pm.group(1), int(pm.group(2)), int(pm.group(3))
                p.state = int(pm.group(4), 16) if pm.group(4).startswith("0x") else int(pm.group(4))
                pos = pm.group(5).split()
                p.x, p.y, p.vx, p.vy = (float(v) for v in pos[:4])
                st = pm.group(6).split()
                p.stamina = float(st[0])
                p.capacity = float(st[3]) if len(st) > 3 else None
                p.counts = [int(c) for c in pm.group(7).split()]
                s.players[(p.side, p.unum)] = p
            shows.append(s)
    bs = sp["ball_size"]
    kickable = {t: r + bs for t, r in kickable.items()}
    return sp, kickable, shows, names, score, changes


def side_of_mode(mode, stem):
    """'l' / 'r' when mode is stem_l / stem_r, else None."""
    if mode.startswith(stem + "_") and len(mode) == len(stem) + 2 and mode[-1] in "lr":
        return mode[-1]
    return None


def other(side):
    return "r" if side == "l" else "l"


def events_of(shows):
    """Kick, tackle and catch events in show order: dicts with index, kind, side, unum, ok."""
    ev = []
    prev = None
    for i, s in enumerate(shows):
        if prev is not None:
            for key, p in s.players.items():
                q = prev.players.get(key)
                if q is None or len(p.counts) < 9 or len(q.counts) < 9:
                    continue
                if p.counts[0] > q.counts[0]:
                    ev.append({"i": i, "kind": "kick", "side": p.side, "unum": p.unum, "ok": True})
                if p.counts[8] > q.counts[8]:
                    ok = bool(p.state & TACKLE) and not (p.state & TACKLE_FAULT)
                    ev.append({"i": i, "kind": "tackle", "side": p.side, "unum": p.unum, "ok": ok})
                if p.counts[3] > q.counts[3]:
                    ok = bool(p.state & CATCH) and not (p.state & CATCH_FAULT)
                    ev.append({"i": i, "kind": "catch", "side": p.side, "unum": p.unum, "ok": ok})
        prev = s
    return ev


def stops_of(shows):
    """Show indices where play stops (a change into a mode other than play_on), with the mode."""
    out = []
    for i in range(1, len(shows)):
        if shows[i].mode != shows[i - 1].mode and shows[i].mode != "play_on":
            out.append((i, shows[i].mode))
    return out


def restart_side(mode):
    for stem in RESTARTS:
        s = side_of_mode(mode, stem)
        if s:
            return s
    for stem in OFFENCES:
        s = side_of_mode(mode, stem)
        if s:
            return other(s)
    if mode.startswith("goal_l"):
        return "r"
    if mode.startswith("goal_r"):
        return "l"
    return None


def shot_of(s, side, sp):
    """(is_shot, on_target) for a kick by `side` whose result is show s."""
    bx, by, vx, vy = s.ball
    gx = GOAL_X if side == "l" else -GOAL_X
    if math.hypot(gx - bx, by) > 35.0 or vx * gx <= 0.0:
        return False, False
    travel = math.hypot(vx, vy) / (1.0 - sp["ball_decay"])  # remaining free path, m
    t = (gx - bx) / vx  # in units of velocity: the line is reached at distance |v| * t
    if t * math.hypot(vx, vy) > travel:
        return False, False
    y = by + vy * t
    return abs(y) <= 10.0, abs(y) <= sp["goal_width"] / 2.0


def owner_of(s, kickable):
    best = None
    for p in s.players.values():
        d = math.hypot(p.x - s.ball[0], p.y - s.ball[1])
        if d <= kickable.get(p.type, 1.085) and (best is None or d < best[0]):
            best = (d, p.side, p.unum)
    return best


def team_block():
    return {"goals": 0, "kicks": 0, "shots": 0, "shots_on_target": 0, "passes": 0,
            "passes_completed": 0, "dribble_kicks": 0, "tackles": 0, "tackles_succeeded": 0,
            "tackles_won": 0, "tackle_fouls": 0, "fouls": 0, "yellow_cards": 0, "red_cards": 0,
            "offside": 0, "other_offences": 0, "catches": 0,
            "set_plays": {k: 0 for k in RESTARTS}, "possession": 0.0}


def analyse(d, us):
    rcg = os.path.join(d, "match.rcg")
    res = {"dir": d}
    run = os.path.join(d, "run.json")
    if os.path.exists(run):
        res.update(json.load(open(run)))
    if not os.path.exists(rcg):
        res["error"] = "no game log"
        return res
    sp, kickable, shows, names, score, changes = read_rcg(rcg)
    if us not in names:
        res["error"] = "team %s not in the log (%s vs %s)" % (us, names[0], names[1])
        return res
    ours = "l" if names[0] == us else "r"
    theirs = other(ours)
    label = {ours: "us", theirs: "them"}
    res.update(teams={"l": names[0], "r": names[1]}, our_side=ours,
               score={"us": score[0 if ours == "l" else 1], "them": score[1 if ours == "l" else 0]},
               last_cycle=shows[-1].time if shows else 0)
    T = {"us": team_block(), "them": team_block()}
    T["us"]["goals"], T["them"]["goals"] = res["score"]["us"], res["score"]["them"]
    ev = events_of(shows)
    touches = [e for e in ev if e["ok"]]
    stops = stops_of(shows)

    # The outcome of each touch: the next touch, or the stop that came first.
    def outcome(pos):
        e = touches[pos]
        nxt = touches[pos + 1] if pos + 1 < len(touches) else None
        stop = next(((i, m) for i, m in stops if i > e["i"]), None)
        if nxt and (stop is None or nxt["i"] <= stop[0]):
            return ("touch", nxt)
        return ("stop", stop[1] if stop else "end")

    for pos, e in enumerate(touches):
        who = label[e["side"]]
        if e["kind"] == "catch":
            T[who]["catches"] += 1
            continue
        if e["kind"] != "kick":
            continue
        T[who]["kicks"] += 1
        kind, what = outcome(pos)
        shot, on = shot_of(shows[e["i"]], e["side"], sp)
        scored = kind == "stop" and what.startswith("goal_" + e["side"]) and \
            not what.startswith("goal_kick")
        if shot or scored:
            T[who]["shots"] += 1
            T[who]["shots_on_target"] += 1 if (on or scored) else 0
            continue
        if kind == "touch" and what["side"] == e["side"] and what["unum"] == e["unum"]:
            T[who]["dribble_kicks"] += 1
            continue
        T[who]["passes"] += 1
        if kind == "touch" and what["side"] == e["side"]:
            T[who]["passes_completed"] += 1

    for e in ev:
        if e["kind"] != "tackle":
            continue
        who = label[e["side"]]
        T[who]["tackles"] += 1
        # A foul tackle: the referee calls foul_charge on the tackler's team right after it.
        for i, m in stops:
            if e["i"] <= i <= e["i"] + 2 and side_of_mode(m, "foul_charge") == e["side"]:
                T[who]["tackle_fouls"] += 1
                break
        if not e["ok"]:
            continue
        T[who]["tackles_succeeded"] += 1
        pos = next(k for k, t in enumerate(touches) if t is e)
        kind, what = outcome(pos)
        if (kind == "touch" and what["side"] == e["side"]) or \
                (kind == "stop" and restart_side(what) == e["side"]):
            T[who]["tackles_won"] += 1

    for _, m in changes:
        for stem in RESTARTS:
            s = side_of_mode(m, stem)
            if s:
                T[label[s]]["set_plays"][stem] += 1
        for stem in ("foul_charge", "foul_push"):
            s = side_of_mode(m, stem)
            if s:
                T[label[s]]["fouls"] += 1
        s = side_of_mode(m, "offside")
        if s:
            T[label[s]]["offside"] += 1
        for stem in ("back_pass", "free_kick_fault", "catch_fault", "illegal_defense",
                     "foul_multiple_attack", "foul_ballout"):
            s = side_of_mode(m, stem)
            if s:
                T[label[s]]["other_offences"] += 1
    prev_cards = {}
    for s in shows:
        for key, p in s.players.items():
            c = p.state & (YELLOW | RED)
            pc = prev_cards.get(key, 0)
            if c & YELLOW and not pc & YELLOW:
                T[label[p.side]]["yellow_cards"] += 1
            if c & RED and not pc & RED:
                T[label[p.side]]["red_cards"] += 1
            prev_cards[key] = c

    # Possession and territory over play_on cycles (the first show of each cycle).
    touch_at = {}
    for e in touches:
        touch_at.setdefault(e["i"], e)
    last_side = None
    poss = {"l": 0, "r": 0}
    thirds = [0, 0, 0]
    play_on = 0
    seen = set()
    for i, s in enumerate(shows):
        if i in touch_at:
            last_side = touch_at[i]["side"]
        o = owner_of(s, kickable)
        if o:
            last_side = o[1]
        if s.mode != "play_on" or s.time in seen:
            continue
        seen.add(s.time)
        play_on += 1
        if last_side:
            poss[last_side] += 1
        x = s.ball[0] if ours == "l" else -s.ball[0]
        thirds[0 if x < -17.5 else (1 if x <= 17.5 else 2)] += 1
    tot = max(1, poss["l"] + poss["r"])
    T["us"]["possession"] = round(poss[ours] / tot, 3)
    T["them"]["possession"] = round(poss[theirs] / tot, 3)
    res["play_on_cycles"] = play_on
    res["territory"] = {k: round(v / max(1, play_on), 3)
                        for k, v in zip(("defensive", "middle", "attacking"), thirds)}

    # Stamina in the last show of the first half.
    half = int(sp["half_time"] * 10)
    ht = None
    for s in shows:
        if s.time <= half:
            ht = s
        else:
            break
    low = sp["effort_dec_thr"] * sp["stamina_max"]
    res["stamina_half_time"] = {}
    if ht:
        res["half_time_cycle"] = ht.time
        for side in (ours, theirs):
            res["stamina_half_time"][label[side]] = {
                str(p.unum): {"stamina": round(p.stamina), "capacity": round(p.capacity or 0),
                              "exhausted": p.stamina < low}
                for (sd, _), p in sorted(ht.players.items(), key=lambda kv: kv[0][1]) if sd == side}

    # Goals against: how they came about.
    goals = []
    for i, m in stops:
        if not (m.startswith("goal_") and not m.startswith("goal_kick")):
            continue
        scorer_side = m[5]
        if scorer_side == ours:
            continue
        t_goal = shows[i].time
        before = [e for e in touches if e["i"] < i]
        scorer = before[-1] if before else None
        chain = [e for e in before if shows[e["i"]].time >= t_goal - 50]
        samples = []
        for s in shows[max(0, i - 60):i + 1]:
            if (t_goal - s.time) % 10 != 0 or s.time < t_goal - 50 or \
                    any(x["t"] == s.time for x in samples):
                continue
            o = owner_of(s, kickable)
            near = sorted((math.hypot(p.x - s.ball[0], p.y - s.ball[1]), p.unum)
                          for p in s.players.values() if p.side == ours)[:2]
            sp_ = s.players.get((scorer["side"], scorer["unum"])) if scorer else None
            samples.append({
                "t": s.time, "ball": [round(s.ball[0], 1), round(s.ball[1], 1)],
                "had_ball": ("%s%d" % (o[1], o[2])) if o else None,
                "scorer_pos": [round(sp_.x, 1), round(sp_.y, 1)] if sp_ else None,
                "our_nearest": [[u, round(dd, 1)] for dd, u in near]})
        goals.append({
            "cycle": t_goal,
            "scorer": ("%s%d" % (scorer["side"], scorer["unum"])) if scorer else None,
            "own_goal": bool(scorer and scorer["side"] == ours),
            "touches": ["%d %s%d %s" % (shows[e["i"]].time, e["side"], e["unum"], e["kind"])
                        for e in chain],
            "samples": samples})
    res["goals_against"] = goals
    res["teams_stats"] = T
    res["our_errors"], res["our_players_without_clean_exit"] = our_log_health(d)
    json.dump(res, open(os.path.join(d, "summary.json"), "w"), indent=1)
    return res


def our_log_health(d):
    """(error ...) replies our players logged, and players whose log has no exit summary."""
    errors, unclean = 0, 0
    logs = glob.glob(os.path.join(d, "ours", "*.log"))
    for fn in logs:
        txt = open(fn, errors="replace").read()
        errors += txt.count("(error ")
        if "summary (" not in txt:
            unclean += 1
    return errors, unclean


def pct(x):
    return "%.0f%%" % (100.0 * x)


def team_line(name, t):
    sp = t["set_plays"]
    return ("  %-12s goals %2d  shots %2d (on target %2d)  passes %3d/%3d  kicks %3d  "
            "tackles %2d (succeeded %2d, won %2d, fouls %d)  fouls %d  cards %d/%d  offside %d  "
            "possession %s\n  %-12s set plays: kick_in %d corner %d free_kick %d goal_kick %d "
            "indirect %d kick_off %d; other offences %d; catches %d"
            % (name, t["goals"], t["shots"], t["shots_on_target"], t["passes_completed"],
               t["passes"], t["kicks"], t["tackles"], t["tackles_succeeded"], t["tackles_won"],
               t["tackle_fouls"], t["fouls"], t["yellow_cards"], t["red_cards"], t["offside"],
               pct(t["possession"]), "", sp["kick_in"], sp["corner_kick"], sp["free_kick"],
               sp["goal_kick"], sp["indirect_free_kick"], sp["kick_off"], t["other_offences"],
               t["catches"]))


def print_match(r):
    if "error" in r:
        print("  %s: %s" % (r["dir"], r["error"]))
        return
    T = r["teams_stats"]
    us = r["teams"][r["our_side"]]
    them = r["teams"][other(r["our_side"])]
    print("Score: %s %d - %d %s (%s; last cycle %d, play_on cycles %d, wall %s s%s)"
          % (us, r["score"]["us"], r["score"]["them"], them,
             "left" if r["our_side"] == "l" else "right", r["last_cycle"], r["play_on_cycles"],
             r.get("wall_s", "?"), ", TIMED OUT" if r.get("timed_out") else ""))
    print(team_line(us, T["us"]))
    print(team_line(them, T["them"]))
    tr = r["territory"]
    print("  territory (ball in %s's thirds): defensive %s  middle %s  attacking %s"
          % (us, pct(tr["defensive"]), pct(tr["middle"]), pct(tr["attacking"])))
    print("  our players: (error ...) received %d, without a clean exit %d"
          % (r["our_errors"], r["our_players_without_clean_exit"]))
    for who, name in (("us", us), ("them", them)):
        st = r["stamina_half_time"].get(who, {})
        print("  stamina at half time (cycle %s), %s: %s" % (
            r.get("half_time_cycle", "?"), name,
            " ".join("%s:%d%s" % (u, v["stamina"], "!" if v["exhausted"] else "")
                     for u, v in st.items())))
    for g in r["goals_against"]:
        print("  goal against at %d, scorer %s%s; touches: %s" % (
            g["cycle"], g["scorer"], " (own goal)" if g["own_goal"] else "",
            ", ".join(g["touches"][-8:]) or "none"))
        for s in g["samples"]:
            print("    %d ball (%5.1f,%5.1f) had %-4s scorer at %-14s our nearest %s" % (
                s["t"], s["ball"][0], s["ball"][1], s["had_ball"] or "-",
                "(%.1f,%.1f)" % tuple(s["scorer_pos"]) if s["scorer_pos"] else "-",
                ", ".join("%d@%.1fm" % (u, dd) for u, dd in s["our_nearest"])))


def total(d, us):
    runs = []
    for fn in sorted(glob.glob(os.path.join(d, "m*", "summary.json")),
                     key=lambda f: int(re.sub(r"\D", "", os.path.basename(os.path.dirname(f))) or 0)):
        runs.append(json.load(open(fn)))
    ok = [r for r in runs if "error" not in r]
    agg = {"us": team_block(), "them": team_block()}
    for r in ok:
        for who in ("us", "them"):
            for k, v in r["teams_stats"][who].items():
                if k == "set_plays":
                    for sk, sv in v.items():
                        agg[who]["set_plays"][sk] += sv
                elif k == "possession":
                    agg[who]["possession"] += v / max(1, len(ok))
                else:
                    agg[who][k] += v
    n = max(1, len(ok))
    terr = {k: round(sum(r["territory"][k] for r in ok) / n, 3)
            for k in ("defensive", "middle", "attacking")}
    exhausted = sum(v["exhausted"] for r in ok for v in r["stamina_half_time"].get("us", {}).values())
    summary = {
        "matches": len(runs), "analysed": len(ok),
        "scores": [[r["score"]["us"], r["score"]["them"]] for r in ok],
        "goals_for": agg["us"]["goals"], "goals_against": agg["them"]["goals"],
        "mean_for": round(agg["us"]["goals"] / n, 2), "mean_against": round(agg["them"]["goals"] / n, 2),
        "won": sum(r["score"]["us"] > r["score"]["them"] for r in ok),
        "drawn": sum(r["score"]["us"] == r["score"]["them"] for r in ok),
        "lost": sum(r["score"]["us"] < r["score"]["them"] for r in ok),
        "our_errors": sum(r["our_errors"] for r in ok),
        "our_players_without_clean_exit": sum(r["our_players_without_clean_exit"] for r in ok),
        "timed_out": sum(bool(r.get("timed_out")) for r in runs),
        "territory": terr, "our_exhausted_at_half_time": exhausted,
        "totals": agg, "per_match": runs,
    }
    for who in ("us", "them"):
        agg[who]["possession"] = round(agg[who]["possession"], 3)
    json.dump(summary, open(os.path.join(d, "series.json"), "w"), indent=1)
    print("== total over %d matches (%d analysed): %s %d - %d (mean %.2f - %.2f), won %d drawn %d lost %d"
          % (len(runs), len(ok), us, summary["goals_for"], summary["goals_against"],
             summary["mean_for"], summary["mean_against"], summary["won"], summary["drawn"],
             summary["lost"]))
    print("  scores: " + ", ".join("%d-%d" % tuple(s) for s in summary["scores"]))
    print(team_line(us, agg["us"]))
    print(team_line("opponent", agg["them"]))
    print("  territory: defensive %s  middle %s  attacking %s; our players exhausted at half "
          "time: %d; (error ...) received %d; players without a clean exit %d; timed out %d"
          % (pct(terr["defensive"]), pct(terr["middle"]), pct(terr["attacking"]), exhausted,
             summary["our_errors"], summary["our_players_without_clean_exit"],
             summary["timed_out"]))
    return summary


def table(d):
    """The per-match Markdown table of DIR/series.json (as docs/benchmarks.md shows it)."""
    fn = os.path.join(d, "series.json")
    try:
        summary = json.load(open(fn))
        runs = [r for r in summary["per_match"] if "error" not in r]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print("series_stats.py table: cannot read %s: %s" % (fn, e), file=sys.stderr)
        return 2
    if not runs:
        print("series_stats.py table: %s has no analysed match" % fn, file=sys.stderr)
        return 2

    def row(label, side, score, u, t, poss, terr):
        return ("| %s | %s | %s | %d (%d) / %d (%d) | %d/%d / %d/%d | %d (%d) / %d (%d) | %d / %d | %d %% | %d / %d / %d %% |"
                % (label, side, score, u["shots"], u["shots_on_target"], t["shots"], t["shots_on_target"],
                   u["passes_completed"], u["passes"], t["passes_completed"], t["passes"],
                   u["tackles"], u["tackles_won"], t["tackles"], t["tackles_won"], u["fouls"], t["fouls"],
                   round(100 * poss), round(100 * terr["defensive"]), round(100 * terr["middle"]),
                   round(100 * terr["attacking"])))

    print("| match | our side | score | shots (on target) us / them | passes completed/tried us / them "
          "| tackles (won) us / them | fouls us / them | possession us | territory def / mid / att |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k, r in enumerate(runs, 1):
        u, t = r["teams_stats"]["us"], r["teams_stats"]["them"]
        print(row(str(k), r["our_side"], "%d-%d" % (r["score"]["us"], r["score"]["them"]), u, t,
                  u["possession"], r["territory"]))
    agg = summary["totals"]
    n = len(runs)
    score = "**%d-%d** (mean %.2f-%.2f)" % (agg["us"]["goals"], agg["them"]["goals"],
                                           agg["us"]["goals"] / n, agg["them"]["goals"] / n)
    print(row("**all %d**" % n, "", score, agg["us"], agg["them"], agg["us"]["possession"],
              summary["territory"]))
    return 0


def main(argv):
    if len(argv) >= 3 and argv[1] == "table":
        return table(argv[2])
    if len(argv) < 3 or argv[1] not in ("match", "total"):
        print(__doc__)
        return 2
    us = "rc2d"
    if "--us" in argv:
        us = argv[argv.index("--us") + 1]
    if argv[1] == "match":
        print_match(analyse(argv[2], us))
    else:
        total(argv[2], us)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
