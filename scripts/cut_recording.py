#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Cuts a short piece out of an `rc2d play --record` file for tests/data/worldmodel/.

Keeps the handshake (every line before the first sense_body) and every
(change_player_type ...) before the piece (they are state the world model needs), then the
lines from the first referee message at or after cycle --from up to --cycles sense_bodies later. Every
(fullstate ...) keeps only the ball and the recorded player (the other 21 players are not
used by the replay); nothing else is changed.
Usage: scripts/cut_recording.py REC --from CYCLE --cycles N --side l --unum 7 > piece.rec
"""
import argparse
import re
import sys


def groups(text, start):
    """Yields (begin, end) of the top-level parenthesised groups of text[start:]."""
    depth = 0
    begin = None
    for i in range(start, len(text)):
        c = text[i]
        if c == '(':
            if depth == 0:
                begin = i
            depth += 1
        elif c == ')':
            depth -= 1
            if depth == 0:
                yield begin, i + 1
            if depth < 0:
                return


def filter_fullstate(line, side, unum):
    body = line[len("R "):]
    inner_start = body.index(' ', len("(fullstate ")) + 1
    head = body[:inner_start]
    keep = []
    for b, e in groups(body, inner_start):
        g = body[b:e]
        if g.startswith("((p "):
            m = re.match(r"\(\(p ([lr]) (\d+)", g)
            if not m or m.group(1) != side or int(m.group(2)) != unum:
                continue
        keep.append(g)
    return "R " + head + " ".join(keep) + ")"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rec")
    ap.add_argument("--from", dest="start", type=int, required=True)
    ap.add_argument("--cycles", type=int, required=True)
    ap.add_argument("--side", default="l")
    ap.add_argument("--unum", type=int, required=True)
    a = ap.parse_args()
    lines = open(a.rec).read().splitlines()
    out = []
    i = 0
    while i < len(lines) and not lines[i].startswith("R (sense_body"):
        out.append(lines[i])
        i += 1
    time = 0
    started = False
    count = 0
    for line in lines[i:]:
        m = re.match(r"R \((?:sense_body|hear) (\d+)", line)
        if m:
            time = int(m.group(1))
        if not started:
            if time >= a.start and line.startswith("R (hear") and " referee " in line:
                started = True
            else:
                if line.startswith("R (change_player_type"):
                    out.append(line)
                continue
        if line.startswith("R (sense_body"):
            count += 1
            if count > a.cycles:
                break
        if line.startswith("R (fullstate"):
            line = filter_fullstate(line, a.side, a.unum)
        out.append(line)
    if not started:
        sys.exit("no referee message at or after cycle %d" % a.start)
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
