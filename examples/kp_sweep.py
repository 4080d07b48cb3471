#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Kp sweep of the paper's scene, notebook style: how the proportional gain changes the tracking
error of PD and feedforward control, and where the sampled loop stops being stable.

Run from the source tree after building:
    PYTHONPATH=build/python /usr/bin/python3 examples/kp_sweep.py [SCENE] [--plot FILE.png]
Prints a table; with matplotlib installed (python3-matplotlib) it also draws the errors and the
spectral radius against Kp (to FILE.png with --plot, else in a window).
"""
import argparse
import pathlib
import sys

import numpy as np

import posturelab

# %% The scene and the grid
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("scene", nargs="?", default=pathlib.Path(__file__).resolve().parents[1] / "scenes" / "paper.json")
parser.add_argument("--plot", metavar="FILE.png", help="write the figure instead of showing it")
parser.add_argument("--points", type=int, default=16, help="Kp values from 0.5 to 32 (log spaced)")
args = parser.parse_args()

scene = posturelab.load_scene(args.scene)
print(f"{scene!r}, posturelab {posturelab.__version__}")

# %% One sweep: Kp log spaced, two controllers; rows come back as NumPy columns
table = posturelab.sweep(scene, {"/controller/kp": f"0.5:32:{args.points}:log"}, controller=["pd", "feedforward"])
kp = table["/controller/kp"]

# %% The table
print(f"{'kp':>10} {'controller':>12} {'status':>9} {'max posture error':>18} {'spectral radius':>16}")
for k, c, s, e, rho in zip(kp, table["controller"], table["status"], table["max_posture_error"], table["spectral_radius"]):
    print(f"{k:10.4g} {c:>12} {s:>9} {e:18.6e} {rho:16.6f}")

# %% One run in detail: the trace as an array, columns by name
best = int(np.argmin(np.where(table["status"] == "ok", table["max_posture_error"], np.inf)))
tuned = posturelab.scene_from_dict({**scene.to_dict(), "controller": {**scene.to_dict()["controller"], "kp": float(kp[best])}})
run = posturelab.simulate(tuned, str(table["controller"][best]))
error = run.trace[:, run.columns.index("posture_error")]
print(f"best: kp = {kp[best]:.4g} ({table['controller'][best]}), max posture error {error.max():.3e} rad over {run.steps} steps")

# %% Plot, if matplotlib is there
try:
    import matplotlib

    if args.plot:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed (apt-get install python3-matplotlib): no plot", file=sys.stderr)
    sys.exit(0)

figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
for controller in ["pd", "feedforward"]:
    rows = table["controller"] == controller
    top.loglog(kp[rows], table["max_posture_error"][rows], "o-", label=controller)
    bottom.semilogx(kp[rows], table["spectral_radius"][rows], "o-", label=controller)
top.set_ylabel("max posture error [rad]")
bottom.axhline(1.0, color="grey", lw=0.8)
bottom.set_ylabel("spectral radius")
bottom.set_xlabel("Kp [N·m/rad]")
top.legend()
top.set_title(scene.name)
figure.tight_layout()
if args.plot:
    figure.savefig(args.plot, dpi=120)
    print(f"wrote {args.plot}")
else:
    plt.show()
