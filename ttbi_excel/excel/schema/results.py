"""The result sheets' blocks: fixed-size ranges, addressed by defined names, that Python
fills with values (Messages, Summary, Envelopes, Modes, Interaction, Report, Log), the single
result cells and the Summary's PASS/FAIL formula cell."""

from __future__ import annotations

from ttbi_excel.excel._refs import Ref
from ttbi_excel.excel.schema.base import ResultBlock
from ttbi_excel.excel.schema.sheets import (
    SHEET_ENVELOPES,
    SHEET_INTERACTION,
    SHEET_LOG,
    SHEET_MESSAGES,
    SHEET_MODES,
    SHEET_REPORT,
    SHEET_SPANS,
    SHEET_SUMMARY,
)

MAX_TRAINS = 12
"""Trains the envelope blocks and charts hold (HSLM-A1..A10 and two more)."""

MAX_SPEEDS = 600
"""Speed runs per train the envelope block holds (coarse grid plus refinement)."""

MESSAGES = ResultBlock(
    "msg_list",
    SHEET_MESSAGES,
    7,
    2,
    300,
    ("Level", "Where", "Value found", "Expected / message", "Case-file key"),
    widths=(10, 22, 26, 90, 34),
)
STATUS = Ref(SHEET_MESSAGES, 4, 3, 4, 3)
STATUS_NAME = "msg_status"
STATUS_NOT_RUN = "not run yet"

SUMMARY_INFO = ResultBlock(
    "out_summary_info",
    SHEET_SUMMARY,
    5,
    2,
    16,
    ("Item", "Value"),
    widths=(34, 60),
    header=False,
)
OVERALL_FORMULA = Ref(SHEET_SUMMARY, 3, 3, 3, 3)
OVERALL_NAME = "out_overall"
CHECKS = ResultBlock(
    "out_checks",
    SHEET_SUMMARY,
    24,
    2,
    40,
    (
        "Check",
        "Span",
        "Value",
        "Limit",
        "Unit",
        "Utilisation",
        "Result",
        "Provisional",
        "Governing train",
        "Speed [km/h]",
        "Position [m]",
        "Clause",
        "Note",
    ),
    (
        "General",
        "0",
        "0.000",
        "0.000",
        "General",
        "0.000",
        "General",
        "General",
        "General",
        "0.0",
        "0.00",
        "General",
        "General",
    ),
    (34, 6, 10, 10, 7, 11, 9, 11, 16, 12, 12, 30, 60),
)
CHECK_STATUS = ResultBlock(
    "out_check_status",
    SHEET_SUMMARY,
    CHECKS.row,
    CHECKS.col + CHECKS.n_cols,
    CHECKS.n_rows,
    ("Data status",),
    ("General",),
    (40,),
    since="2.3.0",
)
"""The data status of each check's limit, row by row next to :data:`CHECKS`."""
CHECK_NAME_COL = 0  # 0-based column "Check" in CHECKS
CHECK_RESULT_COL = 6  # 0-based column "Result" in CHECKS
COMPARISON_MARK = "(comparison)"
"""Text in a check's name marking a comparison only: shown with PASS/FAIL, never part of
the overall verdict (the unfiltered wheel unloading of the interaction analysis)."""
DYNAMIC_FACTORS = ResultBlock(
    "out_dynamic_factors",
    SHEET_SUMMARY,
    67,
    2,
    16,
    ("Train", "φ'dyn", "Speed [km/h]", "Span", "Static deflection [mm]"),
    ("General", "0.000", "0.0", "0", "0.000"),
)
FREQUENCY_LIMITS = ResultBlock(
    "out_frequency_limits",
    SHEET_SUMMARY,
    86,
    2,
    10,
    ("Span", "L [m]", "n0 [Hz]", "Lower limit [Hz]", "Upper limit [Hz]", "Within Figure 6.10"),
    ("0", "0.00", "0.000", "0.000", "0.000", "General"),
)

