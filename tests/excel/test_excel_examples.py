"""The shipped example workbooks run headless, and every result sheet holds what the solver
gives when called directly on the converted inputs.

Reference: ``solver.moving_force.check.run_eurocode_check`` on ``convert_inputs(...).case.check``
(a second, independent call; the workbook must show its numbers unchanged), and for the
20 m slab bridge the case file ``examples/slab_bridge_20m.toml`` describing the same bridge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest
from openpyxl import load_workbook
from openpyxl.workbook.workbook import Workbook

from solver.eurocode import resonance_speeds
from solver.moving_force.check import EurocodeCheckResult, run_eurocode_check
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel import writer as wr
from ttbi_excel.excel._refs import cell
from ttbi_excel.excel.app import RunOutcome, run_file
from ttbi_excel.excel.examples import EXAMPLES, EXAMPLES_DIR
from ttbi_excel.excel.ports import OpenpyxlPort
from ttbi_excel.excel.rows import LINE_HEIGHT_PT
from ttbi_excel.excel.template.results import SUMMARY_VERDICT_ROWS
from ttbi_excel.io import tables as rt
from ttbi_excel.io.casefile import load_case

FILES = [e.file for e in EXAMPLES]


@dataclass
class Run:
    outcome: RunOutcome
    direct: EurocodeCheckResult
    wb: Workbook
    port: OpenpyxlPort
    input_unchanged: bool


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Run]:
    tmp = tmp_path_factory.mktemp("examples")
    out: dict[str, Run] = {}
    for name in FILES:
        src = EXAMPLES_DIR / name
        before = src.read_bytes()
        outcome, saved = run_file(src, tmp / name.replace(".xlsx", "_results.xlsx"))
        assert outcome.ok and saved is not None, outcome.messages
        case = outcome.conversion.case
        assert case is not None
        direct = run_eurocode_check(case.check)
        wb = load_workbook(saved)
        out[name] = Run(
            outcome, direct, wb, OpenpyxlPort(wb, saved.name), src.read_bytes() == before
        )
    return out


def _rows(run: Run, block: sc.ResultBlock) -> list[list[Any]]:
    ref = block.ref
    rows = run.port.read(ref.sheet, ref.local)
    return [r for r in rows if any(v is not None for v in r)]


def _same(a: Any, b: Any) -> bool:
    if isinstance(b, float) and math.isnan(b):
        return a is None
    if isinstance(b, float | int | np.floating) and not isinstance(b, bool):
        return a is not None and math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-12)
    return bool(a == b)


@pytest.mark.parametrize("name", FILES)
def test_summary_matches_the_solver(runs: dict[str, Run], name: str) -> None:
    """Each check: value, limit, utilisation, PASS/FAIL, provisional, governing train,
    speed and position as the solver computes them directly."""
    run = runs[name]
    rows = _rows(run, sc.CHECKS)
    table = rt.checks_table(run.direct)
    assert len(rows) == len(table) >= 4
    for got, want in zip(rows, table.to_dict("records"), strict=True):
        expect = [
            want["check"],
            want["span"],
            want["value"],
            want["limit"],
            want["unit"],
            want["utilisation"],
            want["result"],
            "yes" if want["provisional"] else None,
            want["train"],
            want["speed_kmh"],
            want["position_m"],
            want["clause"],
        ]
        for g, w in zip(got[:12], expect, strict=True):
            assert _same(g, w), (name, got, expect)
    verdicts = {r[6] for r in rows}
    assert verdicts <= {"PASS", "FAIL"}
    assert run.outcome.passed == run.direct.passed


@pytest.mark.parametrize("name", FILES)
def test_other_summary_tables_match(runs: dict[str, Run], name: str) -> None:
    """φ'dyn per train, Figure 6.10 frequency band, modes."""
    run, d = runs[name], runs[name].direct
    phi = _rows(run, sc.DYNAMIC_FACTORS)
    assert [r[0] for r in phi] == [f.train for f in d.dynamic_factors]
    for r, f in zip(phi, d.dynamic_factors, strict=True):
        assert _same(r[1], f.phi_dyn) and _same(r[2], ms_to_kmh(f.speed))
    freq = _rows(run, sc.FREQUENCY_LIMITS)
    assert [r[0] for r in freq] == [f.span for f in d.frequency_limits]
    for r, f in zip(freq, d.frequency_limits, strict=True):
        assert _same(r[2], f.n0) and _same(r[3], f.n0_lower) and _same(r[4], f.n0_upper)
    modes = _rows(run, sc.MODES)
    assert len(modes) == d.basis.n_modes
    for r, f, z in zip(modes, d.basis.frequencies, d.basis.damping, strict=True):
        assert _same(r[1], f) and _same(r[3], 100 * z)


