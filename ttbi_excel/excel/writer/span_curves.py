"""The Spans sheet's data: each span's response against speed with its own limits, and the
two-point lines of the charts (the line speed V and 1.2 V as vertical markers, the
acceleration limit along the deck).

Each span's curve is the largest over the trains, at every speed some train was run. A
train that was not run at a speed (the resonance refinement runs only the train whose peak
it refines) enters there with its value linear between its own neighbouring runs, which is
the line its own curve on the Envelopes sheet draws; so the curve never dips at a refined
speed, and its largest value is a computed one. The comfort limit is read at each speed up
to the line speed, as the check reads it (EN 1990 A2.4.4.3.1 with Figure A2.3); above the
line speed it is blank. The curves are the nominal bridge's (with variants, the Summary's
checks are the envelope over them).

Units: speeds km/h, accelerations m/s², displacements mm, deck positions m.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from solver.design.rules import maximum_design_speed
from solver.eurocode.checks import DECK_ACCELERATION
from solver.eurocode.en1990_a2 import b_v, delta_limit_comfort
from solver.model.bridge import in_span
from solver.moving_force.check import EurocodeCheckResult
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.writer.cells import Rows, _rows

FloatArray = NDArray[np.float64]


def _over_trains(values: FloatArray, speeds: FloatArray, computed: NDArray[np.bool_]) -> FloatArray:
    """The largest over the trains at each speed, shape (n_speeds,); a train not run at a
    speed counts with its value linear between its own runs (none outside them).

    Parameters
    ----------
    values : ndarray, shape (n_trains, n_speeds)
    speeds : ndarray, shape (n_speeds,)
        Ascending [m/s].
    computed : ndarray of bool, shape (n_trains, n_speeds)
    """
    out = np.full(speeds.shape, -np.inf)
    for i in range(values.shape[0]):
        ks = np.flatnonzero(computed[i] & np.isfinite(values[i]))
        if ks.size == 0:
            continue
        v = np.interp(speeds, speeds[ks], values[i, ks])
        v[(speeds < speeds[ks[0]]) | (speeds > speeds[ks[-1]])] = -np.inf
        out = np.maximum(out, v)
    return np.where(np.isfinite(out), out, np.nan)


def _span_max(values: FloatArray, inside: NDArray[np.bool_]) -> FloatArray:
    """The largest of ``values`` (n_trains, n_speeds, n_points) over the points ``inside``
    a span, shape (n_trains, n_speeds); NaN where none was evaluated."""
    sub = np.where(inside, np.nan_to_num(values, nan=-np.inf), -np.inf).max(axis=2)
    return np.where(np.isfinite(sub), sub, np.nan)


def comfort_limits(result: EurocodeCheckResult, length: float, speeds: FloatArray) -> FloatArray:
    """A span's comfort deflection limit [m] at each speed up to the line speed: NaN above
    it, and everywhere when Figure A2.3 gives none (a comfort level without b_v, a span
    longer than the figure's 120 m: the check then says it was not made)."""
    inp = result.input
    b = inp.bridge
    top = float(inp.figure_a23.speeds.max())
    out = np.full(speeds.shape, np.nan)
    try:
        bv = b_v(inp.comfort_level)
        for k, v in enumerate(speeds):
            if v <= inp.line_speed * (1 + 1e-9):
                out[k] = delta_limit_comfort(
                    length,
                    min(float(v), top),
                    b.n_spans,
                    b.continuous,
                    bv,
                    inp.figure_a23,
                    inp.span_factors,
                ).delta_max
    except ValueError:
        out[:] = np.nan
    return out


def _top(*arrays: FloatArray | float | None) -> float | None:
    """The largest finite value of the arrays (None when there is none)."""
    vals = [np.asarray(a, dtype=float).ravel() for a in arrays if a is not None]
    flat = np.concatenate(vals) if vals else np.empty(0)
    flat = flat[np.isfinite(flat)]
    return float(flat.max()) if flat.size else None


def span_curve_rows(result: EurocodeCheckResult) -> tuple[Rows, Rows, list[str]]:
    """The Spans sheet's curves (:data:`sc.SPAN_CURVES`), the chart lines
    (:data:`sc.CHART_LINES`) and truncation warnings."""
    sw = result.sweep
    inp = result.input
    supports = inp.bridge.support_positions
    n_spans = supports.size - 1
    warnings: list[str] = []
    if n_spans > sc.MAX_SPAN_CHARTS:
        warnings.append(
            f"{n_spans} spans: the Spans sheet shows the first {sc.MAX_SPAN_CHARTS} "
            "(the Summary checks cover all)"
        )
    ks = np.flatnonzero(np.any(sw.computed, axis=0))
    if ks.size > sc.MAX_SPEEDS:
        warnings.append(f"{ks.size} speeds: the Spans sheet holds the first {sc.MAX_SPEEDS}")
        ks = ks[: sc.MAX_SPEEDS]
    speeds = np.asarray(sw.speeds, dtype=float)
    acc = next((c for c in result.checks if c.key == DECK_ACCELERATION.key), None)
    acc_limit = None if acc is None else float(acc.limit)
    kmh = np.array([ms_to_kmh(float(v)) for v in speeds[ks]])
    columns: list[list[FloatArray]] = []
    tops: list[float | None] = []
    for s in range(min(n_spans, sc.MAX_SPAN_CHARTS)):
        inside = in_span(sw.x, supports, s)
        a_i = _span_max(sw.max_acceleration, inside)
        u_i = _span_max(sw.max_displacement, inside)
        a = _over_trains(a_i, speeds, sw.computed)[ks]
        u = _over_trains(u_i, speeds, sw.computed)[ks] * 1e3
        lim_u = comfort_limits(result, float(supports[s + 1] - supports[s]), speeds[ks]) * 1e3
        lim_a = np.full(ks.shape, np.nan if acc_limit is None else acc_limit)
        columns.append([kmh, a, lim_a, u, lim_u])
        tops.extend([_top(a, acc_limit), _top(u, lim_u)])
    rows: Rows = []
    for r in range(ks.size):
        row: list[float | None] = []
        for cols in columns:
            row.extend(float(c[r]) for c in cols)
        rows.append(row)  # type: ignore[arg-type]
    acc_top = _top(sw.max_acceleration, acc_limit)
    disp_top = _top(sw.max_displacement * 1e3)
    spans_top = _top(*(c[3] for c in columns), *(c[4] for c in columns))
    v, v12 = ms_to_kmh(inp.line_speed), ms_to_kmh(maximum_design_speed(inp.line_speed))
    lines = [
        [v, v12, float(supports[0]), acc_limit, 0.0, 0.0, 0.0, *(0.0 for _ in tops)],
        [v, v12, float(supports[-1]), acc_limit, acc_top, disp_top, spans_top, *tops],
    ]
    return _rows(rows), _rows(lines), warnings


def interaction_marker_tops(lines: Rows, interaction: Rows) -> Rows:
    """``lines`` (:data:`sc.CHART_LINES`) with the markers of the Interaction charts: from 0
    to the largest number of the Interaction block's columns each chart draws (none when the
    block is empty)."""
    out = [list(r) + [None] * (sc.CHART_LINES.n_cols - len(r)) for r in lines]
    if len(out) < 2:
        return out
    charts = [c for c in sc.CHARTS if c.sheet == sc.SHEET_INTERACTION]
    for k, spec in enumerate(charts):
        cols = {yj for (_, _, _, yb, yj, _) in spec.series if yb == sc.INTERACTION.name}
        vals: list[float] = []
        for r in interaction:
            for j in cols:
                v = r[j] if j < len(r) else None
                if isinstance(v, int | float) and not isinstance(v, bool):
                    vals.append(float(v))
        top = _top(np.array(vals)) if vals else None
        j = sc.CHART_LINES_INTERACTION_TOP + k
        out[0][j], out[1][j] = (None, None) if top is None else (0.0, top)
    return out
