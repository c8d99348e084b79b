"""Results → the result blocks of the workbook (values only).

Every function here builds plain rows (2-D lists of scalars) for one block of
:mod:`ttbi_excel.excel.schema`; :func:`write_blocks` then writes each block in one port call,
padding it to the block's capacity so that rows of an earlier run disappear. Python writes
every engineering number as a value; the template's formulas are previews and PASS/FAIL
flags only. The charts of the template point at these blocks, so no port ever touches a
chart.

Units (from :mod:`ttbi_excel.io.tables`): speeds km/h, displacements mm, accelerations
m/s², frequencies Hz, damping %; interaction indices: ΔQ/Q0 [-], contact loss ms.

The interaction study enters through :func:`interaction_blocks` (the Interaction sheet) and
:func:`interaction_checks` (its checks with the Limits sheet's limits, on the Summary and
the Report).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

import numpy as np
import pandas as pd

from solver.design.rules import MAXIMUM_SPEED_FACTOR, maximum_design_speed
from solver.eurocode.checks import DECK_ACCELERATION, CheckResult, verdict
from solver.eurocode.en1990_a2 import b_v, delta_limit_comfort
from solver.interaction.indices import (
    CAR_BODY_ACCELERATION,
    CONTACT_LOSS,
    DELTA_Q_FILTERED,
    DELTA_Q_UNFILTERED,
)
from solver.interaction.study import InteractionStudyResult
from solver.moving_force.check import EurocodeCheckResult
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.excel.convert import Conversion, Message
from ttbi_excel.excel.ports import WorkbookPort
from ttbi_excel.io import tables as rt
from ttbi_excel.io.toml import dumps

Rows = list[list[sc.CellValue]]

INTERACTION_NOT_REQUESTED = "not requested (Analysis ▸ Method = Eurocode moving force)"
"""Interaction status of a moving-force run."""

INTERACTION_NOT_RUN = "the interaction analysis did not run"
"""Note of the running-safety rows when a requested study has no result."""


@dataclass(frozen=True)
class RunInfo:
    """What the Log and the report header say about a run.

    Attributes
    ----------
    started : datetime
        Local start time.
    run_time : float
        Wall time of the whole run [s].
    source : str
        Workbook name.
    versions : dict
        Package → version (``ttbi``, ``python``, ``numpy`` …).
    """

    started: datetime
    run_time: float
    source: str
    versions: Mapping[str, str] = field(default_factory=dict)

    @property
    def ttbi(self) -> str:
        """ttbi version."""
        return self.versions.get("ttbi", "unknown")

    @property
    def stamp(self) -> str:
        """Start time as ``YYYY-MM-DD HH:MM``."""
        return self.started.strftime("%Y-%m-%d %H:%M")


def cell_value(v: Any) -> sc.CellValue:
    """A value as written to a cell: numpy scalars → Python, NaN → empty, ±inf → text,
    booleans → yes/no, text that would read as a formula gets a leading space."""
    if v is None:
        return None
    if isinstance(v, bool | np.bool_):
        return sc.YES if bool(v) else sc.NO
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, float | np.floating):
        x = float(v)
        if math.isnan(x):
            return None
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return x
    if isinstance(v, int):
        return v
    s = str(v)
    return " " + s if s.startswith(("=", "+", "@")) else s


def header_text(text: str) -> str:
    """Text for a printed page header: ``&`` doubled (Excel reads ``&x`` as a code)."""
    return text.replace("&", "&&")


def _rows(data: Iterable[Sequence[Any]]) -> Rows:
    return [[cell_value(v) for v in r] for r in data]


# ----------------------------------------------------------------------------- messages
def message_rows(messages: Sequence[Message]) -> Rows:
    """Rows of the Messages block: level, where, value, expected / message, case-file key."""
    return _rows([(m.level, m.where, m.value, m.text, m.case_key) for m in messages])


# ----------------------------------------------------------------------------- interaction checks
COMPARISON_NOTE = "comparison only: not part of the verdict"
"""Added to the note of a comparison check (the unfiltered wheel unloading)."""

_LIMIT_KEYS = {
    DELTA_Q_FILTERED.key: "unloading",
    DELTA_Q_UNFILTERED.key: "unloading_unfiltered",
    CONTACT_LOSS.key: "contact_loss_s",
    CAR_BODY_ACCELERATION.key: "carbody_acceleration",
}
"""Key of an interaction check → its limit in ``convert.WorkbookInteraction.limits``."""


def is_comparison(check: CheckResult) -> bool:
    """True for a check shown for comparison only (never part of a verdict)."""
    return check.role == "comparison"


@dataclass(frozen=True)
class InteractionRun:
    """The interaction study of a run, with its checks, as the writer needs it.

    Attributes
    ----------
    study : InteractionStudyResult
        Every passage (:func:`solver.interaction.study.run_interaction_study`).
    checks : tuple of CheckResult
        :func:`interaction_checks` of the study (SI units).
    """

    study: InteractionStudyResult
    checks: tuple[CheckResult, ...]

    @property
    def passed(self) -> bool:
        """Every check that decides passes (comparisons aside)."""
        return verdict(self.checks)


def interaction_checks(conv: Conversion, study: InteractionStudyResult) -> list[CheckResult]:
    """The running-safety and comfort checks of a study, against the Limits sheet.

    :meth:`~solver.interaction.study.InteractionStudyResult.checks` (the bridge case, maximum over
    the realisations and the speeds up to 1.2 × the line speed, as ``ttbi check`` does) with each
    limit replaced by the workbook's (Limits sheet; blank car-body limit = b_v of the comfort
    level): filtered ΔQ/Q0, contact loss, car-body acceleration, and the unfiltered ΔQ/Q0 as a
    comparison.
    """
    case = conv.case
    assert case is not None
    inp = case.check
    limits = {} if conv.interaction is None else conv.interaction.limits
    out = []
    for c in study.checks(inp.comfort_level, max_speed=maximum_design_speed(inp.line_speed)):
        key = _LIMIT_KEYS.get(c.key)
        out.append(c.with_limit(limits.get(key, c.limit)) if key is not None else c)
    return out


MAX_PASSAGE_WARNINGS = 5
"""Distinct passage warnings of a study listed as messages (the rest counted)."""


def interaction_warnings(run: InteractionRun) -> list[str]:
    """Warnings of a study for the Messages: the passages' own (distinct texts, counted),
    and an Interaction block too small for its speeds."""
    out: list[str] = []
    n = len(run.study.study.speeds)
    if n > sc.INTERACTION.n_rows:
        out.append(f"{n} interaction speeds: the Interaction sheet holds the first "
                   f"{sc.INTERACTION.n_rows} (the Summary checks cover all)")
    found: dict[str, int] = {}
    for text in run.study.passages["warnings"]:
        for w in str(text).split("; "):
            if w.strip():
                found[w] = found.get(w, 0) + 1
    for w, k in list(found.items())[:MAX_PASSAGE_WARNINGS]:
        out.append(f"interaction passage: {w}" + (f" ({k} passages)" if k > 1 else ""))
    if len(found) > MAX_PASSAGE_WARNINGS:
        out.append(f"interaction: {len(found) - MAX_PASSAGE_WARNINGS} more distinct passage "
                   "warnings (the interaction_passages table of `ttbi check` on the Log's "
                   "case file has them all)")
    return out


def interaction_run(conv: Conversion, study: InteractionStudyResult) -> InteractionRun:
    """A study and its :func:`interaction_checks`."""
    return InteractionRun(study, tuple(interaction_checks(conv, study)))


def _requested(conv: Conversion) -> bool:
    return conv.interaction is not None and conv.interaction.requested


# ----------------------------------------------------------------------------- summary
def _verdict(result: EurocodeCheckResult) -> str:
    n_fail = sum(not c.passed for c in result.checks)
    n = len(result.checks)
    if n_fail == 0:
        return f"PASS — all {n} moving-force checks pass"
    return f"FAIL — {n_fail} of {n} moving-force checks fail"


def _interaction_verdict(run: InteractionRun) -> str:
    main = [c for c in run.checks if not is_comparison(c)]
    comp = [c for c in run.checks if is_comparison(c)]
    n_fail = sum(not c.passed for c in main)
    text = (f"PASS — all {len(main)} interaction checks pass" if n_fail == 0
            else f"FAIL — {n_fail} of {len(main)} interaction checks fail")
    for c in comp:
        name = c.name.replace(sc.COMPARISON_MARK, "").strip()
        text += f"; comparison only: {name} {'PASS' if c.passed else 'FAIL'}"
    return text


def _mf_verdict_text(conv: Conversion, result: EurocodeCheckResult) -> str:
    if conv.method == sc.METHOD_INTERACTION:
        return (f"information only (Method = {sc.METHOD_INTERACTION}: the check ran to find "
                f"the critical train): {_verdict(result)}")
    return _verdict(result)


def _interaction_verdict_text(conv: Conversion, run: InteractionRun | None) -> str:
    if not _requested(conv):
        return INTERACTION_NOT_REQUESTED
    if run is None:
        return f"NOT RUN — {INTERACTION_NOT_RUN}"
    return _interaction_verdict(run)


def _study_text(res: InteractionStudyResult | None, conv: Conversion) -> str:
    if res is None:
        return "—" if not _requested(conv) else INTERACTION_NOT_RUN
    st = res.study
    v = [ms_to_kmh(x) for x in st.speeds]
    qual = ", ".join(q.name for q in st.qualities)
    return (
        f"{st.vehicle().name} (critical train), {st.n_realisations} realisation"
        f"{'s' if st.n_realisations != 1 else ''} of the {qual} track quality (seed "
        f"{st.seed}), {len(v)} speed{'s' if len(v) != 1 else ''} {min(v):.1f}–{max(v):.1f} "
        f"km/h, {len(res.passages)} passages in {res.elapsed:.1f} s"
    )


def _bridge_text(result: EurocodeCheckResult) -> str:
    b = result.input.bridge
    spans = " + ".join(f"{L:g}" for L in b.span_lengths)
    kind = (
        "continuous" if b.continuous and b.n_spans > 1
        else "simply supported" if b.n_spans == 1 else "simply supported spans"
    )
    return f"{b.n_spans} span{'s' if b.n_spans > 1 else ''} {spans} m, {kind}"


def _speeds_text(result: EurocodeCheckResult) -> str:
    sw = result.sweep
    coarse = [v for v, r in zip(sw.speeds, sw.refined, strict=True) if not r]
    n_ref = int(sw.computed[:, sw.refined].sum())
    inp = result.input
    return (
        f"{ms_to_kmh(min(coarse)):.1f}–{ms_to_kmh(max(coarse)):.1f} km/h, {len(coarse)} speeds "
        f"+ {n_ref} refined passages; line speed {ms_to_kmh(inp.line_speed):.1f} km/h; "
        f"{inp.track} track"
    )


def _trains_text(result: EurocodeCheckResult) -> str:
    names = result.sweep.train_names
    if len(names) <= 4:
        return ", ".join(names)
    return f"{names[0]} … {names[-1]} ({len(names)} trains)"


def _sections_text(conv: Conversion, result: EurocodeCheckResult) -> str:
    """Per span: section type (and height), EI [GN·m²] and mass [t/m], equal spans merged."""
    secs = conv.mapping.get("bridge", {}).get("sections")
    parts: list[str] = []
    for i, span in enumerate(result.input.bridge.spans):
        seg = span.segments[0]
        kind = "direct"
        if isinstance(secs, list) and i < len(secs):
            kind = str(secs[i].get("type", "direct"))
            if "height" in secs[i]:
                kind += f" h = {secs[i]['height']:g} m"
        text = f"{kind}, EI = {seg.EI / 1e9:.2f} GN·m², m = {seg.mass / 1e3:.2f} t/m"
        if len(span.segments) > 1:
            text += " (varying)"
        if parts and parts[-1].endswith(text):
            continue
        parts.append(f"span {i + 1}: {text}" if result.input.bridge.n_spans > 1 else text)
    return "; ".join(parts) + (" (every span)" if len(parts) == 1 and
                               result.input.bridge.n_spans > 1 else "")


def _modes_text(result: EurocodeCheckResult) -> str:
    b = result.basis
    cut = "n_modes given" if b.f_cutoff == float("inf") else f"f ≤ {b.f_cutoff:.1f} Hz"
    return f"{b.n_modes} ({cut}); f1 = {b.frequencies[0]:.3f} Hz"


def _lm71_text(result: EurocodeCheckResult) -> str:
    inp = result.input
    return (
        f"α = {inp.alpha:g}, {'Φ2' if inp.dynamic_factor == 'Phi2' else 'Φ3'} = "
        f"{result.Phi:.3f} (L_Φ = {result.L_phi:.2f} m)"
    )


def _phi_text(result: EurocodeCheckResult) -> str:
    worst = max(result.dynamic_factors, key=lambda f: f.phi_dyn)
    return (
        f"{worst.phi_dyn:.3f} ({worst.train} at {ms_to_kmh(worst.speed):.1f} km/h, span "
        f"{worst.span})"
    )


def summary_info_rows(conv: Conversion, result: EurocodeCheckResult, info: RunInfo,
                      interaction: InteractionRun | None = None) -> Rows:
    """Key facts of the run (Summary sheet, top)."""
    case = conv.case
    assert case is not None
    d = result.decision
    return _rows([
        ("Project", case.name),
        ("Reference", conv.report.get("reference", "")),
        ("Engineer", conv.report.get("engineer", "")),
        ("Run", f"{info.stamp} ({info.run_time:.1f} s) — {info.source}"),
        ("ttbi / template", f"{info.ttbi} / {sc.TEMPLATE_VERSION}"),
        ("Verdict (moving force)", _mf_verdict_text(conv, result)),
        ("Verdict (interaction)", _interaction_verdict_text(conv, interaction)),
        ("Bridge", _bridge_text(result)),
        ("Damping", f"{result.input.bridge.damping * 100:.3f} % — {case.damping_note}"),
        ("Modes", _modes_text(result)),
        ("Trains", _trains_text(result)),
        ("Speeds", _speeds_text(result)),
        ("LM71", _lm71_text(result)),
        ("Dynamic analysis required (Figure 6.9)",
         f"{'yes' if d.required else 'no'} — {d.reason}"),
        ("Largest φ'dyn", _phi_text(result)),
        ("Interaction", _study_text(None if interaction is None else interaction.study, conv)),
    ])


RUNNING_SAFETY = (
    (DELTA_Q_FILTERED, "-"),
    (CONTACT_LOSS, "ms"),
    (CAR_BODY_ACCELERATION, "m/s²"),
    (DELTA_Q_UNFILTERED, "-"),
)
"""The interaction checks and their workbook units, for the NOT RUN rows of a requested study
without a result."""


def _interaction_records(conv: Conversion, run: InteractionRun | None) -> list[dict[str, Any]]:
    it = conv.interaction
    if it is None or not it.requested:
        return []
    recs: list[dict[str, Any]] = []
    if run is None:
        for kind, unit in RUNNING_SAFETY:
            lim = it.limits.get(_LIMIT_KEYS[kind.key])
            if lim is not None and unit == "ms":
                lim *= 1e3
            recs.append({"check": kind.name, "span": None, "value": None, "limit": lim,
                         "unit": unit, "utilisation": None, "result": "NOT RUN",
                         "provisional": False, "train": None, "speed_kmh": None,
                         "position_m": None, "clause": kind.clause,
                         "note": INTERACTION_NOT_RUN})
        return recs
    for c in run.checks:
        scale, unit = (1e3, "ms") if c.unit == "s" else (1.0, c.unit)
        note = c.note + (f"; {COMPARISON_NOTE}" if is_comparison(c) else "")
        recs.append({
            "check": c.name, "span": c.span, "value": c.value * scale,
            "limit": c.limit * scale, "unit": unit, "utilisation": c.utilisation,
            "result": "PASS" if c.passed else "FAIL", "provisional": c.provisional,
            "train": c.train, "speed_kmh": None if c.speed is None else
            round(ms_to_kmh(c.speed), 6), "position_m": c.position, "clause": c.clause,
            "note": note,
        })
    return recs


def check_records(conv: Conversion, result: EurocodeCheckResult,
                  interaction: InteractionRun | None = None) -> list[dict[str, Any]]:
    """Every check of the run's verdict, in workbook units (the keys of
    :func:`ttbi_excel.io.tables.checks_table`): the moving-force checks (left out when
    Method = Interaction: the check then only finds the critical train), then the
    interaction checks when requested (NOT RUN without a result)."""
    recs: list[dict[str, Any]] = []
    if conv.method != sc.METHOD_INTERACTION:
        recs += [{str(k): v for k, v in r.items()}
                 for r in rt.checks_table(result).to_dict("records")]
    return recs + _interaction_records(conv, interaction)


def check_rows(conv: Conversion, result: EurocodeCheckResult,
               interaction: InteractionRun | None = None) -> Rows:
    """One row per check (Summary ▸ Checks), :func:`check_records`."""
    rows: list[list[Any]] = []
    for r in check_records(conv, result, interaction):
        rows.append([
            r["check"], r["span"], r["value"], r["limit"], r["unit"], r["utilisation"],
            r["result"], "yes" if r["provisional"] else "", r["train"], r["speed_kmh"],
            r["position_m"], r["clause"], r["note"],
        ])
    return _rows(rows)


def dynamic_factor_rows(result: EurocodeCheckResult) -> Rows:
    """φ'dyn per train."""
    t = rt.dynamic_factors_table(result)
    return _rows(t[["train", "phi_dyn", "speed_kmh", "span", "static_deflection_mm"]]
                 .itertuples(index=False))


