"""The native charts of the template: each a scatter chart drawing from result blocks, and
the series colours."""

from __future__ import annotations

from dataclasses import dataclass, replace

from ttbi_excel.excel.schema.results import (
    ACC_LIMIT_LINE,
    CHART_LINES,
    CHART_LINES_ACC_TOP,
    CHART_LINES_DISP_TOP,
    CHART_LINES_INTERACTION_TOP,
    CHART_LINES_SPANS_DISP_TOP,
    CHART_LINES_V,
    CHART_LINES_V12,
    DECK_ENVELOPE,
    ENVELOPE,
    INTERACTION,
    MAX_SPAN_CHARTS,
    MAX_TRAINS,
    MODE_SHAPE_MODES,
    MODE_SHAPES,
    REPORT_CHARTS_ROW,
    REPORT_PAGE_BREAK,
    SPAN_CHART_ROWS,
    SPAN_CHARTS_TOP,
    SPAN_CURVE_COLS,
    SPAN_CURVES,
    span_marker_col,
)
from ttbi_excel.excel.schema.sheets import (
    SHEET_ENVELOPES,
    SHEET_INTERACTION,
    SHEET_MODES,
    SHEET_REPORT,
    SHEET_SPANS,
)

Series = tuple[str, str, int, str, int, str]
"""(title, x block, x column, y block, y column, colour) of one chart series."""


@dataclass(frozen=True)
class ChartSpec:
    """A scatter chart of the template (data from result blocks).

    ``series``: (title, x block, x column, y block, y column, colour) per series; an empty
    title takes the name from the envelope train-name cell above the series. The last series
    is a limit line (dashed) when ``dashed_last``; ``dashed`` lists further dashed series
    (0-based), e.g. a second limit; ``dotted`` the markers (the line speed and 1.2 × it).
    ``x_format`` and ``y_format`` are the number formats of the axes' tick labels. A series
    without data keeps no legend entry in a run's results (:func:`ttbi_excel.excel.template.
    charts.hide_empty_series`).
    """

    sheet: str
    anchor: str
    title: str
    x_title: str
    y_title: str
    series: tuple[Series, ...]
    width: float = 16.0
    height: float = 8.5
    dashed_last: bool = True
    dashed: tuple[int, ...] = ()
    dotted: tuple[int, ...] = ()
    x_format: str = "0"
    y_format: str = "General"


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


def _train_series(y_col: int) -> tuple[Series, ...]:
    return tuple(
        ("", ENVELOPE.name, 3 * i, ENVELOPE.name, 3 * i + y_col, TRAIN_COLOURS[i])
        for i in range(MAX_TRAINS)
    )


MARKER_COLOUR = "404040"
"""Colour of the line-speed markers (dotted)."""


def _markers(y_col: int) -> tuple[Series, ...]:
    """The vertical markers at the line speed V and at 1.2 V (EN 1991-2 6.4.6.2), up to the
    top held in column ``y_col`` of :data:`CHART_LINES`."""
    b = CHART_LINES.name
    return (
        ("line speed V", b, CHART_LINES_V, b, y_col, MARKER_COLOUR),
        ("1.2 × V", b, CHART_LINES_V12, b, y_col, MARKER_COLOUR),
    )


def _speed_chart(
    sheet: str,
    anchor: str,
    title: str,
    y_title: str,
    curves: tuple[Series, ...],
    marker_col: int,
    limit: Series | None,
    **kw: object,
) -> ChartSpec:
    """A chart against speed: the curves, the two markers (dotted), the limit (dashed, last)."""
    series = (*curves, *_markers(marker_col), *(() if limit is None else (limit,)))
    n = len(curves)
    return ChartSpec(
        sheet,
        anchor,
        title,
        "Speed [km/h]",
        y_title,
        series,
        dashed_last=limit is not None,
        dotted=(n, n + 1),
        **kw,  # type: ignore[arg-type]
    )


ACC_TITLE = "Max deck acceleration [m/s²]"
DISP_TITLE = "Max deck displacement [mm]"
ACC_LIMIT: Series = ("limit", ACC_LIMIT_LINE.name, 0, ACC_LIMIT_LINE.name, 1, LIMIT_COLOUR)


def _span_col(k: int, j: int) -> int:
    """Column of span k (0-based) in :data:`SPAN_CURVES`: 0 speed, 1 acc., 2 acc. limit,
    3 disp., 4 comfort limit."""
    return SPAN_CURVE_COLS * k + j


def _spans_displacement(sheet: str, anchor: str, **kw: object) -> ChartSpec:
    """Each span's displacement against speed with that span's comfort limit (same colour,
    dashed), and the markers."""
    b = SPAN_CURVES.name
    curves: list[Series] = []
    for k in range(MAX_SPAN_CHARTS):
        c = TRAIN_COLOURS[k]
        curves.append((f"span {k + 1}", b, _span_col(k, 0), b, _span_col(k, 3), c))
        curves.append((f"span {k + 1} limit", b, _span_col(k, 0), b, _span_col(k, 4), c))
    spec = _speed_chart(
        sheet,
        anchor,
        "Deck displacement of each span against speed, with its comfort limit",
        DISP_TITLE,
        tuple(curves),
        CHART_LINES_SPANS_DISP_TOP,
        None,
        **kw,
    )
    return replace(spec, dashed=tuple(range(1, len(curves), 2)))