DESIGN_LOAD_EFFECTS = ResultBlock(
    "out_design_load_effects",
    SHEET_SUMMARY,
    100,
    2,
    60,
    (
        "Span",
        "Effect",
        "Unit",
        "Φ·LM71",
        "x Φ·LM71 [m]",
        "Governing train",
        "Speed [km/h]",
        "Dynamic max",
        "x dynamic [m]",
        "Static",
        "φ'dyn",
        "φ''",
        "(1+φ'dyn+φ''/2)·static",
        "Annex C, real trains",
        "Governing",
        "Design value",
        "Clause",
        "Variant",
    ),
    (
        "0",
        "General",
        "General",
        "0",
        "0.00",
        "General",
        "0.0",
        "0",
        "0.00",
        "0",
        "0.000",
        "0.000",
        "0",
        "0",
        "General",
        "0",
        "General",
        "General",
    ),
    since="2.3.0",
)
"""Design moments [kN m] and shears [kN] per span and effect (EN 1991-2 6.4.6.5(3)); three
effects per span, so 20 spans fit."""

SPAN_PEAKS = ResultBlock(
    "out_span_peaks",
    SHEET_SUMMARY,
    164,
    2,
    40,
    (
        "Span",
        "Quantity",
        "Value",
        "Limit",
        "Unit",
        "Utilisation",
        "Governing train",
        "Speed [km/h]",
        "Position [m]",
        "Clause",
        "Variant",
    ),
    (
        "0",
        "General",
        "0.000",
        "0.000",
        "General",
        "0.000",
        "General",
        "0.0",
        "0.00",
        "General",
        "General",
    ),
    since="2.3.0",
)
VARIANTS_OUT = ResultBlock(
    "out_variants",
    SHEET_SUMMARY,
    208,
    2,
    9,
    (
        "Variant",
        "Mass factor",
        "Added mass [kg/m]",
        "EI factor",
        "Source",
        "f1 [Hz]",
        "Result",
        "Largest utilisation",
        "Governing check",
    ),
    ("General", "0.000", "0", "0.000", "General", "0.000", "General", "0.000", "General"),
    since="2.3.0",
)
"""The nominal bridge and each mass/stiffness variant (EN 1991-2 6.4.6.3), when given."""
"""Each span's largest deck acceleration [m/s²] and displacement [mm]; two rows per span,
so 20 spans fit."""

ENV_TOP = 26
ENV_TRAINS = ResultBlock(
    "out_env_trains",
    SHEET_ENVELOPES,
    ENV_TOP,
    3,
    1,
    tuple(f"train {i + 1}" for i in range(MAX_TRAINS * 3)),
    header=False,
)
ENVELOPE = ResultBlock(
    "out_envelope",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    3,
    MAX_SPEEDS,
    tuple(
        h
        for _ in range(MAX_TRAINS)
        for h in ("Speed [km/h]", "Deck acc. [m/s²]", "Deck disp. [mm]")
    ),
    tuple(f for _ in range(MAX_TRAINS) for f in ("0.00", "0.000", "0.000")),
    tuple(w for _ in range(MAX_TRAINS) for w in (10, 10, 10)),
)
ACC_LIMIT_LINE = ResultBlock(
    "out_acc_limit_line",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    ENVELOPE.col + ENVELOPE.n_cols + 1,
    2,
    ("Speed [km/h]", "Acc. limit [m/s²]"),
    ("0.0", "0.00"),
    (10, 10),
)
DISP_LIMIT_LINE = ResultBlock(
    "out_disp_limit_line",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    ACC_LIMIT_LINE.col + 3,
    MAX_SPEEDS,
    ("Speed [km/h]", "Comfort limit [mm]"),
    ("0.0", "0.000"),
    (10, 12),
)
DECK_ENVELOPE = ResultBlock(
    "out_deck_envelope",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    DISP_LIMIT_LINE.col + 3,
    501,
    (
        "x [m]",
        "Max acc. [m/s²]",
        "Train",
        "Speed [km/h]",
        "Max disp. [mm]",
        "Train",
        "Speed [km/h]",
    ),
    ("0.00", "0.000", "General", "0.0", "0.000", "General", "0.0"),
    (9, 10, 11, 10, 10, 11, 10),
)

