"""The Study sheet, the study export workbook, ``ttbi study WORKBOOK.xlsx`` and the Run-study
button.

References: the same study written as a TOML study file and parsed by
``ttbi_excel.io.studyfile.parse_study`` (the Study sheet must give the identical
``ParametricStudy``); ``StudyResult.summary()`` of the same run (the export and the
result sheets must show its values, in the units of their headers); LibreOffice (it must
open the export). Studies are tiny: one 15 m slab span, two trains, 20 km/h steps, serial,
and one interaction speed with one realisation (3 passages).
"""

from __future__ import annotations

import math
import os
import tomllib
from pathlib import Path
from typing import Any

import pandas as pd
import pytest
from helpers.xlwings_fake import FakeBook, FakeSheets
from openpyxl import Workbook, load_workbook

from solver.studies.parametric import StudyResult, run_study
from ttbi_excel.cli.main import main as cli_main
from ttbi_excel.excel import addin, report
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.examples import fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort
from ttbi_excel.excel.study_export import EXPORT_SHEETS, export_study
from ttbi_excel.excel.study_sheet import read_study
from ttbi_excel.excel.template import build_template
from ttbi_excel.io.errors import InputError
from ttbi_excel.io.studyfile import parse_study

TINY_FIELDS: dict[str, sc.CellValue] = {
    "in_study_name": "tiny",
    "in_study_speed_min": 200.0,
    "in_study_speed_max": 320.0,
    "in_study_speed_step": 20.0,
    "in_study_line_speed": 250.0,
    "in_study_executor": "serial",
}
TINY_LISTS = [
    ["slab", 15.0, 1, 0.9, "HSLM-A1", "lower"],
    [None, None, None, None, "HSLM-A5", None],
]
INTERACTION = {
    "in_study_interaction": "yes",
    "in_study_int_speed_min": 300.0,
    "in_study_int_speed_max": 300.0,
    "in_study_realisations": 1,
}


def _workbook(fields: dict[str, sc.CellValue], lists: list[list[Any]] | None = None) -> Workbook:
    wb = build_template()
    tables = {sc.STUDY_LISTS.name: lists} if lists is not None else {}
    fill_inputs(OpenpyxlPort(wb, "study.xlsx"), fields, tables)
    return wb


def _where(name: str) -> str:
    r = sc.study_field(name).ref
    return f"{r.sheet}!{r.local}"


def _list_cell(i: int, key: str) -> str:
    return sc.STUDY_LISTS.ref.cell(i, sc.STUDY_LISTS.index(key))


# ============================================================================ reading
def test_study_sheet_gives_the_same_study_as_the_study_file() -> None:
    """Every Study-sheet input against its study-file key: the same ParametricStudy (and
    so the same case ids) and the same run options."""
    fields = {
        **TINY_FIELDS,
        **INTERACTION,
        "in_study_name": "grid",
        "in_study_tracks": 1,
        "in_study_track": "ballasted",
        "in_study_material": "prestressed",
        "in_study_continuous": "no",
        "in_study_comfort": "good",
        "in_study_points_per_span": 8,
        "in_study_size_lm71": "yes",
        "in_study_height_min": 0.4,
        "in_study_height_max": 3.0,
        "in_study_scan_ratio": 1.2,
        "in_study_tolerance": 0.01,
        "in_study_search": "lowest",
        "in_study_below_band": "yes",
        "in_study_int_train": "HSLM-A4",
        "in_study_int_speed_step": 25.0,
        "in_study_int_speed_max": 350.0,
        "in_study_seed": 7,
        "in_study_references": "no",
        "in_study_executor": "local",
        "in_study_workers": 2,
        "in_study_retry": "yes",
    }
    lists = [
        ["slab", 10.0, 1, None, "HSLM-A1", "lower"],
        ["beam", 25.0, 2, None, "HSLM-A10", "higher"],
        [None, None, 3, None, None, None],
    ]
    sheet = read_study(OpenpyxlPort(_workbook(fields, lists), "grid.xlsx"), Path("grid.xlsx"))
    toml = tomllib.loads(
        """
        [study]
        name = "grid"
        [bridges]
        types = ["slab", "beam"]
        spans = [10.0, 25.0]
        n_spans = [1, 2, 3]
        heights = "sized"
        tracks = 1
        track = "ballasted"
        material = "prestressed"
        continuous = false
        [analysis]
        trains = ["HSLM-A1", "HSLM-A10"]
        speed_kmh = {min = 200.0, max = 320.0, step = 20.0}
        line_speed_kmh = 250.0
        comfort = "good"
        points_per_span = 8
        [sizing]
        criteria = ["deck acceleration", "deflection for comfort (HSLM dynamic)",
                    "deflection for comfort (LM71)"]
        height_min = 0.4
        height_max = 3.0
        scan_ratio = 1.2
        tolerance = 0.01
        search = "lowest"
        below_band = true
        [interaction]
        train = "HSLM-A4"
        speed_kmh = {min = 300.0, max = 350.0, step = 25.0}
        qualities = ["lower", "higher"]
        realisations = 1
        seed = 7
        references = false
        [run]
        executor = "local"
        workers = 2
        retry_failed = true
        """
    )
    file = parse_study(toml, "grid.toml", Path("grid.toml"))
    assert sheet.study == file.study
    assert len(sheet.study.bridges) == 2 * 2 * 3
    assert sheet.study.interaction is not None and sheet.study.interaction.train == 4
    assert (sheet.run.executor, sheet.run.workers, sheet.run.retry_failed) == ("local", 2, True)
    assert sheet.run.results == Path("grid.results.sqlite")


