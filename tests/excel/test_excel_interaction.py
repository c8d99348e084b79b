"""The interaction analysis from a workbook (issue 4 item 2, "interaction indices against
speed"; Analysis ▸ Method, realisations, track quality, seed, interaction speeds).

One small study runs through ``run_file`` (the OpenpyxlPort): the 20 m slab example with
Method = Both, two HSLM-A trains, one realisation and two interaction speeds, all set
through the workbook's own inputs. References:

- the solver called directly on the converted input — ``convert.interaction_study`` of
  ``convert_inputs`` of the input file, for the critical train of a second moving-force
  check, run by ``solver.interaction.study.run_interaction_study`` (restricted to the first speed to
  keep the test short: each speed's passages are independent and the profiles depend on
  the seed only, so the same seed must give the same numbers);
- ``InteractionStudyResult.checks`` (what ``ttbi check`` reports) for the Summary rows.

The other tests reuse that result through a monkeypatched study (labelled progress,
Method = Interaction, a failing study) or stop at the inputs (bad values named by cell).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import pytest
from openpyxl import load_workbook

from solver.design.rules import critical_hslm_train
from solver.eurocode.en1990_a2 import COMFORT_LEVELS
from solver.interaction.study import InteractionStudyResult, run_interaction_study
from solver.moving_force.check import run_eurocode_check
from solver.units import ms_to_kmh
from ttbi_excel.excel import report
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel import writer as wr
from ttbi_excel.excel.app import RunOutcome, run_file, run_workbook
from ttbi_excel.excel.convert import Conversion, convert_inputs, interaction_study
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort
from ttbi_excel.excel.reader import read_inputs

SMALL = {
    "in_method": sc.METHOD_BOTH,
    "in_speed_step": 20.0,  # a coarse moving-force grid: the check takes a second
    "in_realisations": 1,
    "in_int_speed_min": 300.0,
    "in_int_speed_max": 320.0,
    "in_int_speed_step": 20.0,  # two interaction speeds
}
TRAINS = {"in_trains": [["HSLM-A1"], ["HSLM-A3"]]}


def _where(name: str) -> str:
    f = sc.input_field(name)
    return f"{f.sheet}!{f.ref.local}"


def _rows(port: OpenpyxlPort, block: sc.ResultBlock) -> list[list[Any]]:
    ref = block.ref
    return [r for r in port.read(ref.sheet, ref.local) if any(v is not None for v in r)]


def _cell(port: OpenpyxlPort, ref: sc.Ref) -> Any:
    return port.read(ref.sheet, ref.local)[0][0]


@dataclass
class Study:
    outcome: RunOutcome
    port: OpenpyxlPort  # the results workbook, loaded back
    src: Path
    saved: Path
    input_bytes: bool  # the input file is byte-identical after the run
    conv: Conversion  # a fresh conversion of the input file
    direct: InteractionStudyResult  # run_interaction_study on it, first speed
    progress: list[tuple[int, int]]


@pytest.fixture(scope="module")
def small(tmp_path_factory: pytest.TempPathFactory) -> Study:
    tmp = tmp_path_factory.mktemp("interaction")
    port = build_example(EXAMPLES[0])
    fill_inputs(port, SMALL, TRAINS)
    src = port.save(tmp / "both.xlsx")
    before = src.read_bytes()
    calls: list[tuple[int, int]] = []
    outcome, saved = run_file(
        src, tmp / "both_results.xlsx", progress=lambda d, n: calls.append((d, n))
    )
    assert outcome.ok and saved is not None, outcome.messages
    conv = convert_inputs(read_inputs(OpenpyxlPort.open(src)))
    assert conv.case is not None
    train = critical_hslm_train(run_eurocode_check(conv.case.check))
    study = interaction_study(conv, train)
    direct = run_interaction_study(replace(study, speeds=study.speeds[:1]))
    return Study(
        outcome,
        OpenpyxlPort.open(saved),
        src,
        saved,
        src.read_bytes() == before,
        conv,
        direct,
        calls,
    )


# ----------------------------------------------------------------------------- inputs
def test_workbook_inputs_become_the_study(small: Study) -> None:
    """Method, realisations, track quality, seed and the interaction speeds reach the
    solver's study; the train is the critical HSLM-A train; the Track sheet is the track."""
    assert small.outcome.interaction is not None
    st = small.outcome.interaction.study.study
    assert [round(ms_to_kmh(v), 9) for v in st.speeds] == [300.0, 320.0]
    assert st.n_realisations == 1 and st.seed == 2017
    assert [q.name for q in st.qualities] == ["lower"]
    assert st.references and st.track_length == 400.0
    it = small.conv.interaction
    assert it is not None and it.requested
    assert st.track == it.slab_track()
    check = small.outcome.result
    assert check is not None
    assert st.train == critical_hslm_train(check) and st.vehicle().name.startswith("HSLM-A")
    # the Log's case file says the same ([interaction] of docs/case-file.md)
    text = "\n".join(str(r[0]) for r in _rows(small.port, sc.CASE_TEXT))
    assert "[interaction]" in text and 'train = "critical"' in text
    assert "realisations = 1" in text and "seed = 2017" in text
    assert small.outcome.conversion.case is not None
    inter = small.outcome.conversion.case.interaction
    assert inter is not None and inter.speeds == st.speeds