MAX_SPAN_CHARTS = 10
"""Spans the Spans sheet has charts for (the Bridge sheet's spans table holds 10 rows)."""
SPAN_CHART_ROWS = 18
"""Rows of one row of charts on the Spans sheet (a chart is 8.5 cm high)."""
SPAN_CHARTS_TOP = 4
"""Row of the Spans sheet's first charts (the deck envelope); span k's follow."""
SPAN_CURVE_COLS = 5
"""Columns of one span in :data:`SPAN_CURVES`."""
SPAN_CURVES = ResultBlock(
    "out_span_curves",
    SHEET_SPANS,
    SPAN_CHARTS_TOP + (MAX_SPAN_CHARTS + 1) * SPAN_CHART_ROWS + 3,
    3,
    MAX_SPEEDS,
    tuple(
        h
        for k in range(MAX_SPAN_CHARTS)
        for h in (
            f"Span {k + 1} speed [km/h]",
            f"Span {k + 1} deck acc. [m/s²]",
            f"Span {k + 1} acc. limit [m/s²]",
            f"Span {k + 1} deck disp. [mm]",
            f"Span {k + 1} comfort limit [mm]",
        )
    ),
    tuple(f for _ in range(MAX_SPAN_CHARTS) for f in ("0.0", "0.000", "0.00", "0.000", "0.000")),
    since="2.5.0",
)
"""Each span's largest deck acceleration and displacement over the trains against speed,
with that span's limits (the comfort limit read at each speed up to the line speed, as the
check reads it); blank columns for spans the bridge does not have."""
CHART_LINES = ResultBlock(
    "out_chart_lines",
    SHEET_SPANS,
    SPAN_CURVES.row,
    SPAN_CURVES.col + SPAN_CURVES.n_cols + 1,
    2,
    (
        "V [km/h]",
        "1.2 V [km/h]",
        "Deck x [m]",
        "Acc. limit [m/s²]",
        "Acc. marker [m/s²]",
        "Disp. marker [mm]",
        "Spans disp. marker [mm]",
        *(
            h
            for k in range(MAX_SPAN_CHARTS)
            for h in (f"Span {k + 1} acc. marker [m/s²]", f"Span {k + 1} disp. marker [mm]")
        ),
        "ΔQ/Q0 marker [-]",
        "Contact loss marker [ms]",
        "Car-body acc. marker [m/s²]",
        "Deck acc. 20 Hz marker [m/s²]",
    ),
    ("0.0", "0.0", "0.00", "0.00", *("0.000" for _ in range(7 + 2 * MAX_SPAN_CHARTS))),
    since="2.5.0",
)
"""Two-point lines of the charts: the line speed V and 1.2 V as vertical markers (x: V or
1.2 V twice; y: 0 and the top of each chart's data), the acceleration limit along the deck."""
CHART_LINES_V = 0
CHART_LINES_V12 = 1
CHART_LINES_ACC_TOP = 4
CHART_LINES_DISP_TOP = 5
CHART_LINES_SPANS_DISP_TOP = 6
"""0-based columns of :data:`CHART_LINES`: V, 1.2 V, the marker tops of the acceleration and
displacement charts of the trains and of the Report's chart of every span; span k's
acceleration marker top is :func:`span_marker_col` (k, 0), its displacement's (k, 1)."""


def span_marker_col(k: int, j: int) -> int:
    """Column (0-based) of span k's (0-based) marker top in :data:`CHART_LINES`: j = 0 the
    acceleration chart's, 1 the displacement chart's."""
    return CHART_LINES_SPANS_DISP_TOP + 1 + 2 * k + j