def test_study_sheet_offers_the_real_trains() -> None:
    """A real train (docs/real-trains.md) on the Study sheet's train list is read like the
    study file's name: the study runs it next to an HSLM train."""
    lists = [["slab", 15.0, 1, None, "ICE2", "lower"], [None, None, None, None, "HSLM-A1", None]]
    sheet = read_study(OpenpyxlPort(_workbook(TINY_FIELDS, lists), "real.xlsx"), Path("real.xlsx"))
    assert "ICE2" in sc.STUDY_TRAINS
    assert sheet.study.eurocode is not None
    assert list(sheet.study.eurocode.trains) == ["ICE2", "HSLM-A1"]


def test_template_defaults_are_the_study_file_defaults() -> None:
    """A fresh template: one 20 m slab span, sized, all HSLM-A trains, no interaction —
    the study file with only those lists and everything else left to its defaults."""
    sheet = read_study(OpenpyxlPort(build_template(), "t.xlsx"))
    file = parse_study(
        {
            "study": {"name": "t"},
            "bridges": {"types": ["slab"], "spans": [20.0], "n_spans": [1]},
            "analysis": {"trains": ["HSLM-A"], "line_speed_kmh": 320.0},
        },
        "t",
    )
    assert sheet.study == file.study
    assert sheet.study.interaction is None and sheet.study.sizing is not None
    assert sheet.run.executor == "local"