def frequency_rows(result: EurocodeCheckResult) -> Rows:
    """First frequency against the Figure 6.10 band of each span."""
    return _rows([
        (f.span, f.L, f.n0, f.n0_lower, f.n0_upper,
         "n/a" if f.within is None else ("yes" if f.within else "no"))
        for f in result.frequency_limits
    ])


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
        cols.append([(ms_to_kmh(float(sw.speeds[k])), float(acc[i, k]), float(dis[i, k]) * 1e3)
                     for k in ks])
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
        acc_rows = _rows([(ms_to_kmh(float(v.min())), acc.limit),
                          (ms_to_kmh(float(v.max())), acc.limit)])
    b = inp.bridge
    coarse = v[~result.sweep.refined]
    top = float(inp.figure_a23.speeds.max())
    disp_rows: list[tuple[float, float]] = []
    try:
        bv = b_v(inp.comfort_level)
        for s in coarse[coarse <= inp.line_speed * (1 + 1e-9)]:
            lim = min(
                delta_limit_comfort(float(L), min(float(s), top), b.n_spans, b.continuous, bv,
                                    inp.figure_a23, inp.span_factors).delta_max
                for L in b.span_lengths
            )
            disp_rows.append((ms_to_kmh(float(s)), lim * 1e3))
    except ValueError:
        disp_rows = []
    return acc_rows, _rows(disp_rows)


