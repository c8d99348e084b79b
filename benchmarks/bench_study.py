"""Benchmark: parametric studies on this machine — cases per minute and executor overheads.

Two studies, each run from scratch (a fresh results table) on three executors, side by side
in one run:

- **moving force**: slab bridges of 1 and 2 spans of 15, 20, 25 and 30 m (report sections,
  h = 1.6 m, double track) × HSLM-A1..A10 = 80 cases, each the Eurocode check of one bridge
  and train at 144–384 km/h in 5 km/h steps (refined around resonances);
- **interaction**: the 20 m slab bridge (h = 1.6 m), HSLM-A1 (all carriages), 400 m of slab
  track, lower quality, ``--speeds`` speeds around 320 km/h × ``--realisations`` profiles,
  no reference cases: one passage per case at the default step.

Executors: local processes with 1 worker, local processes with 2 workers, and Dask
(``distributed.LocalCluster`` with 2 single-threaded worker processes on loopback). Times
are wall clock and include everything a user waits for: starting the workers, their first
import and compiled-kernel load, building the bridge model in each worker, and writing each
case to the results table. The Dask workers are restarted before each of their runs, so they
start as cold as a new local pool. The cluster start itself is timed separately.

Run:  python -m benchmarks.bench_study [--speeds 2] [--realisations 4]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.bench_moving_force import machine
from solver.executors import DaskExecutor, LocalExecutor
from solver.studies.parametric import (
    InteractionOptions,
    ParametricStudy,
    bridge_grid,
    run_study,
)
from solver.units import kmh_to_ms


def studies(n_speeds: int, n_real: int) -> dict[str, ParametricStudy]:
    """The two benchmark studies."""
    mf = ParametricStudy(
        "moving force",
        bridge_grid(["slab"], [15.0, 20.0, 25.0, 30.0], [1, 2], heights=[1.6]),
    )
    speeds = tuple(kmh_to_ms(v) for v in np.linspace(300.0, 340.0, n_speeds))
    inter = ParametricStudy(
        "interaction",
        bridge_grid(["slab"], [20.0], [1], heights=[1.6]),
        eurocode=None,
        interaction=InteractionOptions(
            train=1, speeds=speeds, n_realisations=n_real, references=False
        ),
    )
    return {"moving force": mf, "interaction": inter}


def main() -> None:
    """Run the benchmark and print a Markdown report."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--speeds", type=int, default=2, help="speeds of the interaction study")
    ap.add_argument("--realisations", type=int, default=4, help="profiles per speed")
    args = ap.parse_args()
    import distributed

    work = Path(tempfile.mkdtemp(prefix="ttbi-bench-study-"))
    rows: list[tuple[str, str, int, float, float]] = []
    t0 = time.perf_counter()
    cluster = distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    )
    client = distributed.Client(cluster)
    t_cluster = time.perf_counter() - t0
    try:
        for name, study in studies(args.speeds, args.realisations).items():
            for label, make in (
                ("local, 1 worker", lambda: LocalExecutor(1)),
                ("local, 2 workers", lambda: LocalExecutor(2)),
                ("Dask LocalCluster, 2 workers", lambda: DaskExecutor(client=client)),
            ):
                path = work / f"{name}-{label}.sqlite".replace(" ", "_").replace(",", "")
                if label.startswith("Dask"):
                    client.restart()  # fresh worker processes, as a local pool has
                ex = make()
                t = time.perf_counter()
                res = run_study(study, path, executor=ex)
                wall = time.perf_counter() - t
                if isinstance(ex, LocalExecutor):
                    ex.close()
                n = len(res.cases)
                assert res.ran == n and set(res.cases["status"]) == {"done"}
                rows.append((name, label, n, wall, float(res.cases["elapsed_s"].mean())))
    finally:
        client.close()
        cluster.close()

    print(
        f"Command: python -m benchmarks.bench_study --speeds {args.speeds} "
        f"--realisations {args.realisations}"
    )
    print(f"Machine: {machine()}")
    print(f"Date: {_dt.date.today().isoformat()}")
    print(f"Dask LocalCluster start (2 worker processes): {t_cluster:.1f} s (not in the times)")
    print()
    print("| study | executor | cases | wall time | cases / min | mean time in a case | ratio |")
    print("|---|---|---|---|---|---|---|")
    base: dict[str, float] = {}
    for name, label, n, wall, per in rows:
        base.setdefault(name, wall)
        print(
            f"| {name} | {label} | {n} | {wall:.1f} s | {60 * n / wall:.1f} | {per:.2f} s | "
            f"{base[name] / wall:.2f}× |"
        )
    print()
    for name in dict.fromkeys(r[0] for r in rows):
        w = {label: wall for nm, label, _, wall, _ in rows if nm == name}
        speedup = w["local, 1 worker"] / w["local, 2 workers"]
        overhead = w["Dask LocalCluster, 2 workers"] / w["local, 2 workers"] - 1
        print(
            f"- {name}: 1 → 2 local workers {speedup:.2f}×; Dask against local processes "
            f"{overhead * 100:+.0f} % wall time"
        )


if __name__ == "__main__":
    main()
