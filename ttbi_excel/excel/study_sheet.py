"""The Study sheet → the study-file mapping → :func:`ttbi_excel.io.studyfile.parse_study`.

The Study sheet holds the same inputs as a study file (docs/studies.md). This module reads
it through a port (every cell through its defined name), checks each cell against the
schema (unit, range, list), builds the mapping a TOML study file parses to, and hands it to
:func:`~ttbi_excel.io.studyfile.parse_study`, so the sheet and the file mean exactly the same.
Every problem — the cell checks here and whatever the study parser finds, e.g. an upside-down
speed range or a Dask executor without a scheduler — is reported at its ``Sheet!Cell``
with the value found, the unit and the range expected (the study-file key in brackets).

:func:`run_study_workbook` runs the study of a workbook and writes its result sheets (never
an input cell); the CLI (``ttbi study WORKBOOK.xlsx``) and the Run-study button use it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from solver.executors import make_executor
from solver.studies.lock import ResultsLockedError
from solver.studies.parametric import StudyProgress, StudyResult, run_study
from solver.studies.store import ResultsFileError
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.excel.convert import Loc, show, translate
from ttbi_excel.excel.ports import WorkbookPort
from ttbi_excel.excel.reader import (
    declared_version,
    older_template,
    read_cells,
    resolve_names,
    ttbi_sheets_problem,
)
from ttbi_excel.io.errors import InputError, InputProblem
from ttbi_excel.io.studyfile import StudyFile, parse_study

__all__ = ["StudyRun", "read_study", "run_study_workbook", "study_mapping"]

_LIST_KEYS = {
    "types": "[bridges] types",
    "spans": "[bridges] spans",
    "n_spans": "[bridges] n_spans",
    "heights": "[bridges] heights",
    "trains": "[analysis] trains",
    "qualities": "[interaction] qualities",
}


def _blank(v: sc.CellValue) -> bool:
    return v is None or (isinstance(v, str) and not v.strip())


def _num(v: sc.CellValue) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _bound(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def _range_text(kind: sc.Kind, unit: str, lo: float | None, hi: float | None, lo_open: bool) -> str:
    parts = []
    if lo is not None:
        parts.append(f"{'>' if lo_open else '>='} {_bound(lo)}")
    if hi is not None:
        parts.append(f"<= {_bound(hi)}")
    what = "an integer" if kind == "integer" else "a number"
    return f"{what} {' and '.join(parts)} [{unit}]".replace("  ", " ")


class _Sheet:
    """Reads cells, checks them, builds the mapping and the locations."""

    def __init__(self, port: WorkbookPort) -> None:
        self.port = port
        self.problems: list[InputProblem] = []
        self.locs: dict[str, Loc] = {}
        self.values: dict[str, tuple[sc.CellValue, Ref]] = {}
        self.lists: tuple[list[list[sc.CellValue]], Ref] | None = None

    def bad(self, where: str, value: sc.CellValue, expected: str, key: str | None) -> None:
        k = f" (study file: {key})" if key else ""
        self.problems.append(InputProblem(where, show(value), expected + k))

    def read(self) -> None:
        wanted: dict[str, Ref] = {sc.VERSION_NAME: sc.VERSION_CELL}
        what: dict[str, str] = {sc.VERSION_NAME: "the template version cell"}
        declared = declared_version(self.port)
        for f in sc.STUDY_FIELDS:
            if older_template(declared, f.since):
                continue  # added after the workbook's template: it reads as blank
            wanted[f.name] = f.ref
            what[f.name] = f"the study input {f.label!r}"
        wanted[sc.STUDY_LISTS.name] = sc.STUDY_LISTS.ref
        what[sc.STUDY_LISTS.name] = f"the table {sc.STUDY_LISTS.title!r}"
        foreign = ttbi_sheets_problem(self.port)
        if foreign is not None:
            self.problems.append(foreign)
            return
        found, problems, _ = resolve_names(self.port, wanted, what)
        if sc.SHEET_STUDY not in self.port.sheet_names():
            problems = [p for p in problems if p.where == f"{sc.SHEET_STUDY} (sheet)"] or problems
            problems = [
                InputProblem(
                    p.where,
                    p.value,
                    p.expected + " (workbooks from templates before 2.1 have no Study "
                    "sheet: copy it from a fresh template)",
                )
                for p in problems
            ]
        self.problems.extend(problems)
        for name, ref in found.items():
            if name == sc.VERSION_NAME:
                continue
            rows, refused = read_cells(self.port, ref)  # formulas without a value, errors
            self.problems.extend(refused)
            if name == sc.STUDY_LISTS.name:
                self.lists = (rows, ref)
            else:
                self.values[name] = (rows[0][0], ref)

    # -- one cell ------------------------------------------------------------------------
    def field(self, name: str) -> tuple[sc.CellValue, str, sc.InputField] | None:
        got = self.values.get(name)
        if got is None:
            return None
        v, ref = got
        if isinstance(v, str):
            v = v.strip() or None
        return v, f"{ref.sheet}!{ref.local}", sc.study_field(name)

    def scalar(self, name: str) -> Any:
        """The checked value of a field (None: blank or bad; a bad one is reported)."""
        got = self.field(name)
        if got is None:
            return None
        v, where, f = got
        if f.case_key:
            self.locs[f.case_key] = Loc(where, v, True, f.unit, f.unit, 1.0)
        if _blank(v):
            return None
        return self.check(
            v,
            where,
            f.kind,
            f.unit,
            f.choices,
            f.minimum,
            f.maximum,
            f.min_open,
            f.label,
            f.case_key,
        )

    def check(
        self,
        v: sc.CellValue,
        where: str,
        kind: sc.Kind,
        unit: str,
        choices: tuple[str, ...],
        lo: float | None,
        hi: float | None,
        lo_open: bool,
        label: str,
        key: str | None,
    ) -> Any:
        if kind in ("number", "integer"):
            ok = _num(v)
            x = float(v) if ok else math.nan  # type: ignore[arg-type]
            if ok and kind == "integer" and not x.is_integer():
                ok = False
            if ok and lo is not None and (x <= lo if lo_open else x < lo):
                ok = False
            if ok and hi is not None and x > hi:
                ok = False
            if not ok:
                self.bad(
                    where, v, f"{_range_text(kind, unit or '-', lo, hi, lo_open)} ({label})", key
                )
                return None
            return int(x) if kind == "integer" else x
        if kind == "yesno":
            if isinstance(v, bool):
                return v
            if isinstance(v, str) and v.lower() in (sc.YES, sc.NO):
                return v.lower() == sc.YES
            self.bad(where, v, f"yes or no ({label})", key)
            return None
        if kind == "choice":
            if isinstance(v, str):
                for c in choices:
                    if v.lower() == c.lower():
                        return c
            self.bad(where, v, "one of " + ", ".join(repr(c) for c in choices) + f" ({label})", key)
            return None
        if isinstance(v, float) and v.is_integer():
            return str(int(v))
        return str(v)

    def range_loc(self, key: str, first: str, last: str) -> None:
        a, b = self.values.get(first), self.values.get(last)
        if a is None or b is None:
            return
        ref = Ref(a[1].sheet, a[1].row, a[1].col, b[1].row, b[1].col)
        self.locs[key] = Loc(str(ref))

    # -- the lists -------------------------------------------------------------------------
    def column(self, key: str) -> list[Any] | None:
        """The non-blank, valid entries of one list column (None when the table is missing)."""
        if self.lists is None:
            return None
        rows, ref = self.lists
        t = sc.STUDY_LISTS
        j = t.index(key)
        c = t.columns[j]
        study_key = _LIST_KEYS[key]
        self.locs[study_key] = Loc(ref.column(j))
        out: list[Any] = []
        n = 0
        for i, row in enumerate(rows):
            v = row[j]
            if isinstance(v, str):
                v = v.strip() or None
            if _blank(v):
                continue
            where = ref.cell(i, j)
            x = self.check(
                v,
                where,
                c.kind,
                c.unit,
                c.choices,
                c.minimum,
                c.maximum,
                c.min_open,
                f"{t.title}: {c.header}",
                f"{study_key}[{n}]",
            )
            n += 1
            if x is not None:
                self.locs[f"{study_key}[{len(out)}]"] = Loc(where, v, True, c.unit, c.unit, 1.0)
                out.append(x)
        return out


def _put(table: dict[str, Any], key: str, value: Any) -> None:
    if value is not None:
        table[key] = value


def _speed_range(scalar: Any, prefix: str) -> dict[str, Any]:
    """``{min, max, step}`` of the speed cells named ``PREFIX_min`` … (blank ones left out)."""
    out: dict[str, Any] = {}
    for key in ("min", "max", "step"):
        _put(out, key, scalar(f"{prefix}_{key}"))
    return out


def study_mapping(sheet: _Sheet) -> dict[str, Any]:
    """The study-file mapping of the Study sheet (blank cells left out: the file's defaults)."""
    s = sheet.scalar
    m: dict[str, Any] = {}
    study: dict[str, Any] = {}
    _put(study, "name", s("in_study_name"))
    _put(study, "description", s("in_study_description"))
    m["study"] = study
    b: dict[str, Any] = {}
    for key in ("types", "spans", "n_spans"):
        vals = sheet.column(key)
        if vals:
            b[key] = vals
    heights = sheet.column("heights")
    if heights:
        b["heights"] = heights
    _put(b, "tracks", s("in_study_tracks"))
    _put(b, "track", s("in_study_track"))
    _put(b, "material", s("in_study_material"))
    _put(b, "continuous", s("in_study_continuous"))
    m["bridges"] = b
    a: dict[str, Any] = {}
    _put(a, "enabled", s("in_study_eurocode"))
    trains = sheet.column("trains")
    if trains:
        a["trains"] = trains
    _put(a, "speed_kmh", _speed_range(s, "in_study_speed") or None)
    sheet.range_loc("[analysis] speed_kmh", "in_study_speed_min", "in_study_speed_max")
    _put(a, "line_speed_kmh", s("in_study_line_speed"))
    _put(a, "comfort", s("in_study_comfort"))
    _put(a, "points_per_span", s("in_study_points_per_span"))
    m["analysis"] = a
    z: dict[str, Any] = {}
    chosen = [(name, check.key, s(name)) for name, check, _ in sc.STUDY_CRITERIA]
    sheet.range_loc("[sizing] criteria", sc.STUDY_CRITERIA[0][0], sc.STUDY_CRITERIA[-1][0])
    if all(v is not None for _, _, v in chosen):
        crit = [check for _, check, v in chosen if v]
        if crit:
            z["criteria"] = crit
        else:
            first = sheet.locs["[sizing] criteria"].where
            sheet.problems.append(
                InputProblem(
                    first,
                    "(no for every criterion)",
                    "yes for at least one sizing criterion (study file: [sizing] criteria)",
                )
            )
    _put(z, "height_min", s("in_study_height_min"))
    _put(z, "height_max", s("in_study_height_max"))
    _put(z, "scan_ratio", s("in_study_scan_ratio"))
    _put(z, "tolerance", s("in_study_tolerance"))
    _put(z, "search", s("in_study_search"))
    _put(z, "below_band", s("in_study_below_band"))
    m["sizing"] = z
    enabled = s("in_study_interaction")
    i: dict[str, Any] = {}
    _put(i, "train", s("in_study_int_train"))
    _put(i, "speed_kmh", _speed_range(s, "in_study_int_speed") or None)
    sheet.range_loc("[interaction] speed_kmh", "in_study_int_speed_min", "in_study_int_speed_max")
    qualities = sheet.column("qualities")
    if qualities:
        i["qualities"] = list(dict.fromkeys(qualities))
    _put(i, "realisations", s("in_study_realisations"))
    _put(i, "seed", s("in_study_seed"))
    _put(i, "references", s("in_study_references"))
    if enabled:  # an absent [interaction] table is "no interaction"; its cells are still checked
        m["interaction"] = i
    r: dict[str, Any] = {}
    _put(r, "executor", s("in_study_executor"))
    _put(r, "workers", s("in_study_workers"))
    _put(r, "scheduler", s("in_study_scheduler"))
    _put(r, "retry_failed", s("in_study_retry"))
    m["run"] = r
    for table in ("[study]", "[analysis]", "[sizing]", "[interaction]", "[run]"):
        sheet.locs.setdefault(table, Loc(f"{sc.SHEET_STUDY} (sheet)"))
    sheet.locs["[bridges]"] = sheet.locs.get("[bridges] spans", Loc(f"{sc.SHEET_STUDY} (sheet)"))
    return m


def _covers(where: str, reported: set[str]) -> bool:
    """``where`` is a reported cell or a range holding one."""
    if where in reported:
        return True
    r = parse_ref(where)
    if r is None:
        return False
    for w in reported:
        q = parse_ref(w)
        if (
            q is not None
            and q.sheet == r.sheet
            and r.row <= q.row <= r.last_row
            and r.col <= q.col <= r.last_col
        ):
            return True
    return False


def read_study(port: WorkbookPort, path: Path | None = None, scheduler: str = "") -> StudyFile:
    """Read the Study sheet of a workbook into the solver's study.

    Parameters
    ----------
    port : WorkbookPort
    path : Path, optional
        The workbook file: the results table defaults to ``<workbook>.results.sqlite``
        beside it.
    scheduler : str, optional
        A Dask scheduler given on the command line: a sheet whose executor is ``dask`` then
        needs none of its own (as for :func:`~ttbi_excel.io.studyfile.parse_study`).

    Raises
    ------
    InputError
        Every problem, each at its ``Sheet!Cell`` (or ``Study (sheet)``).
    """
    sheet = _Sheet(port)
    sheet.read()
    if any(p.where.endswith("(sheet)") or p.where == port.label for p in sheet.problems):
        raise InputError(port.label, sheet.problems)
    mapping = study_mapping(sheet)
    if not mapping["study"].get("name"):
        mapping["study"]["name"] = Path(port.label).stem
    own = list(sheet.problems)
    reported = {p.where for p in own}
    try:
        sf = parse_study(
            mapping, port.label, path if path is not None else Path(port.label), scheduler
        )
    except InputError as exc:
        moved = []
        for p in exc.problems:
            msg = translate(p, sheet.locs, port.label)
            if _covers(msg.where, reported):  # a consequence of a cell already reported
                continue
            text = msg.text.replace(" — the case file's unit", " — the study file's unit")
            moved.append(InputProblem(msg.where, msg.value, f"{text} (study file: {p.where})"))
        raise InputError(port.label, [*own, *moved]) from None
    if own:
        raise InputError(port.label, own)
    return sf


@dataclass(frozen=True)
class StudyRun:
    """A study run from a workbook: what was read and what came out."""

    study: StudyFile
    result: StudyResult
    results_table: Path


def run_study_workbook(
    port: WorkbookPort,
    path: Path | None = None,
    progress: Callable[[StudyProgress], None] | None = None,
    results: Path | None = None,
    overrides: Mapping[str, Any] | None = None,
    confirm_scheduler: Callable[[str], bool] | None = None,
) -> StudyRun:
    """Read the Study sheet and run the study (resuming from its results table).

    Parameters
    ----------
    port : WorkbookPort
    path : Path, optional
        The workbook file (the results table goes beside it).
    progress : callable, optional
        Called with a :class:`~solver.studies.parametric.StudyProgress` after every case.
    results : Path, optional
        The results table (default ``<workbook>.results.sqlite``).
    overrides : dict, optional
        ``executor``, ``workers``, ``scheduler`` replacing the sheet's Run settings.
    confirm_scheduler : callable, optional
        Asked with the address before ttbi connects to a Dask scheduler named only on the
        Study sheet (Dask exchanges pickled data, docs/reliability.md); True connects.
        Without it, or when it answers False, such a scheduler is refused at its cell and
        nothing runs. A scheduler given in ``overrides`` needs no confirmation.

    Raises
    ------
    InputError
        Input problems (nothing has run).
    """
    sf = read_study(port, path)
    run = sf.run
    o = dict(overrides or {})
    executor = o.get("executor") or run.executor
    workers = run.workers if o.get("workers") is None else int(o["workers"])
    scheduler = o.get("scheduler") or run.scheduler
    if executor == "dask" and not o.get("scheduler"):
        _trusted(port, scheduler, confirm_scheduler)
    table = results or run.results
    if not table.parent.exists():
        raise InputError(
            port.label, [InputProblem("results table", str(table), "a file in an existing folder")]
        )
    try:
        with make_executor(executor, workers, scheduler) as ex:
            result = run_study(
                sf.study, table, ex, progress=progress, retry_failed=run.retry_failed
            )
    except ResultsFileError as exc:  # another file where the results table belongs
        problem = InputProblem(
            "results table",
            str(exc.path),
            f"a ttbi results table or a new file (the file is {exc.problem})",
        )
        raise InputError(port.label, [problem]) from None
    except ResultsLockedError as exc:  # another run holds the table
        problem = InputProblem(
            "results table", str(table), f"{exc}; run the study again when that run has ended"
        )
        raise InputError(port.label, [problem]) from None
    except RuntimeError as exc:  # e.g. a Dask scheduler that does not answer
        where = sc.study_field("in_study_executor").ref
        raise InputError(
            port.label, [InputProblem(f"{where.sheet}!{where.local}", repr(executor), str(exc))]
        ) from None
    return StudyRun(sf, result, table)


def _trusted(port: WorkbookPort, scheduler: str, confirm: Callable[[str], bool] | None) -> None:
    """A scheduler named only on the Study sheet is used once the engineer confirms it."""
    if confirm is not None and confirm(scheduler):
        return
    where = sc.study_field("in_study_scheduler").ref
    problem = InputProblem(
        f"{where.sheet}!{where.local}",
        repr(scheduler),
        "a scheduler you confirm: Dask exchanges pickled data, which can run code on this "
        "machine, so ttbi connects only after the Run-study button's question is answered "
        f"Yes (or `ttbi study WORKBOOK.xlsx --scheduler {scheduler}`; docs/reliability.md)",
    )
    raise InputError(port.label, [problem])
