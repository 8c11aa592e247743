#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Which cases and steps of a physics trace fail `rc2d simcheck`, and by how much.

simcheck reports, per quantity, the worst error and the number of violations over a whole
trace. This script runs it on every case of the trace on its own. A case is the consecutive
records with the same "case" name. Each case chunk gets the trace's meta and handshake. For a
failing case it also runs every prefix of the case, so that the error of each step is the
difference of the summed errors. That error is set against the tolerance simcheck applies
(worldmodel/trace/replay.cpp toleranceFor: abs + 1e-5 x the magnitudes of the printed inputs
and output). With an opponent in the records, a step's error is the sum over both players.

A case starts from trainer-set values, so replaying it alone gives the same prediction as
replaying the whole trace. The only exception would be hidden state carried over from the
case before, which capture_random.py avoids by idling out tackle freezes and catch bans.

Usage: scripts/simcheck_cases.py [--rc2d build/bin/rc2d] [--json OUT] TRACE.jsonl ...
"""
import argparse
import collections
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

QUANTITIES = ("ball_pos", "ball_vel", "player_pos", "player_vel", "body", "neck", "stamina",
              "effort", "recovery", "capacity")
REL = 1e-5


def scale(q, b, a):
    """The magnitude simcheck's tolerance scales with, for the recorded player."""
    h = math.hypot
    bb, ab, bp, ap = b["ball"], a["ball"], b["player"], a["player"]
    if q == "ball_pos":
        return h(bb["x"], bb["y"]) + h(ab["x"], ab["y"]) + h(bb["vx"], bb["vy"]) + h(ab["vx"], ab["vy"])
    if q == "ball_vel":
        return h(bb["vx"], bb["vy"]) + h(ab["vx"], ab["vy"])
    if q == "player_pos":
        return h(bp["x"], bp["y"]) + h(ap["x"], ap["y"]) + h(bp["vx"], bp["vy"]) + h(ap["vx"], ap["vy"])
    if q == "player_vel":
        return h(bp["vx"], bp["vy"]) + h(ap["vx"], ap["vy"])
    return abs(bp[q]) + abs(ap[q])


def allowed(q, rec):
    floor = 1e-9 if q in ("body", "neck") else 1e-12
    return floor + REL * scale(q, rec["before"], rec["after"])


class Checker:
    def __init__(self, rc2d, trace):
        self.rc2d = rc2d
        self.tmp = tempfile.mkdtemp(prefix="simcheck_cases_")
        stem = trace[:-len(".jsonl")]
        self.chunk = os.path.join(self.tmp, "chunk.jsonl")
        shutil.copy(stem + "_player_handshake.txt", os.path.join(self.tmp, "chunk_player_handshake.txt"))
        if os.path.exists(stem + ".meta.json"):
            shutil.copy(stem + ".meta.json", os.path.join(self.tmp, "chunk.meta.json"))

    def run(self, lines):
        with open(self.chunk, "w") as f:
            f.writelines(lines)
        p = subprocess.run([self.rc2d, "simcheck", "--json", "--trace", self.chunk],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if p.returncode not in (0, 1):
            raise RuntimeError("simcheck: %s" % p.stderr.strip())
        j = json.loads(p.stdout)
        return {q: (v["mean_abs"] * v["steps"], v["violations"], v["worst_ratio"])
                for q, v in j["quantities"].items()}

    def close(self):
        shutil.rmtree(self.tmp, ignore_errors=True)


def cases_of(path):
    cases = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            rec = json.loads(line)
            if not cases or cases[-1]["case"] != rec["case"]:
                cases.append({"case": rec["case"], "lines": [], "recs": [], "first": n})
            cases[-1]["lines"].append(line)
            cases[-1]["recs"].append(rec)
    return cases


def check_trace(rc2d, path):
    ck = Checker(rc2d, path)
    out = {"trace": path, "cases": 0, "failing_cases": 0, "steps": []}
    try:
        for c in cases_of(path):
            out["cases"] += 1
            whole = ck.run(c["lines"])
            if not any(v[1] for v in whole.values()):
                continue
            out["failing_cases"] += 1
            prev = {q: 0.0 for q in QUANTITIES}
            for k in range(1, len(c["lines"]) + 1):
                res = whole if k == len(c["lines"]) else ck.run(c["lines"][:k])
                rec = c["recs"][k - 1]
                for q in QUANTITIES:
                    err = res[q][0] - prev[q]
                    prev[q] = res[q][0]
                    ratio = err / allowed(q, rec)
                    if ratio > 1.0:
                        out["steps"].append({"case": c["case"], "step": rec["step"],
                                             "line": c["first"] + k - 1, "quantity": q,
                                             "error": err, "ratio": ratio,
                                             "command": rec["command"],
                                             "pmode_after": rec["pmode_after"]})
    finally:
        ck.close()
    return out


def summarise(res, stream):
    print("%s: %d of %d cases fail" % (res["trace"], res["failing_cases"], res["cases"]),
          file=stream)
    byq = collections.defaultdict(list)
    for s in res["steps"]:
        byq[s["quantity"]].append(s)
    for q in QUANTITIES:
        if q not in byq:
            continue
        st = sorted(byq[q], key=lambda s: -s["ratio"])
        ratios = sorted(s["ratio"] for s in st)
        print("  %-10s %4d steps in %3d cases, error/tol median %.3g, max %.3g (max error %.3g), "
              "worst: line %d %s step %d %s" %
              (q, len(st), len({s["case"] for s in st}), ratios[len(ratios) // 2], st[0]["ratio"],
               max(s["error"] for s in st), st[0]["line"], st[0]["case"], st[0]["step"],
               json.dumps(st[0]["command"])), file=stream)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--rc2d", default=os.environ.get("RC2D", os.path.join(here, "build/bin/rc2d")))
    ap.add_argument("--json", help="write every failing step here")
    ap.add_argument("traces", nargs="+")
    a = ap.parse_args()
    results = [check_trace(a.rc2d, t) for t in a.traces]
    for r in results:
        summarise(r, sys.stdout)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)
    return 1 if any(r["failing_cases"] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
