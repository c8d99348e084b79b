"""The study result sheets: the summary columns per bridge (also those of the export
workbook), the verdict columns, the chart limit lines, the failures, and where the blocks go
(:class:`StudyLayout`, :func:`study_layout`: the template's study sheets or an export
workbook sized to the study)."""

from __future__ import annotations

from dataclasses import dataclass

from ttbi_excel.excel._refs import Ref
from ttbi_excel.excel.schema.base import ResultBlock
from ttbi_excel.excel.schema.sheets import (
    SHEET_STUDY_CASES,
    SHEET_STUDY_FAILURES,
    SHEET_STUDY_SUMMARY,
)


@dataclass(frozen=True)
class StudyColumn:
    """One column of the study summary: a ``StudyResult.summary()`` column shown with its
    unit (cell value = summary value × ``scale``)."""

    key: str
    header: str
    scale: float = 1.0
    number_format: str = "General"
    width: float = 11.0


STUDY_SUMMARY_COLUMNS: tuple[StudyColumn, ...] = (
    StudyColumn("bridge", "Bridge", width=44.0),
    StudyColumn("kind", "Section type"),
    StudyColumn("span_m", "Span [m]", number_format="0.00"),
    StudyColumn("n_spans", "Spans [-]", number_format="0"),
    StudyColumn("height_m", "Height [m]", number_format="0.000"),
    StudyColumn("sized", "Sized"),
    StudyColumn("sizing_governing", "Sizing governed by", width=22.0),
    StudyColumn("n0_hz", "n0 [Hz]", number_format="0.00"),
    StudyColumn("n0_in_band", "n0 in Figure 6.10 band"),
    StudyColumn("governing_check", "Governing check", width=22.0),
    StudyColumn("utilisation", "Utilisation [-]", number_format="0.000"),
    StudyColumn("critical_train", "Critical train"),
    StudyColumn("critical_speed_kmh", "Critical speed [km/h]", number_format="0.0"),
    StudyColumn("mf_deck_acceleration", "Deck acceleration, moving force [m/s²]", 1.0, "0.000"),
    StudyColumn("mf_deck_acceleration_limit", "Deck acceleration limit [m/s²]", 1.0, "0.00"),
    StudyColumn("mf_deck_acceleration_utilisation", "Deck acceleration util. [-]", 1.0, "0.000"),
    StudyColumn("mf_deck_acceleration_train", "Deck acceleration train"),
    StudyColumn("mf_deck_acceleration_speed_kmh", "Deck acceleration at [km/h]", 1.0, "0.0"),
    StudyColumn("mf_comfort_deflection", "Comfort deflection [mm]", 1e3, "0.00"),
    StudyColumn("mf_comfort_deflection_limit", "Comfort deflection limit [mm]", 1e3, "0.00"),
    StudyColumn("mf_comfort_deflection_utilisation", "Comfort deflection util. [-]", 1.0, "0.000"),
    StudyColumn("mf_comfort_deflection_train", "Comfort deflection train"),
    StudyColumn("mf_comfort_deflection_speed_kmh", "Comfort deflection at [km/h]", 1.0, "0.0"),
    StudyColumn("eurocode_passed", "Moving-force check"),
    StudyColumn("quality", "Track quality"),
    StudyColumn("interaction_train", "Interaction train"),
    StudyColumn("delta_q_filtered", "ΔQ/Q0 20 Hz, bridge [-]", 1.0, "0.000"),
    StudyColumn("delta_q_filtered_plain", "ΔQ/Q0 20 Hz, plain track [-]", 1.0, "0.000"),
    StudyColumn("delta_q_filtered_smooth", "ΔQ/Q0 20 Hz, smooth rail [-]", 1.0, "0.000"),
    StudyColumn("delta_q_unfiltered", "ΔQ/Q0 unfiltered, bridge [-]", 1.0, "0.000"),
    StudyColumn("delta_q_unfiltered_plain", "ΔQ/Q0 unfiltered, plain track [-]", 1.0, "0.000"),
    StudyColumn("contact_loss_duration", "Contact loss, bridge [ms]", 1e3, "0.0"),
    StudyColumn("contact_loss_duration_plain", "Contact loss, plain track [ms]", 1e3, "0.0"),
    StudyColumn("car_body_acceleration", "Car-body acceleration, bridge [m/s²]", 1.0, "0.000"),
    StudyColumn(
        "car_body_acceleration_plain", "Car-body acceleration, plain track [m/s²]", 1.0, "0.000"
    ),
    StudyColumn(
        "car_body_acceleration_smooth", "Car-body acceleration, smooth rail [m/s²]", 1.0, "0.000"
    ),
    StudyColumn("deck_acceleration", "Deck acceleration 20 Hz, bridge [m/s²]", 1.0, "0.000"),
    StudyColumn(
        "deck_acceleration_smooth", "Deck acceleration 20 Hz, smooth rail [m/s²]", 1.0, "0.000"
    ),
    StudyColumn("deck_displacement", "Deck displacement, bridge [mm]", 1e3, "0.00"),
    StudyColumn("running_safety_passed", "Running safety"),
    StudyColumn("comfort_passed", "Comfort"),
    StudyColumn("delta_q_unfiltered_passed", "ΔQ/Q0 unfiltered ≤ 0.8 (comparison)"),
    StudyColumn("comfort_limit", "Car-body limit b_v [m/s²]", 1.0, "0.00"),
    StudyColumn("bridge_id", "Bridge id", width=16.0),
)
"""The summary table per bridge and track quality (``StudyResult.summary()``), in order."""

