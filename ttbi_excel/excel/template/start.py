"""The Start sheet: the title, the template version, the status of the last run, the
workflow and the conventions of the workbook."""

from __future__ import annotations

from openpyxl import Workbook

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.template.styles import (
    F_BODY,
    F_BOLD,
    F_HEAD,
    FILL_INPUT,
    FILL_PREVIEW,
    _abs,
    _font_all,
    _title,
)

WORKFLOW = (
    ("1.", "Project", "name, maximum line speed, track type (slab / ballasted), comfort level."),
    (
        "2.",
        "Bridge",
        "continuity, damping and one row per span: length and a section (slab, "
        "beam, composite box by height, or direct EI and mass); optional support springs.",
    ),
    (
        "3.",
        "Track",
        "track mass per track (blank = the default of the track type); the "
        "slab-track model of the interaction analysis.",
    ),
    (
        "4.",
        "Trains",
        "HSLM-A (all ten), single HSLM trains, HSLM-B, or user trains with their axles.",
    ),
    (
        "5.",
        "Analysis",
        "method (moving force, interaction or both), speed range and step, "
        "modes and numerics, LM71 factors, interaction settings (realisations, track quality, "
        "seed, speeds).",
    ),
    (
        "6.",
        "Limits",
        "deck acceleration limit, running-safety limits and the EN 1990 "
        "Figure A2.3 comfort table (editable; every curve's status in docs/eurocode-data.md).",
    ),
    (
        "7.",
        "Run",
        "in Excel: ribbon tab ttbi ▸ Run check (the add-in: ttbi excel install); "
        "progress shows in the status bar. Without Excel: ttbi run THIS.xlsx (writes "
        "THIS_results.xlsx; this file is not changed).",
    ),
    (
        "8.",
        "Read",
        "Messages (problems, warnings) → Summary (PASS/FAIL of every check) → "
        "Envelopes, Spans, Modes, Interaction (charts against speed) → Report (printable; "
        "PDF: ttbi report THIS_results.xlsx --pdf) → Log.",
    ),
    (
        "9.",
        "Study",
        "a parametric study over many bridges instead of one: fill in the Study sheet (types, "
        "spans, numbers of spans, heights or sized, trains, speeds, interaction, qualities) "
        "and press ttbi ▸ Run study with the Study sheet active, or run ttbi study THIS.xlsx "
        "(writes THIS_study_results.xlsx). Results: Study summary (with two charts), Study "
        "cases, Study failures.",
    ),
)


def _start(wb: Workbook, names: dict[str, str]) -> None:
    ws = wb[sc.SHEET_START]
    _title(
        ws,
        "ttbi — dynamic design check of railway bridges",
        "EN 1990 Annex A2 / EN 1991-2: HSLM moving-force check; train–track–bridge "
        "interaction: running safety and comfort",
    )
    ws.cell(3, 2, "Template version").font = F_BOLD
    ws.cell(sc.VERSION_CELL.row, sc.VERSION_CELL.col, sc.TEMPLATE_VERSION).font = F_BODY
    names[sc.VERSION_NAME] = _abs(sc.VERSION_CELL)
    ws.cell(4, 2, "Last run").font = F_BOLD
    c = ws.cell(4, 3, f"={sc.STATUS_NAME}")
    c.font = F_BODY
    c.fill = FILL_PREVIEW
    _font_all(ws, 6, 2, "Workflow", F_HEAD)
    for i, (n, sheet, text) in enumerate(WORKFLOW):
        r = 7 + i
        ws.cell(r, 2, f"{n} {sheet}").font = F_BOLD
        ws.cell(r, 3, text).font = F_BODY
    r = 7 + len(WORKFLOW) + 1
    _font_all(ws, r, 2, "Conventions", F_HEAD)
    notes = (
        (
            "Input cell",
            "yellow cells are inputs; every one has a unit, a default, a "
            "description (shown when selected) and data validation.",
            FILL_INPUT,
        ),
        (
            "Preview",
            "grey cells are formulas previewing a value from the inputs; the run "
            "computes everything itself.",
            FILL_PREVIEW,
        ),
        (
            "Protection",
            "labels and formulas are protected (no password: Review ▸ Unprotect "
            "sheet). Keep the sheet names and the defined names (in_*, out_*, msg_*): ttbi "
            "finds every cell through them.",
            None,
        ),
        (
            "Results",
            "the run writes only the result sheets and Messages; it never changes an input cell.",
            None,
        ),
        (
            "Status",
            "values from EN 1991-2 / EN 1990 carry a status; several are UNVERIFIED, "
            "among them the Figure A2.3 curves (digitisations; docs/eurocode-data.md).",
            None,
        ),
    )
    for i, (label, text, fill) in enumerate(notes):
        ws.cell(r + 1 + i, 2, label).font = F_BOLD
        if fill is not None:
            ws.cell(r + 1 + i, 2).fill = fill
        ws.cell(r + 1 + i, 3, text).font = F_BODY
    ws.column_dimensions["A"].width = 2
    ws.column_dimensions["B"].width = 18
    ws.column_dimensions["C"].width = 120