@pytest.mark.parametrize("name", FILES)
def test_design_load_effects_match(runs: dict[str, Run], name: str) -> None:
    """The Summary's design load effects: per span and effect, Φ·LM71, φ'dyn and the design
    value in kN m / kN as the solver computes them directly (EN 1991-2 6.4.6.5(3)); the
    three-span continuous deck has hogging moments, the single spans do not."""
    run, d = runs[name], runs[name].direct
    rows = _rows(run, sc.DESIGN_LOAD_EFFECTS)
    assert len(rows) == len(d.design_load_effects) >= 2
    for r, e in zip(rows, d.design_load_effects, strict=True):
        assert r[0] == e.span and r[1] == e.effect
        assert r[2] == ("kN m" if e.unit == "N m" else "kN")
        assert _same(r[3], e.lm71 * 1e-3) and _same(r[10], e.phi_dyn)
        assert _same(r[15], e.design_value * 1e-3)
        assert r[14] == ("dynamic" if e.governing == "dynamic" else "Φ·LM71")
    hogging = any(e.effect == "hogging moment" for e in d.design_load_effects)
    assert hogging == (d.input.bridge.n_spans > 1 and d.input.bridge.continuous)


@pytest.mark.parametrize("name", FILES)
def test_span_peaks_match(runs: dict[str, Run], name: str) -> None:
    """The Summary's largest deck acceleration [m/s²] and displacement [mm] of each span, with
    the governing train, speed and position, as the solver computes them directly."""
    run, d = runs[name], runs[name].direct
    rows = _rows(run, sc.SPAN_PEAKS)
    assert len(rows) == len(d.span_peaks) == 2 * d.input.bridge.n_spans
    for r, p in zip(rows, d.span_peaks, strict=True):
        scale = 1e3 if p.unit == "m" else 1.0
        assert r[0] == p.span and r[1] == p.quantity and _same(r[2], p.value * scale)
        assert r[6] == p.train and _same(r[8], p.position)
        assert r[7] == pytest.approx(ms_to_kmh(p.speed), abs=1e-6)  # km/h to 6 decimals


@pytest.mark.parametrize("name", FILES)
def test_envelopes_match(runs: dict[str, Run], name: str) -> None:
    """Per train: every speed run, and its largest deck acceleration and displacement."""
    run, sw = runs[name], runs[name].direct.sweep
    names = run.port.read(sc.ENV_TRAINS.sheet, sc.ENV_TRAINS.ref.local)[0]
    data = _rows(run, sc.ENVELOPE)
    for i, train in enumerate(sw.train_names):
        assert names[3 * i] == train
        ks = np.flatnonzero(sw.computed[i])
        col = [r[3 * i : 3 * i + 3] for r in data if r[3 * i] is not None]
        assert len(col) == ks.size
        acc = np.nanmax(sw.max_acceleration[i, ks], axis=1)
        dis = np.nanmax(sw.max_displacement[i, ks], axis=1) * 1e3
        assert np.allclose([c[0] for c in col], sw.speeds[ks] * 3.6, rtol=1e-12)
        assert np.allclose([c[1] for c in col], acc, rtol=1e-12)
        assert np.allclose([c[2] for c in col], dis, rtol=1e-12)
    acc_check = next(c for c in run.direct.checks if c.key == "deck_acceleration")
    line = _rows(run, sc.ACC_LIMIT_LINE)
    assert [r[1] for r in line] == [acc_check.limit, acc_check.limit]
    assert len(_rows(run, sc.DISP_LIMIT_LINE)) > 0


@pytest.mark.parametrize("name", FILES)
def test_written_values_carry_their_columns_number_format(runs: dict[str, Run], name: str) -> None:
    """Every number and text a run writes into a result block has its column's number format
    (the schema's), and the block's unused rows hold no cells: the template leaves the
    bodies unformatted and the writer formats what it writes."""
    wb = runs[name].wb
    formats = sc.block_formats()
    checked = 0
    for b in sc.RESULT_BLOCKS:
        ws = wb[b.sheet]
        for (r, c), x in ws._cells.items():
            if not (b.row <= r < b.row + b.n_rows and b.col <= c < b.col + b.n_cols):
                continue
            if x.value is None:
                assert x.number_format == "General", (b.name, x.coordinate)
                continue
            assert x.number_format == formats[b.name][c - b.col], (b.name, x.coordinate)
            checked += formats[b.name][c - b.col] != "General"
    assert checked > 1000


def test_inputs_byte_identical(runs: dict[str, Run]) -> None:
    """ttbi run never writes the input workbook."""
    assert all(r.input_unchanged for r in runs.values())