def test_inputs_never_written(small: Study) -> None:
    """The input file is byte-identical, and every input cell of the results workbook
    holds what the input workbook held."""
    assert small.input_bytes
    src = OpenpyxlPort.open(small.src)
    for f in sc.INPUT_FIELDS:
        assert _cell(small.port, f.ref) == _cell(src, f.ref), f.name


# ----------------------------------------------------------------------------- Interaction sheet
def test_interaction_sheet_equals_the_solver_called_directly(small: Study) -> None:
    """Each speed's row: the bridge envelope, the plain-track and smooth-rail references,
    as the run's study gives them, and — same seed, same numbers — as
    run_interaction_study gives them when called directly on the converted input."""
    rows = _rows(small.port, sc.INTERACTION)
    assert [r[0] for r in rows] == [300.0, 320.0]
    res = small.outcome.interaction
    assert res is not None
    assert small.direct.seeds == res.study.seeds
    for study, n in ((res.study, 2), (small.direct, 1)):
        env = {c: wr.interaction_envelope(study, c) for c in ("bridge", "plain track", "smooth")}
        for r in rows[:n]:
            v = r[0]
            b, p, s = (env[c].loc[v] for c in ("bridge", "plain track", "smooth"))
            want = [
                b.delta_q_filtered,
                b.delta_q_unfiltered,
                1e3 * b.contact_loss_duration,
                b.car_body_acceleration,
                b.deck_acceleration,
                1e3 * b.deck_displacement,
                p.delta_q_filtered,
                p.delta_q_unfiltered,
                1e3 * p.contact_loss_duration,
                p.car_body_acceleration,
                s.delta_q_filtered,
                s.delta_q_unfiltered,
                1e3 * s.contact_loss_duration,
                s.car_body_acceleration,
                s.deck_acceleration,
                1e3 * s.deck_displacement,
            ]
            got = [r[1], r[3], r[5], r[7], r[9], r[11], *r[12:22]]
            for g, w in zip(got, want, strict=True):
                assert g == pytest.approx(float(w), rel=1e-12, abs=1e-15)
    # passages behind the envelope: one per case and profile and speed
    assert len(res.study.passages) == 2 * (2 * 1 + 1)


