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
import collections, pickle, sys, time
from numba.core import event
own = collections.defaultdict(float)
stack = []


class Timer(event.Listener):
    # numba's compile events nest (a called function is compiled inside its caller's):
    # each function's time without the compilations nested in it
    def on_start(self, ev):
        stack.append([ev.data["dispatcher"].py_func.__name__, time.perf_counter(), 0.0])

    def on_end(self, ev):
        name, t0, nested = stack.pop()
        dt = time.perf_counter() - t0
        own[name] += dt - nested
        if stack:
            stack[-1][2] += dt


event.register("numba:compile", Timer())
from benchmarks.ab_kernel import _load
K = _load(sys.argv[1])
with open(sys.argv[2], "rb") as fh:
    call = pickle.load(fh)[0][1]  # (kind, arguments) of the first call
t0 = time.perf_counter()
K.envelope_band(*call)
total = time.perf_counter() - t0
for name, t in sorted(own.items(), key=lambda x: -x[1])[:8]:
    print(f"{name} {t:.1f}")
print(total)
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kernels", nargs="+", help="kernel files to compile")
    ap.add_argument("--reps", type=int, default=1)
    ap.add_argument(
        "--by-function", action="store_true", help="each jitted function's own compile time"
    )
    args = ap.parse_args()
    root = Path(__file__).resolve().parents[1]
    sys.path.insert(0, str(root))
    from benchmarks.ab_kernel import capture

    times: dict[str, list[float]] = {k: [] for k in args.kernels}
    parts: dict[str, list[str]] = {k: [] for k in args.kernels}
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
                    lines = out.stdout.strip().splitlines()
                    times[k].append(float(lines[-1]))
                    parts[k].append(", ".join(f"{n} {t} s" for n, t in map(str.split, lines[:-1])))
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; {args.reps} turns")
    for k, t in times.items():
        print(f"  {k}: first call with an empty cache " + ", ".join(f"{x:.1f} s" for x in t))
        if args.by_function:
            for i, p in enumerate(parts[k]):
                print(f"    turn {i + 1}, each function's own compilation: {p}")


if __name__ == "__main__":
    main()
