#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Figure-2-style map: learnt minus MB cycles over the ball velocity (vbx, vby), player still,
ball at d = 5 m straight ahead (alpha = 0), noise-free, classic action set.

Writes the situation grid, runs `rc2d eval --per-situation` for mb and the learnt model, plots.
usage: scripts/plot_fig2_map.py --rc2d build/bin/rc2d --model models/learnt_intercept.rc2dv \
           --out docs/figures/fig2_map.png [--step 0.2]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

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
try:
    import numpy as np
except ImportError:
    sys.exit("plot_fig2_map.py: numpy is not installed for %s; run scripts/setup.sh (python3-numpy)"
             % sys.executable)


def run_eval(rc2d, sits, policy, model, per, action_set):
    cmd = [rc2d, "eval", "--situations", sits, "--policy", policy, "--per-situation", per,
           "--action-set", action_set]
    if model:
        cmd += ["--model", model]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return {j["id"]: j["cycles"] for j in map(json.loads, open(per))}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rc2d", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--step", type=float, default=0.2)
    ap.add_argument("--action-set", default="classic")
    a = ap.parse_args()
    vs = np.arange(-3.0, 3.0 + 1e-9, a.step)
    tmp = tempfile.mkdtemp()
    sits = os.path.join(tmp, "fig2.jsonl")
    ids = {}
    with open(sits, "w") as f:
        k = 0
        for iy, vy in enumerate(vs):
            for ix, vx in enumerate(vs):
                if vx * vx + vy * vy > 9.0 + 1e-9:
                    continue
                f.write(json.dumps({"id": k, "ball_x": 5.0, "ball_y": 0.0, "ball_vx": round(vx, 6),
                                    "ball_vy": round(vy, 6), "player_x": 0.0, "player_y": 0.0,
                                    "player_vx": 0.0, "player_vy": 0.0, "player_body_dir": 0.0}) + "\n")
                ids[k] = (iy, ix)
                k += 1
    mb = run_eval(a.rc2d, sits, "mb", None, os.path.join(tmp, "mb.jsonl"), a.action_set)
    le = run_eval(a.rc2d, sits, "learnt", a.model, os.path.join(tmp, "le.jsonl"), a.action_set)
    diff = np.full((len(vs), len(vs)), np.nan)
    for k, (iy, ix) in ids.items():
        diff[iy, ix] = le[k] - mb[k]
    lim = max(1.0, np.nanmax(np.abs(diff)))
    fig, ax = plt.subplots(figsize=(6, 5))
    im = ax.imshow(diff, origin="lower", extent=[vs[0], vs[-1], vs[0], vs[-1]], cmap="RdBu_r",
                   vmin=-lim, vmax=lim)
    fig.colorbar(im, ax=ax, label="learnt - MB cycles")
    ax.set_xlabel("ball vx (m/cycle, towards +x = away from the player)")
    ax.set_ylabel("ball vy (m/cycle)")
    d = diff[~np.isnan(diff)]
    ax.set_title(f"player still, d=5, alpha=0: mean {d.mean():+.3f}, "
                 f"faster {np.mean(d < 0) * 100:.0f}% slower {np.mean(d > 0) * 100:.0f}%", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"cells {d.size}, mean learnt-MB {d.mean():+.3f}, faster {np.mean(d < 0):.3f}, "
          f"slower {np.mean(d > 0):.3f}")


if __name__ == "__main__":
    main()
