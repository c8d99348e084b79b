"""Benchmark: where ``ttbi check --json`` of the issue-13 case spends its time after start-up.

In one process, the case of ``benchmarks/bench_peer.py`` (1630 passages with the resonance
refinement) run through the command's ``main`` ``--reps`` times after a first run (numba's
start-up, the kernels' loading), each phase timed by a wrapper: the case file, the design
check (``run_design``), the result tables, the CSV files, the JSON's records and the JSON's
text. Then the writers side by side on the case's tables and JSON, taking turns: the CSV
tables by ``export_csv`` (the csv module) and by pandas' ``to_csv`` with the same format, the
JSON by the command's ``json_text`` (indented two levels deep, json's compiled encoder
below), by ``json.dumps`` indented throughout (one string) and by ``json.dump`` to a stream.

Run:  python -m benchmarks.bench_cli_outputs [--reps 7]
"""

from __future__ import annotations

import argparse
import contextlib
import datetime as _dt
import io
import json
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from benchmarks.bench_moving_force import machine
from benchmarks.bench_peer import CASE


def _timed(owner: Any, name: str, key: str, spent: dict[str, float]) -> None:
    """Wrap ``owner.name`` so that its calls add their time to ``spent[key]``."""
    f = getattr(owner, name)

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return f(*args, **kwargs)
        finally:
            spent[key] = spent.get(key, 0.0) + time.perf_counter() - t0

    setattr(owner, name, wrapper)


def _best(fn: Callable[[], object], reps: int) -> float:
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=7)
    args = ap.parse_args()
    import ttbi_excel.cli.check as cc
    from ttbi_excel.cli.main import main as ttbi
    from ttbi_excel.io import tables as rt

    spent: dict[str, float] = {}
    _timed(cc, "load_case", "case file", spent)
    _timed(cc, "run_design", "design check (run_design)", spent)
    _timed(rt, "check_tables", "result tables", spent)
    _timed(cc, "_export", "CSV files", spent)
    _timed(rt, "result_json", "JSON records (result_json)", spent)
    _timed(cc, "json_text", "JSON text (json_text)", spent)
    tables: dict[str, Any] = {}
    keep = rt.check_tables

    def kept(result: Any) -> Any:
        made = keep(result)
        tables.update(made)
        return made

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        case = work / "case.toml"
        case.write_text(CASE, encoding="utf-8")
        argv = ["check", str(case), "--json", "-q", "-o", str(work / "out")]
        runs: list[dict[str, float]] = []
        for r in range(args.reps + 1):
            spent.clear()
            buf = io.StringIO()
            t0 = time.perf_counter()
            with contextlib.redirect_stdout(buf):
                ttbi(argv)
            spent["the whole command"] = time.perf_counter() - t0
            if r > 0:  # the first run loads the kernels
                runs.append(dict(spent))
        payload = json.loads(buf.getvalue())
        rt.check_tables = kept
        with contextlib.redirect_stdout(io.StringIO()):
            ttbi(argv)
        rt.check_tables = keep
        out = work / "csv"

        def pandas_csv() -> None:
            out.mkdir(exist_ok=True)
            for name, df in tables.items():
                df.to_csv(out / f"{name}.csv", index=False, float_format="%.6g")

        writers = {
            "CSV: export_csv (csv module)": lambda: rt.export_csv(tables, out),
            "CSV: pandas to_csv": pandas_csv,
            "JSON: json_text (the command's)": lambda: cc.json_text(payload),
            "JSON: json.dumps, indented": lambda: json.dumps(payload, indent=2),
            "JSON: json.dump to a stream": lambda: json.dump(payload, io.StringIO(), indent=2),
        }
        best = {name: min(_best(fn, 1) for _ in range(args.reps)) for name, fn in writers.items()}
    print(f"machine: {machine()}; {_dt.date.today().isoformat()}; {args.reps} runs")
    print(f"passages {len(payload['envelope'])}; {os.cpu_count()} cores")
    for key in runs[0]:
        print(f"  {key:30s} best {min(r[key] for r in runs) * 1e3:7.1f} ms")
    for name, t in best.items():
        print(f"  {name:30s} best {t * 1e3:7.1f} ms")


if __name__ == "__main__":
    main()
