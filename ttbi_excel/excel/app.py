"""Run a workbook: read → validate → solve → write, identical for every port.

:func:`run_workbook` is what the live Excel button (an ``XlwingsPort``) and the headless
command (``ttbi run``, an :class:`~ttbi_excel.excel.ports.OpenpyxlPort`) both call. It never
writes an input cell. With input problems it writes only the Messages area (every problem
with its ``Sheet!Cell``) and returns them; otherwise it computes every result block in
memory first and then writes the result sheets, the Messages and the status. When anything
fails while computing, only the Messages and the status are written (the result sheets keep
the previous run's results, which the Summary then flags as not belonging to the inputs).

Analysis ▸ Method:

- *Eurocode moving force*: the HSLM moving-force check;
- *Both*: the check, then the interaction study of its critical HSLM-A train (the train of
  the deciding limit, :func:`solver.design.rules.critical_train`), through the design
  service (:func:`solver.design.service.run_design`); the Summary holds the checks of both;
- *Interaction*: the same two runs — the moving-force check is what finds the critical
  train (it takes seconds, the study minutes), and it gives the Modes and Envelopes sheets —
  but the Summary's checks and verdict are the interaction checks only.

:func:`run_file` wraps it for files: the results go to a new workbook (``IN_results.xlsx``
by default), saved through a temporary file and a rename, so the input file stays
byte-identical and a crash never leaves a half-written workbook.
"""

from __future__ import annotations

import logging
import platform
import time
from collections.abc import Mapping
from dataclasses import dataclass, replace
from datetime import datetime
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Literal

import numpy as np

from solver.design.rules import hslm_a_number
from solver.design.service import run_design
from solver.interaction.study import InteractionStudy
from solver.limits import WorkLimitError
from solver.moving_force.check import EurocodeCheckResult
from solver.moving_force.solver import ProgressCallback
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel import writer as wr
from ttbi_excel.excel.convert import Conversion, Message, convert_inputs
from ttbi_excel.excel.ports import OpenpyxlPort, WorkbookPort
from ttbi_excel.excel.reader import (
    declared_version,
    older_template,
    read_inputs,
    resolve_names,
    ttbi_sheets_problem,
)
from ttbi_excel.excel.template.charts import hide_empty_series
from ttbi_excel.excel.template.results import spans_print_area
from ttbi_excel.io.errors import InputError, InputProblem
from ttbi_excel.io.outputs import check_output_file, write_error

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RunOutcome:
    """What a run did.

    Attributes
    ----------
    status : {"ok", "input_error"}
    messages : tuple of Message
        Everything written to the Messages sheet (errors first).
    conversion : Conversion
        The inputs as read and converted (the case mapping, locations, settings).
    result : EurocodeCheckResult or None
        The moving-force check; None on input errors.
    run_time : float
        Wall time [s].
    status_text : str
        The text written into the status cell.
    interaction : InteractionRun or None
        The interaction study and its checks (Limits sheet limits); None when the method
        does not ask for it, or on input errors.
    written : bool
        Anything was written into the workbook (False for a workbook that is no ttbi
        workbook, or has neither Messages nor status: then it must not be saved).
    """

    status: Literal["ok", "input_error"]
    messages: tuple[Message, ...]
    conversion: Conversion
    result: EurocodeCheckResult | None
    run_time: float
    status_text: str
    interaction: wr.InteractionRun | None = None
    written: bool = True

    @property
    def ok(self) -> bool:
        """True when the run completed and the results were written."""
        return self.status == "ok"

    @property
    def problems(self) -> list[InputProblem]:
        """The input problems (empty when the run completed)."""
        return [m.problem() for m in self.messages if m.level == "ERROR"]

    @property
    def passed(self) -> bool | None:
        """Verdict of the run's checks (None without results): the moving-force checks, the
        interaction checks (comparisons aside) or both, as Analysis ▸ Method asks."""
        if self.result is None:
            return None
        return run_passed(self.conversion, self.result, self.interaction)

    def raise_for_problems(self, source: str = "workbook") -> None:
        """Raise :class:`InputError` with every input problem, if any."""
        if self.problems:
            raise InputError(source, self.problems)


def run_passed(
    conv: Conversion, result: EurocodeCheckResult, interaction: wr.InteractionRun | None
) -> bool:
    """The verdict Analysis ▸ Method asks for: the moving-force checks, the interaction
    checks (comparisons aside; False when a requested study has no result), or both."""
    ok_inter = interaction is not None and interaction.passed
    if conv.method == sc.METHOD_INTERACTION:
        return ok_inter
    if conv.method == sc.METHOD_BOTH:
        return result.passed and ok_inter
    return result.passed


