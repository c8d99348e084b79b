"""The native charts of the template: each a scatter chart drawing from result blocks, and
the series colours."""

from __future__ import annotations

from dataclasses import dataclass

from ttbi_excel.excel.schema.results import (
    ACC_LIMIT_LINE,
    DISP_LIMIT_LINE,
    ENVELOPE,
    INTERACTION,
    MAX_TRAINS,
    MODE_SHAPE_MODES,
    MODE_SHAPES,
    REPORT_CHARTS_ROW,
    REPORT_PAGE_BREAK,
)
from ttbi_excel.excel.schema.sheets import (
    SHEET_ENVELOPES,
    SHEET_INTERACTION,
    SHEET_MODES,
    SHEET_REPORT,
)


@dataclass(frozen=True)
class ChartSpec:
    """A scatter chart of the template (data from result blocks).

    ``series``: (title, x block, x column, y block, y column, colour) per series; an empty
    title takes the name from the envelope train-name cell above the series. The last series
    is a limit line (dashed) when ``dashed_last``; ``dashed`` lists further dashed series
    (0-based), e.g. a second limit.
    """

    sheet: str
    anchor: str
    title: str
    x_title: str
    y_title: str
    series: tuple[tuple[str, str, int, str, int, str], ...]
    width: float = 16.0
    height: float = 8.5
    dashed_last: bool = True
    dashed: tuple[int, ...] = ()


TRAIN_COLOURS = (
    "1F77B4",
    "FF7F0E",
    "2CA02C",
    "9467BD",
    "8C564B",
    "E377C2",
    "7F7F7F",
    "BCBD22",
    "17BECF",
    "AEC7E8",
    "FFBB78",
    "98DF8A",
)
"""Series colours of the trains (tab10 and light variants); limit lines are red, dashed."""
LIMIT_COLOUR = "D62728"
COMPARISON_COLOUR = "FF9896"
"""Colour of a comparison limit line (the unfiltered wheel unloading)."""
REFERENCE_COLOUR = "7F7F7F"
"""Colour of the plain-track reference series on the Interaction charts."""
SMOOTH_COLOUR = "2CA02C"
"""Colour of the smooth-rail reference series on the Interaction charts."""


def _train_series(y_col: int) -> tuple[tuple[str, str, int, str, int, str], ...]:
    return tuple(
        ("", ENVELOPE.name, 3 * i, ENVELOPE.name, 3 * i + y_col, TRAIN_COLOURS[i])
        for i in range(MAX_TRAINS)
    )


CHARTS: tuple[ChartSpec, ...] = (
    ChartSpec(
        SHEET_ENVELOPES,
        "B3",
        "Deck acceleration against speed",
        "Speed [km/h]",
        "Max deck acceleration [m/s²]",
        (
            *_train_series(1),
            ("limit", ACC_LIMIT_LINE.name, 0, ACC_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
    ),
    ChartSpec(
        SHEET_ENVELOPES,
        "L3",
        "Deck displacement against speed",
        "Speed [km/h]",
        "Max deck displacement [mm]",
        (
            *_train_series(2),
            ("comfort limit", DISP_LIMIT_LINE.name, 0, DISP_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
    ),
    ChartSpec(
        SHEET_MODES,
        "B3",
        "Mode shapes (scaled to a unit maximum)",
        "x [m]",
        "Shape [-]",
        tuple(
            (f"mode {j + 1}", MODE_SHAPES.name, 0, MODE_SHAPES.name, j + 1, TRAIN_COLOURS[j])
            for j in range(MODE_SHAPE_MODES)
        ),
        width=24.0,
        dashed_last=False,
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "B5",
        "Wheel unloading against speed",
        "Speed [km/h]",
        "ΔQ/Q0 [-]",
        (
            ("ΔQ/Q0 20 Hz", INTERACTION.name, 0, INTERACTION.name, 1, TRAIN_COLOURS[0]),
            ("ΔQ/Q0 unfiltered", INTERACTION.name, 0, INTERACTION.name, 3, TRAIN_COLOURS[1]),
            ("plain track, 20 Hz", INTERACTION.name, 0, INTERACTION.name, 12, REFERENCE_COLOUR),
            (
                "limit unfiltered (comparison)",
                INTERACTION.name,
                0,
                INTERACTION.name,
                4,
                COMPARISON_COLOUR,
            ),
            ("limit 20 Hz", INTERACTION.name, 0, INTERACTION.name, 2, LIMIT_COLOUR),
        ),
        width=12.0,
        dashed=(3,),
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "H5",
        "Contact loss against speed",
        "Speed [km/h]",
        "Duration [ms]",
        (
            ("contact loss", INTERACTION.name, 0, INTERACTION.name, 5, TRAIN_COLOURS[0]),
            ("plain track", INTERACTION.name, 0, INTERACTION.name, 14, REFERENCE_COLOUR),
            ("limit", INTERACTION.name, 0, INTERACTION.name, 6, LIMIT_COLOUR),
        ),
        width=12.0,
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "N5",
        "Car-body acceleration against speed",
        "Speed [km/h]",
        "Acceleration [m/s²]",
        (
            ("car body", INTERACTION.name, 0, INTERACTION.name, 7, TRAIN_COLOURS[0]),
            ("plain track", INTERACTION.name, 0, INTERACTION.name, 15, REFERENCE_COLOUR),
            ("limit", INTERACTION.name, 0, INTERACTION.name, 8, LIMIT_COLOUR),
        ),
        width=12.0,
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "T5",
        "Deck acceleration (20 Hz) against speed",
        "Speed [km/h]",
        "Acceleration [m/s²]",
        (
            ("deck, 20 Hz", INTERACTION.name, 0, INTERACTION.name, 9, TRAIN_COLOURS[0]),
            ("smooth rail", INTERACTION.name, 0, INTERACTION.name, 20, SMOOTH_COLOUR),
            ("limit", INTERACTION.name, 0, INTERACTION.name, 10, LIMIT_COLOUR),
        ),
        width=12.0,
    ),
    ChartSpec(
        SHEET_REPORT,
        f"B{REPORT_CHARTS_ROW}",
        "Deck acceleration against speed",
        "Speed [km/h]",
        "Max deck acceleration [m/s²]",
        (
            *_train_series(1),
            ("limit", ACC_LIMIT_LINE.name, 0, ACC_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
        width=17.5,
        height=9.0,
    ),
    ChartSpec(
        SHEET_REPORT,
        f"B{REPORT_PAGE_BREAK + 1}",
        "Deck displacement against speed",
        "Speed [km/h]",
        "Max deck displacement [mm]",
        (
            *_train_series(2),
            ("comfort limit", DISP_LIMIT_LINE.name, 0, DISP_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
        width=17.5,
        height=9.0,
    ),
)
"""Native charts of the template, all drawing from result blocks."""
