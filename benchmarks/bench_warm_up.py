"""Benchmark: the test session's warm-up of the numba kernels with an empty cache.

Before its workers start, a parallel test session compiles the kernels into numba's cache in
two processes at once (``tests/helpers/warm_kernels.py``, ``tests/conftest.py``). Two ways of
sharing the work are timed, each from an empty cache of its own (a temporary
``NUMBA_CACHE_DIR``), taking turns ``--reps`` times:

1. by kernel family: the README's check of the shipped example (the moving-force kernels)
   beside a short interaction passage;
2. as the session does it now: the README's check beside the free vibration's chunks of the
   moving-force kernel followed by the interaction passage, the check waiting for the
   chunks (a marker file) instead of compiling them itself.

Each time is the wall time until both processes have ended: what a test session with a cold
cache waits before its first test.

Run:  python -m benchmarks.bench_warm_up [--reps 2]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.bench_moving_force import machine

WARM = Path(__file__).resolve().parents[1] / "tests" / "helpers" / "warm_kernels.py"

#: The two processes of each way, as arguments of the helper (MARKER: a marker file's path).
WAYS = {
    "by kernel family": (("moving_force",), ("interaction",)),
    "the chunks in the second process": (("moving_force", "MARKER"), ("chunks", "MARKER")),
}


def warm_up(parts: tuple[tuple[str, ...], ...]) -> float:
    """Wall time of the two helper processes side by side from an empty numba cache [s]."""
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "numba"
        cache.mkdir()
        marker = str(Path(tmp) / "chunks-compiled")
        env = dict(os.environ, NUMBA_CACHE_DIR=str(cache))
        t0 = time.perf_counter()
        procs = [
            subprocess.Popen(
                [sys.executable, str(WARM), *(marker if a == "MARKER" else a for a in args)],
                env=env,
                stdout=subprocess.DEVNULL,
            )
            for args in parts
        ]
        try:
            for p in procs:
                if p.wait() != 0:
                    raise RuntimeError(f"{p.args!r} ended with {p.returncode}")
        finally:  # the other one too, before its cache folder goes
            for p in procs:
                if p.poll() is None:
                    p.kill()
                    p.wait()
        return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=2)
    args = ap.parse_args()
    times: dict[str, list[float]] = {name: [] for name in WAYS}
    for _ in range(args.reps):
        for name, parts in WAYS.items():
            times[name].append(warm_up(parts))
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; {args.reps} turns")
    first = statistics.median(times[next(iter(WAYS))])
    for name, t in times.items():
        runs = ", ".join(f"{x:.1f}" for x in t)
        print(f"  {name:34s} {runs} s; median {statistics.median(t) / first:.2f} of the first")


if __name__ == "__main__":
    main()
