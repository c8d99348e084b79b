"""Benchmark: ``ttbi check`` of the issue-13 case through the command line, and its start-up.

The case of ``benchmarks/bench_peer.py`` (2 × 20 m, ten HSLM-A trains at 101 speeds, 1010
passages, 1630 with the resonance refinement) as a case file, run as an engineer runs it:
``ttbi check CASE --json -q -o DIR``, a fresh process each time, the numba cache warm. Taking
turns ``--reps`` times, so that the load of a shared machine falls on all alike:

1. ``ttbi --version`` (the interpreter and the command's parser);
2. ``python -c "import ttbi_excel.cli.check"`` (the imports of the check command: numpy,
   scipy, pandas, numba, the solver);
3. ``ttbi check`` of the same bridge with one passage (HSLM-A1 at 300 km/h): everything the
   command does whatever the case — the interpreter, the imports, numba's start-up (its
   registries, loaded on the first call of any compiled function) and the loading of the
   cached kernels, the case file, the modal analysis, LM71 and the tables written;
4. ``ttbi check`` of the case.

It prints the best and the median of each and, per passage of the 1630, the case minus each
of the first three: minus ``ttbi --version`` (the measure of issue 13's first table, made
when ``--version`` imported everything), minus the imports, and minus the one-passage run —
the command with its start-up excluded.

Run:  python -m benchmarks.bench_cli_check [--reps 9]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import statistics
import sys
import tempfile
from pathlib import Path

from benchmarks.bench_moving_force import machine
from benchmarks.bench_peer import CASE
from benchmarks.bench_startup import wall_time

#: The same bridge with one passage: HSLM-A1 at 300 km/h.
ONE_PASSAGE = CASE.replace('trains = ["HSLM-A"]', 'trains = ["HSLM-A1"]').replace(
    "speed_kmh = { min = 150, max = 400, step = 2.5 }",
    "speed_kmh = { min = 300, max = 300, step = 2.5 }",
)


def _passages(cmd: list[str], cwd: Path) -> int:
    """The passages a ``ttbi check --json`` run reports (its envelope's rows)."""
    import subprocess

    out = subprocess.run(cmd, cwd=cwd, check=True, capture_output=True, text=True)
    return len(json.loads(out.stdout)["envelope"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=9)
    args = ap.parse_args()
    assert ONE_PASSAGE != CASE
    py = sys.executable
    ttbi = [py, "-m", "ttbi_excel.cli.main"]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        (work / "case.toml").write_text(CASE, encoding="utf-8")
        (work / "one.toml").write_text(ONE_PASSAGE, encoding="utf-8")
        cases = {
            "ttbi --version": [*ttbi, "--version"],
            "import ttbi_excel.cli.check": [py, "-c", "import ttbi_excel.cli.check"],
            "ttbi check, one passage": [*ttbi, "check", "one.toml", "--json", "-q", "-o", "o1"],
            "ttbi check, the case": [*ttbi, "check", "case.toml", "--json", "-q", "-o", "o2"],
        }
        n_one = _passages(cases["ttbi check, one passage"], work)  # also fills the cache
        n_case = _passages(cases["ttbi check, the case"], work)
        times: dict[str, list[float]] = {name: [] for name in cases}
        for _ in range(args.reps):
            for name, cmd in cases.items():
                times[name].append(wall_time(cmd, work))
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; {args.reps} turns")
    print(f"passages: the case {n_case}, the one-passage run {n_one}")
    for name, t in times.items():
        print(f"  {name:30s} best {min(t):6.3f} s  median {statistics.median(t):6.3f} s")
    case = times["ttbi check, the case"]
    for name in ("ttbi --version", "import ttbi_excel.cli.check", "ttbi check, one passage"):
        n = n_case - (n_one if name == "ttbi check, one passage" else 0)
        d = [c - o for c, o in zip(case, times[name], strict=True)]
        print(
            f"  the case minus {name:28s} best {min(d) / n * 1e3:6.3f} ms  "
            f"median {statistics.median(d) / n * 1e3:6.3f} ms per passage (of {n})"
        )


if __name__ == "__main__":
    main()
