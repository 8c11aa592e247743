#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The bound under noise (docs/benchmarks.md "A bound under noise").

Reads `rc2d eval --per-situation` JSON Lines files (any number, any policies, all run with the
same `--noise on --seeds K`, so every policy met the same seeded noise streams per situation
and seed: common random numbers) and prints, per situation, the best policy of that family:

* in-sample: min over the policies of the mean over all K seeds. Optimistic: choosing on the
  same draws that score the choice picks up lucky draws (selection bias), so it is below what
  any per-situation choice of these policies achieves in expectation.
* held-out: the policy chosen on the first `--select` seeds, scored on the remaining ones.
  An unbiased estimate of what that per-situation choice achieves: an upper estimate of the
  best achievable expected cycles (the optimum under noise is at most this, up to its stderr).

Each is printed with its stderr over situations and the paired difference to mb when an mb
file is among the inputs.
"""
import argparse
import json
import math
import sys
from collections import defaultdict


def mean(v):
    return sum(v) / len(v)


def stderr(v):
    if len(v) < 2:
        return 0.0
    m = mean(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+", help="per-situation JSONL files of rc2d eval")
    ap.add_argument("--select", type=int, default=0,
                    help="seeds used to choose the policy (held-out estimate on the rest); 0: skip")
    args = ap.parse_args()

    # cycles[policy][id] = per-seed list
    cycles = defaultdict(dict)
    for path in args.files:
        try:
            f = open(path)
        except OSError as e:
            sys.exit(f"noise_bound: {e}")
        with f:
            for n, line in enumerate(f, 1):
                line = line.strip()
                if not line:
                    continue
                try:
                    j = json.loads(line)
                    cycles[j["policy"]][j["id"]] = [int(c) for c in j["cycles_per_seed"]]
                except (ValueError, KeyError) as e:
                    sys.exit(f"noise_bound: {path}:{n}: not a per-situation line ({e})")
    if not cycles:
        sys.exit("noise_bound: no per-situation lines in the input")
    policies = sorted(cycles)
    ids = sorted(set.intersection(*(set(c) for c in cycles.values())))
    if not ids:
        sys.exit("noise_bound: the files share no situation")
    seeds = {len(cycles[p][i]) for p in policies for i in ids}
    if len(seeds) != 1:
        sys.exit(f"noise_bound: the files disagree on the number of seeds {sorted(seeds)}")
    k = seeds.pop()
    if args.select and not 0 < args.select < k:
        sys.exit(f"noise_bound: --select needs 1..{k - 1} with {k} seeds")

    def row(name, per_sit, seeds=slice(None)):
        """One line; vs mb pairs with mb on the same seeds."""
        line = f"{name:<40} {mean(per_sit):8.3f} {stderr(per_sit):7.3f}"
        if "mb" in cycles:
            d = [per_sit[n] - mean(cycles['mb'][i][seeds]) for n, i in enumerate(ids)]
            line += f" {mean(d):+8.3f} ({stderr(d):.3f})"
        print(line)

    print(f"{len(policies)} policies, {len(ids)} situations, {k} seeds")
    print(f"{'':<40} {'mean':>8} {'stderr':>7} {'vs mb (+-se)':>17}")
    for p in policies:
        row(p, [mean(cycles[p][i]) for i in ids])
    best = [min(mean(cycles[p][i]) for p in policies) for i in ids]
    row("in-sample best per situation", best)
    if args.select:
        s = args.select
        held = []
        chosen = defaultdict(int)
        # ties on a situation go to the policy with the lower mean over all situations on the
        # selection seeds (deterministic; a tie carries no information about the situation)
        overall = {q: mean([mean(cycles[q][i][:s]) for i in ids]) for q in policies}
        for i in ids:
            p = min(policies, key=lambda q: (mean(cycles[q][i][:s]), overall[q], q))
            chosen[p] += 1
            held.append(mean(cycles[p][i][s:]))
        row(f"held-out (choose on {s}, score on {k - s})", held, slice(s, None))
        print("chosen: " + ", ".join(f"{p} {n}" for p, n in sorted(chosen.items(), key=lambda x: -x[1])))
        # the same held-out seeds for every policy, for a like-for-like comparison
        for p in policies:
            row(f"  {p} on the held-out seeds", [mean(cycles[p][i][s:]) for i in ids], slice(s, None))


if __name__ == "__main__":
    main()