def deck_envelope_rows(result: EurocodeCheckResult) -> Rows:
    """At each deck point: the largest acceleration and displacement over trains and speeds."""
    t = rt.deck_envelope_table(result)
    rows = []
    for x, g in t.groupby("x_m", sort=True):
        a = g.iloc[int(np.argmax(g["max_deck_acceleration_ms2"].to_numpy()))]
        u = g.iloc[int(np.argmax(g["max_deck_displacement_mm"].to_numpy()))]
        rows.append((x, a["max_deck_acceleration_ms2"], a["train"], a["speed_acceleration_kmh"],
                     u["max_deck_displacement_mm"], u["train"], u["speed_displacement_kmh"]))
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


# ----------------------------------------------------------------------------- interaction
_INDEX_SCALE = {"contact_loss_duration": 1e3, "deck_displacement": 1e3}
"""Interaction index → factor from SI to the workbook unit (s → ms, m → mm)."""

_BRIDGE_COLUMNS = ("delta_q_filtered", "delta_q_unfiltered", "contact_loss_duration",
                   "car_body_acceleration", "deck_acceleration")
_PLAIN_COLUMNS = ("delta_q_filtered", "delta_q_unfiltered", "contact_loss_duration",
                  "car_body_acceleration")
_SMOOTH_COLUMNS = (*_BRIDGE_COLUMNS, "deck_displacement")


