"""Benchmark: the 180-case moving-force study of issue 13 run serially, cases per minute, and
the fixed part of one case.

Study: slab bridges of 15, 20 and 25 m, 1 and 2 spans, heights 1.2, 1.6 and 2.0 m, two
tracks, each of the ten HSLM-A trains a case (3 × 2 × 3 × 10 = 180 cases), line speed
250 km/h (speeds from 144 km/h to 1.2 × 250 km/h, refined around resonances), on the serial
executor into a fresh results table: the time a user waits, the table writes included.

The fixed part of a case (building the bridge from its section, the eigen-analysis, the
static LM71 and HSLM responses, the checks and the record) is measured as the same case with
a single speed (one passage), side by side with the whole case, for the 20 m single span
under HSLM-A1.

Run:  python -m benchmarks.bench_study_cases [--repeat 3]
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

from benchmarks.bench_moving_force import machine
from solver.executors import SerialExecutor
from solver.moving_force.check import run_eurocode_check
from solver.studies.parametric import (
    BridgeVariant,
    EurocodeOptions,
    ParametricStudy,
    bridge_grid,
    run_study,
)
from solver.units import kmh_to_ms

TRAINS = tuple(f"HSLM-A{i}" for i in range(1, 11))


def _one_case(options: EurocodeOptions, one_speed: bool) -> float:
    v = BridgeVariant("slab", 20.0, 1, tracks=2)
    inp = options.check_input(v.bridge(1.6), ("HSLM-A1",), v.track)
    if one_speed:
        inp = dataclasses.replace(inp, speeds=(kmh_to_ms(250.0),))
    t0 = time.perf_counter()
    run_eurocode_check(inp)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    options = EurocodeOptions(trains=TRAINS, line_speed=kmh_to_ms(250.0))
    study = ParametricStudy(
        "issue 13",
        bridge_grid(["slab"], [15.0, 20.0, 25.0], [1, 2], heights=[1.2, 1.6, 2.0], tracks=2),
        options,
    )
    _one_case(options, False)  # compile and warm up
    print(f"# {machine()}")
    print("# python -m benchmarks.bench_study_cases")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        res = run_study(study, Path(tmp) / "cases.results.sqlite", executor=SerialExecutor())
        wall = time.perf_counter() - t0
    n = res.ran
    print(
        f"study: {n} cases in {wall:.1f} s serially: {60 * n / wall:.0f} cases/min, "
        f"{wall / n:.3f} s per case"
    )
    whole = [_one_case(options, False) for _ in range(args.repeat)]
    fixed = [_one_case(options, True) for _ in range(args.repeat)]
    print(
        "one case (20 m, HSLM-A1): whole "
        + ", ".join(f"{t:.3f}" for t in whole)
        + " s; one speed "
        + ", ".join(f"{t:.3f}" for t in fixed)
        + " s"
    )


if __name__ == "__main__":
    main()