def _span_charts(k: int) -> tuple[ChartSpec, ChartSpec]:
    """Span k's (0-based) acceleration and displacement against speed, with its limits."""
    b = SPAN_CURVES.name
    row = SPAN_CHARTS_TOP + (k + 1) * SPAN_CHART_ROWS
    acc = _speed_chart(
        SHEET_SPANS,
        f"B{row}",
        f"Span {k + 1}: deck acceleration against speed",
        ACC_TITLE,
        (("deck acceleration", b, _span_col(k, 0), b, _span_col(k, 1), TRAIN_COLOURS[0]),),
        span_marker_col(k, 0),
        ("limit", b, _span_col(k, 0), b, _span_col(k, 2), LIMIT_COLOUR),
    )
    disp = _speed_chart(
        SHEET_SPANS,
        f"L{row}",
        f"Span {k + 1}: deck displacement against speed",
        DISP_TITLE,
        (("deck displacement", b, _span_col(k, 0), b, _span_col(k, 3), TRAIN_COLOURS[0]),),
        span_marker_col(k, 1),
        ("comfort limit", b, _span_col(k, 0), b, _span_col(k, 4), LIMIT_COLOUR),
    )
    return acc, disp


DECK_CHARTS = (
    ChartSpec(
        SHEET_SPANS,
        f"B{SPAN_CHARTS_TOP}",
        "Deck acceleration along the deck (largest over trains and speeds)",
        "x [m]",
        ACC_TITLE,
        (
            ("deck acceleration", DECK_ENVELOPE.name, 0, DECK_ENVELOPE.name, 1, TRAIN_COLOURS[0]),
            ("limit", CHART_LINES.name, 2, CHART_LINES.name, 3, LIMIT_COLOUR),
        ),
    ),
    ChartSpec(
        SHEET_SPANS,
        f"L{SPAN_CHARTS_TOP}",
        "Deck displacement along the deck (largest over trains and speeds)",
        "x [m]",
        DISP_TITLE,
        (("deck displacement", DECK_ENVELOPE.name, 0, DECK_ENVELOPE.name, 4, TRAIN_COLOURS[0]),),
        dashed_last=False,
    ),
)
"""The deck envelope: at each deck point the largest value over trains and speeds."""


def _with_markers(spec: ChartSpec, k: int) -> ChartSpec:
    """An Interaction chart with the markers at V and 1.2 V before its limit (the last
    series), up to the top in the k-th Interaction column of :data:`CHART_LINES`."""
    *curves, limit = spec.series
    n = len(curves)
    markers = _markers(CHART_LINES_INTERACTION_TOP + k)
    return replace(spec, series=(*curves, *markers, limit), dotted=(n, n + 1))


INTERACTION_CHARTS = tuple(
    _with_markers(spec, k)
    for k, spec in enumerate(
        (
            ChartSpec(
                SHEET_INTERACTION,
                "B5",
                "Wheel unloading against speed",
                "Speed [km/h]",
                "ΔQ/Q0 [-]",
                (
                    ("ΔQ/Q0 20 Hz", INTERACTION.name, 0, INTERACTION.name, 1, TRAIN_COLOURS[0]),
                    (
                        "ΔQ/Q0 unfiltered",
                        INTERACTION.name,
                        0,
                        INTERACTION.name,
                        3,
                        TRAIN_COLOURS[1],
                    ),
                    (
                        "plain track, 20 Hz",
                        INTERACTION.name,
                        0,
                        INTERACTION.name,
                        12,
                        REFERENCE_COLOUR,
                    ),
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
        )
    )
)
"""The Interaction sheet's charts: the bridge case, its reference and its limits against
speed, with the markers."""


CHARTS: tuple[ChartSpec, ...] = (
    _speed_chart(
        SHEET_ENVELOPES,
        "B3",
        "Deck acceleration against speed",
        ACC_TITLE,
        _train_series(1),
        CHART_LINES_ACC_TOP,
        ACC_LIMIT,
    ),
    _speed_chart(
        SHEET_ENVELOPES,
        "L3",
        "Deck displacement against speed (limits: Spans sheet)",
        DISP_TITLE,
        _train_series(2),
        CHART_LINES_DISP_TOP,
        None,
    ),
    *DECK_CHARTS,
    *(spec for k in range(MAX_SPAN_CHARTS) for spec in _span_charts(k)),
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
    *INTERACTION_CHARTS,
    _speed_chart(
        SHEET_REPORT,
        f"B{REPORT_CHARTS_ROW}",
        "Deck acceleration against speed",
        ACC_TITLE,
        _train_series(1),
        CHART_LINES_ACC_TOP,
        ACC_LIMIT,
        width=17.5,
        height=9.0,
    ),
    _spans_displacement(SHEET_REPORT, f"B{REPORT_PAGE_BREAK + 1}", width=17.5, height=9.0),
)
"""Native charts of the template, all drawing from result blocks."""