def versions() -> dict[str, str]:
    """Versions of ttbi, Python and the numerical and workbook libraries."""
    out = {}
    for pkg in ("ttbi", "numpy", "scipy", "pandas", "numba", "openpyxl", "xlwings"):
        try:
            out[pkg] = version(pkg)
        except PackageNotFoundError:
            out[pkg] = "unknown"
    out["python"] = platform.python_version()
    return out


def _output_names(declared: str | None = None) -> tuple[dict[str, sc.Ref], dict[str, str]]:
    """The result blocks and cells a workbook of template version ``declared`` must have
    (those added after its version are left out)."""
    wanted = {b.name: b.ref for b in sc.RESULT_BLOCKS if not older_template(declared, b.since)}
    wanted.update(sc.RESULT_CELLS)
    what = {n: f"the result block {n}" for n in wanted}
    return wanted, what


def _newer_blocks_note(
    blocks: Mapping[str, object], available: set[str], declared: str | None
) -> list[Message]:
    """A NOTE naming the result blocks a workbook of an older template has no room for."""
    newer = [b.name for b in sc.RESULT_BLOCKS if b.name in blocks and b.name not in available]
    if not newer:
        return []
    return [
        Message(
            "NOTE",
            "",
            "",
            f"this workbook's template ({declared}) has no room for {', '.join(newer)} (added "
            f"in later templates): those results are in `ttbi check` and a fresh template of "
            f"this ttbi ({sc.TEMPLATE_VERSION}); copy the inputs into one to see them here",
        )
    ]


def _write_messages(
    port: WorkbookPort, messages: list[Message], status: str, available: set[str]
) -> bool:
    """Write the Messages area and the status cell (those of them the workbook has); True
    when anything was written."""
    rows = wr.message_rows(messages)
    cap = sc.MESSAGES.n_rows
    if len(rows) > cap:
        more = len(rows) - (cap - 1)
        rows = [*rows[: cap - 1], ["INFO", "", "", f"… {more} more messages (see the CLI)", ""]]
    blocks = {sc.MESSAGES.name: rows} if sc.MESSAGES.name in available else {}
    cells = {sc.STATUS_NAME: status} if sc.STATUS_NAME in available else {}
    wr.write_blocks(port, blocks, cells)
    return bool(blocks or cells)


def _labelled(
    progress: ProgressCallback | None, port: WorkbookPort, label: str
) -> ProgressCallback | None:
    """The progress callback of one stage of the run, labelled.

    ``progress`` is called as it is; a port with a status bar (a ``status(text)`` method:
    the live Excel port) also shows ``ttbi: <label> — passages n of N (p %)`` there.
    """
    status = getattr(port, "status", None)
    if not callable(status):
        return progress

    def report(done: int, total: int) -> None:
        if progress is not None:
            progress(done, total)
        pct = int(100 * done / total) if total else 100
        status(f"ttbi: {label} — passages {done} of {total} ({pct} %)")

    return report


def _status_text(
    conv: Conversion,
    result: EurocodeCheckResult,
    interaction: wr.InteractionRun | None,
    passed: bool,
) -> str:
    """``OK — PASS`` / ``OK — FAIL (what fails)`` of a completed run."""
    fails = []
    n_mf = sum(not c.passed for c in result.checks)
    if conv.method != sc.METHOD_INTERACTION and n_mf:
        fails.append(f"{n_mf} of {len(result.checks)} moving-force checks fail")
    if interaction is not None:
        main = [c for c in interaction.checks if not wr.is_comparison(c)]
        n_int = sum(not c.passed for c in main)
        if n_int:
            fails.append(f"{n_int} of {len(main)} interaction checks fail")
    verdict = "PASS" if passed else "FAIL"
    return f"OK — {verdict}" + (f" ({'; '.join(fails)})" if fails else "")


