#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Learning curves: held-out mean cycles vs training episodes for one or more runs.

usage: scripts/plot_learning_curves.py --out docs/figures/learning_curves.png \
           [--mb 21.3] runs/A/curve.csv[:label] runs/B/curve.csv[:label] ...
"""
import argparse
import csv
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
    ap.add_argument("curves", nargs="+", help="curve.csv[:label]")
    ap.add_argument("--out", required=True)
    ap.add_argument("--mb", type=float, help="MB mean on the held-out set (reference line)")
    ap.add_argument("--ymax", type=float, default=None)
    a = ap.parse_args()
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for spec in a.curves:
        path, _, label = spec.partition(":")
        rows = list(csv.DictReader(open(path)))
        if not rows:
            continue
        ep = [int(r["episodes"]) for r in rows]
        ev = [float(r["eval_mean"]) for r in rows]
        ax.plot(ep, ev, marker=".", label=label or path)
    if a.mb is not None:
        ax.axhline(a.mb, color="k", ls="--", lw=1, label=f"MB {a.mb:.2f}")
    ax.set_xlabel("training episodes")
    ax.set_ylabel("held-out mean cycles (noise-free)")
    if a.ymax:
        ax.set_ylim(top=a.ymax)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
