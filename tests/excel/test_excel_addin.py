"""The live Excel path without Excel: XlwingsPort over a fake of the xlwings objects it uses,
the port contract shared with OpenpyxlPort, the ribbon entry point, and the add-in build.

The fake (:class:`FakeBook` …) behaves like xlwings on Windows where it matters to the port:
``range(ref).value`` gives a scalar for one cell and a 1-D list for one row or column unless
``options(ndim=2)``; numbers come back as floats (Excel stores doubles); a text written with a
leading apostrophe is stored without it; formulas are not evaluated (``None``); defined names
carry ``refers_to`` with a leading ``=``; sheet-scope names are named ``Sheet!name``.
"""

from __future__ import annotations

import re
import zipfile
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import pytest
from helpers.xlwings_fake import FakeBook
from openpyxl import Workbook, load_workbook

from solver.moving_force.check import run_eurocode_check
from ttbi_excel.excel import addin
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import parse_ref
from ttbi_excel.excel.addin import AddinError, XlwingsPort, build_addin, run_active_workbook
from ttbi_excel.excel.app import run_workbook
from ttbi_excel.excel.examples import EXAMPLES, fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort, WorkbookPort
from ttbi_excel.excel.template import build_template
from ttbi_excel.io import tables as rt

EXAMPLE = EXAMPLES[0]  # the 20 m slab bridge


def _example_workbook() -> Workbook:
    wb = build_template()
    fill_inputs(OpenpyxlPort(wb), EXAMPLE.fields, EXAMPLE.tables)
    return wb


def _block(port: WorkbookPort, block: sc.ResultBlock) -> list[list[Any]]:
    ref = parse_ref(port.defined_names()[block.name])
    assert ref is not None
    return [r for r in port.read(ref.sheet, ref.local) if any(v is not None for v in r)]


@pytest.fixture(scope="module")
def expected_checks() -> list[list[Any]]:
    """The Summary check rows from the solver called directly on the converted inputs."""
    from ttbi_excel.excel.convert import convert_inputs
    from ttbi_excel.excel.reader import read_inputs

    conv = convert_inputs(read_inputs(OpenpyxlPort(_example_workbook())))
    assert conv.case is not None
    t = rt.checks_table(run_eurocode_check(conv.case.check))
    return [
        [
            r["check"],
            r["span"],
            r["value"],
            r["limit"],
            r["unit"],
            r["utilisation"],
            r["result"],
            r["train"],
            r["speed_kmh"],
            r["position_m"],
        ]
        for r in t.to_dict("records")
    ]


@pytest.fixture(scope="module")
def runs() -> dict[str, tuple[WorkbookPort, Any]]:
    """run_workbook on the example through each port (the workbooks stay in memory): the
    file path's OpenpyxlPort, and the live path — the button's run_active_workbook, which
    calls run_workbook through an XlwingsPort — on the fake."""
    port = OpenpyxlPort(_example_workbook(), EXAMPLE.file)
    book = FakeBook(_example_workbook(), EXAMPLE.file)
    return {
        "openpyxl": (port, run_workbook(port)),
        "xlwings-fake": (XlwingsPort(book), run_active_workbook(book)),
    }


# ============================================================================ contract
@pytest.mark.parametrize("kind", ["openpyxl", "xlwings-fake"])
def test_run_workbook_contract(
    kind: str, runs: dict[str, Any], expected_checks: list[list[Any]]
) -> None:
    """Both ports: run_workbook on the example writes the Summary the solver gives directly."""
    port, outcome = runs[kind]
    assert isinstance(port, WorkbookPort)
    assert outcome.ok and outcome.passed is True
    rows = _block(port, sc.CHECKS)
    got = [[r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[8], r[9], r[10]] for r in rows]
    assert len(got) == len(expected_checks)
    for g, e in zip(got, expected_checks, strict=True):
        assert g[0] == e[0] and g[4] == e[4] and g[6] == e[6] and g[7] == e[7]
        assert float(g[1]) == e[1]
        for a, b in zip([*g[2:4], g[5]], [*e[2:4], e[5]], strict=True):
            assert a == pytest.approx(b, rel=1e-12)
        assert (g[8] is None) == (e[8] is None or e[8] != e[8])
        if g[8] is not None:
            assert g[8] == pytest.approx(e[8], rel=1e-12)
        assert g[9] == pytest.approx(e[9], rel=1e-12)
    status = port.read(*_cell(port, sc.STATUS_NAME))[0][0]
    assert str(status).startswith("OK — PASS")


