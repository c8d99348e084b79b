"""LibreOffice headless as the oracle for the workbooks ttbi writes: it opens the template
and a results workbook, recalculates every formula (openpyxl never does) to the values
Python wrote, and renders the Report sheet to a PDF.

Skipped when ``soffice`` is missing, unless ``REQUIRE_LIBREOFFICE=1`` (CI sets it): then a
missing LibreOffice fails. References: the values Python wrote into the same workbook
(status, check results, speeds, limits, frequencies) and the closed-form first frequency.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from openpyxl import load_workbook
from openpyxl.workbook.workbook import Workbook

from ttbi_excel.excel import report
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.app import RunOutcome, run_file
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.template import DEFAULT_PATH

REQUIRED = os.environ.get("REQUIRE_LIBREOFFICE") == "1"
SOFFICE = report.find_soffice()

pytestmark = [
    pytest.mark.libreoffice,
    pytest.mark.skipif(
        SOFFICE is None and not REQUIRED,
        reason="LibreOffice (soffice) not installed; CI sets REQUIRE_LIBREOFFICE=1",
    ),
]

L_SPAN, EI_GNM2, MASS_TPM = 20.0, 100.62, 36.6
ERRORS = ("#NAME?", "#REF!", "#VALUE!", "#DIV/0!", "#N/A", "#NUM!", "Err:")


@dataclass
class Oracle:
    template: Workbook  # LibreOffice's recalculated copy, values only
    template_formulas: Workbook
    results: Workbook
    results_formulas: Workbook
    outcome: RunOutcome
    results_path: Path
    profile: Path


@pytest.fixture(scope="module")
def oracle(tmp_path_factory: pytest.TempPathFactory) -> Oracle:
    if SOFFICE is None:
        pytest.fail(
            "REQUIRE_LIBREOFFICE=1 but LibreOffice (soffice) is not on PATH; "
            "install libreoffice-calc-nogui (.ci/run does)"
        )
    tmp = tmp_path_factory.mktemp("lo")
    # a results workbook: one direct span (so the f1 preview applies), two trains
    port = build_example(EXAMPLES[0])
    row: list[Any] = [None] * len(sc.SPANS.columns)
    for key, v in (("length", L_SPAN), ("type", "direct"), ("EI", EI_GNM2), ("mass", MASS_TPM)):
        row[sc.SPANS.index(key)] = v
    fill_inputs(
        port, {"in_speed_step": 10.0}, {"in_spans": [row], "in_trains": [["HSLM-A1"], ["HSLM-A6"]]}
    )
    src = port.save(tmp / "direct.xlsx")
    outcome, saved = run_file(src, tmp / "direct_results.xlsx")
    assert outcome.ok and saved is not None
    template = tmp / "ttbi_template.xlsx"
    shutil.copy(DEFAULT_PATH, template)
    profile = tmp / "profile"
    recalc = report.convert(
        [template, saved], "xlsx:Calc MS Excel 2007 XML", tmp / "recalc", profile
    )
    return Oracle(
        load_workbook(recalc[0], data_only=True),
        load_workbook(template),
        load_workbook(recalc[1], data_only=True),
        load_workbook(saved),
        outcome,
        saved,
        profile,
    )


def _formula_cells(wb: Workbook) -> list[tuple[str, str]]:
    return [
        (ws.title, c.coordinate)
        for ws in wb.worksheets
        for row in ws.iter_rows()
        for c in row
        if c.data_type == "f"
    ]


@pytest.mark.parametrize("which", ["template", "results"])
def test_every_formula_recalculates_without_error(oracle: Oracle, which: str) -> None:
    """LibreOffice computes every formula of the file (defined names, FLOOR, COUNTIF …)
    without an error value; the file keeps its names and validations through it."""
    formulas = getattr(oracle, f"{which}_formulas")
    values = getattr(oracle, which)
    cells = _formula_cells(formulas)
    assert len(cells) > 20
    bad = [
        (s, c, values[s][c].value)
        for s, c in cells
        if isinstance(values[s][c].value, str) and values[s][c].value.startswith(ERRORS)
    ]
    assert bad == []
    assert set(sc.defined_names()) <= set(values.defined_names)
    for name in sc.INPUT_SHEETS:
        assert (
            len(values[name].data_validations.dataValidation)
            >= len(formulas[name].data_validations.dataValidation)
            > 0
        )


def _at(wb: Workbook, name: str) -> Any:
    ref = sc.defined_names()[name]
    return wb[ref.sheet][ref.local].value


def _preview(wb: Workbook, field: str) -> Any:
    f = sc.input_field(field)
    return wb[f.sheet].cell(f.row, sc.PREVIEW_COL).value


def test_template_formulas(oracle: Oracle) -> None:
    """A fresh template: previews from the defaults, no verdict yet, the train list."""
    t = oracle.template
    assert t[sc.SHEET_START]["C4"].value == sc.STATUS_NOT_RUN
    assert _at(t, sc.OVERALL_NAME) in (None, "")
    assert _preview(t, "in_acc_limit") == 5  # slab track default
    assert _preview(t, "in_lim_carbody") == 1  # very good comfort
    assert _preview(t, "in_speed_max") in (None, "")  # no line speed yet
    lists = [t[sc.SHEET_LISTS].cell(2 + i, 1).value for i in range(len(sc.TRAIN_CHOICES))]
    assert lists == list(sc.TRAIN_CHOICES)


def test_results_formulas_equal_what_python_wrote(oracle: Oracle) -> None:
    """A results workbook: the overall verdict, the status echo, the speed grid, the limits
    and the first frequency that the formulas compute equal Python's values."""
    r, out = oracle.results, oracle.outcome
    result = out.result
    assert result is not None
    assert _at(r, sc.OVERALL_NAME) == ("PASS" if result.passed else "FAIL")
    assert r[sc.SHEET_START]["C4"].value == out.status_text == _at(r, sc.STATUS_NAME)
    assert r[sc.SHEET_SUMMARY]["E3"].value in (None, "")  # results belong to these inputs
    sw = result.sweep
    coarse = [v * 3.6 for v, refined in zip(sw.speeds, sw.refined, strict=True) if not refined]
    assert _preview(r, "in_speed_max") == pytest.approx(max(coarse), rel=1e-12)
    assert _preview(r, "in_speed_step") == len(coarse)
    acc = next(c for c in result.checks if c.key == "deck_acceleration")
    assert _preview(r, "in_acc_limit") == pytest.approx(acc.limit, rel=1e-12)
    # f1 preview of the direct span = the frequency Python wrote on the Modes sheet
    spans = sc.SPANS.ref
    f1_preview = r[spans.sheet].cell(spans.row, spans.last_col + 2).value
    modes = sc.MODES.ref
    f1_python = r[modes.sheet].cell(modes.row, modes.col + 1).value
    exact = math.pi / (2 * L_SPAN**2) * math.sqrt(EI_GNM2 * 1e9 / (MASS_TPM * 1e3))
    assert f1_python == pytest.approx(result.basis.frequencies[0], rel=1e-12)
    assert f1_preview == pytest.approx(exact, rel=1e-12)
    assert f1_preview == pytest.approx(f1_python, rel=1e-6)  # FE vs closed form, 20 elements
    assert r[spans.sheet].cell(spans.row, spans.last_col + 1).value == L_SPAN


