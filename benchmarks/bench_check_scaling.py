"""Benchmark: how the moving-force design check scales with speeds, modes, spans and trains.

Base case (issue 13): a continuous 2 × 20 m bridge, m = 15 t/m, EI = 2.4317e10 N m², 1 %
damping, all ten HSLM-A trains, 101 speeds (150–400 km/h in 2.5 km/h steps), default modes
(up to max(30 Hz, 1.5 f1, f3)) and settings, the whole check with the design load effects
(:func:`solver.moving_force.check.run_eurocode_check`, in process, the numba cache warm).
One parameter at a time is changed from the base case:

* speeds: 26, 51, 101 and 201 speeds over the same range;
* modes: 3, 4, 6 and 8 modes (``n_modes``; the default is 4 here);
* spans: 1, 2, 3 and 4 continuous spans of 20 m;
* trains: HSLM-A1 alone, A1–A2, A1–A5 and A1–A10.

For each, the best of ``--repeat`` runs, the passages run (the resonance refinement
included) and the time per passage. Run:  python -m benchmarks.bench_check_scaling
"""

from __future__ import annotations

import argparse
import datetime as _dt
import time
from collections.abc import Callable

import numpy as np

from benchmarks.bench_moving_force import machine
from solver.model.bridge import Bridge
from solver.model.trains import Train, hslm_a_all
from solver.moving_force.check import EurocodeCheckInput, run_eurocode_check

EI = 2.4317e10  # [N m²]
MASS = 15000.0  # [kg/m]


def check_input(
    n_speeds: int = 101,
    n_modes: int | None = None,
    n_spans: int = 2,
    n_trains: int = 10,
) -> EurocodeCheckInput:
    """The base case of this benchmark with one parameter changed (the defaults: the base)."""
    bridge = Bridge.uniform([20.0] * n_spans, EI=EI, mass=MASS, damping=0.01)
    speeds = tuple(np.linspace(150.0, 400.0, n_speeds) / 3.6)
    trains: tuple[Train, ...] = tuple(hslm_a_all())[:n_trains]
    return EurocodeCheckInput(bridge, trains, speeds, line_speed=300 / 3.6, n_modes=n_modes)


def _best(inp: EurocodeCheckInput, repeat: int) -> tuple[float, int, int]:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = run_eurocode_check(inp)
        times.append(time.perf_counter() - t0)
    return min(times), int(res.sweep.computed.sum()), int(res.basis.n_modes)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs of each configuration")
    args = parser.parse_args(argv)
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}")
    run_eurocode_check(check_input(n_speeds=26))  # compile or load the kernels
    series: list[tuple[str, list[int], Callable[[int], EurocodeCheckInput]]] = [
        ("speeds", [26, 51, 101, 201], lambda n: check_input(n_speeds=n)),
        ("modes", [3, 4, 6, 8], lambda n: check_input(n_modes=n)),
        ("spans", [1, 2, 3, 4], lambda n: check_input(n_spans=n)),
        ("trains", [1, 2, 5, 10], lambda n: check_input(n_trains=n)),
    ]
    print("| varied | value | modes | passages | check [s] | ms per passage |")
    print("|---|---|---|---|---|---|")
    for name, values, make in series:
        for value in values:
            t, n_pass, n_modes = _best(make(value), args.repeat)
            print(f"| {name} | {value} | {n_modes} | {n_pass} | {t:.3f} | {t / n_pass * 1e3:.3f} |")


if __name__ == "__main__":
    main()