@pytest.mark.parametrize(
    ("fields", "lists", "where", "fragment"),
    [
        ({"in_study_tracks": 3}, None, _where("in_study_tracks"), "an integer >= 1 and <= 2 [-]"),
        ({"in_study_line_speed": "fast"}, None, _where("in_study_line_speed"), "[km/h]"),
        ({"in_study_height_min": -1.0}, None, _where("in_study_height_min"), "> 0 and <= 20 [m]"),
        ({"in_study_interaction": "maybe"}, None, _where("in_study_interaction"), "yes or no"),
        ({"in_study_executor": "cloud"}, None, _where("in_study_executor"), "'serial'"),
        ({"in_study_realisations": 0}, None, _where("in_study_realisations"), ">= 1 and <= 1000"),
        (
            {},
            [["slab", -20.0, 1, None, "HSLM-A", "lower"]],
            _list_cell(0, "spans"),
            "> 0 and <= 500 [m]",
        ),
        (
            {},
            [["slab", 20.0, 1, None, "HSLM-A", None], [None, None, 1.5, None, "HSLM-B", None]],
            _list_cell(1, "n_spans"),
            "an integer >= 1 and <= 10 [-]",
        ),
        (
            {},
            [["slab", 20.0, 1, None, "HSLM-B", None]],
            _list_cell(0, "trains"),
            "'HSLM-A10'",
        ),
        # found by the study parser, moved to the cells
        (
            {"in_study_speed_min": 400.0},
            None,
            f"{_where('in_study_speed_min')}:{_where('in_study_speed_max').split('!')[1]}",
            "max >= min",
        ),
        (
            {"in_study_height_max": 0.2},
            None,
            _where("in_study_height_max"),
            "above height_min = 0.3 [m]",
        ),
        (
            {"in_study_executor": "dask"},
            None,
            _where("in_study_scheduler"),
            "Dask scheduler address",
        ),
        (
            {name: "no" for name, _, _ in sc.STUDY_CRITERIA},
            None,
            f"{_where(sc.STUDY_CRITERIA[0][0])}:{_where(sc.STUDY_CRITERIA[-1][0]).split('!')[1]}",
            "at least one sizing criterion",
        ),
    ],
)
def test_bad_inputs_are_named_by_sheet_and_cell(
    fields: dict[str, sc.CellValue], lists: list[list[Any]] | None, where: str, fragment: str
) -> None:
    """Each bad value: its Sheet!Cell, the value found, the expectation with unit and range,
    the study-file key; never a traceback."""
    port = OpenpyxlPort(_workbook(fields, lists), "bad.xlsx")
    with pytest.raises(InputError) as err:
        read_study(port)
    problems = {p.where: p for p in err.value.problems}
    assert where in problems, err.value.message()
    p = problems[where]
    assert fragment in p.expected and "(study file: [" in p.expected
    assert p.value not in ("", "None")
    assert all(q.where.startswith(f"{sc.SHEET_STUDY}!") for q in err.value.problems)


def test_all_problems_at_once() -> None:
    """A cell problem and a parser problem are listed together."""
    port = OpenpyxlPort(_workbook({"in_study_tracks": 0, "in_study_speed_min": 400.0}), "b")
    with pytest.raises(InputError) as err:
        read_study(port)
    wheres = [p.where for p in err.value.problems]
    assert _where("in_study_tracks") in wheres
    assert any(w.startswith(_where("in_study_speed_min")) and ":" in w for w in wheres)


def test_a_workbook_without_the_study_sheet() -> None:
    """A 2.0 workbook (no Study sheet): one problem naming the sheet."""
    wb = build_template()
    del wb[sc.SHEET_STUDY]
    with pytest.raises(InputError) as err:
        read_study(OpenpyxlPort(wb, "old.xlsx"))
    (p,) = err.value.problems
    assert p.where == f"{sc.SHEET_STUDY} (sheet)" and "fresh template" in p.expected


# ============================================================================ a run
@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """``ttbi study WORKBOOK.xlsx`` on a tiny study with an interaction stage (headless),
    then the same study read again and resumed from its results table (nothing runs) to
    get the StudyResult the export was made from."""
    d = tmp_path_factory.mktemp("study")
    src = d / "tiny.xlsx"
    OpenpyxlPort(_workbook({**TINY_FIELDS, **INTERACTION}, TINY_LISTS)).save(src)
    before = src.read_bytes()
    code = cli_main(["study", str(src), "-q"])
    sf = read_study(OpenpyxlPort.open(src), src)
    result = run_study(sf.study, sf.run.results, _serial())
    return {
        "code": code,
        "src": src,
        "before": before,
        "out": d / "tiny_study_results.xlsx",
        "result": result,
        "dir": d,
    }


def _serial() -> Any:
    from solver.executors import SerialExecutor

    return SerialExecutor()


def test_cli_workbook_leaves_the_input_unchanged(run: dict[str, Any]) -> None:
    assert run["code"] == 0
    assert run["src"].read_bytes() == run["before"]
    assert run["out"].is_file()
    assert (run["dir"] / "tiny.results.sqlite").is_file()
    assert run["result"].ran == 0  # everything came from the results table


def _expected_summary(result: StudyResult) -> list[list[Any]]:
    rows = []
    for rec in result.summary().to_dict("records"):
        row = []
        for c in sc.STUDY_SUMMARY_COLUMNS:
            v = rec.get(c.key)
            if c.key in sc.STUDY_VERDICT_KEYS:
                row.append(None if v is None else ("PASS" if v else "FAIL"))
            elif isinstance(v, bool):
                row.append(sc.YES if v else sc.NO)
            elif isinstance(v, float):
                row.append(None if math.isnan(v) else v * c.scale)
            else:
                row.append(v)
        rows.append(row)
    return rows