def run_workbook(port: WorkbookPort, progress: ProgressCallback | None = None) -> RunOutcome:
    """Read, check, solve and write one workbook.

    Parameters
    ----------
    port : WorkbookPort
        The workbook (file or live Excel).
    progress : callable, optional
        ``progress(done, total)`` in train passages: first the moving-force passages, then
        (when the method asks for it) the interaction passages, counted from 0 again. A port
        with a status bar (``port.status(text)``) shows the interaction stage labelled.

    Returns
    -------
    RunOutcome
        With ``status == "input_error"`` only the Messages area was written and
        ``problems`` lists every problem with its ``Sheet!Cell``.
    """
    t0 = time.perf_counter()
    started = datetime.now()
    inp = read_inputs(port)
    declared = declared_version(port)
    wanted, what = _output_names(declared)
    foreign = ttbi_sheets_problem(port)  # another workbook: nothing of it is written
    found_out, out_problems, _ = (
        ({}, [], set()) if foreign is not None else resolve_names(port, wanted, what)
    )
    conv = convert_inputs(inp)
    errors = conv.errors + [
        Message("ERROR", p.where, p.value, f"{p.expected} (needed to write the results)")
        for p in out_problems
    ]
    available = set(found_out)
    if errors:
        others = [m for m in conv.messages if m.level != "ERROR"]
        n = len(errors)
        status = (
            f"INPUT PROBLEMS — {n} problem{'s' if n != 1 else ''} listed below; no results "
            f"written ({started:%Y-%m-%d %H:%M})"
        )
        msgs = [*errors, *others]
        written = _write_messages(port, msgs, status, available)
        return RunOutcome(
            "input_error",
            tuple(msgs),
            conv,
            None,
            time.perf_counter() - t0,
            status,
            written=written,
        )
    case = conv.case
    assert case is not None
    messages = list(conv.messages)
    requested = conv.interaction is not None and conv.interaction.requested
    interaction: wr.InteractionRun | None = None
    try:
        # everything is computed in memory first: a failure writes only the Messages
        design_case = case.design() if requested else replace(case.design(), interaction=None)

        def interaction_progress(train: int) -> ProgressCallback | None:
            return _labelled(progress, port, f"interaction HSLM-A{train}")

        def log_study(study: InteractionStudy) -> InteractionStudy:
            log.info(
                "interaction study: HSLM-A%s, %d speeds, %d realisations",
                study.train,
                len(study.speeds),
                study.n_realisations,
            )
            return study

        design = run_design(
            design_case,
            progress=progress,
            interaction_progress=interaction_progress,
            prepare=log_study,
        )
        result = design.check
        messages += [Message("WARNING", "", "", w) for w in result.warnings]
        if design.interaction is not None:
            name = f"HSLM-A{design.train}"
            acc = max(
                float(np.nanmax(result.sweep.max_acceleration[i]))
                for i, t in enumerate(result.sweep.train_names)
                if hslm_a_number(str(t)) == design.train
            )
            messages.append(
                Message(
                    "NOTE",
                    "",
                    "",
                    f"interaction train {name}: the critical HSLM-A train of the "
                    f"moving-force check (the train of its deciding limit; its largest deck "
                    f"acceleration {acc:.3f} m/s²)",
                )
            )
            interaction = wr.InteractionRun(design.interaction, design.interaction_checks)
            messages += [
                Message("WARNING", sc.SHEET_INTERACTION, "", w)
                for w in wr.interaction_warnings(interaction)
            ]
        info = wr.RunInfo(started, time.perf_counter() - t0, port.label, versions())
        env_warnings = wr.envelope_rows(result)[2]
        messages += [Message("WARNING", str(sc.ENVELOPE.ref.sheet), "", w) for w in env_warnings]
        notes = [m.text for m in messages if m.level in ("WARNING", "NOTE")]
        blocks, cells, _ = wr.result_blocks(conv, result, info, messages, notes, interaction)
    except WorkLimitError as exc:
        # the inputs ask for more work than solver.limits allows (a unit slip, as a rule)
        problem = Message(
            "ERROR", sc.SHEET_BRIDGE, "(analysis too large to run)", f"a smaller analysis: {exc}"
        )
        status = (
            f"INPUT PROBLEMS — 1 problem listed below: the analysis is too large to run; no "
            f"results written ({started:%Y-%m-%d %H:%M})"
        )
        msgs = [problem, *(m for m in messages if m.level != "ERROR")]
        written = _write_messages(port, msgs, status, available)
        return RunOutcome(
            "input_error",
            tuple(msgs),
            conv,
            None,
            time.perf_counter() - t0,
            status,
            written=written,
        )
    except Exception as exc:
        status = f"FAILED — internal error: {type(exc).__name__}: {exc}"
        _write_messages(port, [*messages, Message("ERROR", "", "", status)], status, available)
        raise
    messages += _newer_blocks_note(blocks, available, declared)
    blocks = {k: v for k, v in blocks.items() if k in available}
    cut = wr.write_blocks(port, blocks, cells)
    for name in cut:
        messages.append(
            Message(
                "WARNING", name, "", "the block is full: further rows are not shown in the workbook"
            )
        )
    port.set_page_header(
        sc.SHEET_REPORT,
        wr.header_text(f"ttbi — {case.name}"),
        wr.header_text(conv.report.get("reference", "")),
        wr.header_text(f"{info.stamp} · ttbi {info.ttbi}"),
    )
    fit_rows = getattr(port, "fit_rows", None)  # a file port: rows for the wrapped notes
    if callable(fit_rows):
        for sheet in (sc.SHEET_REPORT, sc.SHEET_SUMMARY):
            fit_rows(sheet)
    passed = run_passed(conv, result, interaction)
    status = (
        _status_text(conv, result, interaction, passed)
        + f"; run {info.stamp}, {info.run_time:.1f} s; results on the Summary sheet"
    )
    _write_messages(port, messages, status, available)
    return RunOutcome(
        "ok", tuple(messages), conv, result, time.perf_counter() - t0, status, interaction
    )