def interaction_envelope(study: InteractionStudyResult, case: str) -> pd.DataFrame:
    """Worst over the realisations (and the qualities) per speed of one case, indexed by
    the speed [km/h]; SI units
    (:meth:`~solver.interaction.study.InteractionStudyResult.envelope`)."""
    if case not in set(study.passages["case"]):
        return pd.DataFrame(columns=list(study.INDICES))
    env = study.envelope(case).drop(columns=["quality"])
    return env.groupby("speed_kmh").max()


def interaction_blocks(conv: Conversion, result: InteractionStudyResult | None = None,
                       deck_limit: float | None = None) -> tuple[str, Rows]:
    """Status text and rows of the Interaction sheet — **the seam of the interaction solver**.

    One row per speed of the study, the columns of :data:`ttbi_excel.excel.schema.INTERACTION`:
    speed [km/h]; for the bridge (the case, worst of the realisations): ΔQ/Q0 20 Hz and its
    limit [-], ΔQ/Q0 unfiltered and its limit [-], contact loss and its limit [ms],
    car-body acceleration and its limit [m/s²], deck acceleration 20 Hz and its limit
    [m/s²], deck displacement 20 Hz [mm]; for plain track (the same profiles without the
    bridge): ΔQ/Q0 20 Hz and unfiltered [-], contact loss [ms], car-body acceleration
    [m/s²]; for the smooth rail: the bridge's six indices. The limits (Limits sheet; the
    deck's from the moving-force check) repeat on every row: they draw the charts' limit
    lines. No index is ever made up: without a result the block stays empty and the status
    says why.

    Parameters
    ----------
    conv : Conversion
        The converted inputs (method, limits).
    result : InteractionStudyResult, optional
        The study; None when the method does not ask for it.
    deck_limit : float, optional
        Deck acceleration limit of the moving-force check [m/s²].

    Returns
    -------
    status : str
        Text of the Interaction sheet's status cell.
    rows : list of list
        Rows of the Interaction block (empty without a result).
    """
    it = conv.interaction
    if it is None or not it.requested:
        return INTERACTION_NOT_REQUESTED, []
    if result is None:
        return (f"NOT RUN — {INTERACTION_NOT_RUN} (requested: {it.realisations} "
                f"realisations, {it.track_quality} track quality, seed {it.seed})"), []
    lim = it.limits
    env = {case: interaction_envelope(result, case) for case in ("bridge", "plain track",
                                                                 "smooth")}

    def value(case: str, speed: float, col: str) -> Any:
        e = env[case]
        if speed not in e.index:
            return None
        return float(e[col].loc[speed]) * _INDEX_SCALE.get(col, 1.0)

    rows: list[list[Any]] = []
    for v in sorted(float(x) for x in env["bridge"].index):
        b = [value("bridge", v, col) for col in (*_BRIDGE_COLUMNS, "deck_displacement")]
        rows.append([
            v,
            b[0], lim.get("unloading"), b[1], lim.get("unloading_unfiltered"),
            b[2], None if "contact_loss_s" not in lim else lim["contact_loss_s"] * 1e3,
            b[3], lim.get("carbody_acceleration"), b[4], deck_limit, b[5],
            *(value("plain track", v, col) for col in _PLAIN_COLUMNS),
            *(value("smooth", v, col) for col in _SMOOTH_COLUMNS),
        ])
    inp = conv.case.check if conv.case is not None else None
    top = "" if inp is None else (
        f"; checks up to {maximum_design_speed(ms_to_kmh(inp.line_speed)):.1f} km/h "
        f"({MAXIMUM_SPEED_FACTOR:g} × line speed) on the "
        "Summary")
    return f"{_study_text(result, conv)} — worst of the realisations per speed{top}", \
        _rows(rows)