def _block(ws: Any, block: sc.ResultBlock, n: int) -> list[list[Any]]:
    r = block.ref
    return [[ws.cell(r.row + i, r.col + j).value for j in range(r.n_cols)] for i in range(n)]


def _same(a: list[list[Any]], b: list[list[Any]]) -> None:
    assert len(a) == len(b)
    for ra, rb in zip(a, b, strict=True):
        for x, y in zip(ra, rb, strict=True):
            if isinstance(y, float):
                assert x == pytest.approx(y, rel=1e-12)
            else:
                assert x == y


def test_export_summary_cases_failures(run: dict[str, Any]) -> None:
    """Summary = StudyResult.summary() in the headers' units; every case; no failures."""
    result: StudyResult = run["result"]
    wb = load_workbook(run["out"])
    assert wb.sheetnames == list(EXPORT_SHEETS)
    layout = sc.study_layout(*EXPORT_SHEETS, n_summary=len(result.summary()))
    ws = wb["Summary"]
    headers = [ws.cell(layout.summary.row - 1, layout.summary.col + j).value for j in range(3)]
    assert headers == ["Bridge", "Section type", "Span [m]"]
    expected = _expected_summary(result)
    _same(_block(ws, layout.summary, len(expected)), expected)
    summary = result.summary()
    assert summary["delta_q_filtered"].notna().all()  # the interaction stage ran
    cases = wb["Cases"]
    header = [c.value for c in cases[layout.cases.row]][1:]
    assert header[:3] == ["case_id", "stage", "status"] and "speed_kmh [km/h]" in header
    ids = [cases.cell(layout.cases.row + 1 + i, 2).value for i in range(len(result.cases))]
    assert ids == list(result.cases["case_id"])
    assert len(result.cases) == 2 + 3  # 2 trains; bridge, plain track, smooth at one speed
    assert wb["Failures"].cell(layout.failures.row, 2).value is None


def test_export_charts_with_limit_lines(run: dict[str, Any]) -> None:
    """Two scatter charts: data from the summary columns, limits from the lines block, and
    the limit values are the study's (deck limit, 0.6, utilisation 1, b_v)."""
    result: StudyResult = run["result"]
    summary = result.summary()
    wb = load_workbook(run["out"])
    ws = wb["Summary"]
    charts = ws._charts
    assert len(charts) == 2
    titles = [[s.tx.v for s in ch.series] for ch in charts]
    assert titles[0] == ["bridge", "plain track", "deck acceleration limit", "ΔQ/Q0 limit 0.6"]
    assert titles[1] == ["bridge", "plain track", "deflection utilisation 1.0", "comfort limit b_v"]
    layout = sc.study_layout(*EXPORT_SHEETS, n_summary=len(summary))
    lines = _block(ws, layout.lines, 2)
    deck_limit = float(summary["mf_deck_acceleration_limit"].iloc[0])
    assert lines[0][1] == lines[1][1] == pytest.approx(deck_limit)
    assert lines[0][2] == lines[1][2] == pytest.approx(0.6)
    assert lines[0][5] == lines[1][5] == pytest.approx(1.0)
    assert lines[0][6] == pytest.approx(float(summary["comfort_limit"].iloc[0]))
    # the limit line spans the plotted points
    assert lines[1][0] >= float(summary["delta_q_filtered"].max())
    lines_col = layout.lines.ref.local.split(":")[0].rstrip("0123456789")
    assert lines_col in charts[0].series[2].xVal.numRef.f


def test_export_without_interaction_has_no_charts(tmp_path: Path) -> None:
    """A moving-force-only study: the charts are left out and the notes say why."""
    src = tmp_path / "mf.xlsx"
    OpenpyxlPort(_workbook(TINY_FIELDS, [["slab", 15.0, 1, 0.9, "HSLM-A1", None]])).save(src)
    sf = read_study(OpenpyxlPort.open(src), src)
    result = run_study(sf.study, sf.run.results, _serial())
    out = export_study(result, tmp_path / "mf_results.xlsx", sf.source)
    wb = load_workbook(out)
    assert wb["Summary"]._charts == []
    notes = [r[1].value for r in wb["Summary"].iter_rows() if r[1].value == "Notes"]
    assert notes
    text = " ".join(str(c.value) for row in wb["Summary"].iter_rows() for c in row if c.value)
    assert "no charts" in text and "interaction stage" in text


