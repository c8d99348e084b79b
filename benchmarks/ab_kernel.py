"""Side-by-side timing of two versions of the compiled moving-force kernel, in one process.

The sweep's kernel (``solver/moving_force/_kernel.py``) needs only numpy, numba and
llvmlite, so two versions of the file can be loaded side by side as modules of their own.
This script records the arguments of every :func:`envelope_band` call of one design check
of the benchmark case of ``benchmarks/ab_check.py`` (2 × 20 m, ten HSLM-A trains, 101
speeds: three coarse bands, a call per train, the refinement bands of the governing trains and
the single-speed passages of the fine grid), made with the ``solver`` on the path; then a
child process loads the two kernel files and replays the calls, the two versions taking
turns at every repetition and group, so that the load of a shared machine falls on both
alike. It prints whether their outputs are the same to the bit (or the largest relative
difference), and per group of calls and in all the best and median times and their ratios.

Timing the kernel alone in one process is steadier than timing whole checks in two
(``ab_check.py``): the load of the other tenants of a shared machine moves whole checks by
10–20 % from run to run.

The replaying child compiles both kernels into a numba cache of its own (in the system's
temporary folder), so the caches beside the kernel files, which ``ab_check.py`` and the
package use, are left alone; the first run compiles (about a minute per kernel).

Run: ``python -m benchmarks.ab_kernel OLD_KERNEL.py NEW_KERNEL.py [--reps N]``, for
example with ``git show REV:solver/moving_force/_kernel.py > /tmp/old_kernel.py``.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.util
import os
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

#: Positions of the output arrays in the arguments of ``envelope_band``.
OUTPUTS = (13, 14, 19, 20)


def capture(path: Path) -> int:
    """Record the ``envelope_band`` calls of one check of the benchmark case into ``path``,
    each with its kind (:func:`_groups`)."""
    import solver.moving_force.solver as sweep
    from benchmarks.bench_check_scaling import check_input
    from solver.moving_force.check import run_eurocode_check

    calls: list[tuple[Any, ...]] = []
    n_caps: list[
        Any
    ] = []  # each call's speed steps, the object itself (the trains of a band share it)
    kernel = sweep.envelope_band

    def recording(*args: Any) -> None:
        kernel(*args)
        n_caps.append(args[4])
        calls.append(tuple(a.copy() if isinstance(a, np.ndarray) else a for a in args))

    sweep.envelope_band = recording  # type: ignore[assignment]
    try:
        run_eurocode_check(check_input())
    finally:
        sweep.envelope_band = kernel
    # a coarse band's trains share its speed steps (one object); a refinement band has a
    # single train: this tells them apart for the benchmark case's ten trains (with one
    # train, its coarse bands would count as refinement bands)
    assert len(check_input().trains) > 1
    shared = {id(c) for c in n_caps if sum(d is c for d in n_caps) > 1}
    kinds = [
        "coarse bands"
        if id(c) in shared
        else ("refinement bands" if c.shape[0] > 1 else "single speeds")
        for c in n_caps
    ]
    with path.open("wb") as fh:
        pickle.dump(list(zip(kinds, calls, strict=True)), fh)
    return len(calls)


def _load(path: str) -> ModuleType:
    """A kernel file as a module of its own (named by its path, so each has its cache)."""
    name = "ab_kernel_" + hashlib.sha1(str(Path(path).resolve()).encode()).hexdigest()[:10]
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod  # numba's cache finds the module of its functions by name
    spec.loader.exec_module(mod)
    return mod


def _groups(calls: list[tuple[str, tuple[Any, ...]]]) -> dict[str, list[tuple[Any, ...]]]:
    """The calls by kind: the coarse bands (a call per train, the trains of a band sharing
    its speeds), the refinement bands (one train's speeds), the single speeds."""
    return {
        kind: [c for k, c in calls if k == kind]
        for kind in ("coarse bands", "refinement bands", "single speeds")
    }


def replay(calls_file: str, old: str, new: str, reps: int) -> None:
    """Load both kernels, compare their outputs, then time them taking turns."""
    with open(calls_file, "rb") as fh:
        kinds_calls = pickle.load(fh)
    calls = [c for _, c in kinds_calls]
    kernels = (_load(old), _load(new))
    outs = []
    for K in kernels:  # compile (or load from the cache) and keep each version's outputs
        res = []
        for c in calls:
            args = list(c)
            for j in OUTPUTS:
                args[j] = c[j].copy()
            K.envelope_band(*args)
            res.append([args[j] for j in OUTPUTS])
        outs.append(res)
    pairs = [(x, y) for ra, rb in zip(*outs, strict=True) for x, y in zip(ra, rb, strict=True)]
    if all(np.array_equal(x, y) for x, y in pairs):
        print("outputs: the same to the bit")
    else:
        dev = max(float(np.max(np.abs(y - x)) / np.max(np.abs(x))) for x, y in pairs if x.size)
        print(f"outputs: largest |new - old| / max |old| of an output array = {dev:.1e}")
    groups = _groups(kinds_calls)
    times: dict[tuple[str, int], list[float]] = {(g, k): [] for g in groups for k in (0, 1)}
    for r in range(reps):
        for g, cs in groups.items():
            for k in (0, 1) if r % 2 == 0 else (1, 0):
                t0 = time.perf_counter()
                for c in cs:
                    kernels[k].envelope_band(*c)
                times[g, k].append(time.perf_counter() - t0)
    total = {k: [sum(times[g, k][r] for g in groups) for r in range(reps)] for k in (0, 1)}
    print(f"{len(calls)} kernel calls of one check, {reps} turns; times [ms]")
    for g in (*groups, "all"):
        a = total[0] if g == "all" else times[g, 0]
        b = total[1] if g == "all" else times[g, 1]
        n = len(calls) if g == "all" else len(groups[g])
        print(
            f"  {g + f' ({n})':22s} old best {min(a) * 1e3:7.1f} median {np.median(a) * 1e3:7.1f}"
            f" | new best {min(b) * 1e3:7.1f} median {np.median(b) * 1e3:7.1f}"
            f" | ratio best {min(b) / min(a):.2f}, median {np.median(b) / np.median(a):.2f}"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="the kernel file before (a copy of solver/moving_force/_kernel.py)")
    ap.add_argument("new", help="the kernel file after")
    ap.add_argument("--reps", type=int, default=9)
    ap.add_argument("--replay", metavar="CALLS", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.replay:
        replay(args.replay, args.old, args.new, args.reps)
        return
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    with tempfile.TemporaryDirectory() as tmp:
        calls_file = Path(tmp) / "calls.pkl"
        n = capture(calls_file)
        print(f"recorded {n} envelope_band calls of one check")
        env = dict(
            os.environ, NUMBA_CACHE_DIR=str(Path(tempfile.gettempdir()) / "ttbi-ab-kernel-cache")
        )
        child = [sys.executable, __file__, args.old, args.new, "--reps", str(args.reps)]
        subprocess.run(
            [*child, "--replay", str(calls_file)],
            env=env,
            check=True,
        )


if __name__ == "__main__":
    main()