# ----------------------------------------------------------------------------- report
def _overall_text(conv: Conversion, result: EurocodeCheckResult,
                  interaction: InteractionRun | None) -> str:
    """The Report's verdict line (short: it prints on one line of a portrait page)."""
    if not _requested(conv):
        return _verdict(result)
    if interaction is None:
        return f"NOT RUN — {INTERACTION_NOT_RUN}"
    main = [c for c in interaction.checks if not is_comparison(c)]
    n_int = sum(c.passed for c in main)
    inter = f"interaction {n_int}/{len(main)} pass"
    if conv.method == sc.METHOD_INTERACTION:
        ok = interaction.passed
        return f"{'PASS' if ok else 'FAIL'} — {inter} (moving force: information only)"
    n_mf = sum(c.passed for c in result.checks)
    ok = result.passed and interaction.passed
    return (f"{'PASS' if ok else 'FAIL'} — moving force {n_mf}/{len(result.checks)} pass, "
            f"{inter}")


def _study_short(run: InteractionRun | None, conv: Conversion) -> str:
    """The Report's line on the study."""
    if run is None:
        return _study_text(None, conv)
    st = run.study.study
    v = [ms_to_kmh(x) for x in st.speeds]
    qual = ", ".join(q.name for q in st.qualities)
    return (f"{_train_name(run)}, {st.n_realisations} × {qual} quality (seed {st.seed}), "
            f"{len(v)} speeds {min(v):.0f}–{max(v):.0f} km/h, {len(run.study.passages)} "
            "passages")