SOFFICE = report.find_soffice()


@pytest.mark.libreoffice
@pytest.mark.skipif(
    SOFFICE is None and os.environ.get("REQUIRE_LIBREOFFICE") != "1",
    reason="LibreOffice (soffice) not installed; CI sets REQUIRE_LIBREOFFICE=1",
)
def test_libreoffice_opens_the_export(run: dict[str, Any], tmp_path: Path) -> None:
    """LibreOffice converts the export (charts included) to PDF and back to xlsx with the
    same summary values."""
    profile = tmp_path / "lo"
    (pdf,) = report.convert([run["out"]], "pdf", tmp_path / "pdf", profile)
    (xlsx,) = report.convert([run["out"]], "xlsx:Calc MS Excel 2007 XML", tmp_path / "x", profile)
    assert pdf.read_bytes().startswith(b"%PDF") and pdf.stat().st_size > 10_000
    result: StudyResult = run["result"]
    layout = sc.study_layout(*EXPORT_SHEETS, n_summary=len(result.summary()))
    expected = _expected_summary(result)
    got = _block(load_workbook(xlsx, data_only=True)["Summary"], layout.summary, len(expected))
    _same(got, expected)


# ============================================================================ the button
class _Sheets(FakeSheets):
    @property
    def active(self) -> Any:
        return self._get(self.book.active or self.book.wb.sheetnames[0])


class _Book(FakeBook):
    def __init__(self, wb: Workbook, name: str = "study.xlsx", active: str = sc.SHEET_STUDY):
        super().__init__(wb, name)
        self.sheets = _Sheets(self)
        self.active = active


def _inputs(wb: Workbook) -> dict[str, list[list[Any]]]:
    return {s: [[c.value for c in r] for r in wb[s].iter_rows()] for s in sc.INPUT_SHEETS}


