"""Workbooks of an older minor template version run (docs/excel.md): the inputs, tables and
result blocks added after their version are left out, and the run says which results it
could not show."""

from __future__ import annotations

from pathlib import Path

from ttbi_excel.excel import report
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.app import RunOutcome, run_workbook
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort


def _older(version: str) -> OpenpyxlPort:
    """The slab example as a workbook of template ``version``: the defined names added after
    it removed (the cells stay, as they would hold nothing in such a workbook)."""
    port: OpenpyxlPort = build_example(EXAMPLES[0])
    newer = [
        *(f.name for f in sc.INPUT_FIELDS if f.since > version),
        *(t.name for t in sc.INPUT_TABLES if t.since > version),
        *(b.name for b in sc.RESULT_BLOCKS if b.since > version),
    ]
    assert newer
    for name in newer:
        port.wb.defined_names.pop(name)
    fill_inputs(port, {sc.VERSION_NAME: version})
    return port


def _run_with_one_note(port: OpenpyxlPort, checks_block: sc.ResultBlock) -> tuple[RunOutcome, str]:
    """Run the older workbook: it succeeds, ``checks_block`` holds one row per check, and one
    NOTE says which result blocks have no room. Returns the outcome and that note."""
    outcome = run_workbook(port)
    assert outcome.status == "ok", outcome.messages
    rows = [r for r in port.read(checks_block.sheet, checks_block.ref.local) if r[0]]
    assert outcome.result is not None and len(rows) == len(outcome.result.checks)
    notes = [m.text for m in outcome.messages if m.level == "NOTE" and "has no room" in m.text]
    assert len(notes) == 1
    return outcome, notes[0]


def test_a_2_2_workbook_runs_and_names_the_results_it_cannot_show() -> None:
    """A 2.2 workbook (before the design load effects, span peaks, variants and data-status
    blocks) runs the check: the checks are written, a NOTE lists the blocks it lacks."""
    _, note = _run_with_one_note(_older("2.2.0"), sc.CHECKS)
    for block in (sc.DESIGN_LOAD_EFFECTS, sc.SPAN_PEAKS, sc.VARIANTS_OUT, sc.CHECK_STATUS):
        assert block.name in note


def test_a_2_4_workbook_runs_without_the_report_sections(tmp_path: Path) -> None:
    """A 2.4 workbook (before the Report's title block, input per span, modes, resonance
    speeds, check notes, design load effects and interaction summary, and the Project
    sheet's title-block fields) runs: the Report's checks are written, a NOTE lists the
    blocks it lacks, and the title-block fields read as blank."""
    port = _older("2.4.0")
    outcome, note = _run_with_one_note(port, sc.REPORT_CHECKS)
    for block in sc.RESULT_BLOCKS:
        if block.since == sc.REPORT_SINCE:
            assert block.name in note
    rep = outcome.conversion.report
    assert (rep["structure"], rep["checker"], rep["revision"], rep["date"]) == ("",) * 4
    # the Markdown report of such a workbook falls back to the report tables
    sections = report.report_sections(port)
    assert "title_block" not in sections and "facts" in sections
    md = report.export_markdown(report.report_tables(port), tmp_path / "r.md", "x", sections)
    assert "## Key facts" in md.read_text("utf-8")
