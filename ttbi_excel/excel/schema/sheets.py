"""The sheets of the template, in tab order, and the template version.

Which sheets take inputs (protected: only the input cells are unlocked), which take results
(written by ttbi), and the Start-sheet cell that holds :data:`TEMPLATE_VERSION`.
"""

from __future__ import annotations

from ttbi_excel.excel._refs import Ref

TEMPLATE_VERSION = "2.5.0"
"""Version of the workbook contract. The major number changes when a defined name, a
sheet or a table layout changes incompatibly; the reader refuses other major versions.
2.0.0: the interaction speed inputs (``in_int_speed_*``), the wider Interaction block with
the reference cases, and the Summary and Report blocks moved to make room for the
interaction facts. 2.2.0: the trains list of the Trains sheet offers the real trains
(docs/real-trains.md), and the default rows of the Figure A2.3 table are the digitisation of
eurocode-facts Addendum 2 (a 2.1 workbook with the old default rows gets the new curves).
2.3.0: the design load effects, span peaks and bridge variants blocks on the Summary sheet,
the Data status column of the checks and the bridge-variants table on the Analysis sheet.
2.4.0: the deck-end inputs at the end of the Analysis sheet (``in_deck_end_e``,
``in_deck_end_overhang``, ``in_deck_end_interaction``, EN 1991-2 6.5.4.5.2); a 2.3 workbook
lacks them and reads them as blank (no deck-end check). 2.5.0: the Spans sheet (each span's
response against speed with its own limits, the line-speed markers, the deck envelope
charts); the sizing search and below-band cells of the Study sheet (``in_study_search``,
``in_study_below_band``); the report title-block fields at the end of the Project sheet
(``in_structure``, ``in_checker``, ``in_revision``, ``in_report_date``) and the Report sheet's
new blocks (title block, input per span, modes, frequency decisions, resonance speeds, check
clauses and notes, design load effects; A4 landscape); a 2.4 workbook runs without them (the
study file's defaults, blank title fields) and says which results it has no room for."""

# ----------------------------------------------------------------------------- sheets
SHEET_START = "Start"
SHEET_PROJECT = "Project"
SHEET_BRIDGE = "Bridge"
SHEET_TRACK = "Track"
SHEET_TRAINS = "Trains"
SHEET_ANALYSIS = "Analysis"
SHEET_LIMITS = "Limits"
SHEET_MESSAGES = "Messages"
SHEET_SUMMARY = "Summary"
SHEET_ENVELOPES = "Envelopes"
SHEET_SPANS = "Spans"
SHEET_MODES = "Modes"
SHEET_INTERACTION = "Interaction"
SHEET_REPORT = "Report"
SHEET_LOG = "Log"
SHEET_LISTS = "Lists"
SHEET_STUDY = "Study"
SHEET_STUDY_SUMMARY = "Study summary"
SHEET_STUDY_CASES = "Study cases"
SHEET_STUDY_FAILURES = "Study failures"

INPUT_SHEETS = (
    SHEET_PROJECT,
    SHEET_BRIDGE,
    SHEET_TRACK,
    SHEET_TRAINS,
    SHEET_ANALYSIS,
    SHEET_LIMITS,
    SHEET_STUDY,
)
"""Sheets an engineer fills in (protected: only the input cells are unlocked)."""

RESULT_SHEETS = (
    SHEET_SUMMARY,
    SHEET_ENVELOPES,
    SHEET_SPANS,
    SHEET_MODES,
    SHEET_INTERACTION,
    SHEET_REPORT,
    SHEET_LOG,
    SHEET_STUDY_SUMMARY,
    SHEET_STUDY_CASES,
    SHEET_STUDY_FAILURES,
)
"""Sheets ttbi writes results into (unprotected; never holding inputs)."""

SHEETS = (
    SHEET_START,
    *INPUT_SHEETS,
    SHEET_MESSAGES,
    *RESULT_SHEETS,
    SHEET_LISTS,
)
"""Every sheet of the template, in tab order (``Lists`` is hidden)."""

VERSION_NAME = "ttbi_template_version"
"""Defined name of the cell holding :data:`TEMPLATE_VERSION` (Start sheet)."""

VERSION_CELL = Ref(SHEET_START, 3, 3, 3, 3)