def _cell(port: WorkbookPort, name: str) -> tuple[str, str]:
    ref = parse_ref(port.defined_names()[name])
    assert ref is not None
    return ref.sheet, ref.local


def test_ports_write_the_same_blocks(runs: dict[str, Any]) -> None:
    """Every result block written through the fake equals the openpyxl one (run-time
    dependent texts aside); ints written by Python come back as Excel's floats."""
    (p1, _), (p2, _) = runs["openpyxl"], runs["xlwings-fake"]
    stable = [
        b
        for b in sc.RESULT_BLOCKS
        if b not in (sc.SUMMARY_INFO, sc.REPORT_TITLE, sc.LOG, sc.MESSAGES)
    ]
    for b in stable:
        a, c = _block(p1, b), _block(p2, b)
        assert len(a) == len(c), b.name
        for ra, rc in zip(a, c, strict=True):
            for x, y in zip(ra, rc, strict=True):
                if isinstance(x, float | int) and not isinstance(x, bool):
                    assert float(x) == pytest.approx(float(y), rel=1e-12), b.name
                else:
                    assert x == y, b.name


def test_both_ports_give_the_written_values_their_number_formats(runs: dict[str, Any]) -> None:
    """The number format of each column (schema.block_formats) reaches every written value
    through both ports: the openpyxl port per cell, the xlwings port per run of columns on the
    written range (the fake sets them on its cells)."""
    (p1, _), (p2, _) = runs["openpyxl"], runs["xlwings-fake"]
    formats = sc.block_formats()
    for b in (sc.CHECKS, sc.SPAN_CURVES, sc.ENVELOPE, sc.MODES, sc.REPORT_CHECKS):
        n = len(_block(p1, b))
        assert n > 0, b.name
        for ws in (p1.wb[b.sheet], p2.book.sheets[b.sheet].ws):
            for j, fmt in enumerate(formats[b.name]):
                for i in (0, n - 1):
                    c = ws.cell(b.row + i, b.col + j)
                    if c.value is not None:
                        assert c.number_format == fmt, (b.name, c.coordinate)


def test_page_header_through_both_ports(runs: dict[str, Any]) -> None:
    """The Report header (project, date, ttbi version) reaches both ports."""
    p1, _ = runs["openpyxl"]
    p2, _ = runs["xlwings-fake"]
    h1 = p1.wb[sc.SHEET_REPORT].oddHeader
    ps = p2.book.sheets[sc.SHEET_REPORT].api.PageSetup
    assert h1.left.text == ps.LeftHeader == "ttbi — Slab bridge 20 m, double track"
    assert h1.center.text == ps.CenterHeader == "ttbi example 1"
    assert re.fullmatch(r"\d{4}-\d\d-\d\d \d\d:\d\d · ttbi \S+", ps.RightHeader)


def test_xlwings_port_reads_like_the_openpyxl_port() -> None:
    """read() is always 2-D through the fake's ndim=2; sheet-scope names are left out."""
    wb = _example_workbook()
    po, px = OpenpyxlPort(wb), XlwingsPort(FakeBook(wb))
    assert px.sheet_names() == po.sheet_names()
    assert px.defined_names() == po.defined_names()
    assert not any("!" in n for n in px.defined_names())
    f = sc.input_field("in_line_speed")
    assert px.read(f.sheet, f.ref.local) == [[320.0]]
    ref = sc.SPANS.ref
    assert len(px.read(ref.sheet, ref.local)) == ref.n_rows


# ============================================================================ entry point
def test_main_outside_excel_raises_a_clear_error() -> None:
    """On Linux there is no calling workbook: main() says what to do instead."""
    with pytest.raises(AddinError, match="ribbon button in Excel"):
        addin.main()