def _train_name(run: InteractionRun) -> str:
    train = run.study.study.train
    return f"HSLM-A{train}" if isinstance(train, int) else train.name


def report_blocks(conv: Conversion, result: EurocodeCheckResult, info: RunInfo,
                  notes: Sequence[str],
                  interaction: InteractionRun | None = None) -> dict[str, Rows]:
    """Title, key facts, checks and notes of the printable Report sheet."""
    case = conv.case
    assert case is not None
    inp = result.input
    ref = " · ".join(x for x in (conv.report.get("reference", ""),
                                 conv.report.get("engineer", "")) if x)
    title = [[f"Dynamic design check — {case.name}"], [ref or " "],
             [f"Run {info.stamp} · ttbi {info.ttbi} · template {sc.TEMPLATE_VERSION} · "
              f"{info.source}"]]
    facts = [
        ("Verdict", _overall_text(conv, result, interaction)),
        ("Line", f"V = {ms_to_kmh(inp.line_speed):.0f} km/h, {inp.track} track, "
                 f"{inp.comfort_level} comfort"),
        ("Bridge", _bridge_text(result)),
        ("Sections", _sections_text(conv, result)),
        ("Damping", f"{inp.bridge.damping * 100:.3f} %"),
        ("Modes", _modes_text(result)),
        ("Trains", _trains_text(result)),
        ("Speeds", _speeds_text(result)),
        ("LM71", _lm71_text(result)),
        ("Largest φ'dyn", _phi_text(result)),
        ("Interaction", _study_short(interaction, conv)),
    ]
    recs = check_records(conv, result, interaction)
    short = {} if interaction is None else {c.train: _train_name(interaction)
                                             for c in interaction.checks}
    checks: list[list[Any]] = [
        [r["check"], r["span"], r["value"], r["limit"], r["unit"], r["utilisation"],
         r["result"] + (" *" if r["provisional"] else ""), short.get(r["train"], r["train"]),
         r["speed_kmh"], r["position_m"]]
        for r in recs
    ]
    cap = sc.REPORT_CHECKS.n_rows
    if len(checks) > cap:
        more = len(checks) - (cap - 1)
        checks = [*checks[: cap - 1], [f"… {more} more checks on the Summary sheet"]]
    n = list(notes)
    if any(bool(r["provisional"]) for r in recs):
        n.insert(0, "* provisional: the limit rests on a PROVISIONAL Figure A2.3 curve.")
    if interaction is not None:
        n.insert(0, "Interaction: indices against speed and their charts on the Interaction "
                 f"sheet; the {sc.COMPARISON_MARK} check is not part of the verdict.")
    return {
        sc.REPORT_TITLE.name: _rows(title),
        sc.REPORT_INFO.name: _rows(facts),
        sc.REPORT_CHECKS.name: _rows(checks),
        sc.REPORT_NOTES.name: _rows([[x] for x in n]),
    }


