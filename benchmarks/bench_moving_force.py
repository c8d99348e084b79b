"""Benchmark: HSLM moving-force sweep on the 2 × 20 m continuous bridge.

The case of issue 2: all ten HSLM-A trains × 101 speeds (150–400 km/h, step 2.5 km/h) on a
2 × 20 m continuous bridge, m = 15 t/m, EI = 2.4317e10 N m² (f1 = 5 Hz), 1 % damping,
3 modes. Measured side by side in one run:

1. the production sweep (``MovingForceSolver.envelopes``, compiled recurrence), per passage;
2. the same recurrence through :func:`scipy.signal.lfilter` with full histories
   (``MovingForceSolver.history``), per passage, on a subset;
3. the project's full-FE direct Newmark reference (:mod:`solver.moving_force.direct`), per
   passage, on a subset — and the deviation of (1) from it on that subset.

Run:  python -m benchmarks.bench_moving_force [--repeat 5] [--ref-passages 6]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import platform
import statistics
import time

import numpy as np

from solver.model.bridge import Bridge
from solver.model.trains import hslm_a_all
from solver.moving_force.direct import direct_moving_force
from solver.moving_force.modal import compute_modes
from solver.moving_force.solver import MovingForceSolver


def machine() -> str:
    """CPU model and core count of this machine."""
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}"


def main() -> None:
    """Run the benchmark and print a Markdown report."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5, help="timed repetitions of the sweep")
    ap.add_argument("--ref-passages", type=int, default=6, help="passages for the references")
    ap.add_argument("--ref-dt", type=float, default=5e-4, help="time step of the reference [s]")
    args = ap.parse_args()

    bridge = Bridge.uniform([20.0, 20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    basis = compute_modes(bridge, n_modes=3)
    trains = hslm_a_all()
    speeds = np.arange(150.0, 400.0 + 1e-9, 2.5) / 3.6
    n_pass = len(trains) * speeds.size
    solver = MovingForceSolver(basis)
    solver.envelopes(trains[:1], speeds[:2])  # compile (numba cache) outside the timing

    times = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        U, A = solver.envelopes(trains, speeds)
        times.append(time.perf_counter() - t0)
    fast = min(times) / n_pass

    # subset for the references: trains and speeds spread over the grid, resonances included
    rng = np.random.default_rng(2)
    picks = [
        (int(i), int(k))
        for i, k in zip(
            rng.integers(0, len(trains), args.ref_passages),
            rng.integers(0, speeds.size, args.ref_passages),
            strict=True,
        )
    ]
    # the global acceleration peak is always part of the subset
    i_pk, k_pk = np.unravel_index(int(np.argmax(A.max(axis=2))), A.shape[:2])
    picks[0] = (int(i_pk), int(k_pk))

    # the first history and reference passages of a process load their code (scipy.signal,
    # the cached table loops, the sparse solvers): once, outside the timing
    solver.history(trains[0], float(speeds[0]))
    direct_moving_force(
        basis.mesh, trains[0], float(speeds[-1]), 4 * args.ref_dt, solver.x, mode_counts=(3,)
    )
    t_hist, t_ref = [], []
    dev_u, dev_a3, dev_a = [], [], []
    for i, k in picks:
        t0 = time.perf_counter()
        solver.history(trains[i], float(speeds[k]))
        t_hist.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        ref = direct_moving_force(
            basis.mesh, trains[i], float(speeds[k]), args.ref_dt, solver.x, mode_counts=(3,)
        )
        t_ref.append(time.perf_counter() - t0)
        u_ref = ref.max_abs_displacement
        a3_ref = np.abs(ref.acceleration_lowest_modes[0]).max(axis=1)
        a_ref = ref.max_abs_acceleration
        dev_u.append(abs(U[i, k].max() - u_ref.max()) / u_ref.max())
        dev_a3.append(abs(A[i, k].max() - a3_ref.max()) / a3_ref.max())
        dev_a.append(abs(A[i, k].max() - a_ref.max()) / a_ref.max())

    hist = statistics.median(t_hist)
    refp = statistics.median(t_ref)
    print(f"## Moving-force sweep benchmark ({_dt.date.today().isoformat()})\n")
    print("Command: `python -m benchmarks.bench_moving_force`  ")
    print(f"Machine: {machine()}  ")
    print(
        f"Case: 10 HSLM-A × {speeds.size} speeds = {n_pass} passages, 2 × 20 m, 3 modes "
        f"({', '.join(f'{f:.2f}' for f in basis.frequencies)} Hz), {solver.x.size} deck "
        f"points, samples per period {solver.settings.samples_per_period:g}\n"
    )
    print("| method | time per passage | ratio to the sweep |")
    print("|---|---|---|")
    print(f"| ttbi sweep (compiled recurrence, best of {args.repeat}) | {fast * 1e3:.3f} ms | 1 |")
    print(
        f"| same recurrence via scipy lfilter, full histories (median of {len(picks)}) "
        f"| {hist * 1e3:.2f} ms | {hist / fast:.0f} |"
    )
    print(
        f"| full-FE Newmark reference, dt = {args.ref_dt * 1e3:g} ms (median of {len(picks)}) "
        f"| {refp * 1e3:.0f} ms | {refp / fast:.0f} |"
    )
    print(f"\nAll sweep repetitions [s]: {', '.join(f'{t:.3f}' for t in times)}\n")
    print(
        f"Deviation of the sweep from the full-FE reference on {len(picks)} passages "
        "(largest over the deck, relative):\n"
    )
    print(f"- displacement (sweep with static residual vs full model): max {max(dev_u):.2e}")
    print(f"- acceleration vs the reference's lowest-3-mode part: max {max(dev_a3):.2e}")
    print(f"- acceleration vs the full reference (all modes): max {max(dev_a):.2e}")


if __name__ == "__main__":
    main()