def test_interaction_sheet_limits_units_and_charts(small: Study) -> None:
    """Every column header carries its unit; the limit columns hold the Limits sheet's
    limits on every row (the charts' limit lines); each Interaction chart draws from the
    block's written columns, its last series the dashed limit line."""
    for h in sc.INTERACTION.headers:
        assert h.endswith(("[km/h]", "[-]", "[ms]", "[m/s²]", "[mm]")), h
    rows = _rows(small.port, sc.INTERACTION)
    check = small.outcome.result
    assert check is not None
    deck = next(c.limit for c in check.checks if c.key == "deck_acceleration")
    for r in rows:
        assert (r[2], r[4], r[6], r[8], r[10]) == (
            0.6,
            0.8,
            15.0,
            COMFORT_LEVELS["very good"],
            deck,
        )
    ws = load_workbook(small.saved)[sc.SHEET_INTERACTION]
    block = sc.INTERACTION.ref
    specs = [c for c in sc.CHARTS if c.sheet == sc.SHEET_INTERACTION]
    assert len(ws._charts) == len(specs) == 4
    lines = _rows(small.port, sc.CHART_LINES)
    for k, (ch, spec) in enumerate(zip(ws._charts, specs, strict=True)):
        tops = []
        for s, (_, xb, xj, yb, yj, _) in zip(ch.series, spec.series, strict=True):
            if xb == sc.CHART_LINES.name:  # the markers at V and 1.2 V, dotted
                assert s.graphicalProperties.line.prstDash == "sysDot"
                continue
            assert xb == yb == sc.INTERACTION.name
            for ref, j in ((s.xVal.numRef.f, xj), (s.yVal.numRef.f, yj)):
                assert ref.replace("'", "") == block.sub(0, j, block.n_rows, 1).absolute
            assert all(r[yj] is not None for r in rows), (spec.title, yj)
            tops.extend(float(r[yj]) for r in rows)
        assert sum(x[1] == sc.CHART_LINES.name for x in spec.series) == 2
        j = sc.CHART_LINES_INTERACTION_TOP + k
        assert (lines[0][j], lines[1][j]) == (0.0, pytest.approx(max(tops)))
        assert ch.series[-1].graphicalProperties.line.prstDash == "dash"
    status = str(_cell(small.port, sc.INTERACTION_STATUS))
    assert "HSLM-A" in status and "1 realisation" in status and "seed 2017" in status
    assert "2 speeds 300.0–320.0 km/h" in status and "6 passages" in status


# ----------------------------------------------------------------------------- Summary, Report
def test_summary_gains_the_interaction_checks(small: Study) -> None:
    """After the moving-force checks: filtered ΔQ/Q0, contact loss [ms], car-body
    acceleration and the unfiltered ΔQ/Q0 comparison, with value, limit, utilisation,
    PASS/FAIL, governing train and speed as InteractionStudyResult.checks gives them up to
    1.2 × line speed; the comparison is marked and stays out of the verdict."""
    res, check = small.outcome.interaction, small.outcome.result
    assert res is not None and check is not None
    rows = _rows(small.port, sc.CHECKS)
    n_mf = len(check.checks)
    assert [r[0] for r in rows[:n_mf]] == [c.name for c in check.checks]
    case = small.outcome.conversion.case
    assert case is not None
    want = res.study.checks(case.check.comfort_level, max_speed=1.2 * case.check.line_speed)
    got = rows[n_mf:]
    assert [r[0] for r in got] == [c.name for c in want] and len(want) == 4
    for r, c in zip(got, want, strict=True):
        scale, unit = (1e3, "ms") if c.unit == "s" else (1.0, c.unit)
        assert r[2] == pytest.approx(c.value * scale, rel=1e-12, abs=1e-15)
        assert r[3] == pytest.approx(c.limit * scale, rel=1e-12)
        assert r[4] == unit and r[5] == pytest.approx(c.utilisation, rel=1e-12, abs=1e-15)
        assert r[6] == ("PASS" if c.passed else "FAIL")
        assert r[8] == c.train and r[9] == pytest.approx(ms_to_kmh(c.speed), rel=1e-12)
        assert r[11] == c.clause
    comparison = [r for r in got if sc.COMPARISON_MARK in r[0]]
    assert len(comparison) == 1 and wr.COMPARISON_NOTE in comparison[0][12]
    assert [r[4] for r in got] == ["-", "ms", "m/s²", "-"]
    main = [c for c in want if c.role != "comparison"]
    assert small.outcome.passed == (check.passed and all(c.passed for c in main))
    info = {r[0]: r[1] for r in _rows(small.port, sc.SUMMARY_INFO)}
    assert info["Verdict (interaction)"].startswith(
        "PASS" if all(c.passed for c in main) else "FAIL"
    )
    assert "6 passages" in info["Interaction"]
    assert str(_cell(small.port, sc.input_field("in_method").ref)) == sc.METHOD_BOTH
    verdict = "PASS" if small.outcome.passed else "FAIL"
    assert small.outcome.status_text.startswith(f"OK — {verdict}")
    report_rows = _rows(small.port, sc.REPORT_CHECKS)
    assert [r[0] for r in report_rows] == [r[0] for r in rows]