# ----------------------------------------------------------------------------- log
def _interaction_log(conv: Conversion, interaction: InteractionRun | None) -> list[tuple[Any, ...]]:
    it = conv.interaction
    if it is None:
        return []
    seed_cell = sc.input_field("in_seed")
    where = f"{seed_cell.sheet}!{seed_cell.ref.local}"
    if not it.requested:
        return [("Seeds", "interaction profiles", it.seed,
                 f"master seed ({where}); not used: Method = {conv.method}")]
    if interaction is None:
        return [("Seeds", "interaction profiles", it.seed,
                 f"master seed ({where}); {INTERACTION_NOT_RUN}")]
    res, st = interaction.study, interaction.study.study
    rows: list[tuple[Any, ...]] = [
        ("Seeds", "interaction profiles", st.seed,
         f"master seed ({where}); realisation j uses SeedSequence(seed).spawn(n)[j]"),
    ]
    for quality, seeds in res.seeds.items():
        for j, s in enumerate(seeds):
            rows.append(("Seeds", f"{quality} profile {j + 1}", "" if s is None else str(s),
                         f"realisation {j + 1} of {len(seeds)} (worst of 1000 samples)"))
    rows += [
        ("Run", "interaction run time", round(res.elapsed, 3), "s"),
        ("Run", "interaction passages", len(res.passages),
         "bridge and plain track per profile and speed, smooth rail per speed"),
        ("Derived", "interaction train", st.vehicle().name,
         "critical: largest deck acceleration of the moving-force check"),
        ("Derived", "interaction speeds", ", ".join(f"{ms_to_kmh(v):.2f}" for v in st.speeds),
         "km/h"),
        ("Derived", "interaction track length", st.track_length, "m"),
        ("Derived", "interaction time step", st.settings.step_length,
         "m travelled per step (dt = step / v)"),
    ]
    return rows


def log_rows(conv: Conversion, result: EurocodeCheckResult, info: RunInfo,
             messages: Sequence[Message], interaction: InteractionRun | None = None) -> Rows:
    """The Log: run, versions, seeds, messages, derived values, and every input."""
    rows: list[tuple[Any, ...]] = [
        ("Run", "started", info.started.isoformat(timespec="seconds"), "local time"),
        ("Run", "run time", round(info.run_time, 3), "s"),
        ("Run", "workbook", info.source, ""),
        ("Run", "method", conv.method, ""),
        ("Run", "passages", int(result.sweep.computed.sum()), "moving-force train passages"),
    ]
    rows += [("Versions", k, v, "") for k, v in info.versions.items()]
    rows.append(("Versions", "template", sc.TEMPLATE_VERSION, ""))
    rows.append(("Seeds", "moving force", "none", "deterministic (no random numbers)"))
    rows += _interaction_log(conv, interaction)
    case = conv.case
    assert case is not None
    rows.append(("Derived", "damping", case.damping_note, ""))
    rows += [("Derived", "section", s, "") for s in case.section_notes]
    rows += [("Derived", "frequency", float(f), f"Hz, mode {j + 1}")
             for j, f in enumerate(result.basis.frequencies)]
    rows += [("Message", m.level, m.text, m.where) for m in messages]
    rows += [("Input", f"{e.where} {e.item}", e.value, e.unit) for e in conv.echo]
    return _rows(rows)