STUDY_VERDICT_KEYS = (
    "eurocode_passed",
    "running_safety_passed",
    "comfort_passed",
    "delta_q_unfiltered_passed",
)
"""Summary columns shown as PASS / FAIL."""

STUDY_LINE_HEADERS = (
    "deck limit: ΔQ/Q0 [-]",
    "deck limit [m/s²]",
    "ΔQ/Q0 limit [-]",
    "ΔQ/Q0 limit: deck [m/s²]",
    "util. 1.0: car body [m/s²]",
    "util. 1.0 [-]",
    "b_v [m/s²]",
    "b_v: util. [-]",
)
"""The chart limit lines (two points per line, x and y columns)."""

STUDY_FAILURE_HEADERS = (
    "Case id",
    "Stage",
    "Bridge",
    "Train",
    "Speed [km/h]",
    "Error",
)

MAX_STUDY_ROWS = 300
"""Summary rows (bridges × track qualities) the template holds."""
MAX_STUDY_CASES = 5000
"""Cases the template's Study cases sheet holds (the results table and the export hold all)."""
MAX_STUDY_CASE_COLUMNS = 60
MAX_STUDY_FAILURES = 1000


@dataclass(frozen=True)
class StudyLayout:
    """Where the study results go: the template's study sheets, or an export workbook.

    Attributes
    ----------
    status : Ref
        One cell: what the results are.
    info, summary, lines, cases, failures : ResultBlock
        Key facts, the summary per bridge, the chart limit lines, every case (its own
        header row first), the failed cases.
    chart_anchors : tuple of str
        Top-left cells of the two charts (summary sheet).
    """

    status: Ref
    info: ResultBlock
    summary: ResultBlock
    lines: ResultBlock
    cases: ResultBlock
    failures: ResultBlock
    chart_anchors: tuple[str, str]

    @property
    def blocks(self) -> tuple[ResultBlock, ...]:
        """Every block."""
        return (self.info, self.summary, self.lines, self.cases, self.failures)

    def names(self) -> dict[str, Ref]:
        """Defined name → range."""
        out = {b.name: b.ref for b in self.blocks}
        out[STUDY_STATUS_NAME] = self.status
        return out


STUDY_STATUS_NAME = "out_study_status"
STUDY_CHART_ROW = 15
STUDY_SUMMARY_ROW = 36


def study_layout(
    summary_sheet: str,
    cases_sheet: str,
    failures_sheet: str,
    n_summary: int = MAX_STUDY_ROWS,
    n_cases: int = MAX_STUDY_CASES,
    n_case_columns: int = MAX_STUDY_CASE_COLUMNS,
    n_failures: int = MAX_STUDY_FAILURES,
) -> StudyLayout:
    """The study result blocks on the given sheets, with the given capacities."""
    return StudyLayout(
        status=Ref(summary_sheet, 3, 3, 3, 3),
        info=ResultBlock(
            "out_study_info", summary_sheet, 6, 2, 8, ("Item", "Value"), widths=(44, 60)
        ),
        summary=ResultBlock(
            "out_study_summary",
            summary_sheet,
            STUDY_SUMMARY_ROW,
            2,
            max(1, n_summary),
            tuple(c.header for c in STUDY_SUMMARY_COLUMNS),
            tuple(c.number_format for c in STUDY_SUMMARY_COLUMNS),
        ),
        lines=ResultBlock(
            "out_study_lines", summary_sheet, 6, 5, 5, STUDY_LINE_HEADERS, ("0.000",) * 8
        ),
        cases=ResultBlock(
            "out_study_cases",
            cases_sheet,
            4,
            2,
            max(1, n_cases) + 1,
            tuple(f"column {j + 1}" for j in range(n_case_columns)),
            header=False,
        ),
        failures=ResultBlock(
            "out_study_failures",
            failures_sheet,
            5,
            2,
            max(1, n_failures),
            STUDY_FAILURE_HEADERS,
            widths=(16, 12, 44, 11, 12, 90),
        ),
        chart_anchors=(f"B{STUDY_CHART_ROW}", f"J{STUDY_CHART_ROW}"),
    )


STUDY_LAYOUT = study_layout(SHEET_STUDY_SUMMARY, SHEET_STUDY_CASES, SHEET_STUDY_FAILURES)
"""The study result sheets of the template (the Run-study button writes them)."""
