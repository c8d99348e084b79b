"""Side-by-side timing of the moving-force design check with two versions of ``solver``.

Each of the two directories must hold a ``solver`` package (for example a git worktree or
``git archive <rev> solver | tar -x -C DIR``). One worker process per version builds the case
of issue 13 — a 2 × 20 m continuous bridge, m = 15 t/m, EI = 2.4317e10 N m², 1 % damping,
all ten HSLM-A trains at 101 speeds (150–400 km/h, step 2.5 km/h), default modes and
settings — and the two workers run :func:`solver.moving_force.check.run_eurocode_check` in
turn, so that the load of a shared machine falls on both alike. Wall times per passage
(passages of the sweep, refinement included) are printed with their best and median ratios,
and the largest relative difference of the deck displacement and acceleration envelopes.

``--spans K`` runs K continuous spans of 20 m instead of two (one span: three modes).

Run: ``python benchmarks/ab_check.py OLD_DIR NEW_DIR [--reps N] [--spans K]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np


def worker(n_spans: int = 2) -> None:
    """Build the case with the ``solver`` on the path, then time one check per line."""
    from solver.model.bridge import Bridge
    from solver.model.trains import hslm_a_all
    from solver.moving_force.check import EurocodeCheckInput, run_eurocode_check

    bridge = Bridge.uniform([20.0] * n_spans, EI=2.4317e10, mass=15000.0, damping=0.01)
    speeds = tuple(np.arange(150.0, 400.0 + 1e-9, 2.5) / 3.6)
    inp = EurocodeCheckInput(bridge, hslm_a_all(), speeds, line_speed=300 / 3.6)
    run_eurocode_check(inp)  # compile (numba cache) and warm up outside the timing
    print("ready", flush=True)
    for line in sys.stdin:
        out = line.strip()
        if out == "quit":
            break
        t0 = time.perf_counter()
        res = run_eurocode_check(inp)
        dt = time.perf_counter() - t0
        n_pass = int(res.sweep.computed.sum())
        if out:
            np.savez(out, u=res.sweep.max_displacement, a=res.sweep.max_acceleration)
        print(f"{dt:.4f} {n_pass}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", help="OLD_DIR NEW_DIR, each holding a solver package")
    ap.add_argument("--reps", type=int, default=6)
    ap.add_argument("--spans", type=int, default=2, help="continuous spans of 20 m")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker(args.spans)
        return
    if len(args.dirs) != 2:
        ap.error("expected OLD_DIR NEW_DIR")
    # the harness is imported here, in the parent only: a worker's path starts with the tree
    # under test, whose own benchmarks package may lack it
    sys.path.append(str(Path(__file__).resolve().parents[1]))
    from benchmarks._ab import print_comparison, run_side_by_side

    answers, files, tmp = run_side_by_side(
        __file__, args.dirs, args.reps, ("--spans", str(args.spans))
    )
    per = [[float(a.split()[0]) / int(a.split()[1]) for a in ans] for ans in answers]
    counts = [int(ans[0].split()[1]) for ans in answers]
    with tmp:
        a, b = np.load(files[0]), np.load(files[1])
        for name, t, n in zip(("old", "new"), per, counts, strict=True):
            runs = " ".join(f"{x * 1e3:.3f}" for x in t)
            print(f"{name} ({n} passages): {runs} ms/passage")
        print_comparison(per, a, b)


if __name__ == "__main__":
    main()