def results_path(src: str | Path) -> Path:
    """Default output of ``ttbi run IN.xlsx``: ``IN_results.xlsx`` next to the input."""
    p = Path(src)
    return p.with_name(f"{p.stem}_results{p.suffix}")


def check_results_path(
    src: str | Path, dst: str | Path | None = None, *, in_place: bool = False, option: str = "-o"
) -> Path:
    """Where the results of ``src`` go, checked before the run (a run can take minutes).

    An existing results file is replaced (a run after changing the inputs replaces its
    results); refused are: another extension than the input's (an ``.xlsx`` stays ``.xlsx``,
    an ``.xlsm`` ``.xlsm``: openpyxl writes the format it read), an existing folder, the
    input itself (unless ``in_place``), a read-only file, a folder that cannot be written.

    Parameters
    ----------
    src : path
        The input workbook.
    dst : path, optional
        The results workbook (default :func:`results_path`).
    in_place : bool
        The results go into ``src``.
    option : str
        The option named in messages (the CLI's ``-o``).

    Returns
    -------
    Path

    Raises
    ------
    InputError
        One problem naming the option and the path.
    """
    src = Path(src)
    if in_place:
        return check_output_file(src, "--in-place", (src.suffix.lower(),))
    target = Path(dst) if dst is not None else results_path(src)
    shown = option if dst is not None else f"{option} (default)"
    return check_output_file(
        target,
        shown,
        (src.suffix.lower(),),
        inputs=(src,),
        input_hint="use --in-place to write into the input workbook",
        suffix_hint=(
            ", the input's format (the results are a workbook; ttbi report RESULTS.xlsx "
            "--csv DIR writes its tables as CSV)"
        ),
    )


def run_file(
    src: str | Path,
    dst: str | Path | None = None,
    *,
    in_place: bool = False,
    progress: ProgressCallback | None = None,
) -> tuple[RunOutcome, Path | None]:
    """Run a workbook file and save the results.

    Parameters
    ----------
    src : path
        The input workbook; never written unless ``in_place``.
    dst : path, optional
        Where to save the results (default :func:`results_path`).
    in_place : bool
        Write the results (or, on input problems, the Messages) into ``src``.
    progress : callable, optional

    Returns
    -------
    outcome : RunOutcome
    saved : Path or None
        The file written (None when nothing was written: input problems, not in place).

    Raises
    ------
    InputError
        The input file is not a readable workbook, or the output cannot be written (checked
        before the run, :func:`check_results_path`, and when saving: a full disk): one
        problem naming the file.
    """
    src = Path(src)
    port = OpenpyxlPort.open(src)
    target = check_results_path(src, dst, in_place=in_place)
    outcome = run_workbook(port, progress)
    if outcome.ok and outcome.conversion.case is not None:
        port.wb.properties.title = f"ttbi results — {outcome.conversion.case.name}"
    if outcome.ok:
        hide_empty_series(port.wb)  # no legend entry for a train, span or mode not there
        if outcome.result is not None and sc.SHEET_SPANS in port.wb.sheetnames:
            n_spans = outcome.result.input.bridge.n_spans
            port.wb[sc.SHEET_SPANS].print_area = spans_print_area(n_spans)
    if outcome.ok or (in_place and outcome.written):
        try:
            return outcome, port.save(target)
        except OSError as exc:
            option = "--in-place" if in_place else "-o" if dst is not None else "-o (default)"
            raise write_error(target, option, exc) from None
    return outcome, None
