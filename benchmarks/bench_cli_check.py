"""Benchmark: ``ttbi check`` of the issue-13 case through the command line, and its start-up.

The case of ``benchmarks/bench_peer.py`` (2 × 20 m, ten HSLM-A trains at 101 speeds, 1010
passages, 1630 with the resonance refinement) as a case file, the numba cache warm, each run
a fresh process. Taking turns ``--reps`` times, so that the load of a shared machine falls on
all alike:

1. ``ttbi --version`` (the interpreter and the command's parser);
2. ``python -c "import ttbi_excel.cli.check"`` (the imports of the check command: numpy,
   scipy, pandas, numba, the solver);
3. ``ttbi check CASE --json -q -o DIR``, the whole process;
4. a fresh process that imports the command, runs ``ttbi check`` (its ``main``, the same
   arguments) of the same bridge with one passage (HSLM-A1 at 300 km/h) and then of the
   case, timing each: the one-passage run takes what any case costs first — numba's
   start-up (its registries, loaded on the first call of a compiled function) and the
   loading of the cached kernels —, so the case after it is the command with its start-up
   excluded (case file, modal analysis, the sweep, LM71, the tables and the JSON written);
   its page faults are counted too (memory the process had not used before, which costs
   several times as much to write as memory it uses again).

It prints the best and the median of each, and per passage of the 1630: the whole process
minus ``ttbi --version`` (the measure of issue 13's first table, made when ``--version``
imported everything), minus the imports, and the case after its start-up.

With ``--against DIR`` (a folder holding other versions of ``solver`` and ``ttbi_excel``,
e.g. ``git archive REV solver ttbi_excel | tar -x -C DIR``) the fresh process of 4. also runs
with that code (``PYTHONPATH=DIR``), taking turns with this one, and the case after its
start-up is compared (the ratios of the best, of the medians, and the median of each turn's
ratio, the steadiest of the three when the machine's load drifts during the run).

With ``--blas-one`` the fresh process of 4. also runs with ``OPENBLAS_NUM_THREADS=1`` in its
turns: issue 13 asks that the check not depend on the thread variables (it found the default
environment 1.5–13 ms per passage against 1.4–1.5 ms with one BLAS thread).

Run:  python -m benchmarks.bench_cli_check [--reps 9] [--against DIR] [--blas-one]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from benchmarks.bench_moving_force import machine
from benchmarks.bench_peer import CASE
from benchmarks.bench_startup import wall_time

#: One BLAS thread (``--blas-one``): the check should not depend on it (issue 13).
BLAS_ONE = "OPENBLAS_NUM_THREADS=1"

#: The same bridge with one passage: HSLM-A1 at 300 km/h.
ONE_PASSAGE = CASE.replace('trains = ["HSLM-A"]', 'trains = ["HSLM-A1"]').replace(
    "speed_kmh = { min = 150, max = 400, step = 2.5 }",
    "speed_kmh = { min = 300, max = 300, step = 2.5 }",
)


#: A fresh process: the imports, the one-passage run, then the case, each timed.
PHASES = """
import contextlib, io, json, resource, sys, time
t0 = time.perf_counter()
from ttbi_excel.cli.main import main
import ttbi_excel.cli.check
t1 = time.perf_counter()
def run(case, out):
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        main(["check", case, "--json", "-q", "-o", out])
    return len(json.loads(buf.getvalue())["envelope"])