def test_button_progress_and_summary(runs: dict[str, Any]) -> None:
    """A good workbook: progress in the status bar, status bar handed back, no message box,
    the Summary in front, screen updating restored."""
    port, outcome = runs["xlwings-fake"]
    book = port.book
    assert outcome is not None and outcome.ok
    hist = book.app.status_history
    assert hist[0] == "ttbi: reading the inputs …"
    assert any(isinstance(h, str) and "HSLM passages" in h and "100 %" in h for h in hist)
    assert hist[-1] is False
    assert book.app.alerts == []
    assert book.active == sc.SHEET_SUMMARY
    assert book.app.screen_updating is True


def test_button_with_input_problems() -> None:
    """Bad inputs: every problem in the Messages area, a critical message box listing them
    with Sheet!Cell, the result sheets untouched."""
    wb = _example_workbook()
    fill_inputs(OpenpyxlPort(wb), {"in_line_speed": "fast", "in_speed_step": -5.0})
    before = [[c.value for c in row] for row in wb[sc.SHEET_SUMMARY].iter_rows()]
    book = FakeBook(wb)
    outcome = run_active_workbook(book)
    assert outcome is not None and not outcome.ok
    (box,) = book.app.alerts
    assert box["mode"] == "critical" and "input problems" in box["title"]
    assert "Project!C12: 'fast'" in box["prompt"]
    step = sc.input_field("in_speed_step").ref
    assert f"{step.sheet}!{step.local}: -5" in box["prompt"]
    assert "Traceback" not in box["prompt"]
    msgs = _block(XlwingsPort(book), sc.MESSAGES)
    wheres = {r[1] for r in msgs if r[0] == "ERROR"}
    assert {"Project!C12", f"{step.sheet}!{step.local}"} <= wheres
    assert [[c.value for c in row] for row in wb[sc.SHEET_SUMMARY].iter_rows()] == before
    assert book.active == sc.SHEET_MESSAGES


def test_button_on_a_workbook_that_is_not_ttbi() -> None:
    """The button pressed on any other workbook: one clear message box, nothing written."""
    book = FakeBook(Workbook(), "Book1.xlsx")
    outcome = run_active_workbook(book)
    assert outcome is not None and not outcome.ok
    (box,) = book.app.alerts
    assert "Book1.xlsx is not a ttbi workbook" in box["prompt"]
    assert "ttbi template" in box["prompt"]
    assert book.writes == 0


