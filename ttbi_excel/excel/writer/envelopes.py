"""The Envelopes and Modes sheets: per-train envelopes against speed, the limit lines of the
charts, the deck envelope, the modes and the first mode shapes (the template's charts draw
from these blocks)."""

from __future__ import annotations

from typing import Any

import numpy as np

from solver.eurocode.checks import DECK_ACCELERATION
from solver.moving_force.check import EurocodeCheckResult
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.writer.cells import Rows, _rows
from ttbi_excel.excel.writer.span_curves import comfort_limits
from ttbi_excel.io import tables as rt


# ----------------------------------------------------------------------------- envelopes
def envelope_rows(result: EurocodeCheckResult) -> tuple[Rows, Rows, list[str]]:
    """Per-train envelopes against speed, train names row, and truncation warnings."""
    sw = result.sweep
    n_tr = len(sw.train_names)
    warnings = []
    if n_tr > sc.MAX_TRAINS:
        warnings.append(
            f"{n_tr} trains: the Envelopes sheet holds the first {sc.MAX_TRAINS} "
            "(the Summary checks cover all)"
        )
    iu = np.argmax(np.nan_to_num(sw.max_displacement, nan=-np.inf), axis=2)
    ia = np.argmax(np.nan_to_num(sw.max_acceleration, nan=-np.inf), axis=2)
    acc = np.take_along_axis(sw.max_acceleration, ia[..., None], axis=2)[..., 0]
    dis = np.take_along_axis(sw.max_displacement, iu[..., None], axis=2)[..., 0]
    cols: list[list[tuple[float, float, float]]] = []
    for i in range(min(n_tr, sc.MAX_TRAINS)):
        ks = np.flatnonzero(sw.computed[i])
        if ks.size > sc.MAX_SPEEDS:
            warnings.append(
                f"{sw.train_names[i]}: {ks.size} speed runs, the Envelopes sheet holds "
                f"{sc.MAX_SPEEDS}"
            )
            ks = ks[: sc.MAX_SPEEDS]
        cols.append(
            [(ms_to_kmh(float(sw.speeds[k])), float(acc[i, k]), float(dis[i, k]) * 1e3) for k in ks]
        )
    n = max((len(c) for c in cols), default=0)
    rows: list[list[Any]] = []
    for r in range(n):
        row: list[Any] = []
        for c in cols:
            row.extend(c[r] if r < len(c) else (None, None, None))
        rows.append(row)
    names: list[Any] = []
    for i in range(sc.MAX_TRAINS):
        # a blank (not empty) name keeps an unused series out of the chart legends
        names.extend([sw.train_names[i] if i < n_tr else " ", None, None])
    return _rows(rows), _rows([names]), warnings


def limit_lines(result: EurocodeCheckResult) -> tuple[Rows, Rows]:
    """The acceleration limit over the speed range, and the comfort deflection limit [mm]
    at each speed up to the line speed (the smallest over the spans)."""
    inp = result.input
    v = np.asarray(result.sweep.speeds)
    acc = next((c for c in result.checks if c.key == DECK_ACCELERATION.key), None)
    acc_rows: Rows = []
    if acc is not None:
        acc_rows = _rows(
            [(ms_to_kmh(float(v.min())), acc.limit), (ms_to_kmh(float(v.max())), acc.limit)]
        )
    coarse = v[~result.sweep.refined]
    low = np.min(
        [comfort_limits(result, float(L), coarse) for L in inp.bridge.span_lengths], axis=0
    )
    disp_rows = [
        (ms_to_kmh(float(s)), float(lim) * 1e3)
        for s, lim in zip(coarse, low, strict=True)
        if np.isfinite(lim)
    ]
    return acc_rows, _rows(disp_rows)


def deck_envelope_rows(result: EurocodeCheckResult) -> Rows:
    """At each deck point: the largest acceleration and displacement over trains and speeds."""
    t = rt.deck_envelope_table(result)
    rows = []
    for x, g in t.groupby("x_m", sort=True):
        a = g.iloc[int(np.argmax(g["max_deck_acceleration_ms2"].to_numpy()))]
        u = g.iloc[int(np.argmax(g["max_deck_displacement_mm"].to_numpy()))]
        rows.append(
            (
                x,
                a["max_deck_acceleration_ms2"],
                a["train"],
                a["speed_acceleration_kmh"],
                u["max_deck_displacement_mm"],
                u["train"],
                u["speed_displacement_kmh"],
            )
        )
    return _rows(rows)


# ----------------------------------------------------------------------------- modes
def mode_rows(result: EurocodeCheckResult) -> tuple[Rows, Rows]:
    """Modes table and the first mode shapes scaled to a unit maximum (sign: max > 0)."""
    m = rt.modes_table(result.basis)
    shapes = rt.mode_shapes_table(result.basis, per_span=20)
    out = shapes[["x_m"]].copy()
    for j in range(min(sc.MODE_SHAPE_MODES, result.basis.n_modes)):
        col = shapes[f"mode_{j + 1}"].to_numpy()
        k = int(np.argmax(np.abs(col)))
        scale = col[k] if col[k] != 0 else 1.0
        out[f"mode_{j + 1}"] = col / scale
    return (_rows(m.itertuples(index=False)), _rows(out.itertuples(index=False)))
