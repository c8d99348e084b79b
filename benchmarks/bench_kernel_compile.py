"""Benchmark: how long numba takes to compile versions of the moving-force kernel.

Each kernel file (a copy of ``solver/moving_force/_kernel.py``, for example by ``git show
REV:solver/moving_force/_kernel.py > /tmp/k.py``) is loaded as a module of its own in a fresh
process with an empty numba cache (a temporary ``NUMBA_CACHE_DIR``), and its first
``envelope_band`` call with the first recorded call of the benchmark check of
``benchmarks/ab_kernel.py`` is timed: what an engineer's first ``ttbi check`` after
installing pays once (later runs load the cached code). The files take turns ``--reps``
times.

Run:  python -m benchmarks.bench_kernel_compile KERNEL.py [KERNEL.py ...] [--reps 1]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from benchmarks.bench_moving_force import machine

CHILD = """
import pickle, sys, time
from benchmarks.ab_kernel import _load
K = _load(sys.argv[1])
with open(sys.argv[2], "rb") as fh:
    call = pickle.load(fh)[0]
t0 = time.perf_counter()
K.envelope_band(*call)
print(time.perf_counter() - t0)
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kernels", nargs="+", help="kernel files to compile")
    ap.add_argument("--reps", type=int, default=1)
    args = ap.parse_args()
    root = Path(__file__).resolve().parents[1]
    sys.path.insert(0, str(root))
    from benchmarks.ab_kernel import capture

    times: dict[str, list[float]] = {k: [] for k in args.kernels}
    with tempfile.TemporaryDirectory() as tmp:
        calls = Path(tmp) / "calls.pkl"
        capture(calls)
        for _ in range(args.reps):
            for k in args.kernels:
                with tempfile.TemporaryDirectory() as cache:
                    env = dict(os.environ, NUMBA_CACHE_DIR=cache, PYTHONPATH=str(root))
                    out = subprocess.run(
                        [sys.executable, "-c", CHILD, str(Path(k).resolve()), str(calls)],
                        env=env,
                        check=True,
                        capture_output=True,
                        text=True,
                    )
                    times[k].append(float(out.stdout.strip().splitlines()[-1]))
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; {args.reps} turns")
    for k, t in times.items():
        print(f"  {k}: first call with an empty cache " + ", ".join(f"{x:.1f} s" for x in t))


if __name__ == "__main__":
    main()
