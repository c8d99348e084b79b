"""Running a study: the stages in order, each on an executor, every finished case stored at
once; later stages read the sized heights and the critical trains back from the results
table (:func:`run_study`, :class:`StudyProgress`, :class:`StudyResult`). A run holds the
lock of its results table (:mod:`solver.studies.lock`), so two runs never run the same
cases; a case whose worker process dies is stored as failed and the others go on.
"""

from __future__ import annotations

import json
import logging
import math
import os
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from solver.executors import LocalExecutor
from solver.studies.lock import ResultsLock
from solver.studies.parametric.cases import (
    StudyCase,
    eurocode_cases,
    interaction_cases,
    n_interaction_cases,
    sizing_cases,
)
from solver.studies.parametric.definition import ParametricStudy, _canonical
from solver.studies.parametric.stages import crashed_case, execute_case
from solver.studies.parametric.summary import critical_train, summarise
from solver.studies.store import (
    FORMAT,
    STATUS_DONE,
    STATUS_FAILED,
    ResultsFileError,
    ResultsStore,
)

__all__ = [
    "StudyProgress",
    "StudyResult",
    "default_results_path",
    "format_duration",
    "run_study",
]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StudyProgress:
    """Where a study run stands.

    Attributes
    ----------
    done, total : int
        Cases finished (including those found in the results table) and cases known so far.
    ran, failed : int
        Cases run in this session, and how many of all finished cases failed.
    stage : str
    elapsed : float
        Seconds since the run started.
    remaining : float
        Estimated seconds left (NaN until a case has run).
    """

    done: int
    total: int
    ran: int
    failed: int
    stage: str
    elapsed: float
    remaining: float

    def text(self) -> str:
        """``"eurocode: 35 / 120 cases, 1 failed, elapsed 0:01:23, about 0:03:40 left"``."""
        left = (
            "estimating"
            if math.isnan(self.remaining)
            else f"about {format_duration(self.remaining)} left"
        )
        failed = f", {self.failed} failed" if self.failed else ""
        return (
            f"{self.stage}: {self.done} / {self.total} cases{failed}, "
            f"elapsed {format_duration(self.elapsed)}, {left}"
        )


def format_duration(seconds: float) -> str:
    """``"1:02:03"`` (hours:minutes:seconds)."""
    s = round(seconds)
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


@dataclass(frozen=True, eq=False)
class StudyResult:
    """The rows of a study's current cases.

    Attributes
    ----------
    study : ParametricStudy
    cases : pandas.DataFrame
        One row per case (see :mod:`solver.studies.store`); speeds in km/h, else SI.
    path : Path
        The results table.
    ran : int
        Cases run by this call (the others were already stored).
    elapsed : float
        Wall-clock time of this call [s].
    executor : str
    skipped : tuple of str
        Bridges left out of later stages, with the reason.
    """

    study: ParametricStudy
    cases: pd.DataFrame
    path: Path
    ran: int
    elapsed: float
    executor: str
    skipped: tuple[str, ...] = ()

    def stage(self, name: str) -> pd.DataFrame:
        """The rows of one stage."""
        return self.cases[self.cases["stage"] == name].reset_index(drop=True)

    def failures(self) -> pd.DataFrame:
        """Failed cases with their errors."""
        df = self.cases[self.cases["status"] == STATUS_FAILED]
        return df[["case_id", "stage", "bridge", "train", "speed_kmh", "error"]].reset_index(
            drop=True
        )

    def summary(self) -> pd.DataFrame:
        """One row per bridge and track quality; see :func:`summarise`."""
        return summarise(self.cases, self.study)


def _resolve_heights(
    study: ParametricStudy, rows: pd.DataFrame, skipped: list[str]
) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    for b in study.bridges:
        if not b.sized:
            out[b.id] = b.height
            continue
        r = rows[(rows["stage"] == "sizing") & (rows["bridge_id"] == b.id)]
        if r.empty or r.iloc[0]["status"] != STATUS_DONE:
            why = "not sized" if r.empty else f"sizing failed: {r.iloc[0]['error']}"
            skipped.append(f"{b.describe()}: {why}")
            continue
        out[b.id] = float(r.iloc[0]["sized_height_m"])
    return out


def _resolve_trains(
    study: ParametricStudy,
    heights: Mapping[str, float | None],
    rows: pd.DataFrame,
    skipped: list[str],
) -> dict[str, int]:
    opt = study.interaction
    assert opt is not None
    out: dict[str, int] = {}
    for b in study.bridges:
        if b.id not in heights:
            continue
        if opt.train is not None:
            out[b.id] = opt.train
            continue
        mine = rows[(rows["stage"] == "eurocode") & (rows["bridge_id"] == b.id)]
        t = critical_train(mine) if not mine.empty else None
        if t is None:
            skipped.append(
                f"{b.describe(heights[b.id])}: no critical HSLM-A train (no Eurocode result)"
            )
            continue
        out[b.id] = t
    return out


def default_results_path(study_file: str | os.PathLike[str]) -> Path:
    """``<study file without suffix>.results.sqlite`` next to the study file."""
    p = Path(study_file)
    return p.with_name(p.stem + ".results.sqlite")


