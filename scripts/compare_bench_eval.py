#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Per-situation agreement of a real-server intercept benchmark run with `rc2d eval`.

usage: compare_bench_eval.py BENCH.jsonl EVAL_PER_SITUATION.jsonl [--policy SPEC]

BENCH.jsonl: the result lines of the shared rig (intercept_bench.py / bench_session.py) or of
`rc2d server-bench` (fields id, status, cycles). EVAL: `rc2d eval --per-situation OUT.jsonl`
(fields id, policy, cycles, success). A failed real-server trial (timeout, player_lost,
setup_failed) counts as 100 cycles, as in eval; trials that ended by a play-mode change (ball
out of the pitch, a goal) are left out. Prints the mean of both over the common situations,
the share with equal cycles, and the largest differences.
"""
import argparse
import json


def load(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench")
    ap.add_argument("eval")
    ap.add_argument("--policy", help="use only eval lines of this policy spec")
    ap.add_argument("--max-cycles", type=int, default=100)
    ap.add_argument("--show", type=int, default=10, help="list this many largest differences")
    a = ap.parse_args()
    ev = {}
    for r in load(a.eval):
        if a.policy and r.get("policy") != a.policy:
            continue
        ev[r["id"]] = float(r["cycles"])
    rows = []
    left_out = 0
    for r in load(a.bench):
        if r["id"] not in ev:
            continue
        if r.get("status") == "playmode":
            left_out += 1
            continue
        c = r["cycles"] if r.get("status") == "ok" else a.max_cycles
        rows.append((r["id"], float(c), ev[r["id"]]))
    if not rows:
        raise SystemExit("no common situations")
    n = len(rows)
    mb = sum(b for _, b, _ in rows) / n
    me = sum(e for _, _, e in rows) / n
    eq = sum(1 for _, b, e in rows if b == e)
    fails = sum(1 for _, b, _ in rows if b >= a.max_cycles)
    print(f"situations {n} (left out: {left_out} ball out of play)")
    print(f"real server mean {mb:.3f} (failures {fails})  eval mean {me:.3f}  diff {mb - me:+.3f}")
    print(f"equal cycles {eq}/{n} = {100.0 * eq / n:.1f} %")
    worst = sorted(rows, key=lambda x: -abs(x[1] - x[2]))[: a.show]
    for i, b, e in worst:
        if b != e:
            print(f"  id {i}: server {b:g} eval {e:g}")


if __name__ == "__main__":
    main()
