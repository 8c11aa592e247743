#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Start-situation distribution with and without active learning: histograms of the difficulty
A, the ball speed and the ball distance of training starts, from JSONL files written by
`rc2d learn --config C --sample-starts N --starts-out FILE`.

usage: scripts/plot_start_distribution.py --out docs/figures/starts.png \
           uniform.jsonl:canonical active.jsonl:active
"""
import argparse
import json
import math
import os
import sys

try:
    import matplotlib
except ImportError:
    # setup.sh installs python3-matplotlib (and numpy) for the system interpreter, the one in the
    # shebang: another python3 first on PATH may not have them.
    sys.exit("%s: matplotlib is not installed for %s; run scripts/setup.sh (python3-matplotlib) "
             "or start the script as scripts/%s (/usr/bin/python3)"
             % (os.path.basename(__file__), sys.executable, os.path.basename(__file__)))
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="+", help="starts.jsonl[:label]")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    fig, axs = plt.subplots(1, 3, figsize=(11, 3.5))
    for spec in a.files:
        path, _, label = spec.partition(":")
        rows = [json.loads(l) for l in open(path) if l.strip()]
        A = [r["difficulty_a"] for r in rows]
        sp = [math.hypot(r["ball_vx"], r["ball_vy"]) for r in rows]
        d = [math.hypot(r["ball_x"] - r["player_x"], r["ball_y"] - r["player_y"]) for r in rows]
        kw = dict(bins=30, histtype="step", density=True, label=f"{label or path} (n={len(rows)})")
        axs[0].hist(A, **kw)
        axs[1].hist(sp, **kw)
        axs[2].hist(d, **kw)
    axs[0].set_xlabel("difficulty A = |v_ball x v_player| at MB's interception")
    axs[1].set_xlabel("start ball speed (m/cycle)")
    axs[2].set_xlabel("start ball distance (m)")
    for ax in axs:
        ax.set_ylabel("density")
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