CHART_LINES_INTERACTION_TOP = CHART_LINES_SPANS_DISP_TOP + 1 + 2 * MAX_SPAN_CHARTS
"""First of the four columns of :data:`CHART_LINES` with the marker tops of the Interaction
charts, in their order (wheel unloading, contact loss, car body, deck acceleration)."""


MODES = ResultBlock(
    "out_modes",
    SHEET_MODES,
    26,
    2,
    50,
    ("Mode", "f [Hz]", "ω [rad/s]", "ζ [%]"),
    ("0", "0.000", "0.00", "0.000"),
)
MODE_SHAPE_MODES = 6
MODE_SHAPES = ResultBlock(
    "out_mode_shapes",
    SHEET_MODES,
    26,
    8,
    401,
    ("x [m]", *(f"mode {j + 1}" for j in range(MODE_SHAPE_MODES))),
    ("0.00", *("0.0000" for _ in range(MODE_SHAPE_MODES))),
)

INTERACTION_STATUS = Ref(SHEET_INTERACTION, 3, 2, 3, 2)
INTERACTION_STATUS_NAME = "out_interaction_status"
INTERACTION_CASES_ROW = 26
"""Row of the group labels above the Interaction block (the case, the two references)."""
INTERACTION = ResultBlock(
    "out_interaction",
    SHEET_INTERACTION,
    28,
    2,
    200,
    (
        "Speed [km/h]",
        # the bridge case: worst of the realisations, with the limits of the checks
        "ΔQ/Q0 20 Hz [-]",
        "ΔQ/Q0 20 Hz limit [-]",
        "ΔQ/Q0 unfiltered [-]",
        "ΔQ/Q0 unfiltered limit [-]",
        "Contact loss [ms]",
        "Contact loss limit [ms]",
        "Car-body acc. [m/s²]",
        "Car-body acc. limit [m/s²]",
        "Deck acc. 20 Hz [m/s²]",
        "Deck acc. limit [m/s²]",
        "Deck disp. 20 Hz [mm]",
        # plain track: the same profiles without the bridge
        "Plain track ΔQ/Q0 20 Hz [-]",
        "Plain track ΔQ/Q0 unfiltered [-]",
        "Plain track contact loss [ms]",
        "Plain track car-body acc. [m/s²]",
        # the bridge with a smooth rail
        "Smooth ΔQ/Q0 20 Hz [-]",
        "Smooth ΔQ/Q0 unfiltered [-]",
        "Smooth contact loss [ms]",
        "Smooth car-body acc. [m/s²]",
        "Smooth deck acc. 20 Hz [m/s²]",
        "Smooth deck disp. 20 Hz [mm]",
    ),
    (
        "0.0",
        "0.000",
        "0.00",
        "0.000",
        "0.00",
        "0.0",
        "0.0",
        "0.000",
        "0.00",
        "0.000",
        "0.00",
        "0.000",
        "0.000",
        "0.000",
        "0.0",
        "0.000",
        "0.000",
        "0.000",
        "0.0",
        "0.000",
        "0.000",
        "0.000",
    ),
    tuple(12 for _ in range(22)),
)
INTERACTION_GROUPS = (
    (0, "Speed"),
    (1, "Bridge (the case): worst of the realisations"),
    (12, "Plain track (reference: the same profiles, no bridge)"),
    (16, "Smooth rail (reference: the bridge without irregularities)"),
)
"""Group labels above the Interaction block: first column (0-based) and text."""

