#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Statistics of one match directory written by scripts/match.sh.

Reads match.rcg (ULG5/6 game log), match.rcl (server text log), the team logs and the
per-player decision-time files (stats/team_<side>_<unum>.ms) and prints:
  * the score;
  * late and missing commands per team, from the server text log: for every player and
    cycle (time, stoppage) the number of body commands (dash/turn/kick/tackle/catch/move)
    the server received. More than one means a command arrived after its cycle (the second
    one is ignored by the server); zero means none arrived in time (rc2d sends exactly one
    body command per cycle, so for rc2d both are faults);
  * "(error" replies, counted in the team logs (the server does not log what it sends);
  * ball control share (play_on cycles in which a team's player has the ball within its
    kickable area, nearest player decides), possession (the team that controlled the ball
    last, over play_on cycles), and loose balls: after at least 3 play_on cycles in which
    nobody controlled the ball, which team got it first;
  * decision time per team (median, p99 over all players' cycles).
Usage: match_stats.py [--json] DIR
"""
import argparse
import glob
import json
import math
import os
import re
import sys
from collections import defaultdict

NUM = r"(-?[\d.]+(?:e-?\d+)?)"
BALL_RE = re.compile(r"\(\(b\) " + " ".join([NUM] * 4) + r"\)")
PLAYER_RE = re.compile(r"\(\((l|r) (\d+)\) (\d+) (0x[0-9a-fA-F]+|\d+) " + " ".join([NUM] * 4))
SHOW_RE = re.compile(r"^\(show (\d+) ")
PMODE_RE = re.compile(r"^\(playmode (\d+) (\S+)\)")
TEAM_RE = re.compile(r"^\(team (\d+) (\S+) (\S+) (\d+) (\d+)")
TYPE_RE = re.compile(r"^\(player_type \(id (\d+)\)")
BODY_RE = re.compile(r"\((dash|turn|kick|tackle|catch|move)[ )]")
RCL_RE = re.compile(r"^(\d+),(\d+)\tRecv (\S+)_(\d+): (.*)$")


def field(line, name):
    m = re.search(r"\(" + name + r" " + NUM + r"\)", line)
    return float(m.group(1)) if m else None


def read_rcg(path):
    kickable = {}
    shows = []  # (time, mode, ball(x,y), [(side, unum, type, x, y)])
    mode = "before_kick_off"
    names = ("?", "?")
    score = (0, 0)
    last_time = -1
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("(player_type "):
                m = TYPE_RE.match(line)
                size = field(line, "player_size")
                margin = field(line, "kickable_margin")
                if m and size is not None and margin is not None:
                    kickable[int(m.group(1))] = size + margin + 0.085
                continue
            m = PMODE_RE.match(line)
            if m:
                mode = m.group(2)
                continue
            m = TEAM_RE.match(line)
            if m:
                names = (m.group(2), m.group(3))
                score = (int(m.group(4)), int(m.group(5)))
                continue
            m = SHOW_RE.match(line)
            if not m:
                continue
            t = int(m.group(1))
            if t == last_time:
                continue  # stoppage: keep the first show of a cycle
            last_time = t
            b = BALL_RE.search(line)
            if not b:
                continue
            players = [(p.group(1), int(p.group(2)), int(p.group(3)), float(p.group(5)),
                        float(p.group(6))) for p in PLAYER_RE.finditer(line)]
            shows.append((t, mode, (float(b.group(1)), float(b.group(2))), players))
    return kickable, shows, names, score


def ball_stats(kickable, shows):
    control = {"l": 0, "r": 0}
    possession = {"l": 0, "r": 0}
    loose_won = {"l": 0, "r": 0}
    last = None
    loose_run = 0
    play_on = 0
    for t, mode, ball, players in shows:
        if mode != "play_on":
            loose_run = 0
            continue
        play_on += 1
        best = None
        for side, unum, ptype, x, y in players:
            d = math.hypot(x - ball[0], y - ball[1])
            if d <= kickable.get(ptype, 1.085) and (best is None or d < best[0]):
                best = (d, side)
        if best:
            control[best[1]] += 1
            if loose_run >= 3:
                loose_won[best[1]] += 1
            loose_run = 0
            last = best[1]
        else:
            loose_run += 1
        if last:
            possession[last] += 1
    return play_on, control, possession, loose_won


def read_rcl(path, names):
    # counts[(team, unum)][(time, stoppage)] = body commands received
    counts = defaultdict(lambda: defaultdict(int))
    seen_cycles = set()
    with open(path, errors="replace") as f:
        for line in f:
            m = RCL_RE.match(line)
            if not m:
                continue
            key = (int(m.group(1)), int(m.group(2)))
            seen_cycles.add(key)
            n = len(BODY_RE.findall(m.group(5)))
            counts[(m.group(3), int(m.group(4)))][key] += n
    late = defaultdict(int)
    missing = defaultdict(int)
    # The final cycle is time_over: players stop acting there.
    final = max(seen_cycles)[0] if seen_cycles else 0
    for (team, unum), per in counts.items():
        cycles = sorted(k for k in per)
        if not cycles:
            continue
        first, last_c = cycles[0], cycles[-1]
        for key in seen_cycles:
            if key < first or key > last_c or key[0] == 0 or key[0] >= final:
                continue  # before the player's first command / before kick-off
            n = per.get(key, 0)
            if n > 1:
                late[team] += n - 1
            elif n == 0:
                missing[team] += 1
    return late, missing, len(seen_cycles)


def count_errors(out):
    counts = {}
    for side in ("left", "right"):
        n = 0
        files = glob.glob(os.path.join(out, side, "**", "*"), recursive=True)
        files.append(os.path.join(out, side + ".log"))
        for fn in files:
            if os.path.isfile(fn):
                with open(fn, errors="replace") as f:
                    n += sum(line.count("(error ") for line in f)
        counts[side] = n
    return counts


def quantile(xs, q):
    if not xs:
        return float("nan")
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * (len(xs) - 1) + 0.5))]


def decision_times(out):
    res = {}
    for side in ("l", "r"):
        xs = []
        for fn in glob.glob(os.path.join(out, "stats", "team_%s_*.ms" % side)):
            with open(fn) as f:
                xs.extend(float(x) for x in f if x.strip())
        if xs:
            res[side] = {"cycles": len(xs), "median_ms": quantile(xs, 0.5),
                         "p99_ms": quantile(xs, 0.99), "max_ms": max(xs)}
    return res


def main():
    ap = argparse.ArgumentParser(
        prog="match_stats.py", description=__doc__.split("\nUsage:")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", metavar="DIR", help="a match directory written by scripts/match.sh -o DIR")
    ap.add_argument("--json", action="store_true", help="print the statistics as JSON")
    args = ap.parse_args()
    out = args.dir
    rcg = os.path.join(out, "match.rcg")
    if not os.path.isfile(rcg):
        ap.error("%s: no match.rcg (not a directory written by scripts/match.sh?)" % out)
    kickable, shows, names, score = read_rcg(rcg)
    if not shows:
        ap.error("%s: no (show ...) lines: not a ULG5/6 game log" % rcg)
    play_on, control, possession, loose = ball_stats(kickable, shows)
    rcl = os.path.join(out, "match.rcl")
    late, missing, cycles = read_rcl(rcl, names) if os.path.exists(rcl) else ({}, {}, 0)
    errors = count_errors(out)
    times = decision_times(out)
    last_time = shows[-1][0] if shows else 0
    res = {
        "teams": names, "score": score, "last_cycle": last_time, "play_on_cycles": play_on,
        "control_cycles": control, "possession_cycles": possession, "loose_balls_won": loose,
        "late_commands": {n: late.get(n, 0) for n in names},
        "missing_commands": {n: missing.get(n, 0) for n in names},
        "error_replies": {names[0]: errors["left"], names[1]: errors["right"]},
        "decision_time": {names[0]: times.get("l"), names[1]: times.get("r")},
    }
    if args.json:
        print(json.dumps(res, indent=1))
        return 0
    ln, rn = names
    tot_c = max(1, control["l"] + control["r"])
    tot_p = max(1, possession["l"] + possession["r"])
    tot_l = max(1, loose["l"] + loose["r"])
    print("Score: %s %d - %d %s (last cycle %d, play_on cycles %d)"
          % (ln, score[0], score[1], rn, last_time, play_on))
    print("ball control: %s %.1f%%  %s %.1f%%" % (ln, 100.0 * control["l"] / tot_c, rn,
                                                100.0 * control["r"] / tot_c))
    print("possession:   %s %.1f%%  %s %.1f%%" % (ln, 100.0 * possession["l"] / tot_p, rn,
                                                100.0 * possession["r"] / tot_p))
    print("loose balls reached first: %s %d (%.1f%%)  %s %d"
          % (ln, loose["l"], 100.0 * loose["l"] / tot_l, rn, loose["r"]))
    for n, side in ((ln, "l"), (rn, "r")):
        t = times.get(side)
        tt = ("decision median %.3f ms p99 %.3f ms max %.1f ms over %d player-cycles"
              % (t["median_ms"], t["p99_ms"], t["max_ms"], t["cycles"]) if t else "no decision times")
        print("%s: late commands %d, missing commands %d, (error replies %d; %s"
              % (n, late.get(n, 0), missing.get(n, 0),
                 errors["left" if side == "l" else "right"], tt))
    return 0


if __name__ == "__main__":
    sys.exit(main())