def test_run_study_button(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """The ribbon with the Study sheet active runs the study: progress (cases, elapsed,
    estimate) in the status bar, the study result sheets written with the summary of the
    run, no input cell touched, the Study summary in front."""
    import xlwings as xw

    wb = _workbook(TINY_FIELDS, [["slab", 15.0, 1, 0.9, "HSLM-A1", None]])
    before = _inputs(wb)
    book = _Book(wb)
    table = tmp_path / "button.results.sqlite"
    monkeypatch.setattr(addin, "run_active_workbook", lambda b: pytest.fail("ran the check"))
    monkeypatch.setattr(xw.Book, "caller", staticmethod(lambda: book))
    real = addin.run_study_active_workbook
    got: list[Any] = []
    monkeypatch.setattr(
        addin, "run_study_active_workbook", lambda b: got.append(real(b, results=table))
    )
    addin.main()
    (outcome,) = got
    assert outcome is not None and book.app.alerts == []
    hist = [h for h in book.app.status_history if isinstance(h, str)]
    assert hist[0].startswith("ttbi study: reading")
    assert any("eurocode: 1 / 1 cases" in h and "elapsed 0:00:" in h for h in hist), hist
    assert book.app.status_history[-1] is False
    assert _inputs(wb) == before
    ws = wb[sc.SHEET_STUDY_SUMMARY]
    expected = _expected_summary(outcome.result)
    _same(_block(ws, sc.STUDY_LAYOUT.summary, len(expected)), expected)
    assert str(ws[sc.STUDY_LAYOUT.status.local].value).startswith("OK")
    assert len(ws._charts) == 2  # the template's charts stay (empty without interaction)
    assert wb[sc.SHEET_STUDY_CASES].cell(sc.STUDY_LAYOUT.cases.row, 2).value == "case_id"
    assert book.active == sc.SHEET_STUDY_SUMMARY


def test_run_study_button_with_bad_inputs(tmp_path: Path) -> None:
    """Bad Study inputs: a message box naming the cells, the problems on Messages, the
    study result sheets and every input cell untouched."""
    wb = _workbook({"in_study_tracks": 5})
    before = _inputs(wb)
    results_before = [[c.value for c in r] for r in wb[sc.SHEET_STUDY_SUMMARY].iter_rows()]
    book = _Book(wb)
    assert addin.run_study_active_workbook(book, results=tmp_path / "x.sqlite") is None
    (box,) = book.app.alerts
    assert box["mode"] == "critical" and f"{_where('in_study_tracks')}: 5" in box["prompt"]
    assert "Traceback" not in box["prompt"]
    assert _inputs(wb) == before
    assert [[c.value for c in r] for r in wb[sc.SHEET_STUDY_SUMMARY].iter_rows()] == (
        results_before
    )
    ref = sc.MESSAGES.ref
    assert wb[ref.sheet].cell(ref.row, ref.col + 1).value == _where("in_study_tracks")
    assert not (tmp_path / "x.sqlite").exists()


def test_run_study_button_asks_before_it_connects_to_the_sheets_scheduler(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A Dask scheduler named only on the Study sheet: the Run-study button asks (Yes/No,
    naming the address and why) before connecting, as `ttbi study` asks for --scheduler or
    --trust-scheduler (docs/reliability.md, trust model). No: nothing connects, the problem
    is at the scheduler's cell. Yes: the executor is made with that scheduler. Without a way
    to ask, run_study_workbook refuses; a scheduler passed in (the command line's) needs no
    question."""
    from ttbi_excel.excel import study_sheet
    from ttbi_excel.excel.study_sheet import run_study_workbook

    address = "tcp://192.0.2.7:8786"
    fields = {**TINY_FIELDS, "in_study_executor": "dask", "in_study_scheduler": address}
    made: list[tuple[str, int, str]] = []

    def no_scheduler(name: str, workers: int, scheduler: str) -> Any:
        made.append((name, workers, scheduler))
        raise RuntimeError(f"no scheduler answers at {scheduler}")

    monkeypatch.setattr(study_sheet, "make_executor", no_scheduler)
    wb = _workbook(fields, TINY_LISTS)
    before = _inputs(wb)
    book = _Book(wb)
    book.app.answer = "no"
    assert addin.run_study_active_workbook(book, results=tmp_path / "x.sqlite") is None
    question, box = book.app.alerts
    assert question["buttons"] == "yes_no" and address in question["prompt"]
    assert "pickled" in question["prompt"]
    assert f"{_where('in_study_scheduler')}: '{address}'" in box["prompt"]
    assert made == [] and _inputs(wb) == before
    assert not (tmp_path / "x.sqlite").exists()

    book = _Book(_workbook(fields, TINY_LISTS))
    book.app.answer = "yes"
    assert addin.run_study_active_workbook(book, results=tmp_path / "x.sqlite") is None
    assert [a["buttons"] for a in book.app.alerts] == ["yes_no", "ok"]
    ((name, _, scheduler),) = made
    assert (name, scheduler) == ("dask", address)

    port = OpenpyxlPort(_workbook(fields, TINY_LISTS), "study.xlsx")
    with pytest.raises(InputError) as err:
        run_study_workbook(port, tmp_path / "study.xlsx", results=tmp_path / "y.sqlite")
    (p,) = err.value.problems
    assert p.where == _where("in_study_scheduler") and "--scheduler" in p.expected
    made.clear()
    with pytest.raises(InputError):  # the given scheduler does not answer: executor's cell
        run_study_workbook(
            port,
            tmp_path / "study.xlsx",
            results=tmp_path / "y.sqlite",
            overrides={"scheduler": "tcp://127.0.0.1:8786"},
        )
    assert [m[2] for m in made] == ["tcp://127.0.0.1:8786"]


def test_check_button_still_runs_the_check_elsewhere(monkeypatch: pytest.MonkeyPatch) -> None:
    """With any other sheet active the ribbon runs the single-bridge check."""
    import xlwings as xw

    book = _Book(build_template(), active=sc.SHEET_BRIDGE)
    monkeypatch.setattr(xw.Book, "caller", staticmethod(lambda: book))
    seen: list[str] = []
    monkeypatch.setattr(addin, "run_active_workbook", lambda b: seen.append("check"))
    monkeypatch.setattr(addin, "run_study_active_workbook", lambda b: seen.append("study"))
    addin.main()
    assert seen == ["check"]


def test_cli_study_file_with_xlsx_export(tmp_path: Path) -> None:
    """``ttbi study STUDY.toml --xlsx OUT.xlsx``: the CSV tables and the export workbook,
    whose summary is the study's."""
    toml = tmp_path / "mf.toml"
    toml.write_text(
        '[study]\nname = "mf"\n[bridges]\ntypes = ["slab"]\nspans = [15.0]\nheights = [0.9]\n'
        '[analysis]\ntrains = ["HSLM-A1"]\nspeed_kmh = {min = 200, max = 300, step = 20}\n'
        'line_speed_kmh = 250\n[run]\nexecutor = "serial"\n',
        encoding="utf-8",
    )
    out = tmp_path / "mf.xlsx"
    assert cli_main(["study", str(toml), "-q", "--xlsx", str(out)]) == 0
    assert (tmp_path / "mf_results" / "summary.csv").is_file()
    wb = load_workbook(out)
    summary = pd.read_csv(tmp_path / "mf_results" / "summary.csv")
    layout = sc.study_layout(*EXPORT_SHEETS, n_summary=1)
    col = next(j for j, c in enumerate(sc.STUDY_SUMMARY_COLUMNS) if c.key == "utilisation")
    got = wb["Summary"].cell(layout.summary.row, layout.summary.col + col).value
    assert got == pytest.approx(float(summary["utilisation"].iloc[0]), rel=1e-5)
    assert cli_main(["study", str(toml), "-q", "--xlsx", str(tmp_path / "x.csv")]) == 2


def test_run_study_workbook_names_the_results_table_it_cannot_use(tmp_path: Path) -> None:
    """The Run-study button on a results table that is another file, or that another run
    holds, reports the results table (its path and why), not the executor's cell; the other
    file is left as it was (docs/reliability.md)."""
    import sqlite3

    from solver.studies.lock import ResultsLock
    from ttbi_excel.excel.study_sheet import run_study_workbook

    port = OpenpyxlPort(_workbook(TINY_FIELDS, TINY_LISTS), "study.xlsx")
    other = tmp_path / "other.sqlite"
    con = sqlite3.connect(other)
    con.execute("CREATE TABLE customers (id INTEGER)")
    con.commit()
    con.close()
    before = other.read_bytes()
    with pytest.raises(InputError) as err:
        run_study_workbook(port, tmp_path / "study.xlsx", results=other)
    (p,) = err.value.problems
    assert p.where == "results table" and p.value == str(other)
    assert "not a ttbi results table" in p.expected
    assert other.read_bytes() == before
    held = tmp_path / "held.sqlite"
    with ResultsLock(held), pytest.raises(InputError) as err:
        run_study_workbook(port, tmp_path / "study.xlsx", results=held)
    (p,) = err.value.problems
    assert p.where == "results table" and "run the study again" in p.expected


def test_a_2_4_study_sheet_reads_without_the_sizing_search_cells() -> None:
    """A Study sheet of template 2.4 has no search or below-band cells: it reads without a
    problem and takes the study file's defaults (stiff-side, no cells below the band); a
    workbook claiming 2.5 without them is told the names are missing."""
    from solver.studies.sizing import SizingOptions

    names = ("in_study_search", "in_study_below_band")
    wb = _workbook(TINY_FIELDS, [["slab", 15.0, 1, None, "HSLM-A1", "lower"]])  # sized
    for n in names:
        wb.defined_names.pop(n)
    port = OpenpyxlPort(wb, "old.xlsx")
    fill_inputs(port, {sc.VERSION_NAME: "2.4.0"})
    sizing = read_study(port, Path("old.xlsx")).study.sizing
    assert sizing is not None
    assert (sizing.search, sizing.below_band) == (SizingOptions().search, False)
    fill_inputs(port, {sc.VERSION_NAME: sc.TEMPLATE_VERSION})
    with pytest.raises(InputError) as err:
        read_study(port, Path("old.xlsx"))
    assert {p.where for p in err.value.problems} >= {_where(n) for n in names}