def case_text_rows(conv: Conversion) -> Rows:
    """The equivalent case file (TOML), one line per row."""
    text = dumps(conv.mapping)
    return [[cell_value(line) if line else None] for line in text.splitlines()]


# ----------------------------------------------------------------------------- writing
def fit(rows: Rows, ref: Ref) -> tuple[Rows, bool]:
    """Rows padded (with empty cells) or cut to the size of ``ref``; True if cut."""
    cut = len(rows) > ref.n_rows or any(len(r) > ref.n_cols for r in rows)
    out = [list(r[: ref.n_cols]) + [None] * (ref.n_cols - min(len(r), ref.n_cols))
           for r in rows[: ref.n_rows]]
    out += [[None] * ref.n_cols for _ in range(ref.n_rows - len(out))]
    return out, cut


def write_blocks(port: WorkbookPort, blocks: Mapping[str, Rows],
                 cells: Mapping[str, sc.CellValue] | None = None) -> list[str]:
    """Write result blocks and single result cells by defined name.

    Parameters
    ----------
    port : WorkbookPort
    blocks : dict
        Block name → rows; each block is written whole (padded to capacity).
    cells : dict, optional
        Single-cell name → value.

    Returns
    -------
    list of str
        Names of the blocks whose rows did not all fit.
    """
    names = port.defined_names()
    cut_blocks = []
    for name, rows in blocks.items():
        ref = parse_ref(names[name])
        assert ref is not None
        data, cut = fit(rows, ref)
        if cut:
            cut_blocks.append(name)
        port.write(ref.sheet, cell_anchor(ref), data)
    for name, value in (cells or {}).items():
        ref = parse_ref(names[name])
        assert ref is not None
        port.write(ref.sheet, cell_anchor(ref), [[cell_value(value)]])
    return cut_blocks


def cell_anchor(ref: Ref) -> str:
    """Top-left cell of a range, e.g. ``"C5"``."""
    return ref.sub(0, 0, 1, 1).local


def result_blocks(conv: Conversion, result: EurocodeCheckResult, info: RunInfo,
                  messages: Sequence[Message], notes: Sequence[str],
                  interaction: InteractionRun | None = None,
                  ) -> tuple[dict[str, Rows], dict[str, sc.CellValue], list[str]]:
    """Every result block of a completed run, built in memory before anything is written.

    ``interaction`` is the run's interaction study with its checks (None when the method
    does not ask for it): the Interaction sheet (:func:`interaction_blocks`), its checks on
    the Summary and the Report, its seeds and run time in the Log.

    Returns
    -------
    blocks : dict
        Block name → rows.
    cells : dict
        Single result cells (interaction status).
    warnings : list of str
        Truncations.
    """
    env, env_names, warnings = envelope_rows(result)
    acc_line, disp_line = limit_lines(result)
    modes, shapes = mode_rows(result)
    deck = next((c.limit for c in result.checks if c.key == DECK_ACCELERATION.key), None)
    int_status, int_rows = interaction_blocks(
        conv, None if interaction is None else interaction.study, deck)
    blocks: dict[str, Rows] = {
        sc.SUMMARY_INFO.name: summary_info_rows(conv, result, info, interaction),
        sc.CHECKS.name: check_rows(conv, result, interaction),
        sc.DYNAMIC_FACTORS.name: dynamic_factor_rows(result),
        sc.FREQUENCY_LIMITS.name: frequency_rows(result),
        sc.ENV_TRAINS.name: env_names,
        sc.ENVELOPE.name: env,
        sc.ACC_LIMIT_LINE.name: acc_line,
        sc.DISP_LIMIT_LINE.name: disp_line,
        sc.DECK_ENVELOPE.name: deck_envelope_rows(result),
        sc.MODES.name: modes,
        sc.MODE_SHAPES.name: shapes,
        sc.INTERACTION.name: int_rows,
        sc.LOG.name: log_rows(conv, result, info, messages, interaction),
        sc.CASE_TEXT.name: case_text_rows(conv),
    }
    blocks.update(report_blocks(conv, result, info, notes, interaction))
    return blocks, {sc.INTERACTION_STATUS_NAME: int_status}, warnings
