#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Learning curves: held-out mean cycles vs training episodes for one or more runs.

usage: scripts/plot_learning_curves.py --out docs/figures/learning_curves.png \
           [--mb 21.3] runs/A/curve.csv[:label] runs/B/curve.csv[:label] ...
"""
import argparse
import csv

import matplotlib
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