def test_report_interaction_summary(small: Study) -> None:
    """Issue 12: the Report's interaction summary holds each index worst over the study's
    speeds for the bridge and its two references (plain track, smooth rail), the limit,
    the result and the clause of its check.

    Reference: the Interaction sheet's rows of the same run (their maxima over speed) and
    the interaction checks."""
    rows = _rows(small.port, sc.REPORT_INTERACTION)
    inter = _rows(small.port, sc.INTERACTION)
    res = small.outcome.interaction
    assert res is not None and len(rows) == 6
    checks = {c.key: c for c in res.checks}

    def col_max(j: int) -> float:
        return max(float(r[j]) for r in inter if r[j] is not None)

    # (bridge, plain track, smooth rail) columns of the Interaction block per index row
    cols = [(1, 12, 16), (3, 13, 17), (5, 14, 18), (7, 15, 19), (9, None, 20), (11, None, 21)]
    for r, (b, p, sm) in zip(rows, cols, strict=True):
        assert r[2] == pytest.approx(col_max(b), rel=1e-12)
        assert r[4] == pytest.approx(col_max(sm), rel=1e-12)
        assert (r[3] is None) if p is None else r[3] == pytest.approx(col_max(p), rel=1e-12)
    for r, key in zip(rows[:4], ("delta_q_filtered", "delta_q_unfiltered"), strict=False):
        c = checks[key]
        assert r[7] == c.clause and r[6].startswith("PASS" if c.passed else "FAIL")
    assert rows[1][6].endswith("(comparison)")
    assert rows[2][1] == "ms" and rows[2][5] == pytest.approx(15.0)


def test_log_has_the_seeds_and_the_run_time(small: Study) -> None:
    """The Log: master seed, each realisation's seed (as text: it exceeds Excel's 15
    digits), the study's run time and passages, the interaction train."""
    res = small.outcome.interaction
    assert res is not None
    log = {(r[0], r[1]): r[2] for r in _rows(small.port, sc.LOG)}
    assert log[("Seeds", "interaction profiles")] == 2017
    (seed,) = res.study.seeds["lower"]
    assert log[("Seeds", "lower profile 1")] == str(seed)
    assert set(res.study.passages.loc[res.study.passages["case"] == "bridge", "seed"]) == {
        str(seed)
    }
    assert log[("Run", "interaction run time")] == pytest.approx(res.study.elapsed, abs=1e-3)
    assert log[("Run", "interaction run time")] > 0
    assert log[("Run", "interaction passages")] == 6
    assert str(log[("Derived", "interaction train")]).startswith("HSLM-A")


def test_progress_through_the_same_callback(small: Study) -> None:
    """The moving-force passages, then the interaction passages from 0 (reported before the
    first passage, which compiles the kernel on a first run) up to their total."""
    totals = [n for _, n in small.progress]
    assert small.progress[-1] == (6, 6)
    assert totals[0] != 6 and 6 in totals
    assert small.progress[totals.index(6)] == (0, 6)


def test_report_tables_include_the_interaction(small: Study, tmp_path: Path) -> None:
    """``ttbi report --csv`` reads the Interaction block back (units in the headers)."""
    tables = report.report_tables(small.port)
    t = tables["interaction"]
    assert list(t.columns) == list(sc.INTERACTION.headers) and len(t) == 2
    md = report.export_markdown(tables, tmp_path / "r.md")
    assert "## Interaction: running safety and comfort against speed" in md.read_text("utf-8")


# ----------------------------------------------------------------------------- app behaviour
class StatusPort(OpenpyxlPort):
    """An OpenpyxlPort with a status bar, as the live Excel port has."""

    def __init__(self, port: OpenpyxlPort) -> None:
        super().__init__(port.wb, port.label)
        self.statuses: list[str] = []

    def status(self, text: str | None) -> None:
        self.statuses.append(str(text))


def _small_port(**fields: Any) -> OpenpyxlPort:
    port = build_example(EXAMPLES[0])
    fill_inputs(port, {**SMALL, **fields}, TRAINS)
    return port


def _fake_study(result: InteractionStudyResult, seen: list[Any]) -> Any:
    def fake(study: Any, progress: Any = None) -> InteractionStudyResult:
        seen.append(study)
        if progress is not None:
            progress(3, 6)
            progress(6, 6)
        return result

    return fake


