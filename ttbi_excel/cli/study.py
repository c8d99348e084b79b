"""``ttbi study``: run a parametric study file or a workbook's Study sheet (docs/studies.md,
docs/excel.md).

::

    ttbi study STUDY.toml [--executor serial|local|dask] [--workers N]
                          [--scheduler tcp://host:8786] [--trust-scheduler]
                          [--results FILE] [--retry-failed] [--wait]
                          [-o DIR] [--xlsx OUT.xlsx] [--json] [-q] [--strict]
    ttbi study WORKBOOK.xlsx [same options]

Every finished case is stored at once in the study's results table (SQLite, default
``STUDY.results.sqlite`` beside the file); running the same command again runs only the
cases that are missing. One run at a time writes a results table: a second run says which
run holds it and exits with 2, or waits for it with ``--wait``. A Dask scheduler named only
in the file is used only with ``--scheduler`` or ``--trust-scheduler`` (Dask exchanges
pickled data). A study stopped by its executor (a lost scheduler) keeps every finished case
and exits with 2, saying how to resume (docs/reliability.md).

The summary per bridge, every case and the failures are written as CSV to
``STUDY_results/``; ``--xlsx`` also writes them as a workbook with charts
(:mod:`ttbi_excel.excel.study_export`). A workbook is read from its Study sheet (every
problem at its ``Sheet!Cell``) and never changed: the results go to
``WORKBOOK_study_results.xlsx`` (or ``--xlsx``), with no CSV unless ``-o`` is given.
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import sys
from pathlib import Path
from typing import Any

import pandas as pd
from tqdm import tqdm

from solver.executors import ExecutorError, make_executor
from solver.studies.lock import ResultsLockedError
from solver.studies.parametric import StudyProgress, StudyResult, format_duration, run_study
from solver.studies.store import ResultsFileError
from ttbi_excel.io.errors import (
    EXIT_FAIL,
    EXIT_INPUT,
    EXIT_INTERRUPTED,
    EXIT_OK,
    InputError,
    InputProblem,
)
from ttbi_excel.io.studyfile import RunOptions, StudyFile, load_study
from ttbi_excel.io.tables import export_csv

SUMMARY_COLUMNS = {
    "bridge": "bridge",
    "height_m": "h [m]",
    "n0_hz": "n0 [Hz]",
    "governing_check": "governing check",
    "utilisation": "util.",
    "critical_train": "critical train",
    "critical_speed_kmh": "at [km/h]",
    "quality": "track",
    "delta_q_filtered": "ΔQ/Q0 20 Hz",
    "delta_q_filtered_plain": "ΔQ/Q0 plain",
    "contact_loss_duration": "loss [s]",
    "car_body_acceleration": "car body [m/s²]",
    "car_body_acceleration_plain": "car body plain",
}


class StudyProgressBar:
    """A tqdm bar over the study's cases with elapsed time and the estimate left."""

    def __init__(self, enabled: bool) -> None:
        self.enabled = enabled
        self.bar: tqdm[Any] | None = None

    def __call__(self, p: StudyProgress) -> None:
        if not self.enabled:
            return
        if self.bar is None:
            self.bar = tqdm(total=p.total, unit="case", desc="ttbi study", file=sys.stderr)
        self.bar.total = p.total
        self.bar.n = p.done
        left = "?" if math.isnan(p.remaining) else format_duration(p.remaining)
        self.bar.set_postfix_str(f"{p.stage}, {p.failed} failed, about {left} left", refresh=False)
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _terminate(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def study_tables(result: StudyResult) -> dict[str, pd.DataFrame]:
    """The CSV tables of a study: summary per bridge, every case, the failures."""
    return {
        "summary": result.summary(),
        "cases": result.cases,
        "failures": result.failures(),
    }


def _print_summary(sf: StudyFile, result: StudyResult) -> None:
    s = result.summary()
    cols = [c for c in SUMMARY_COLUMNS if c in s]
    shown = s[cols].rename(columns=SUMMARY_COLUMNS)
    for col in shown.columns:
        if shown[col].dtype.kind == "f":
            shown[col] = [("" if v != v else f"{v:.3g}") for v in shown[col]]
    print(shown.fillna("").to_string(index=False))


def _is_workbook(path: Path) -> bool:
    return path.suffix.lower() in (".xlsx", ".xlsm")


def _load(args: argparse.Namespace) -> StudyFile:
    src = Path(args.study)
    if not _is_workbook(src):
        return load_study(src, scheduler=args.scheduler or "")
    from ttbi_excel.excel.ports import OpenpyxlPort
    from ttbi_excel.excel.study_sheet import read_study

    # read only: the workbook is never saved; a file that is no readable workbook (missing,
    # empty, cut short, encrypted, another format) is an InputError naming it
    port = OpenpyxlPort.open(src)
    return read_study(port, src, scheduler=args.scheduler or "")


def _trusted_scheduler(sf: StudyFile, args: argparse.Namespace, workbook: bool) -> None:
    """A scheduler named only in the study file (or sheet) needs the engineer's word.

    Dask exchanges pickled data, which can run code on either side: connect only to a
    scheduler named on the command line (``--scheduler``), or confirmed with
    ``--trust-scheduler``.
    """
    if args.scheduler or args.trust_scheduler:
        return
    where = "Study sheet: scheduler" if workbook else "[run] scheduler"
    confirm = " (or --trust-scheduler)"
    raise InputError(
        sf.source,
        [
            InputProblem(
                where,
                repr(sf.run.scheduler),
                "a scheduler you name yourself: Dask exchanges pickled data, which can run "
                "code on this machine, so ttbi connects only to a scheduler given on the "
                f"command line: --scheduler {sf.run.scheduler}{confirm} (docs/reliability.md)",
            )
        ],
    )


def _note(text: str) -> None:
    print(f"Note     : {text}", file=sys.stderr)


def _xlsx_target(args: argparse.Namespace, sf: StudyFile, src: Path, workbook: bool) -> Path | None:
    """The results workbook to write (``--xlsx``; by default one for a workbook), checked."""
    if args.xlsx:
        xlsx = Path(args.xlsx)
    elif workbook:
        xlsx = src.with_name(src.stem + "_study_results.xlsx")
    else:
        return None
    if xlsx.suffix.lower() != ".xlsx":
        raise InputError(sf.source, [InputProblem("--xlsx", str(xlsx), "a .xlsx file")])
    if xlsx.resolve() == src.resolve():
        raise InputError(
            sf.source,
            [InputProblem("--xlsx", str(xlsx), "another file than the input workbook")],
        )
    if not xlsx.parent.exists():
        raise InputError(
            sf.source, [InputProblem("--xlsx", str(xlsx), "a file in an existing folder")]
        )
    return xlsx


def _stopped(
    exc: ResultsLockedError | ResultsFileError | ExecutorError,
    args: argparse.Namespace,
    sf: StudyFile,
    results: Path,
    results_key: str,
) -> int:
    """Say why a study could not run or go on (every finished case is kept): exit code 2."""
    if isinstance(exc, ResultsFileError):
        raise InputError(
            sf.source,
            [
                InputProblem(
                    results_key,
                    str(exc.path),
                    f"a ttbi results table or a new file (the file is {exc.problem})",
                )
            ],
        ) from None
    if isinstance(exc, ResultsLockedError):
        text = (
            f"{exc}\nRun the same command again when that run has ended, or add --wait to wait "
            "for it (this run then runs what is still missing)."
        )
    else:
        text = (
            f"\n{sf.source}: the study stopped: {exc}.\n"
            f"Every finished case is kept in {results}: start the executor again (a Dask "
            "scheduler and its workers), or choose another one (e.g. --executor local), and "
            "run the same command to resume."
        )
    print(text, file=sys.stderr)
    return EXIT_INPUT


def cmd_study(args: argparse.Namespace) -> int:
    """``ttbi study``: expand, run (resuming) and summarise a study file or workbook."""
    sf = _load(args)
    src = Path(args.study)
    workbook = _is_workbook(src)
    run: RunOptions = sf.run
    executor_name = args.executor or run.executor
    scheduler = args.scheduler or run.scheduler
    if args.scheduler and not args.executor:
        executor_name = "dask"
    if executor_name == "dask" and not scheduler:
        raise InputError(
            sf.source,
            [
                InputProblem(
                    "--scheduler", "(missing)", "a Dask scheduler address, e.g. tcp://host:8786"
                )
            ],
        )
    if executor_name == "dask":
        _trusted_scheduler(sf, args, workbook)
    workers = run.workers if args.workers is None else args.workers
    results = Path(args.results) if args.results else run.results
    results_key = "--results" if args.results else "[run] results"
    if not results.parent.exists():
        raise InputError(
            sf.source,
            [InputProblem(results_key, str(results), "a file in an existing folder")],
        )
    xlsx = _xlsx_target(args, sf, src, workbook)
    quiet = args.quiet or args.json
    if not quiet:
        print(f"ttbi study — {sf.study.name} ({sf.source})")
        print(f"Bridges  : {len(sf.study.bridges)}")
        print(
            f"Executor : {executor_name}"
            + (f" at {scheduler}" if executor_name == "dask" else "")
            + (f", {workers or 'all'} workers" if executor_name == "local" else "")
        )
        print(f"Results  : {results} (resumes: finished cases are not run again)")
        for note in sf.notes:
            print(f"Note     : {note}")
    try:
        executor = make_executor(executor_name, workers, scheduler)
    except (RuntimeError, ValueError) as exc:
        raise InputError(sf.source, [InputProblem("executor", executor_name, str(exc))]) from None
    bar = StudyProgressBar(not quiet)
    # the cases run on this machine (numba's cache here): the first run compiles, which is
    # said as the first case is about to run (not when a resumed study has none left)
    notice = executor_name != "dask" and not quiet

    def progress(p: StudyProgress) -> None:
        nonlocal notice
        if notice and p.done < p.total:
            notice = False
            from ttbi_excel.cli.check import first_run_notice

            first_run_notice(True)
        bar(p)

    # a terminated run (SIGTERM, e.g. a batch system's time limit) stops like Ctrl+C
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        with executor as ex:
            result = run_study(
                sf.study,
                results,
                ex,
                progress=progress,
                retry_failed=args.retry_failed or run.retry_failed,
                wait=args.wait,
                notify=_note,
            )
    except KeyboardInterrupt:
        bar.close()
        print(
            f"\ninterrupted: every finished case is in {results}; run the same command again "
            "to resume",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    except (ResultsLockedError, ResultsFileError, ExecutorError) as exc:
        bar.close()
        return _stopped(exc, args, sf, results, results_key)
    finally:
        signal.signal(signal.SIGTERM, previous)
    bar.close()
    written = []
    if args.out or not workbook:
        out = Path(args.out) if args.out else src.with_name(src.stem + "_results")
        written += export_csv(study_tables(result), out)
    if xlsx is not None:
        from ttbi_excel.excel.study_export import export_study

        written.append(export_study(result, xlsx, sf.source))
    failures = result.failures()
    summary = result.summary()
    eurocode_fail = (
        "eurocode_passed" in summary and not summary["eurocode_passed"].fillna(True).all()
    )
    if args.json:
        json.dump(
            {
                "study": sf.study.name,
                "results": str(results),
                "cases": len(result.cases),
                "ran": result.ran,
                "failed": len(failures),
                "elapsed_s": result.elapsed,
                "executor": result.executor,
                "skipped": list(result.skipped),
                "summary": json.loads(summary.to_json(orient="records")),
                "tables": [str(p) for p in written],
            },
            sys.stdout,
            indent=2,
        )
        print()
    else:
        print()
        print(
            f"{len(result.cases)} cases ({result.ran} run now, "
            f"{len(result.cases) - result.ran} from the results table) in "
            f"{format_duration(result.elapsed)} on {result.executor}"
        )
        print()
        _print_summary(sf, result)
        for s in result.skipped:
            print(f"Skipped  : {s}")
        if len(failures):
            print(f"\n{len(failures)} case(s) failed (in the failures table; the others ran):")
            for r in failures.head(10).itertuples():
                print(f"  - {r.case_id} {r.stage}: {r.bridge}: {r.error}")
        print(f"\nWritten: {', '.join(str(p) for p in written)}")
    if args.strict and (len(failures) or eurocode_fail):
        return EXIT_FAIL
    return EXIT_OK