def test_button_internal_error_is_reported_not_raised(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """An internal error: a message box with the error text (no traceback), the status cell,
    the traceback in the log file; run_active_workbook returns None and never raises."""

    def boom(*args: Any, **kwargs: Any) -> Any:
        raise RuntimeError("solver exploded")

    monkeypatch.setattr("solver.design.service.run_eurocode_check", boom)
    log = tmp_path / "ttbi-addin.log"
    monkeypatch.setattr(addin, "LOG_FILE", log)
    book = FakeBook(_example_workbook())
    assert run_active_workbook(book) is None
    (box,) = book.app.alerts
    assert "RuntimeError: solver exploded" in box["prompt"] and str(log) in box["prompt"]
    assert "Traceback" not in box["prompt"]
    assert "Traceback" in log.read_text()
    port = XlwingsPort(book)
    assert port.read(*_cell(port, sc.STATUS_NAME))[0][0].startswith("FAILED — internal error")
    assert book.app.status_history[-1] is False


def test_text_is_written_as_text() -> None:
    """XlwingsPort prefixes text with an apostrophe so Excel keeps '1/2' or '2026-01-02'
    as text; Excel (and the fake) store it without the apostrophe."""
    wb = Workbook()
    book = FakeBook(wb)
    XlwingsPort(book).write(wb.active.title, "B2", [["1/2", 3, None], ["x"]])
    ws = wb.active
    assert (ws["B2"].value, ws["C2"].value, ws["D2"].value, ws["B3"].value) == (
        "1/2",
        3.0,
        None,
        "x",
    )
    assert book.writes == 1  # one call per block


# ============================================================================ add-in build
def _xlwings_source() -> Path:
    return addin.xlwings_addin_source()


def test_build_addin_is_xlwings_addin_with_a_ttbi_ribbon(tmp_path: Path) -> None:
    """Same parts as xlwings' own ribbon add-in, VBA byte-identical, content type
    macro-enabled add-in; only the ribbon changed; the button runs ttbi_excel.excel.addin.main."""
    built = build_addin(tmp_path)
    assert built.path == tmp_path / "ttbi_excel.excel.addin.xlam"
    assert built.command == "import ttbi_excel.excel.addin;ttbi_excel.excel.addin.main()"
    with zipfile.ZipFile(_xlwings_source()) as src, zipfile.ZipFile(built.path) as out:
        assert out.testzip() is None
        assert out.namelist() == src.namelist()
        changed = [n for n in src.namelist() if src.read(n) != out.read(n)]
        assert changed == ["customUI/customUI.xml"]
        assert "addin.macroEnabled.main+xml" in out.read("[Content_Types].xml").decode()
        ui = ElementTree.fromstring(out.read("customUI/customUI.xml"))
    ns = "{http://schemas.microsoft.com/office/2006/01/customui}"
    (tab,) = ui.iter(f"{ns}tab")
    assert tab.get("label") == "ttbi"
    button, study = ui.iter(f"{ns}button")
    assert button.get("onAction") == "RibbonMyAddin.RunMain"
    assert button.get("label") == "Run check"
    # the Run-study button calls the same macro: main() dispatches on the active sheet
    assert study.get("onAction") == "RibbonMyAddin.RunMain"
    assert study.get("label") == "Run study"
    # what the button imports exists and has main()
    module = built.command.split(";")[0].removeprefix("import ")
    assert module == "ttbi_excel.excel.addin" and callable(addin.main)


def test_build_addin_with_interpreter_enables_its_config_sheet(tmp_path: Path) -> None:
    """--interpreter: the add-in's sheet myaddin.conf holds Interpreter_Win and UDF Modules
    (read back with openpyxl from a copy whose content type says .xlsm)."""
    exe = r"%USERPROFILE%\ttbi\.venv\Scripts\pythonw.exe"
    built = build_addin(tmp_path / "ttbi_excel.excel.addin.xlam", interpreter=exe)
    copy = tmp_path / "conf.xlsm"
    with zipfile.ZipFile(built.path) as zin, zipfile.ZipFile(copy, "w") as zout:
        for n in zin.namelist():
            data = zin.read(n)
            if n == "[Content_Types].xml":
                data = data.replace(b"addin.macroEnabled.main+xml", b"sheet.macroEnabled.main+xml")
            zout.writestr(n, data)
    wb = load_workbook(copy)  # keep_vba would hold the zip open
    assert wb.sheetnames == ["myaddin.conf"]
    conf = {
        str(r[0].value).upper(): r[1].value for r in wb.active.iter_rows(max_col=2) if r[0].value
    }
    assert conf["INTERPRETER_WIN"] == exe
    assert conf["UDF MODULES"] == "ttbi_excel.excel.udfs"
    assert conf["DEBUG UDFS"] is False


def test_build_addin_refuses_another_file_name(tmp_path: Path) -> None:
    with pytest.raises(AddinError, match=r"must be named ttbi_excel\.excel\.addin\.xlam"):
        build_addin(tmp_path / "ttbi.xlam")


def test_build_addin_into_a_new_folder_readable_by_others(tmp_path: Path) -> None:
    """A folder that does not exist yet is created (it was refused with a wrong message), and
    the add-in gets the permissions of any file the user writes (umask), not 0600."""
    import os
    import stat

    built = build_addin(tmp_path / "new" / "addins")
    assert built.path == tmp_path / "new" / "addins" / addin.ADDIN_FILE
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(built.path.stat().st_mode) == 0o666 & ~umask


def test_install_is_windows_only() -> None:
    with pytest.raises(AddinError, match="Windows"):
        addin.install_addin()