REPORT_SINCE = "2.5.0"
"""The template version that added the Report's title block, input echo per span, modes,
frequency decisions, resonance speeds, check clauses and notes, design load effects and
interaction summary."""
REPORT_TITLE = ResultBlock(
    "out_report_title",
    SHEET_REPORT,
    1,
    2,
    3,
    ("title",),
    header=False,
)
REPORT_TITLE_BLOCK = ResultBlock(
    "out_report_title_block",
    SHEET_REPORT,
    5,
    2,
    7,
    ("Item", "Value"),
    header=False,
    since=REPORT_SINCE,
)
"""Project, structure, reference, revision, author, checker and date."""
REPORT_INFO = ResultBlock(
    "out_report_info",
    SHEET_REPORT,
    13,
    2,
    11,
    ("Item", "Value"),
    header=False,
)
REPORT_SPANS = ResultBlock(
    "out_report_spans",
    SHEET_REPORT,
    27,
    2,
    10,
    (
        "Span: section",
        "L [m]",
        "E [GPa]",
        "EI [GN·m²]",
        "m [t/m]",
        "Struct. [t/m]",
        "Track [t/m]",
        "ζ [%]",
        "Height [m]",
        "Tracks",
        "Dimensions",
        "Supports (left; right)",
    ),
    ("General", "0.00", "0.0", "0.00", "0.00", "0.00", "0.00", "0.000", "0.000", "0"),
    since=REPORT_SINCE,
)
"""The input echo of each span: section, E, EI, mass per metre (structure and track),
damping, dimensions and supports (10 spans; more are on the Log sheet)."""
REPORT_MODES = ResultBlock(
    "out_report_modes",
    SHEET_REPORT,
    40,
    2,
    8,
    ("Mode", "f [Hz]", "ω [rad/s]", "ζ [%]"),
    ("0", "0.000", "0.00", "0.000"),
    since=REPORT_SINCE,
)
REPORT_DECISIONS = ResultBlock(
    "out_report_decisions",
    SHEET_REPORT,
    49,
    2,
    4,
    ("Item", "Value"),
    header=False,
    since=REPORT_SINCE,
)
"""The speed range, the Figure 6.9 decision and the Figure 6.10 band of each span."""
REPORT_RESONANCE = ResultBlock(
    "out_report_resonance",
    SHEET_REPORT,
    56,
    2,
    12,
    (
        "Train (coach length D)",
        "D [m]",
        "f1·D [km/h]",
        "f1·D/2 [km/h]",
        "f1·D/3 [km/h]",
        "f2·D [km/h]",
        "f3·D [km/h]",
        "Within the speed range",
    ),
    ("General", "0.00", "0.0", "0.0", "0.0", "0.0", "0.0", "General"),
    since=REPORT_SINCE,
)
"""Resonance speeds v = f_j·D/i (EN 1991-2 6.4.6.2) of each train with a regular coach
length D, for the first modes."""
REPORT_CHECKS = ResultBlock(
    "out_report_checks",
    SHEET_REPORT,
    71,
    2,
    40,
    (
        "Check",
        "Span",
        "Value",
        "Limit",
        "Unit",
        "Util.",
        "Result",
        "Governing",
        "v [km/h]",
        "x [m]",
    ),
    ("General", "0", "0.000", "0.000", "General", "0.000", "General", "General", "0.0", "0.00"),
    (36, 7, 9, 9, 7, 6, 9, 11, 8, 8),
)
REPORT_CHECK_NOTES = ResultBlock(
    "out_report_check_notes",
    SHEET_REPORT,
    REPORT_CHECKS.row,
    REPORT_CHECKS.col + REPORT_CHECKS.n_cols,
    REPORT_CHECKS.n_rows,
    ("Clause", "How the limit was derived", "Data status"),
    widths=(40, 42, 22),
    since=REPORT_SINCE,
)
"""Clause, note (how the limit was derived: L/δ, k, b_v, Φ, α) and data status of each
check, row by row next to :data:`REPORT_CHECKS`."""
REPORT_DESIGN = ResultBlock(
    "out_report_design",
    SHEET_REPORT,
    114,
    2,
    30,
    (
        "Span: effect",
        "Unit",
        "Φ·LM71",
        "Dynamic (1+φ'+φ''/2)·S",
        "Annex C real trains",
        "Design value",
        "Governing",
        "Train",
        "v [km/h]",
        "x [m]",
        "Clause",
        "Variant",
    ),
    ("General", "General", "0", "0", "0", "0", "General", "General", "0.0", "0.00"),
    since=REPORT_SINCE,
)
"""Design moments [kN m] and shears [kN] per span and effect, EN 1991-2 6.4.6.5(3): the
larger of Φ·LM71 and the dynamic HSLM effect (10 spans)."""
REPORT_INTERACTION = ResultBlock(
    "out_report_interaction",
    SHEET_REPORT,
    REPORT_DESIGN.ref.last_row + 4,
    2,
    6,
    ("Index", "Unit", "Bridge", "Plain track", "Smooth rail", "Limit", "Result", "Clause"),
    ("General", "General", "0.000", "0.000", "0.000", "0.000", "General", "General"),
    since=REPORT_SINCE,
)
"""The interaction study's indices, worst over its speeds: the bridge against the plain track
and the smooth rail (its references), the limit, the check's result and its clause."""
REPORT_CHARTS_ROW = REPORT_INTERACTION.ref.last_row + 3
"""Anchor row of the Report's first chart (after the interaction summary)."""
REPORT_PAGE_BREAK = REPORT_CHARTS_ROW + 18
"""Last row of the page with the first chart (the second chart starts the next page)."""
REPORT_NOTES = ResultBlock(
    "out_report_notes",
    SHEET_REPORT,
    REPORT_PAGE_BREAK + 22,
    2,
    20,
    ("Notes and warnings",),
)
REPORT_LAST_COL = REPORT_CHECK_NOTES.ref.last_col
"""Last column of the Report's print area (the checks' data status)."""

