"""The workbook template: committed file current, and everything issue 4 item 1 asks for is
really in the file (read back with openpyxl): defined names, units, defaults, descriptions,
data validation, number formats, protection, charts, conditional formats, page setup.

Reference: :mod:`ttbi_excel.excel.schema` (the contract) — each assertion compares the written
file against it, never against the builder's own code.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
from openpyxl import load_workbook
from openpyxl.utils.cell import range_boundaries
from openpyxl.workbook.workbook import Workbook

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, cell
from ttbi_excel.excel.examples import EXAMPLES, EXAMPLES_DIR, build_example
from ttbi_excel.excel.ports import OpenpyxlPort
from ttbi_excel.excel.reader import read_inputs
from ttbi_excel.excel.template import DEFAULT_PATH, fingerprint, write_template
from ttbi_excel.excel.template.results import SUMMARY_VERDICT_ROWS


@pytest.fixture(scope="module")
def fresh(tmp_path_factory: pytest.TempPathFactory) -> Workbook:
    """A fresh build, saved and loaded back as any reader sees it."""
    path = write_template(tmp_path_factory.mktemp("template") / "t.xlsx")
    return load_workbook(path)


@pytest.fixture(scope="module")
def committed() -> Workbook:
    return load_workbook(DEFAULT_PATH)


def test_committed_template_is_current(committed: Workbook, fresh: Workbook) -> None:
    """templates/ttbi_template.xlsx equals a fresh build in content (openpyxl writes zip
    timestamps, so bytes are not compared). Fix: ``python -m ttbi_excel.excel.template``."""
    assert fingerprint(committed) == fingerprint(fresh), (
        "templates/ttbi_template.xlsx is stale: run `python -m ttbi_excel.excel.template`"
    )


@pytest.mark.parametrize("ex", EXAMPLES, ids=[e.file for e in EXAMPLES])
def test_committed_examples_are_current(ex: Any, tmp_path: Path) -> None:
    """Each examples/*.xlsx equals a fresh build. Fix: ``python -m ttbi_excel.excel.examples``."""
    path = build_example(ex).save(tmp_path / ex.file)
    assert fingerprint(load_workbook(EXAMPLES_DIR / ex.file)) == fingerprint(load_workbook(path)), (
        f"examples/{ex.file} is stale: run `python -m ttbi_excel.excel.examples`"
    )


def test_sheets_and_first_sheet_explains_the_workflow(fresh: Workbook) -> None:
    assert fresh.sheetnames == list(sc.SHEETS)
    assert fresh.sheetnames[0] == sc.SHEET_START
    ws = fresh[sc.SHEET_START]
    text = "\n".join(str(c.value) for row in ws.iter_rows() for c in row if c.value)
    for sheet in (*sc.INPUT_SHEETS, sc.SHEET_MESSAGES, sc.SHEET_SUMMARY, sc.SHEET_REPORT):
        assert sheet in text
    assert "ttbi run" in text and "Run" in text and "Workflow" in text
    assert ws[sc.VERSION_CELL.local].value == sc.TEMPLATE_VERSION
    assert fresh[sc.SHEET_LISTS].sheet_state == "hidden"


def test_every_defined_name_is_present(fresh: Workbook) -> None:
    """Exactly the schema's names, each referring to its range."""
    want = {n: r.absolute for n, r in sc.defined_names().items()}
    got = {n: str(d.attr_text) for n, d in fresh.defined_names.items()}
    assert got == want
    inputs = {f.name for f in sc.INPUT_FIELDS} | {t.name for t in sc.INPUT_TABLES}
    assert inputs <= set(got)


def _validations(ws: Any, coord: str) -> list[Any]:
    return [dv for dv in ws.data_validations.dataValidation if coord in dv.sqref]


@pytest.mark.parametrize("f", sc.INPUT_FIELDS, ids=[f.name for f in sc.INPUT_FIELDS])
def test_input_field(fresh: Workbook, f: sc.InputField) -> None:
    """Every input cell: unlocked, default value, number format, unit, default text and
    description next to it, and a data validation of its kind with a prompt."""
    ws = fresh[f.sheet]
    c = ws[f.ref.local]
    assert c.protection.locked is False
    assert c.value == f.default
    assert c.number_format == ("@" if f.kind == "text" else f.number_format)
    assert ws.cell(f.row, 2).value == f.label
    assert ws.cell(f.row, 4).value == (f.unit or "–")
    assert ws.cell(f.row, 5).value == f.default_text and f.default_text
    assert ws.cell(f.row, 6).value == f.description and f.description
    (dv,) = _validations(ws, f.ref.local)
    kind = {
        "number": "decimal",
        "integer": "whole",
        "text": "textLength",
        "choice": "list",
        "yesno": "list",
    }[f.kind]
    # an open lower bound with an upper one is a custom formula (test_excel_validation
    # evaluates every number rule)
    assert dv.type == kind or (f.kind == "number" and f.min_open and dv.type == "custom")
    assert dv.showErrorMessage and dv.error and dv.prompt
    if f.kind in ("choice", "yesno"):
        assert dv.formula1 == '"' + ",".join(f.choices) + '"'
    if f.kind in ("number", "integer") and f.minimum is not None and dv.type != "custom":
        assert float(dv.formula1) == f.minimum


@pytest.mark.parametrize("t", sc.INPUT_TABLES, ids=[t.name for t in sc.INPUT_TABLES])
def test_input_table(fresh: Workbook, t: sc.InputTable) -> None:
    """Every table column: header with its description as a comment, unit row, default
    row, body cells unlocked with the column's number format and one data validation."""
    ws = fresh[t.sheet]
    ref = t.ref
    for j, col in enumerate(t.columns):
        cc = ref.col + j
        head = ws.cell(t.top + 2, cc)
        assert head.value == col.header
        assert head.comment is not None and col.description in head.comment.text
        assert ws.cell(t.top + 3, cc).value == (col.unit or "–")
        assert ws.cell(t.top + 4, cc).value == col.default_text
        body = f"{cell(ref.row, cc)}:{cell(ref.last_row, cc)}"
        for r in (ref.row, ref.last_row):
            c = ws.cell(r, cc)
            assert c.protection.locked is False
            assert c.number_format == ("@" if col.kind == "text" else col.number_format)
        dvs = [dv for dv in ws.data_validations.dataValidation if body in str(dv.sqref)]
        assert len(dvs) == 1, (t.name, col.key)
        assert dvs[0].prompt
    for i, row in enumerate(t.default_rows):
        assert [ws.cell(ref.row + i, ref.col + j).value for j in range(len(row))] == list(row)


def test_figure_a23_table_holds_the_solver_defaults(fresh: Workbook) -> None:
    """The editable Figure A2.3 table starts as ttbi's built-in curves, row for row, none
    marked provisional, each with its curve's status in the Source column."""
    from solver.eurocode.en1990_a2 import FIGURE_A2_3_DEFAULT

    want = [
        (round(c.V * 3.6, 6), float(L), float(y), sc.NO, f"ttbi default ({c.provenance.status})")
        for c in FIGURE_A2_3_DEFAULT.curves
        for L, y in zip(c.L, c.l_over_delta, strict=True)
    ]
    assert [tuple(r) for r in sc.FIGURE_A2_3.default_rows] == want


def test_protection(fresh: Workbook) -> None:
    """Input sheets protected (labels, units and preview formulas locked); result sheets
    unprotected so the live Excel path can write them."""
    for name in (sc.SHEET_START, *sc.INPUT_SHEETS):
        assert fresh[name].protection.sheet is True, name
    for name in (sc.SHEET_MESSAGES, *sc.RESULT_SHEETS):
        assert fresh[name].protection.sheet is False, name
    for f in sc.INPUT_FIELDS[:5]:
        ws = fresh[f.sheet]
        assert ws.cell(f.row, 2).protection.locked is True  # label
        assert ws.cell(f.row, 4).protection.locked is True  # unit
    for p in sc.PREVIEWS:
        c = fresh[p.sheet].cell(p.row, sc.PREVIEW_COL)
        assert c.data_type == "f" and c.protection.locked is True


def test_result_blocks_have_headers_and_unformatted_bodies(fresh: Workbook) -> None:
    """Result blocks: headers above the body; the body's cells are not made in advance with
    their number formats (the writer sets them with the values: tests/excel/
    test_excel_examples.py), since every cell costs time in each load and save: the empty
    template's blocks hold 65 000 cells' worth of formats otherwise."""
    for b in (*sc.RESULT_BLOCKS, *sc.STUDY_LAYOUT.blocks):
        ws = fresh[b.sheet]
        if b.header:
            assert [ws.cell(b.row - 1, b.col + j).value for j in range(b.n_cols)] == list(
                b.headers
            ), b.name
        body = [
            (r, c)
            for (r, c), x in ws._cells.items()
            if b.row <= r < b.row + b.n_rows
            and b.col <= c < b.col + b.n_cols
            and x.number_format != "General"
        ]
        assert body == [], b.name


def _chart_ref(text: str) -> Ref:
    sheet, rng = text.split("!")
    c0, r0, c1, r1 = range_boundaries(rng.replace("$", ""))
    assert c0 and r0 and c1 and r1
    return Ref(sheet.strip("'"), r0, c0, r1, c1)


def _colour(fill: Any) -> str:
    rgb = fill.srgbClr
    return str(rgb if isinstance(rgb, str) else rgb.val)


def test_native_charts_with_limit_lines(fresh: Workbook) -> None:
    """Every chart of the schema is in the file, draws from its result blocks, has both
    axes and, against speed, a dashed red limit line as its last series."""
    blocks = {b.name: b for b in sc.RESULT_BLOCKS}
    for sheet in set(c.sheet for c in sc.CHARTS):
        specs = [c for c in sc.CHARTS if c.sheet == sheet]
        charts = fresh[sheet]._charts
        assert len(charts) == len(specs), sheet
        for ch, spec in zip(charts, specs, strict=True):
            assert ch.x_axis.delete is False and ch.y_axis.delete is False
            assert len(ch.series) == len(spec.series)
            for s, (_, xb, xj, yb, yj, colour) in zip(ch.series, spec.series, strict=True):
                x, y = _chart_ref(s.xVal.numRef.f), _chart_ref(s.yVal.numRef.f)
                assert x == blocks[xb].ref.sub(0, xj, blocks[xb].n_rows, 1)
                assert y == blocks[yb].ref.sub(0, yj, blocks[yb].n_rows, 1)
                assert _colour(s.graphicalProperties.line.solidFill) == colour
            if spec.dashed_last:
                last = ch.series[-1].graphicalProperties.line
                assert last.prstDash == "dash" and _colour(last.solidFill) == sc.LIMIT_COLOUR
    by_sheet = {c.sheet for c in sc.CHARTS}
    assert {sc.SHEET_ENVELOPES, sc.SHEET_MODES, sc.SHEET_INTERACTION, sc.SHEET_REPORT} <= by_sheet


def _fills(ws: Any, target: str) -> list[tuple[str, str]]:
    """(formula, fill colour) of the conditional-format rules whose range holds ``target``."""
    min_col, min_row, _, _ = range_boundaries(target)
    out = []
    for r in ws.conditional_formatting:
        for bounds in str(r.sqref).split():
            c0, r0, c1, r1 = range_boundaries(bounds)
            if c0 <= min_col <= c1 and r0 <= min_row <= r1:
                out += [(rule.formula[0], rule.dxf.fill.fgColor.rgb) for rule in r.rules]
    return out


def _fill_of(ws: Any, target: str, value: str) -> str | None:
    """The fill a cell holding ``value`` gets: the rules are read back from the file and
    evaluated for the two forms the template writes (``"WORD"`` equality and
    ``LEFT(cell,n)="WORD"``)."""
    for formula, fill in _fills(ws, target):
        m = re.fullmatch(r'LEFT\(\$?[A-Z]+\$?\d+,(\d+)\)="([^"]+)"', formula)
        if m is not None and value[: int(m.group(1))] == m.group(2):
            return str(fill)
        if formula == f'"{value}"':
            return str(fill)
    return None


GREEN, RED, GREY = "C6EFCE", "FFC7CE", "E7E6E6"


def test_pass_fail_colours(fresh: Workbook) -> None:
    """PASS green, FAIL red on the Summary results, the overall cell and the Report."""
    for sheet in (sc.SHEET_SUMMARY, sc.SHEET_REPORT):
        rules = [
            (str(r.sqref), rule.formula[0], rule.dxf.fill.fgColor.rgb)
            for r in fresh[sheet].conditional_formatting
            for rule in r.rules
        ]
        assert any("PASS" in f and fill.endswith(GREEN) for _, f, fill in rules)
        assert any("FAIL" in f and fill.endswith(RED) for _, f, fill in rules)
    overall = fresh[sc.SHEET_SUMMARY][sc.OVERALL_FORMULA.local]
    assert overall.data_type == "f" and "FAIL" in overall.value


@pytest.mark.parametrize(
    ("value", "colour"),
    [
        ("PASS", GREEN),
        ("PASS *", GREEN),
        ("FAIL", RED),
        ("FAIL *", RED),
        ("NOT RUN", GREY),
    ],
)
def test_report_results_coloured_provisional_too(fresh: Workbook, value: str, colour: str) -> None:
    """Issue 12: the Report's Result column colours a provisional verdict (``PASS *``,
    ``FAIL *``) as it does an exact one, in every row of the checks block."""
    ws = fresh[sc.SHEET_REPORT]
    col = sc.REPORT_CHECKS.col + sc.CHECK_RESULT_COL
    for row in (sc.REPORT_CHECKS.row, sc.REPORT_CHECKS.ref.last_row):
        fill = _fill_of(ws, cell(row, col), value)
        assert fill is not None and fill.endswith(colour), (row, value, fill)
    assert _fill_of(ws, cell(sc.REPORT_CHECKS.row, col), "deck acceleration") is None


@pytest.mark.parametrize(
    ("value", "colour"),
    [
        ("PASS — all 10 moving-force checks pass", GREEN),
        ("FAIL — 1 of 10 moving-force checks fail", RED),
        ("NOT RUN — the interaction analysis did not run", GREY),
    ],
)
def test_verdict_lines_coloured(fresh: Workbook, value: str, colour: str) -> None:
    """Issue 12: the Report's Verdict line, and the Summary's two verdict lines, are coloured
    by the verdict they begin with."""
    targets = [(sc.SHEET_REPORT, cell(sc.REPORT_INFO.row, sc.REPORT_INFO.col + 1))]
    targets += [
        (sc.SHEET_SUMMARY, cell(sc.SUMMARY_INFO.row + i, sc.SUMMARY_INFO.col + 1))
        for i in SUMMARY_VERDICT_ROWS
    ]
    for sheet, target in targets:
        fill = _fill_of(fresh[sheet], target, value)
        assert fill is not None and fill.endswith(colour), (sheet, target, fill)
    other = cell(sc.REPORT_INFO.row + 1, sc.REPORT_INFO.col + 1)  # the Line fact
    assert _fill_of(fresh[sc.SHEET_REPORT], other, value) is None


def test_report_page_setup(fresh: Workbook) -> None:
    """The Report prints on A4 landscape, fit to width, with repeated title rows, page
    breaks before the checks and each chart, a header and a "Page i of n" footer, and its
    print area holds the Clause, Note and Data status columns of the checks."""
    ws = fresh[sc.SHEET_REPORT]
    assert ws.page_setup.orientation == "landscape"
    assert int(ws.page_setup.paperSize) == int(ws.PAPERSIZE_A4)
    assert ws.sheet_properties.pageSetUpPr.fitToPage is True
    assert ws.page_setup.fitToWidth == 1 and ws.page_setup.fitToHeight == 0
    assert ws.print_title_rows == "$1:$3"
    breaks = [b.id for b in ws.row_breaks.brk]
    assert sc.REPORT_PAGE_BREAK in breaks and sc.REPORT_CHARTS_ROW - 2 in breaks
    assert sc.REPORT_CHECKS.row - 3 in breaks
    last = cell(sc.REPORT_NOTES.ref.last_row, sc.REPORT_CHECK_NOTES.ref.last_col)
    assert ws.print_area == "'Report'!$A$1:" + "".join(
        f"${p}"
        for p in re.match(r"([A-Z]+)(\d+)", last).groups()  # type: ignore[union-attr]
    )
    headers = [
        ws.cell(sc.REPORT_CHECK_NOTES.row - 1, sc.REPORT_CHECK_NOTES.col + j).value
        for j in range(3)
    ]
    assert headers == ["Clause", "How the limit was derived", "Data status"]
    assert sc.REPORT_CHECK_NOTES.col == sc.REPORT_CHECKS.ref.last_col + 1
    for j in (1, 2):  # the note and data status wrap within the page width
        c = ws.cell(sc.REPORT_CHECK_NOTES.row, sc.REPORT_CHECK_NOTES.col + j)
        assert c.alignment.wrap_text
    assert ws.oddHeader.left.text and ws.oddHeader.right.text == "&D"
    assert ws.oddFooter.right.text == "Page &P of &N"
    # the charts come after the Report's last table, the notes after the charts
    assert sc.REPORT_DESIGN.ref.last_row < sc.REPORT_CHARTS_ROW
    assert sc.REPORT_NOTES.row > sc.REPORT_PAGE_BREAK + 18


def test_summary_prints_clause_apart_and_note_whole(fresh: Workbook) -> None:
    """Issue 12: the Summary's printout keeps the Clause apart from the Position (no
    "6.60EN 1990") and wraps the Note and Data status instead of cutting them; its print
    area holds every column of the checks."""
    ws = fresh[sc.SHEET_SUMMARY]
    row = sc.CHECKS.row
    clause = ws.cell(row, sc.CHECKS.col + 11)
    assert sc.CHECKS.headers[11] == "Clause" and clause.alignment.indent >= 1
    note = ws.cell(row, sc.CHECKS.col + 12)
    assert sc.CHECKS.headers[12] == "Note" and note.alignment.wrap_text
    assert ws.cell(row, sc.CHECK_STATUS.col).alignment.wrap_text
    _, _, max_col, _ = range_boundaries(str(ws.print_area).split("!")[1].replace("$", ""))
    assert max_col >= sc.CHECK_STATUS.ref.last_col
    assert ws.page_setup.orientation == "landscape"
    for name in (
        sc.SHEET_MESSAGES,
        sc.SHEET_SUMMARY,
        sc.SHEET_ENVELOPES,
        sc.SHEET_MODES,
        sc.SHEET_INTERACTION,
        sc.SHEET_LOG,
    ):
        assert fresh[name].print_area, name


def test_template_reads_back_to_its_defaults(fresh: Workbook) -> None:
    """The reader finds every input of a fresh template (no structural problem) with the
    schema's defaults."""
    inp = read_inputs(OpenpyxlPort(fresh, "t.xlsx"))
    assert inp.problems == [] and inp.template_version == sc.TEMPLATE_VERSION
    for f in sc.INPUT_FIELDS:
        assert inp.fields[f.name].value == f.default
    assert set(inp.tables) == {t.name for t in sc.INPUT_TABLES}
