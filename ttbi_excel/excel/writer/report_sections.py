"""The Report's sections after the key facts: the title block, the input echo per span, the
modes, the speed range with the Figure 6.9 and 6.10 decisions, the resonance speeds, the
clause and derivation of each check's limit, the design load effects and the interaction
study's indices against their references.

Everything arrives in SI units from the solver and is converted here, once, to the
workbook's units (km/h, t/m, GN·m², GPa, kN, kN m, %).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

from solver.eurocode import resonance_speeds
from solver.model.bridge import Support
from solver.moving_force.check import EurocodeCheckResult
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert import Conversion
from ttbi_excel.excel.writer.cells import Rows, RunInfo, _rows
from ttbi_excel.excel.writer.interaction import (
    INTERACTION_NOT_REQUESTED,
    INTERACTION_NOT_RUN,
    InteractionRun,
    _requested,
    interaction_envelope,
    is_comparison,
)
from ttbi_excel.io import tables as rt

RESONANCE_ORDERS = ((1, 1), (1, 2), (1, 3), (2, 1), (3, 1))
"""(mode j, order i) of each resonance-speed column of the Report: f1·D, f1·D/2, f1·D/3,
f2·D, f3·D."""

_SKIPPED_FIELDS = {"track", "EI", "mass", "description", "height"}
"""Section fields that are not dimensions (or have their own column)."""


def title_block_rows(conv: Conversion, info: RunInfo) -> Rows:
    """Project, structure, reference, revision, author, checker and date (the run date
    when the Date cell is blank)."""
    case = conv.case
    rep = conv.report
    name = rep.get("name") or (case.name if case is not None else "")
    return _rows(
        [
            ("Project", name),
            ("Structure", rep.get("structure", "")),
            ("Reference", rep.get("reference", "")),
            ("Revision", rep.get("revision", "")),
            ("Author", rep.get("engineer", "")),
            ("Checker", rep.get("checker", "")),
            ("Date", rep.get("date") or info.started.date().isoformat()),
        ]
    )


def _support_text(s: Support) -> str:
    """``rigid`` or the vertical stiffness [MN/m], and a rotational spring [MN m/rad]."""
    text = "rigid" if math.isinf(s.k_vertical) else f"k_v = {s.k_vertical / 1e6:g} MN/m"
    if s.k_rotation:
        text += f", k_θ = {s.k_rotation / 1e6:g} MN m/rad"
    return text


def _dimensions(section: Any) -> str:
    """The dimensions of a section [m] (and its number of beams), from its fields."""
    parts = []
    for f in dataclasses.fields(section):
        v = getattr(section, f.name)
        if f.name in _SKIPPED_FIELDS or v is None or f.name.startswith(("E", "density")):
            continue
        if f.name == "n_beams":
            parts.append(f"{v:d} beams")
        elif isinstance(v, int | float):
            parts.append(f"{f.name.replace('_', ' ')} {v:.3g} m")
    return ", ".join(parts)


def span_rows(conv: Conversion, result: EurocodeCheckResult) -> Rows:
    """One row per span: section, L [m], E [GPa], EI [GN·m²], mass [t/m] with its structure
    and track parts, damping [%], height [m], tracks, dimensions and the two supports."""
    case = conv.case
    assert case is not None
    b = result.input.bridge
    sections = case.sections if len(case.sections) == b.n_spans else ()
    rows: list[list[Any]] = []
    for i, span in enumerate(b.spans):
        seg = span.segments[0]
        varying = " (varying)" if len(span.segments) > 1 else ""
        sec = sections[i] if sections else None
        if sec is None:
            kind = "EI and mass given"
            props = None
        else:
            # SlabSection → slab, BeamSection → beam, CompositeBoxSection → composite box
            kind = type(sec).__name__.replace("Section", "").replace("Box", " box").lower()
            props = sec.properties()
        E = None if props is None or props.E is None else props.E / 1e9
        height = None if props is None else props.height
        tracks = None if sec is None or sec.track is None else sec.track.n_tracks
        left, right = b.supports[i], b.supports[i + 1]
        rows.append(
            [
                f"span {i + 1}: {kind}{varying}",
                span.length,
                E,
                seg.EI / 1e9,
                seg.mass / 1e3,
                None if props is None or props.E is None else props.mass_structure / 1e3,
                None if props is None or props.E is None else props.mass_track / 1e3,
                b.damping * 100,
                height,
                tracks,
                "" if sec is None else _dimensions(sec),
                f"{_support_text(left)}; {_support_text(right)}",
            ]
        )
    return _rows(rows)


def report_mode_rows(result: EurocodeCheckResult) -> Rows:
    """The first modes: number, f [Hz], ω [rad/s], ζ [%]."""
    bas = result.basis
    n = min(bas.n_modes, sc.REPORT_MODES.n_rows)
    return _rows(
        [
            (
                j + 1,
                float(bas.frequencies[j]),
                2 * math.pi * float(bas.frequencies[j]),
                float(bas.damping[j]) * 100,
            )
            for j in range(n)
        ]
    )


def _speed_range(result: EurocodeCheckResult) -> tuple[float, float]:
    """The coarse speed range of the sweep [m/s]."""
    sw = result.sweep
    coarse = [v for v, r in zip(sw.speeds, sw.refined, strict=True) if not r]
    return min(coarse), max(coarse)


def _band_text(result: EurocodeCheckResult) -> str:
    """The first frequency of each span against its Figure 6.10 band."""
    parts = []
    for f in result.frequency_limits:
        if f.n0_lower is None or f.n0_upper is None:  # within is None: no band for this L
            parts.append(
                f"span {f.span}: n0 = {f.n0:.2f} Hz, L = {f.L:g} m outside the figure's "
                "4–100 m range"
            )
            continue
        verdict = "n/a" if f.within is None else ("within" if f.within else "outside")
        parts.append(
            f"span {f.span}: n0 = {f.n0:.2f} Hz, band {f.n0_lower:.2f}–{f.n0_upper:.2f} Hz, "
            f"{verdict}"
        )
    return "; ".join(parts)


def decision_rows(result: EurocodeCheckResult) -> Rows:
    """The speed range, the Figure 6.9 decision and the Figure 6.10 band of each span."""
    lo, hi = _speed_range(result)
    inp = result.input
    return _rows(
        [
            (
                "Speed range",
                f"{ms_to_kmh(lo):.1f}–{ms_to_kmh(hi):.1f} km/h (line speed V = "
                f"{ms_to_kmh(inp.line_speed):.1f} km/h)",
            ),
            ("Figure 6.9 (dynamic analysis)", rt.decision_text(result)),
            ("Figure 6.10 (n0 band)", _band_text(result)),
        ]
    )


def resonance_rows(result: EurocodeCheckResult) -> Rows:
    """Each train with a regular coach length D: its resonance speeds v = f_j·D/i [km/h]
    (:data:`RESONANCE_ORDERS`) and those within the speed range."""
    lo, hi = _speed_range(result)
    f = result.basis.frequencies
    heads = sc.REPORT_RESONANCE.headers[2 : 2 + len(RESONANCE_ORDERS)]
    rows: list[list[Any]] = []
    for train in result.input.trains:
        D = train.coach_length
        if D is None:
            continue
        speeds: list[float | None] = []
        inside = []
        for (j, i), head in zip(RESONANCE_ORDERS, heads, strict=True):
            if j > len(f):
                speeds.append(None)
                continue
            v = float(resonance_speeds(float(f[j - 1]), D, i)[i - 1])
            speeds.append(ms_to_kmh(v))
            if lo <= v <= hi:
                inside.append(head.split(" [")[0])
        rows.append([train.name, D, *speeds, ", ".join(inside) or "none"])
    return _rows(rows)


def check_note_rows(records: Sequence[dict[str, Any]]) -> Rows:
    """Clause, note and data status of each check, in the rows of the Report's checks."""
    cap = sc.REPORT_CHECKS.n_rows
    recs = list(records)
    if len(recs) > cap:
        recs = recs[: cap - 1]
    return _rows([[r.get("clause", ""), r.get("note", ""), r.get("data_status", "")] for r in recs])