LOG = ResultBlock(
    "out_log",
    SHEET_LOG,
    5,
    2,
    900,
    ("Section", "Item", "Value", "Unit / note"),
    widths=(14, 34, 40, 40),
)
CASE_TEXT = ResultBlock(
    "out_case_file",
    SHEET_LOG,
    5,
    7,
    600,
    ("Equivalent case file (TOML, docs/case-file.md)",),
    widths=(100,),
)

RESULT_BLOCKS: tuple[ResultBlock, ...] = (
    MESSAGES,
    SUMMARY_INFO,
    CHECKS,
    CHECK_STATUS,
    DYNAMIC_FACTORS,
    FREQUENCY_LIMITS,
    DESIGN_LOAD_EFFECTS,
    SPAN_PEAKS,
    VARIANTS_OUT,
    ENV_TRAINS,
    ENVELOPE,
    ACC_LIMIT_LINE,
    DISP_LIMIT_LINE,
    DECK_ENVELOPE,
    SPAN_CURVES,
    CHART_LINES,
    MODES,
    MODE_SHAPES,
    INTERACTION,
    REPORT_TITLE,
    REPORT_TITLE_BLOCK,
    REPORT_INFO,
    REPORT_SPANS,
    REPORT_MODES,
    REPORT_DECISIONS,
    REPORT_RESONANCE,
    REPORT_CHECKS,
    REPORT_CHECK_NOTES,
    REPORT_DESIGN,
    REPORT_INTERACTION,
    REPORT_NOTES,
    LOG,
    CASE_TEXT,
)
"""Every result block; each is a defined name."""

RESULT_CELLS: dict[str, Ref] = {
    STATUS_NAME: STATUS,
    INTERACTION_STATUS_NAME: INTERACTION_STATUS,
}
"""Single result cells written by Python (defined names)."""

FORMULA_CELLS: dict[str, Ref] = {OVERALL_NAME: OVERALL_FORMULA}
"""Result-sheet formula cells (PASS/FAIL flags) with a defined name."""
