"""Side-by-side timing of the moving-force core sweep with two versions of ``solver``.

The core sweep of issue 13 is :meth:`MovingForceSolver.envelopes` (modal-load tables, step
matrices and the compiled recurrence, every passage's maxima of deck displacement and
acceleration) on the issue's case: a 2 × 20 m continuous bridge, m = 15 t/m,
EI = 2.4317e10 N m², 1 % damping, 3 modes, all ten HSLM-A trains at 101 speeds (150–400
km/h, step 2.5 km/h), 1010 passages, default settings, in the caller's environment (run it
without thread variables set for the issue's default environment). One worker process per
version builds the case and the two take turns, so that the load of a shared machine falls
on both alike. Wall times per passage are
printed with their best and median ratios, and the largest relative difference of the
envelopes.

``--check-settings`` runs the sweep as the design check runs it instead: the default modes
(four on this bridge, up to 30 Hz) and the bending moments and shears; a version without
``internal_forces`` runs it without them.

Each directory must hold a ``solver`` package (``git archive REV solver | tar -x -C DIR``).
The workers import from either layout of the package (``solver.moving_force`` a module, as
until 2026-12-17, or a package).

Run: ``python benchmarks/ab_sweep.py OLD_DIR NEW_DIR [--reps N] [--check-settings]``.
"""

from __future__ import annotations

import argparse
import importlib
import inspect
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

#: Seconds each worker waits before its turn: the threads of the other worker's thread pool
#: busy-wait for a while after its sweep and would otherwise take a share of its cores.
PAUSE = 0.2


def _case(check_settings: bool) -> tuple[Any, Any, Any]:
    """The solver, the trains and the speeds, with whichever layout the tree has."""
    layouts = {  # name: (module now, module before the package split of 2026-12-17)
        "Bridge": ("solver.model.bridge", "solver.bridge"),
        "hslm_a_all": ("solver.model.trains", "solver.trains"),
        "compute_modes": ("solver.moving_force.modal", "solver.modal"),
        "MovingForceSolver": ("solver.moving_force.solver", "solver.moving_force"),
        "SweepSettings": ("solver.moving_force.solver", "solver.moving_force"),
    }
    names: dict[str, Any] = {}
    for name, (now, before) in layouts.items():
        try:
            names[name] = getattr(importlib.import_module(now), name)
        except ImportError:
            names[name] = getattr(importlib.import_module(before), name)
    Bridge, hslm_a_all, compute_modes = names["Bridge"], names["hslm_a_all"], names["compute_modes"]
    MovingForceSolver, SweepSettings = names["MovingForceSolver"], names["SweepSettings"]

    bridge = Bridge.uniform([20.0, 20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    if not check_settings:
        return MovingForceSolver(compute_modes(bridge, n_modes=3)), hslm_a_all(), _speeds()
    basis = compute_modes(bridge)
    fields = inspect.signature(SweepSettings).parameters
    settings = SweepSettings(internal_forces=True) if "internal_forces" in fields else None
    solver = MovingForceSolver(basis, settings=settings) if settings else MovingForceSolver(basis)
    return solver, hslm_a_all(), _speeds()


def _speeds() -> Any:
    return np.arange(150.0, 400.0 + 1e-9, 2.5) / 3.6


def worker(check_settings: bool) -> None:
    """Build the case with the ``solver`` on the path, then time one sweep per line."""
    solver, trains, speeds = _case(check_settings)
    solver.envelopes(trains, speeds)  # compile (numba cache) and warm up outside the timing
    print("ready", flush=True)
    for line in sys.stdin:
        out = line.strip()
        if out == "quit":
            break
        time.sleep(PAUSE)
        t0 = time.perf_counter()
        U, A = solver.envelopes(trains, speeds)
        dt = time.perf_counter() - t0
        if out:
            np.savez(out, u=U, a=A, modes=len(solver.basis.frequencies))
        print(f"{dt:.5f} {len(trains) * speeds.size}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", help="OLD_DIR NEW_DIR, each holding a solver package")
    ap.add_argument("--reps", type=int, default=9)
    ap.add_argument(
        "--check-settings", action="store_true", help="default modes, moments and shears"
    )
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker(args.check_settings)
        return
    if len(args.dirs) != 2:
        ap.error("expected OLD_DIR NEW_DIR")
    # the harness is imported here, in the parent only: a worker's path starts with the tree
    # under test, whose own benchmarks package may lack it
    sys.path.append(str(Path(__file__).resolve().parents[1]))
    from benchmarks._ab import print_comparison, run_side_by_side

    extra = ("--check-settings",) if args.check_settings else ()
    answers, files, tmp = run_side_by_side(__file__, args.dirs, args.reps, extra)
    per = [[float(a.split()[0]) / int(a.split()[1]) for a in ans] for ans in answers]
    with tmp:
        a, b = np.load(files[0]), np.load(files[1])
        for name, t, d in zip(("old", "new"), per, (a, b), strict=True):
            runs = " ".join(f"{x * 1e3:.4f}" for x in t)
            print(f"{name} ({int(d['modes'])} modes): {runs} ms/passage")
            print(f"  best {min(t) * 1e3:.4f}, median {np.median(t) * 1e3:.4f} ms/passage")
        print_comparison(per, a, b, digits=3)


if __name__ == "__main__":
    main()