def design_rows(result: EurocodeCheckResult) -> Rows:
    """Design moments [kN m] and shears [kN] per span and effect (EN 1991-2 6.4.6.5(3))."""
    t = rt.design_load_effects_table(result)
    if t.empty:
        return _rows([])
    rows = []
    for r in t.to_dict("records"):
        gov = r["governing"] == "dynamic"
        rows.append(
            [
                f"span {r['span']}: {r['effect']}",
                r["unit"],
                r["phi_lm71"],
                r["dynamic_design"],
                r["annex_c_real_trains"],
                r["design_value"],
                "dynamic" if gov else "Φ·LM71",
                r["train"] if gov else "LM71",
                r["speed_kmh"] if gov else None,
                r["x_dynamic_m"] if gov else r["x_lm71_m"],
                r["clause"],
                r["variant"],
            ]
        )
    return _rows(rows)


INTERACTION_INDICES = (
    ("delta_q_filtered", "ΔQ/Q0, 20 Hz", "-", 1.0),
    ("delta_q_unfiltered", "ΔQ/Q0, unfiltered", "-", 1.0),
    ("contact_loss_duration", "Contact loss", "ms", 1e3),
    ("car_body_acceleration", "Car-body acceleration", "m/s²", 1.0),
    ("deck_acceleration", "Deck acceleration, 20 Hz", "m/s²", 1.0),
    ("deck_displacement", "Deck displacement, 20 Hz", "mm", 1e3),
)
"""The Report's interaction rows: index key, label, workbook unit and the factor from SI."""


def interaction_rows(
    conv: Conversion, run: InteractionRun | None, deck_limit: float | None = None
) -> Rows:
    """The interaction study's indices, worst over its speeds: the bridge, the plain track
    and the smooth rail, the limit and the result and clause of the index's check (one row
    saying why without a study)."""
    if not _requested(conv):
        return _rows([[INTERACTION_NOT_REQUESTED]])
    if run is None:
        return _rows([[f"NOT RUN — {INTERACTION_NOT_RUN}"]])
    env = {
        case: interaction_envelope(run.study, case) for case in ("bridge", "plain track", "smooth")
    }
    checks = {c.key: c for c in run.checks}
    rows: list[list[Any]] = []
    for key, label, unit, scale in INTERACTION_INDICES:

        def worst(case: str, key: str = key, scale: float = scale) -> float | None:
            e = env[case]
            if key not in e or e.empty:
                return None
            return float(e[key].max()) * scale

        c = checks.get(key)
        limit = None if c is None else c.limit * scale
        if c is None and key == "deck_acceleration":
            limit = deck_limit
        result = ""
        if c is not None:
            result = ("PASS" if c.passed else "FAIL") + (" *" if c.provisional else "")
            if is_comparison(c):
                result += " (comparison)"
        rows.append(
            [
                label,
                unit,
                worst("bridge"),
                worst("plain track"),
                worst("smooth"),
                limit,
                result,
                "" if c is None else c.clause,
            ]
        )
    return _rows(rows)