def test_interaction_progress_is_labelled(small: Study, monkeypatch: pytest.MonkeyPatch) -> None:
    """A port with a status bar shows the interaction stage by name; the progress callback
    gets the same counts."""
    res = small.outcome.interaction
    assert res is not None
    seen: list[Any] = []
    monkeypatch.setattr("solver.design.service.run_interaction_study", _fake_study(res.study, seen))
    port = StatusPort(_small_port())
    calls: list[tuple[int, int]] = []
    outcome = run_workbook(port, progress=lambda d, n: calls.append((d, n)))
    assert outcome.ok and len(seen) == 1
    name = res.study.study.vehicle().name.split()[0]
    assert port.statuses == [
        f"ttbi: interaction {name} — passages 3 of 6 (50 %)",
        f"ttbi: interaction {name} — passages 6 of 6 (100 %)",
    ]
    assert calls[-2:] == [(3, 6), (6, 6)]


def test_method_interaction_only(small: Study, monkeypatch: pytest.MonkeyPatch) -> None:
    """Method = Interaction: the moving-force check still runs (it finds the critical
    train), but the Summary's checks and the verdict are the interaction checks alone."""
    res = small.outcome.interaction
    assert res is not None
    seen: list[Any] = []
    monkeypatch.setattr("solver.design.service.run_interaction_study", _fake_study(res.study, seen))
    port = _small_port(in_method=sc.METHOD_INTERACTION)
    outcome = run_workbook(port)
    assert outcome.ok and outcome.result is not None and outcome.interaction is not None
    assert seen[0].train == critical_hslm_train(outcome.result)
    rows = _rows(port, sc.CHECKS)
    assert [r[0] for r in rows] == [c.name for c in outcome.interaction.checks]
    assert outcome.passed == outcome.interaction.passed
    info = {r[0]: r[1] for r in _rows(port, sc.SUMMARY_INFO)}
    assert info["Verdict (moving force)"].startswith("information only")
    assert len(_rows(port, sc.ENVELOPE)) > 0  # the check's envelopes stay as information


def test_limits_sheet_limits_are_used(small: Study, monkeypatch: pytest.MonkeyPatch) -> None:
    """Edited running-safety limits replace the defaults in the checks and the limit
    lines (value and governing speed unchanged)."""
    res = small.outcome.interaction
    assert res is not None
    monkeypatch.setattr("solver.design.service.run_interaction_study", _fake_study(res.study, []))
    port = _small_port(in_lim_unloading=0.1, in_lim_contact_loss=20.0, in_lim_carbody=0.5)
    outcome = run_workbook(port)
    assert outcome.ok and outcome.interaction is not None
    by = {c.name: c for c in outcome.interaction.checks}
    dq = by["filtered wheel unloading ΔQ/Q0"]
    assert dq.limit == 0.1 and dq.passed == (dq.value <= 0.1)
    assert by["duration of contact loss"].limit == pytest.approx(0.020)
    assert by["car-body acceleration"].limit == 0.5
    rows = _rows(port, sc.INTERACTION)
    assert all((r[2], r[6], r[8]) == (0.1, 20.0, 0.5) for r in rows)