def _pages(pdf: Path) -> int:
    if shutil.which("pdfinfo"):
        info = subprocess.run(
            ["pdfinfo", str(pdf)], capture_output=True, text=True, check=True
        ).stdout
        m = re.search(r"^Pages:\s+(\d+)", info, re.MULTILINE)
        assert m is not None
        return int(m.group(1))
    return len(re.findall(rb"/Type\s*/Page[^s]", pdf.read_bytes()))


def test_report_renders_to_pdf(oracle: Oracle, tmp_path: Path) -> None:
    """The Report sheet alone renders to a PDF of a few pages (the tables, then a page per
    chart), headed by the project; the workbook is not changed."""
    before = oracle.results_path.read_bytes()
    pdf = report.export_pdf(oracle.results_path, tmp_path / "report.pdf", profile=oracle.profile)
    assert pdf.read_bytes().startswith(b"%PDF")
    n = _pages(pdf)
    assert 3 <= n <= 8
    if shutil.which("pdftotext"):
        text = subprocess.run(
            ["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True
        ).stdout
        assert "Dynamic design check" in text and "Slab bridge 20 m" in text
        assert "Summary" not in text.split("\n")[0]  # no other sheet printed first
    assert oracle.results_path.read_bytes() == before


# ----------------------------------------------------------------------------- issue 12
TITLE_BLOCK = {
    "in_structure": "Bridge 12/345 over the river",
    "in_engineer": "A. Author",
    "in_checker": "C. Checker",
    "in_revision": "P02",
    "in_report_date": "2026-12-01",
}


@dataclass
class Printed:
    outcome: RunOutcome
    text: str  # pdftotext of the Report, whitespace collapsed to single spaces
    pages: int
    markdown: str
    results: Path


@pytest.fixture(scope="module")
def printed(tmp_path_factory: pytest.TempPathFactory) -> Printed:
    """The three-span example with a title block, two trains, rendered to PDF and to the
    Markdown report (ttbi report --pdf --md)."""
    if SOFFICE is None or shutil.which("pdftotext") is None:
        pytest.fail("REQUIRE_LIBREOFFICE=1 but soffice or pdftotext is missing")
    from ttbi_excel.cli.main import main

    tmp = tmp_path_factory.mktemp("printed")
    port = build_example(EXAMPLES[2])
    fill_inputs(
        port,
        {**TITLE_BLOCK, "in_speed_step": 10.0},
        {"in_trains": [["HSLM-A1"], ["HSLM-A6"]]},
    )
    src = port.save(tmp / "three.xlsx")
    outcome, saved = run_file(src, tmp / "three_results.xlsx")
    assert outcome.ok and saved is not None, outcome.messages
    pdf, md = tmp / "report.pdf", tmp / "report.md"
    assert main(["report", str(saved), "--pdf", str(pdf), "--md", str(md)]) == 0
    raw = subprocess.run(
        ["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    return Printed(outcome, " ".join(raw.split()), _pages(pdf), md.read_text("utf-8"), saved)


def test_printed_report_holds_every_section(printed: Printed) -> None:
    """Issue 12: the Report rendered by LibreOffice (pdftotext) holds the title block, the
    input row of every span, the modes table, the Figure 6.9/6.10 decisions, the resonance
    speeds, the clause and derivation of every check and "Page i of n".

    Reference: the solver's result of the same run (clauses, frequencies, coach lengths)."""
    text, result = printed.text, printed.outcome.result
    assert result is not None
    for label in ("Project", "Structure", "Reference", "Revision", "Author", "Checker", "Date"):
        assert label in text
    for value in TITLE_BLOCK.values():
        assert value in text, value
    for i in range(result.input.bridge.n_spans):
        assert f"span {i + 1}: slab" in text
    assert "slab width 7 m" in text and "rigid; rigid" in text
    assert "Modes (the first frequencies and their damping)" in text
    for f in result.basis.frequencies[:3]:
        assert f"{f:.3f}" in text
    assert "Figure 6.9 (dynamic analysis)" in text and "Figure 6.10 (n0 band)" in text
    for train in result.input.trains:
        assert train.coach_length is not None
        assert f"{train.coach_length * result.basis.frequencies[0] * 3.6:.1f}" in text
    for c in result.checks:
        assert c.clause in text, c.clause
        assert c.name in text
    # how the limit was derived: L/δ, k and b_v of Figure A2.3, Φ of LM71
    assert "L/δ" in text and "k 0.9" in text and "b_v" in text and "Φ3" in text
    assert "How the limit was derived" in text and "Data status" in text
    assert f"Page 1 of {printed.pages}" in text
    assert f"Page {printed.pages} of {printed.pages}" in text


def test_markdown_report_holds_the_same_sections(printed: Printed) -> None:
    """Issue 12: ``ttbi report --md`` writes the Report's sections in its order: title
    block, key facts, input per span, modes, decisions, resonance speeds, checks with
    clause and note, design load effects, notes."""
    md, result = printed.markdown, printed.outcome.result
    assert result is not None
    heads = [line[3:] for line in md.splitlines() if line.startswith("## ")]
    want = [
        "Title block",
        "Key facts",
        "Input per span",
        "Modes",
        "Speed range, Figure 6.9 and Figure 6.10",
        "Resonance speeds v = f·D/i (EN 1991-2 6.4.6.2)",
        "Design checks",
        "Design load effects (EN 1991-2 6.4.6.5(3))",
    ]
    assert [h for h in heads if h in want] == want
    for value in TITLE_BLOCK.values():
        assert f"| {value} |" in md, value
    for i in range(result.input.bridge.n_spans):
        assert f"| span {i + 1}: slab |" in md
    for c in result.checks:
        assert c.clause in md and c.note.replace("|", "\\|") in md
    assert md.count("| span 1: sagging moment |") == 1


def test_printed_summary_keeps_clause_and_note(printed: Printed, tmp_path: Path) -> None:
    """Issue 12: the Summary's printout (LibreOffice, pdftotext -layout) shows every check's
    clause apart from the position before it (never "6.60EN 1990") and its note."""
    pdf = report.export_pdf(printed.results, tmp_path / "summary.pdf", [sc.SHEET_SUMMARY])
    text = subprocess.run(
        ["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    result = printed.outcome.result
    assert result is not None
    assert re.search(r"\d\.\d\dEN", text) is None
    flat = " ".join(text.split())
    for c in result.checks:
        assert f"{c.position:.2f} {c.clause}" in flat, c.clause
        # a wrapped note prints on two lines between the other cells: its first line and
        # its end are both on the page (a cut note loses the end)
        words = c.note.split()
        assert " ".join(words[:4]) in flat and words[-1] in flat, c.note
