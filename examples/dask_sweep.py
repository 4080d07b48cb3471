#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A Kp × Kv sweep of the paper's scene on Dask: a local cluster of worker processes, or a real
cluster's scheduler.

Run from the source tree after building (Debian: apt-get install python3-distributed):
    PYTHONPATH=build/python /usr/bin/python3 examples/dask_sweep.py [SCENE] [--workers 2]
    PYTHONPATH=build/python /usr/bin/python3 examples/dask_sweep.py --scheduler tcp://HOST:8786
With --scheduler the sweep runs on that cluster's workers (started with `dask scheduler` and
`dask worker tcp://HOST:8786`; each worker needs `import posturelab` to work, e.g. the .deb
installed or PYTHONPATH set). The table is the local sweep's, row for row.
"""
from __future__ import annotations

import argparse
import pathlib

import distributed
import numpy as np

import posturelab


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("scene", nargs="?", default=pathlib.Path(__file__).resolve().parents[1] / "scenes" / "paper.json")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (default: a local cluster)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster")
    parser.add_argument("--points", type=int, default=6, help="values of Kp and of Kv each")
    args = parser.parse_args()

    scene = posturelab.load_scene(args.scene)
    vary = {"/controller/kp": f"0.5:32:{args.points}:log", "/controller/kv": f"0.01:0.04:{args.points}:log"}

    # %% The cluster: a real scheduler's address, or worker processes on this machine
    if args.scheduler:
        client = distributed.Client(args.scheduler)
    else:
        cluster = distributed.LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                           dashboard_address=None)
        client = distributed.Client(cluster)
    with client:
        workers = len(client.scheduler_info()["workers"])
        print(f"{scene!r} on {workers} Dask workers ({client.scheduler.address})")
        # %% The sweep: the grid goes out in chunks, the rows come back in run order
        table = posturelab.sweep(scene, vary, controller=["pd", "feedforward"], executor=client)

    # %% The table
    print(f"{'kp':>8} {'kv':>8} {'controller':>12} {'status':>9} {'max posture error':>18}")
    for kp, kv, c, s, e in zip(table["/controller/kp"], table["/controller/kv"], table["controller"],
                               table["status"], table["max_posture_error"]):
        print(f"{kp:8.4g} {kv:8.4g} {c:>12} {s:>9} {e:18.6e}")
    ok = table["status"] == "ok"
    best = int(np.argmin(np.where(ok, table["max_posture_error"], np.inf)))
    print(f"best: kp = {table['/controller/kp'][best]:.4g}, kv = {table['/controller/kv'][best]:.4g} "
          f"({table['controller'][best]}), max posture error {table['max_posture_error'][best]:.3e} rad; "
          f"{int(ok.sum())} of {len(ok)} runs ok")


if __name__ == "__main__":
    main()