def test_log_sheet(runs: dict[str, Run]) -> None:
    """Log: run time, versions, seeds, warnings and an echo of every input read."""
    run = runs[FILES[0]]
    rows = _rows(run, sc.LOG)
    items = {(r[0], r[1]): r[2] for r in rows}
    assert items[("Run", "run time")] > 0
    for pkg in ("ttbi", "python", "numpy", "scipy", "openpyxl", "xlwings", "template"):
        assert ("Versions", pkg) in items
    assert ("Seeds", "moving force") in items and ("Seeds", "interaction profiles") in items
    logged = " | ".join(str(r[2]) for r in rows if r[0] == "Message")
    assert run.outcome.messages and all(m.text in logged for m in run.outcome.messages)
    assert "PROVISIONAL" not in logged  # no built-in Figure A2.3 curve is provisional
    echoed = {str(r[1]).split(" ")[0] for r in rows if r[0] == "Input"}
    for f in sc.INPUT_FIELDS:
        if f.default is not None:
            assert f"{f.sheet}!{f.ref.local}" in echoed, f.name
    case_lines = [r[0] for r in _rows(run, sc.CASE_TEXT)]
    assert "[bridge]" in case_lines


def test_report_sheet(runs: dict[str, Run]) -> None:
    """The printable Report: title, facts, checks, header with project, date and version."""
    run = runs[FILES[1]]
    case = run.outcome.conversion.case
    assert case is not None
    title = _rows(run, sc.REPORT_TITLE)
    assert case.name in title[0][0]
    checks = _rows(run, sc.REPORT_CHECKS)
    assert [r[0] for r in checks] == [c.name for c in run.direct.checks]
    header = run.wb[sc.SHEET_REPORT].oddHeader
    assert case.name in header.left.text
    assert "ttbi" in header.right.text and header.right.text[:4].isdigit()
    assert run.wb.properties.title == f"ttbi results — {case.name}"


def test_report_sections_match_the_solver(runs: dict[str, Run]) -> None:
    """Issue 12: the Report's input per span, modes, resonance speeds, check clauses and
    design load effects of the three-span example hold the solver's numbers, converted
    to the workbook's units once.

    Reference: ``run_eurocode_check`` called directly on the converted inputs, the section
    properties of ``solver.model.sections`` and ``resonance_speeds`` (EN 1991-2 6.4.6.2)."""
    run = runs["three_span_continuous.xlsx"]
    direct, case = run.direct, run.outcome.conversion.case
    assert case is not None
    title = {r[0]: r[1] for r in _rows(run, sc.REPORT_TITLE_BLOCK)}
    assert title["Project"] == case.name and title["Reference"] == "ttbi example 3"
    assert set(title) == {"Project", "Structure", "Reference", "Revision", "Author"} | {
        "Checker",
        "Date",
    }
    spans = _rows(run, sc.REPORT_SPANS)
    assert len(spans) == direct.input.bridge.n_spans == len(case.sections)
    for i, (r, span, sec) in enumerate(
        zip(spans, direct.input.bridge.spans, case.sections, strict=True)
    ):
        props = sec.properties()
        assert r[0] == f"span {i + 1}: slab" and r[1] == span.length
        assert props.E is not None
        assert r[2] == pytest.approx(props.E / 1e9, rel=1e-12)
        assert r[3] == pytest.approx(span.segments[0].EI / 1e9, rel=1e-12)
        assert r[4] == pytest.approx(span.segments[0].mass / 1e3, rel=1e-12)
        assert r[5] + r[6] == pytest.approx(r[4], rel=1e-12)
        assert r[7] == pytest.approx(direct.input.bridge.damping * 100, rel=1e-12)
        assert r[8] == 1.6 and r[9] == 2 and r[11] == "rigid; rigid"
    modes = _rows(run, sc.REPORT_MODES)
    f = direct.basis.frequencies
    assert [r[1] for r in modes] == pytest.approx(list(f[: len(modes)]), rel=1e-12)
    decisions = {r[0]: r[1] for r in _rows(run, sc.REPORT_DECISIONS)}
    assert decisions["Figure 6.9 (dynamic analysis)"] == rt.decision_text(direct)
    assert "span 3: n0" in decisions["Figure 6.10 (n0 band)"]
    res = _rows(run, sc.REPORT_RESONANCE)
    trains = [t for t in direct.input.trains if t.coach_length is not None]
    assert [r[0] for r in res] == [t.name for t in trains]
    for r, t in zip(res, trains, strict=True):
        assert t.coach_length is not None
        want = [
            ms_to_kmh(float(resonance_speeds(float(f[j - 1]), t.coach_length, i)[i - 1]))
            for j, i in ((1, 1), (1, 2), (1, 3), (2, 1), (3, 1))
        ]
        assert r[2:7] == pytest.approx(want, rel=1e-12)
        assert r[2] == pytest.approx(3.6 * f[0] * t.coach_length, rel=1e-12)
    notes = _rows(run, sc.REPORT_CHECK_NOTES)
    assert [r[0] for r in notes] == [c.clause for c in direct.checks]
    assert [r[1] for r in notes] == [c.note for c in direct.checks]
    assert [r[2] for r in notes] == [c.status for c in direct.checks]
    design = _rows(run, sc.REPORT_DESIGN)
    assert len(design) == len(direct.design_load_effects)
    for r, e in zip(design, rt.design_load_effects_table(direct).itertuples(), strict=True):
        assert r[0] == f"span {e.span}: {e.effect}" and r[5] == pytest.approx(e.design_value)
    interaction = _rows(run, sc.REPORT_INTERACTION)
    assert interaction == [[wr.INTERACTION_NOT_REQUESTED, *[None] * 7]]


