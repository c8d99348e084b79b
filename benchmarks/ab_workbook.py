"""Side-by-side timing of the workbook round trip with two versions of ``ttbi``.

Each of the two directories must hold the ``solver`` and ``ttbi_excel`` packages and the
``examples`` folder (a git worktree). One worker process per version takes turns with the
other (``benchmarks/_ab.py``): per repetition it loads its own ``examples/slab_bridge_20m.xlsx``
(openpyxl, as ``ttbi run`` does), runs it whole (``run_file``: load, HSLM-A1..A10 check,
results written and saved), then loads and saves the results workbook once more, and builds
and saves an empty template. Wall times per step are printed with their median ratios.

Run: ``python benchmarks/ab_workbook.py OLD_DIR NEW_DIR [--reps N]``.
"""

from __future__ import annotations

import argparse
import io
import itertools
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

STEPS = ("load example", "run_file", "load results", "save results", "build+save template")


def worker() -> None:
    """Time the steps with the tree on the path, one repetition per input line."""
    from ttbi_excel.excel.app import run_file
    from ttbi_excel.excel.examples import EXAMPLES_DIR
    from ttbi_excel.excel.ports import load_file
    from ttbi_excel.excel.template.build import build_template

    src = EXAMPLES_DIR / "slab_bridge_20m.xlsx"
    tmp = Path(tempfile.mkdtemp())
    run_file(src, tmp / "warm.xlsx")  # compile (numba cache) and warm up outside the timing
    print("ready", flush=True)
    for line in sys.stdin:
        if line.strip() == "quit":
            break
        out = tmp / "results.xlsx"
        out.unlink(missing_ok=True)
        t = [time.perf_counter()]
        load_file(src)
        t.append(time.perf_counter())
        outcome, saved = run_file(src, out)
        assert outcome.ok and saved is not None
        t.append(time.perf_counter())
        wb = load_file(saved)
        t.append(time.perf_counter())
        wb.save(io.BytesIO())
        t.append(time.perf_counter())
        build_template().save(io.BytesIO())
        t.append(time.perf_counter())
        print(" ".join(f"{b - a:.4f}" for a, b in itertools.pairwise(t)), flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", help="OLD_DIR NEW_DIR, each a source tree")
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
    t = [np.array([[float(x) for x in a.split()] for a in ans]) for ans in answers]
    print(f"{'step':22s} {'old median [s]':>15s} {'new median [s]':>15s} {'ratio':>6s}")
    for j, step in enumerate(STEPS):
        old, new = np.median(t[0][:, j]), np.median(t[1][:, j])
        print(f"{step:22s} {old:15.3f} {new:15.3f} {new / old:6.2f}")


if __name__ == "__main__":
    main()
