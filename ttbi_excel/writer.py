"""Results → the result blocks of the workbook (values only).

Every function here builds plain rows (2-D lists of scalars) for one block of
:mod:`ttbi_excel.schema`; :func:`write_blocks` then writes each block in one port call,
padding it to the block's capacity so that rows of an earlier run disappear. Python writes
every engineering number as a value; the template's formulas are previews and PASS/FAIL
flags only. The charts of the template point at these blocks, so no port ever touches a
chart.

Units (from :mod:`ttbi_excel.report_tables`): speeds km/h, displacements mm, accelerations
m/s², frequencies Hz, damping %.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

import numpy as np

from solver.analysis import EurocodeCheckResult
from solver.eurocode.en1990_a2 import b_v, delta_limit_comfort
from solver.units import ms_to_kmh
from ttbi_excel import report_tables as rt
from ttbi_excel import schema as sc
from ttbi_excel._refs import Ref, parse_ref
from ttbi_excel._toml import dumps
from ttbi_excel.convert import Conversion, Message
from ttbi_excel.ports import WorkbookPort

Rows = list[list[sc.CellValue]]

INTERACTION_UNAVAILABLE = (
    "interaction analysis not available in this version — moving-force results only"
)
"""The message of a run whose method asks for the interaction analysis."""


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


# ----------------------------------------------------------------------------- summary
def _verdict(result: EurocodeCheckResult) -> str:
    n_fail = sum(not c.passed for c in result.checks)
    n = len(result.checks)
    if n_fail == 0:
        return f"PASS — all {n} moving-force checks pass"
    return f"FAIL — {n_fail} of {n} moving-force checks fail"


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


def summary_info_rows(conv: Conversion, result: EurocodeCheckResult, info: RunInfo) -> Rows:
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
        ("Verdict (moving force)", _verdict(result)),
        ("Bridge", _bridge_text(result)),
        ("Damping", f"{result.input.bridge.damping * 100:.3f} % — {case.damping_note}"),
        ("Modes", _modes_text(result)),
        ("Trains", _trains_text(result)),
        ("Speeds", _speeds_text(result)),
        ("LM71", _lm71_text(result)),
        ("Dynamic analysis required (Figure 6.9)",
         f"{'yes' if d.required else 'no'} — {d.reason}"),
        ("Largest φ'dyn", _phi_text(result)),
    ])


RUNNING_SAFETY = (
    ("wheel unloading ΔQ/Q0, 20 Hz (interaction)", "unloading", "-", "EN 14363"),
    ("wheel unloading ΔQ/Q0, unfiltered (interaction)", "unloading_unfiltered", "-",
     "Japanese practice"),
    ("duration of contact loss (interaction)", "contact_loss_s", "ms", "KTH report 2.6"),
    ("car-body acceleration (interaction)", "carbody_acceleration", "m/s²",
     "EN 1990 A2.4.4.3.1, Table A2.9"),
)


def check_rows(conv: Conversion, result: EurocodeCheckResult) -> Rows:
    """One row per check (Summary ▸ Checks); running-safety rows NOT RUN when requested."""
    t = rt.checks_table(result)
    rows: list[list[Any]] = []
    for r in t.to_dict("records"):
        rows.append([
            r["check"], r["span"], r["value"], r["limit"], r["unit"], r["utilisation"],
            r["result"], "yes" if r["provisional"] else "", r["train"], r["speed_kmh"],
            r["position_m"], r["clause"], r["note"],
        ])
    it = conv.interaction
    if it is not None and it.requested:
        for name, key, unit, clause in RUNNING_SAFETY:
            lim = it.limits.get(key)
            if lim is not None and key == "contact_loss_s":
                lim *= 1e3
            rows.append([name, None, None, lim, unit, None, "NOT RUN", "", None, None, None,
                         clause, INTERACTION_UNAVAILABLE])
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
    acc = next((c for c in result.checks if c.name == "deck acceleration"), None)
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
def interaction_blocks(conv: Conversion, result: object | None = None) -> tuple[str, Rows]:
    """Status text and rows of the Interaction sheet — **the seam of the interaction solver**.

    The interaction solver (issue 3) is not available yet: the status says so when the
    method asks for it, and the block stays empty (no index is ever made up). When it
    lands, ``result`` carries the indices against speed and this function — the only place
    that turns interaction results into workbook rows — fills the columns of
    :data:`ttbi_excel.schema.INTERACTION`, one row per speed: speed [km/h], ΔQ/Q0 20 Hz and
    its limit [-], ΔQ/Q0 unfiltered and its limit [-], contact loss and its limit [ms],
    car-body acceleration and its limit [m/s²], deck acceleration 20 Hz and its limit
    [m/s²]. The four interaction charts and the running-safety rows of the Summary already
    point at that block; :func:`result_blocks` passes ``result`` through.

    Parameters
    ----------
    conv : Conversion
        The converted inputs (method, realisations, track quality, seed, limits).
    result : object, optional
        The interaction result; None until issue 3 lands.

    Returns
    -------
    status : str
        Text of the Interaction sheet's status cell.
    rows : list of list
        Rows of the Interaction block (empty without a result).
    """
    if result is not None:
        raise NotImplementedError(
            "interaction results cannot be written yet: fill writer.interaction_blocks when "
            "the interaction solver (issue 3) lands"
        )
    it = conv.interaction
    if it is None or not it.requested:
        return "not requested (Analysis ▸ Method = Eurocode moving force)", []
    return (
        f"{INTERACTION_UNAVAILABLE} (requested: {it.realisations} realisations, "
        f"{it.track_quality} track quality, seed {it.seed})",
        [],
    )


# ----------------------------------------------------------------------------- report
def report_blocks(conv: Conversion, result: EurocodeCheckResult, info: RunInfo,
                  notes: Sequence[str]) -> dict[str, Rows]:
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
        ("Verdict", _verdict(result)),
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
    ]
    t = rt.checks_table(result)
    checks: list[list[Any]] = [
        [r["check"], r["span"], r["value"], r["limit"], r["unit"], r["utilisation"],
         r["result"] + (" *" if r["provisional"] else ""), r["train"], r["speed_kmh"],
         r["position_m"]]
        for r in t.to_dict("records")
    ]
    cap = sc.REPORT_CHECKS.n_rows
    if len(checks) > cap:
        more = len(checks) - (cap - 1)
        checks = [*checks[: cap - 1], [f"… {more} more checks on the Summary sheet"]]
    n = list(notes)
    if any(bool(p) for p in t["provisional"]):
        n.insert(0, "* provisional: the limit rests on a PROVISIONAL Figure A2.3 curve.")
    return {
        sc.REPORT_TITLE.name: _rows(title),
        sc.REPORT_INFO.name: _rows(facts),
        sc.REPORT_CHECKS.name: _rows(checks),
        sc.REPORT_NOTES.name: _rows([[x] for x in n]),
    }


# ----------------------------------------------------------------------------- log
def log_rows(conv: Conversion, result: EurocodeCheckResult, info: RunInfo,
             messages: Sequence[Message]) -> Rows:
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
    it = conv.interaction
    rows.append(("Seeds", "moving force", "none", "deterministic (no random numbers)"))
    if it is not None:
        rows.append(("Seeds", "interaction profiles", it.seed,
                     "used when the interaction analysis runs (not in this version)"))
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
                  interaction: object | None = None,
                  ) -> tuple[dict[str, Rows], dict[str, sc.CellValue], list[str]]:
    """Every result block of a completed run, built in memory before anything is written.

    ``interaction`` is the interaction result, handed to :func:`interaction_blocks` (None
    until the interaction solver lands).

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
    int_status, int_rows = interaction_blocks(conv, interaction)
    blocks: dict[str, Rows] = {
        sc.SUMMARY_INFO.name: summary_info_rows(conv, result, info),
        sc.CHECKS.name: check_rows(conv, result),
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
        sc.LOG.name: log_rows(conv, result, info, messages),
        sc.CASE_TEXT.name: case_text_rows(conv),
    }
    blocks.update(report_blocks(conv, result, info, notes))
    return blocks, {sc.INTERACTION_STATUS_NAME: int_status}, warnings
