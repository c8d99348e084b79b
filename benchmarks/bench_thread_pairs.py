"""Benchmark: two processes side by side, each running the sweep's parallel kernels on one or
on two numba threads (OpenMP).

The workload of each process is the sizing of a double-track slab bridge for HSLM-A1..A10
(the search of ``tests/studies/test_sizing.py``: 145–385 km/h in 10 km/h steps, 2 %
tolerance, scan ratio 1.2) for spans of 10, 20 and 30 m: many short calls of the compiled
sweep, with Python work between them, as in the test suite and in a study. Three set-ups,
each run in fresh interpreters, one after the other:

1. one process alone with numba's default threads (one per core);
2. two processes at once, each with the default threads (what two pytest-xdist workers did);
3. two processes at once, each with one thread (``NUMBA_NUM_THREADS=1``).

Wall time of each process. Run:  python -m benchmarks.bench_thread_pairs [--spans 10 20 30]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import subprocess
import sys
import time
from pathlib import Path

from benchmarks.bench_moving_force import machine

ROOT = Path(__file__).resolve().parents[1]


def work(spans: list[float]) -> None:
    """The workload of one process (run with ``--work``)."""
    from solver.studies.parametric import BridgeVariant, EurocodeOptions
    from solver.studies.sizing import SizingOptions, size_section
    from solver.units import kmh_to_ms

    opts = EurocodeOptions(speeds=tuple(kmh_to_ms(v) for v in range(145, 390, 10)))
    for span in spans:
        v = BridgeVariant("slab", span, 1, tracks=2)
        check = opts.check_input(v.bridge(1.0), opts.trains, v.track)
        size_section(v.bridge, check, SizingOptions(tolerance=0.02, scan_ratio=1.2, height_min=0.3))


def _start(spans: list[float], threads: int | None) -> subprocess.Popen[bytes]:
    env = dict(os.environ)
    env.pop("NUMBA_NUM_THREADS", None)
    if threads is not None:
        env["NUMBA_NUM_THREADS"] = str(threads)
    cmd = [sys.executable, "-m", "benchmarks.bench_thread_pairs", "--work"]
    cmd += [str(s) for s in spans]
    return subprocess.Popen(cmd, cwd=ROOT, env=env)


def _run(spans: list[float], n_proc: int, threads: int | None) -> list[float]:
    t0 = time.perf_counter()
    procs = [_start(spans, threads) for _ in range(n_proc)]
    times = []
    for p in procs:
        if p.wait() != 0:
            raise SystemExit(f"a worker failed with exit code {p.returncode}")
        times.append(time.perf_counter() - t0)
    return times


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spans", type=float, nargs="+", default=[10.0, 20.0, 30.0])
    parser.add_argument("--work", type=float, nargs="*", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.work is not None:
        work(args.work)
        return
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; spans {args.spans} m")
    _run(args.spans[:1], 1, None)  # fill the numba cache
    rows = [
        ("alone, default threads", 1, None),
        ("two at once, default threads", 2, None),
        ("two at once, one thread each", 2, 1),
    ]
    for name, n, threads in rows:
        times = _run(args.spans, n, threads)
        print(f"{name:32s} " + "  ".join(f"{t:6.1f} s" for t in times))


if __name__ == "__main__":
    main()