n_one = run("one.toml", "p1")
t2 = time.perf_counter()
f2 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
n_case = run("case.toml", "p2")
t3 = time.perf_counter()
f3 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
print(json.dumps([t1 - t0, t2 - t1, t3 - t2, n_one, n_case, f3 - f2]))
"""


def _phases(
    py: str, cwd: Path, code: str | None = None, env_extra: dict[str, str] | None = None
) -> list[float]:
    """Imports, the one-passage run, the case after it [s], the two runs' passages and the
    case's page faults; with the packages of the folder ``code`` instead of the installed
    ones where given, and the environment variables ``env_extra`` added."""
    env = dict(os.environ, **(env_extra or {}))
    if code is not None:
        env["PYTHONPATH"] = str(Path(code).resolve())
    out = subprocess.run(
        [py, "-c", PHASES], cwd=cwd, check=True, capture_output=True, text=True, env=env
    )
    return [float(v) for v in json.loads(out.stdout.strip().splitlines()[-1])]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=9)
    ap.add_argument("--against", help="folder with other versions of solver and ttbi_excel")
    ap.add_argument(
        "--blas-one",
        action="store_true",
        help=f"also the case after its start-up with {BLAS_ONE} (the default environment "
        "against one BLAS thread)",
    )
    args = ap.parse_args()
    if args.blas_one and BLAS_ONE.split("=")[0] in os.environ:
        sys.exit(
            f"--blas-one compares with the default environment: unset {BLAS_ONE.split('=')[0]}"
        )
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
            "ttbi check CASE --json": [*ttbi, "check", "case.toml", "--json", "-q", "-o", "o"],
        }
        _phases(py, work)  # fills the numba cache
        if args.against:
            _phases(py, work, args.against)
        times: dict[str, list[float]] = {name: [] for name in cases}
        phases: list[list[float]] = []
        other: list[list[float]] = []
        one_blas: list[list[float]] = []
        for _ in range(args.reps):
            for name, cmd in cases.items():
                times[name].append(wall_time(cmd, work))
            phases.append(_phases(py, work))
            if args.against:
                other.append(_phases(py, work, args.against))
            if args.blas_one:
                one_blas.append(_phases(py, work, env_extra=dict([BLAS_ONE.split("=")])))
    n_one, n_case = int(phases[0][3]), int(phases[0][4])
    times["  in it: the imports"] = [p[0] for p in phases]
    times["  the one-passage run first"] = [p[1] for p in phases]
    times["  the case after it"] = [p[2] for p in phases]
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; {args.reps} turns")
    print(f"passages: the case {n_case}, the one-passage run {n_one}")
    for name, t in times.items():
        if name.startswith("  in it"):
            print("a fresh process: the imports, one passage, then the case")
        print(f"  {name:30s} best {min(t):6.3f} s  median {statistics.median(t):6.3f} s")
    whole = times["ttbi check CASE --json"]
    for name in ("ttbi --version", "import ttbi_excel.cli.check"):
        d = [c - o for c, o in zip(whole, times[name], strict=True)]
        print(
            f"  the process minus {name:28s} best {min(d) / n_case * 1e3:6.3f} ms  "
            f"median {statistics.median(d) / n_case * 1e3:6.3f} ms per passage"
        )
    after = times["  the case after it"]
    print(
        f"  the case after its start-up                   best {min(after) / n_case * 1e3:6.3f} ms"
        f"  median {statistics.median(after) / n_case * 1e3:6.3f} ms per passage; "
        f"{statistics.median(p[5] for p in phases):.0f} page faults (median)"
    )
    if other:
        _print_beside(f"{args.against}", "this code / that", after, other)
    if one_blas:
        _print_beside(BLAS_ONE, "default / one BLAS thread", after, one_blas)


def _print_beside(label: str, ratio: str, after: list[float], runs: list[list[float]]) -> None:
    """The case after its start-up run the other way (``runs``, the phases of each turn)
    beside this one (``after``): per passage, the ratios of the best, of the medians and the
    median of the turns' ratios, and the page faults."""
    them = [p[2] for p in runs]
    n = int(runs[0][4])  # the passages of the case run that way
    print(
        f"  the same with {label} ({n} passages): best {min(them) / n * 1e3:6.3f} ms  median "
        f"{statistics.median(them) / n * 1e3:6.3f} ms per passage; {ratio} (whole case): "
        f"best {min(after) / min(them):.2f}, median "
        f"{statistics.median(after) / statistics.median(them):.2f}, median of the turns' "
        f"ratios {statistics.median(a / b for a, b in zip(after, them, strict=True)):.2f}; "
        f"{statistics.median(p[5] for p in runs):.0f} page faults (median)"
    )


if __name__ == "__main__":
    main()
