"""Side-by-side timing of the interaction's per-speed step operator with two versions of
``solver``.

Each of the two directories must hold a ``solver`` package (a git worktree). One worker
process per version builds the benchmark structure of the interaction passage (20 m simply
supported bridge, m = 15 t/m, EI = 2.4317e10 N m², 1 % damping, in 400 m of slab track,
Craig–Bampton reduced) and one operator (compiling and warming up), then, per repetition,
the step operators of five new time steps (what a study builds once per speed and track
case: :func:`solver.interaction._operator.step_operator`). The workers take turns
(``benchmarks/_ab.py``). Wall times per operator are printed with their median ratio.

Run: ``python benchmarks/ab_operator.py OLD_DIR NEW_DIR [--reps N]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np


def worker() -> None:
    """Build the structure with the ``solver`` on the path, then time five operators per line."""
    from solver.interaction import _operator
    from solver.interaction.reduction import reduce_structure
    from solver.interaction.track import SlabTrack, build_structure
    from solver.model.bridge import Bridge

    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    reduced = reduce_structure(build_structure(bridge, SlabTrack(), track_length=400.0))
    _operator.step_operator(reduced, 4.0e-4)
    print("ready", flush=True)
    dt = 4.0e-4
    for line in sys.stdin:
        if line.strip() == "quit":
            break
        t0 = time.perf_counter()
        for _ in range(5):
            dt *= 1.01  # a new time step each time: no cached operator
            _operator.step_operator(reduced, dt)
        print(f"{(time.perf_counter() - t0) / 5:.4f}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", help="OLD_DIR NEW_DIR, each holding a solver package")
    ap.add_argument("--reps", type=int, default=6)
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker()
        return
    if len(args.dirs) != 2:
        ap.error("expected OLD_DIR NEW_DIR")
    sys.path.append(str(Path(__file__).resolve().parents[1]))
    from benchmarks._ab import run_side_by_side

    answers, _, tmp = run_side_by_side(__file__, args.dirs, args.reps)
    tmp.cleanup()
    t = [np.array([float(a) for a in ans]) for ans in answers]
    for name, x in zip(("old", "new"), t, strict=True):
        print(f"{name}: " + " ".join(f"{v:.3f}" for v in x) + " s per operator")
    print(f"ratio new/old: median {np.median(t[1]) / np.median(t[0]):.2f}")


if __name__ == "__main__":
    main()