def test_failed_study_writes_no_result_sheets(
    small: Study, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A study that fails: nothing of the run reaches the result sheets (they keep what
    they held), the status says FAILED, the error propagates."""

    def boom(*args: Any, **kwargs: Any) -> Any:
        raise RuntimeError("study exploded")

    monkeypatch.setattr("solver.design.service.run_interaction_study", boom)
    port = _small_port()
    before = {
        s: [[c.value for c in row] for row in port.wb[s].iter_rows()] for s in sc.RESULT_SHEETS
    }
    with pytest.raises(RuntimeError, match="study exploded"):
        run_workbook(port)
    for s in sc.RESULT_SHEETS:
        assert [[c.value for c in row] for row in port.wb[s].iter_rows()] == before[s], s
    assert str(_cell(port, sc.STATUS)).startswith("FAILED — internal error: RuntimeError")


# ----------------------------------------------------------------------------- bad inputs
BAD = (
    (
        "realisations 0",
        {"in_realisations": 0},
        {},
        _where("in_realisations"),
        "0",
        "an integer >= 1",
    ),
    (
        "realisations text",
        {"in_realisations": "many"},
        {},
        _where("in_realisations"),
        "'many'",
        "an integer >= 1",
    ),
    ("seed negative", {"in_seed": -1}, {}, _where("in_seed"), "-1", "an integer >= 0"),
    (
        "quality",
        {"in_track_quality": "medium"},
        {},
        _where("in_track_quality"),
        "'medium'",
        "one of 'lower', 'higher'",
    ),
    (
        "speed step",
        {"in_int_speed_step": -5.0},
        {},
        _where("in_int_speed_step"),
        "-5",
        "a number > 0",
    ),
    (
        "speed text",
        {"in_int_speed_min": "fast"},
        {},
        _where("in_int_speed_min"),
        "'fast'",
        "a number > 0",
    ),
    (
        "speeds upside down",
        {"in_int_speed_min": 350.0, "in_int_speed_max": 300.0},
        {},
        f"{_where('in_int_speed_min')}:{sc.input_field('in_int_speed_max').ref.local}",
        "(min = 350, max = 300)",
        "max >= min",
    ),
    (
        "no speed checked",
        {"in_int_speed_min": 400.0, "in_int_speed_max": 420.0},
        {},
        _where("in_int_speed_min"),
        "400",
        "<= 1.2 × line speed = 384.0 km/h",
    ),
    (
        "no HSLM-A train",
        {},
        {
            "in_trains": [["mine"]],
            "in_user_trains": [["mine", None]],
            "in_user_axles": [["mine", 0.0, 170.0], ["mine", 3.0, 170.0]],
        },
        str(sc.TRAINS.ref.column(0)),
        "'mine'",
        "at least one HSLM-A train",
    ),
)


@pytest.mark.parametrize(
    ("fields", "tables", "where", "value", "expected"),
    [b[1:] for b in BAD],
    ids=[b[0] for b in BAD],
)
def test_bad_interaction_inputs_name_their_cell(
    fields: dict[str, Any],
    tables: dict[str, Any],
    where: str,
    value: str,
    expected: str,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A bad interaction input: one problem at its Sheet!Cell with the value found and
    what is expected; nothing is solved, no result sheet written."""

    def never(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("solved despite input problems")

    monkeypatch.setattr("solver.design.service.run_eurocode_check", never)
    port = build_example(EXAMPLES[0])
    fill_inputs(port, {**SMALL, **fields}, tables or TRAINS)
    before = [[c.value for c in row] for row in port.wb[sc.SHEET_SUMMARY].iter_rows()]
    outcome = run_workbook(port)
    assert outcome.status == "input_error"
    errors = [m for m in outcome.messages if m.level == "ERROR"]
    assert len(errors) == 1, errors
    (m,) = errors
    assert m.where == where and m.value == value and expected in m.text, m
    assert [[c.value for c in row] for row in port.wb[sc.SHEET_SUMMARY].iter_rows()] == before
    msgs = _rows(port, sc.MESSAGES)
    assert [r[1] for r in msgs if r[0] == "ERROR"] == [where]


def test_interaction_inputs_are_checked_whatever_the_method() -> None:
    """As every input: a bad interaction input is reported with Method = Eurocode too."""
    port = build_example(EXAMPLES[0])
    fill_inputs(port, {"in_int_speed_step": 0.0})
    outcome = run_workbook(port)
    assert [m.where for m in outcome.messages if m.level == "ERROR"] == [
        _where("in_int_speed_step")
    ]


# ----------------------------------------------------------------------------- LibreOffice
@pytest.mark.libreoffice
@pytest.mark.skipif(report.find_soffice() is None, reason="LibreOffice (soffice) not installed")
def test_overall_verdict_leaves_the_comparison_out(small: Study, tmp_path: Path) -> None:
    """Recalculated by LibreOffice: the Summary's overall formula is FAIL when a check
    fails, but not when only the comparison (unfiltered ΔQ/Q0) does."""
    paths = []
    for fail in ("comparison", "filtered wheel unloading ΔQ/Q0"):
        wb = load_workbook(small.saved)
        ws = wb[sc.SHEET_SUMMARY]
        ref = sc.CHECKS.ref
        for i in range(ref.n_rows):
            name = ws.cell(ref.row + i, ref.col).value
            if name is None:
                continue
            hit = name == fail or (fail == "comparison" and sc.COMPARISON_MARK in name)
            ws.cell(ref.row + i, ref.col + sc.CHECK_RESULT_COL).value = "FAIL" if hit else "PASS"
        p = tmp_path / f"{fail.split()[0]}.xlsx"
        wb.save(p)
        paths.append(p)
    out = report.convert(paths, "xlsx:Calc MS Excel 2007 XML", tmp_path / "recalc")
    verdicts = [
        load_workbook(p, data_only=True)[sc.SHEET_SUMMARY][sc.OVERALL_FORMULA.local].value
        for p in out
    ]
    assert verdicts == ["PASS", "FAIL"]
