"""Benchmark: how long the ``ttbi`` command takes before it does any work.

Measured side by side in one run, alternating, each a fresh interpreter:

1. ``ttbi --version`` and ``ttbi check --help`` (the parser only, :mod:`ttbi_excel.cli.main`);
2. the import of the check command's module, :mod:`ttbi_excel.cli.check` (what every command
   paid up front before the commands were imported on use: the solver, pandas, the case file);
3. ``ttbi check`` of the README's example, for the whole warm run (the numba cache filled by a
   first run that is not counted).

Run:  python -m benchmarks.bench_startup [--repeat 7]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.bench_moving_force import machine

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "slab_bridge_20m.toml"


def wall_time(cmd: list[str], cwd: Path | None = None) -> float:
    """Wall time [s] of running ``cmd`` to its end (in ``cwd``), its output captured."""
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, capture_output=True)
    return time.perf_counter() - t0


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="runs of each command")
    args = parser.parse_args(argv)
    py = sys.executable
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "out")
        cases = {
            "ttbi --version": [py, "-m", "ttbi_excel.cli.main", "--version"],
            "ttbi check --help": [py, "-m", "ttbi_excel.cli.main", "check", "--help"],
            "import ttbi_excel.cli.check": [py, "-c", "import ttbi_excel.cli.check"],
            "ttbi check README example (warm)": [
                py,
                "-m",
                "ttbi_excel.cli.main",
                "check",
                str(EXAMPLE),
                "-q",
                "-o",
                out,
            ],
        }
        wall_time(cases["ttbi check README example (warm)"])  # fill the numba cache
        times: dict[str, list[float]] = {k: [] for k in cases}
        for _ in range(args.repeat):
            for name, cmd in cases.items():
                times[name].append(wall_time(cmd))
    print(f"# {machine()}, {_dt.date.today().isoformat()}")
    print(f"# python -m benchmarks.bench_startup --repeat {args.repeat}")
    print("| command | median [s] | min [s] |")
    print("|---|---|---|")
    for name, ts in times.items():
        print(f"| `{name}` | {statistics.median(ts):.2f} | {min(ts):.2f} |")


if __name__ == "__main__":
    main()