def _open_table(
    results: str | os.PathLike[str], wait: bool, notify: Callable[[str], None]
) -> tuple[ResultsLock, ResultsStore]:
    """Take the lock of the results table, then open the table (the lock is released again
    if the file is not a results table)."""
    lock = ResultsLock(results)
    try:
        lock.acquire(wait=wait, notify=notify)
    except OSError as exc:  # a read-only folder, say
        raise ResultsFileError(
            lock.path, f"not writable ({exc}); the results table needs its lock file beside it"
        ) from None
    try:
        for note in lock.notes:
            notify(note)
        return lock, ResultsStore(results)
    except BaseException:
        lock.release()
        raise


def run_study(
    study: ParametricStudy,
    results: str | os.PathLike[str],
    executor: Any = None,
    progress: Callable[[StudyProgress], None] | None = None,
    retry_failed: bool = False,
    wait: bool = False,
    notify: Callable[[str], None] | None = None,
) -> StudyResult:
    """Run every case of ``study`` that is not yet in the results table.

    Parameters
    ----------
    study : ParametricStudy
    results : path
        The study's results table (created if missing; see :mod:`solver.studies.store`).
    executor : Executor, optional
        Default: local processes on all cores (:class:`solver.executors.LocalExecutor`).
        The caller keeps ownership of an executor it passes in.
    progress : callable, optional
        Called with a :class:`StudyProgress` after every case.
    retry_failed : bool
        Run failed cases again (by default a failed case counts as finished).
    wait : bool
        Wait while another run holds the results table, then run what it left missing
        (by default :class:`~solver.studies.lock.ResultsLockedError` is raised at once).
    notify : callable, optional
        Called with a sentence when the run waits for the table or takes over the lock
        left by a run that ended without releasing it (default: the log).

    Returns
    -------
    StudyResult

    Raises
    ------
    solver.studies.lock.ResultsLockedError
        Another run holds the results table (and ``wait`` is false).
    solver.studies.store.ResultsFileError
        The file is not a ttbi results table, or it is damaged.
    solver.executors.ExecutorError
        The executor cannot go on (a Dask scheduler that no longer answers); every case
        finished before is stored.
    """
    t0 = time.perf_counter()
    tell = notify if notify is not None else log.warning
    own = executor is None
    ex = executor if executor is not None else LocalExecutor()
    try:
        lock, store = _open_table(results, wait, tell)
    except BaseException:
        if own:
            ex.close()
        raise
    skipped: list[str] = []
    ran = 0
    done_ids: list[str] = []
    try:
        # read first: a damaged table is found before anything is written into it
        statuses = store.statuses()
        store.set_meta(
            {
                "study": study.name,
                "definition": json.dumps(_canonical(study), sort_keys=True),
                "format": FORMAT,
            }
        )
        n_bridges = len(study.bridges)
        n_trains = len(study.eurocode.trains) if study.eurocode else 0
        total = (
            len(sizing_cases(study))
            + n_bridges * n_trains
            + n_bridges * n_interaction_cases(study.interaction)
        )
        failed = sum(1 for s in statuses.values() if s == STATUS_FAILED)

        def report(stage: str, rate: float) -> None:
            if progress:
                elapsed = time.perf_counter() - t0
                left = max(0, total - len(done_ids)) * rate
                progress(StudyProgress(len(done_ids), total, ran, failed, stage, elapsed, left))

        def run_stage(cases: list[StudyCase]) -> None:
            nonlocal ran, failed
            todo = []
            for c in cases:
                s = statuses.get(c.id)
                if s == STATUS_DONE or (s == STATUS_FAILED and not retry_failed):
                    done_ids.append(c.id)
                else:
                    todo.append(c)
            if not cases:
                return
            stage = cases[0].stage
            report(stage, math.nan)
            wall0 = time.perf_counter()
            done = ex.map_unordered(execute_case, todo, crashed=crashed_case)
            for n, (case, row) in enumerate(done, start=1):
                store.write(row)
                statuses[case.id] = str(row["status"])
                done_ids.append(case.id)
                ran += 1
                if row["status"] == STATUS_FAILED:
                    failed += 1
                    log.warning("case %s failed: %s", case.describe(), row["error"])
                # this stage's wall-clock rate, applied to every case still to come
                report(stage, (time.perf_counter() - wall0) / n)

        # later stages read back only this definition's rows: the table may also hold
        # rows of an earlier definition for the same bridges (another sized height)
        sized = sizing_cases(study)
        run_stage(sized)
        rows = store.frame([c.id for c in sized], stage="sizing")
        heights = _resolve_heights(study, rows, skipped)
        total -= (n_bridges - len(heights)) * (n_trains + n_interaction_cases(study.interaction))
        checked = eurocode_cases(study, heights)
        run_stage(checked)
        if study.interaction is not None:
            rows = store.frame([c.id for c in checked], stage="eurocode")
            trains = _resolve_trains(study, heights, rows, skipped)
            total -= (len(heights) - len(trains)) * n_interaction_cases(study.interaction)
            run_stage(interaction_cases(study, heights, trains))
        frame = store.frame(done_ids)
    finally:
        store.close()
        lock.release()
        if own:
            ex.close()
    return StudyResult(
        study=study,
        cases=frame,
        path=Path(results),
        ran=ran,
        elapsed=time.perf_counter() - t0,
        executor=getattr(ex, "name", type(ex).__name__),
        skipped=tuple(skipped),
    )