def test_report_verdict_and_provisional_rows(runs: dict[str, Run]) -> None:
    """The Report's verdict line and Result column read as the colour rules expect: the
    verdict begins with PASS or FAIL, a provisional check's result is ``PASS *`` or
    ``FAIL *``, and the Summary's verdict lines sit in the rows the template colours
    (tests/excel/test_excel_template.py checks that all of them are coloured)."""
    for run in runs.values():
        facts = _rows(run, sc.REPORT_INFO)
        assert facts[0][0] == "Verdict"
        assert facts[0][1].startswith("PASS" if run.direct.passed else "FAIL")
        info = [r[0] for r in _rows(run, sc.SUMMARY_INFO)]
        verdicts = tuple(i for i, item in enumerate(info) if item.startswith("Verdict"))
        assert verdicts == SUMMARY_VERDICT_ROWS  # the rows the template colours
        got = [r[sc.CHECK_RESULT_COL] for r in _rows(run, sc.REPORT_CHECKS)]
        want = [
            ("PASS" if c.passed else "FAIL") + (" *" if c.provisional else "")
            for c in run.direct.checks
        ]
        assert got == want


def test_wrapped_notes_get_their_rows_height(runs: dict[str, Run]) -> None:
    """A results workbook written through a file port gives each Report row whose note
    wraps the height of its lines (LibreOffice would otherwise print it over the next
    row), and leaves the empty rows of the checks block at the default height."""
    run = runs["three_span_continuous.xlsx"]
    ws = run.wb[sc.SHEET_REPORT]
    notes = _rows(run, sc.REPORT_CHECK_NOTES)
    width = ws.column_dimensions[cell(1, sc.REPORT_CHECK_NOTES.col + 1)[:-1]].width
    for i, r in enumerate(notes):
        height = ws.row_dimensions[sc.REPORT_CHECKS.row + i].height
        if len(r[1]) > 1.2 * width:  # the note needs a second line
            assert height is not None and height >= 2 * LINE_HEIGHT_PT, (i, r[1])
    assert ws.row_dimensions[sc.REPORT_CHECKS.ref.last_row].height is None


def test_slab_example_is_the_case_file_bridge(runs: dict[str, Run]) -> None:
    """examples/slab_bridge_20m.xlsx describes the bridge of slab_bridge_20m.toml: both
    convert to the same solver input."""
    case = runs["slab_bridge_20m.xlsx"].outcome.conversion.case
    assert case is not None
    a, b = case.check, load_case(EXAMPLES_DIR / "slab_bridge_20m.toml").check
    assert a.bridge.spans == b.bridge.spans and a.bridge.damping == b.bridge.damping
    assert a.bridge.continuous == b.bridge.continuous
    assert a.speeds == b.speeds and a.line_speed == b.line_speed
    assert [t.name for t in a.trains] == [t.name for t in b.trains]
    assert (a.track, a.comfort_level) == (b.track, b.comfort_level)


def test_interaction_not_requested(runs: dict[str, Run]) -> None:
    """Moving-force method: the Interaction sheet says 'not requested' and holds no index,
    the Summary lists no interaction check and says so, the Log keeps the (unused) seed.
    Runs with the interaction analysis: tests/test_excel_interaction.py."""
    run = runs[FILES[0]]
    status = run.port.read(sc.INTERACTION_STATUS.sheet, sc.INTERACTION_STATUS.local)[0][0]
    assert status == wr.INTERACTION_NOT_REQUESTED
    assert _rows(run, sc.INTERACTION) == []
    assert wr.interaction_blocks(run.outcome.conversion) == (wr.INTERACTION_NOT_REQUESTED, [])
    assert [r[0] for r in _rows(run, sc.CHECKS)] == [c.name for c in run.direct.checks]
    info = {r[0]: r[1] for r in _rows(run, sc.SUMMARY_INFO)}
    assert info["Verdict (interaction)"] == wr.INTERACTION_NOT_REQUESTED
    assert run.outcome.interaction is None
    log = {(r[0], r[1]): r[3] for r in _rows(run, sc.LOG)}
    assert "not used" in log[("Seeds", "interaction profiles")]
