"""Workbook inputs → the case-file mapping → :class:`~ttbi_excel.io.casefile.Case`.

One source of truth for input semantics: the input sheets are turned into the *same
mapping* a TOML case file parses to (docs/case-file.md), together with a map from every
case-file location (``"[bridge] spans[1]"``, ``"[analysis] speed_kmh min"``) to the
workbook cell it came from. :func:`~ttbi_excel.io.casefile.parse_case` then validates it, and
each problem it reports is moved to its ``Sheet!Cell`` (the case-file key stays in the
message). Only what a case file cannot express is checked here: rows of the tables, yes/no
cells, and the workbook-only inputs (running-safety limits, the track model of the
interaction analysis).

The interaction analysis (Analysis ▸ Method = Interaction or Both) becomes the case file's
``[interaction]`` table (train ``"critical"``, the interaction speed range, the track
quality, realisations, seed and the pad stiffness), parsed like a case file into
:class:`~ttbi_excel.io.casefile.InteractionCase`; :func:`interaction_study` then builds the
solver's :class:`~solver.interaction.study.InteractionStudy` for the critical train, with the whole
slab-track model of the Track sheet.

Units: cell value × the field's ``scale`` = case-file value (t/m → kg/m, GN·m² → N m²,
GPa → Pa, MN/m → N/m, % → ratio). km/h and kN are the case file's own units.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, is_dataclass, replace
from datetime import date, datetime, time
from typing import Any, Literal

from solver.design.rules import hslm_a_number, maximum_design_speed
from solver.eurocode.en1990_a2 import COMFORT_LEVELS
from solver.interaction.indices import (
    CAR_BODY_ACCELERATION,
    CONTACT_LOSS,
    DELTA_Q_FILTERED,
    DELTA_Q_UNFILTERED,
)
from solver.interaction.study import (
    APPROACH_LENGTH,
    TRACK_SECTION,
    InteractionStudy,
    default_track_length,
)
from solver.interaction.track import BeamLayer, SlabTrack
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.excel.reader import FieldValue, TableValue, WorkbookInput
from ttbi_excel.io.casefile import Case, parse_case
from ttbi_excel.io.errors import InputError, InputProblem

Level = Literal["ERROR", "WARNING", "NOTE", "INFO"]


@dataclass(frozen=True)
class Message:
    """One line of the Messages sheet.

    Attributes
    ----------
    level : {"ERROR", "WARNING", "NOTE", "INFO"}
    where : str
        ``Sheet!Cell`` (or a range, or ``"Sheet (sheet)"``); empty for general messages.
    value : str
        What was found (as text).
    text : str
        What is expected (for errors) or the message.
    case_key : str
        The case-file location, where there is one.
    """

    level: Level
    where: str
    value: str
    text: str
    case_key: str = ""

    def problem(self) -> InputProblem:
        """As an :class:`InputProblem` (the case-file key appended to the expectation)."""
        key = f" (case file: {self.case_key})" if self.case_key else ""
        return InputProblem(self.where, self.value, self.text + key)


@dataclass(frozen=True)
class Loc:
    """Where a case-file value came from.

    Attributes
    ----------
    where : str
        ``Sheet!Cell`` or ``Sheet!C5:C9``.
    raw : CellValue
        The cell value as entered (single cells only).
    single : bool
        True for one cell.
    unit, case_unit : str
        Unit of the cell and of the case-file value (equal when ``scale`` is 1).
    scale : float
    """

    where: str
    raw: sc.CellValue = None
    single: bool = False
    unit: str = ""
    case_unit: str = ""
    scale: float = 1.0




LIMIT_CHECK_KEYS = {
    "unloading": DELTA_Q_FILTERED.key,
    "unloading_unfiltered": DELTA_Q_UNFILTERED.key,
    "contact_loss_s": CONTACT_LOSS.key,
    "carbody_acceleration": CAR_BODY_ACCELERATION.key,
}
"""A limit of :attr:`WorkbookInteraction.limits` → the key of the check it limits."""


@dataclass(frozen=True)
class WorkbookInteraction:
    """Workbook inputs of the train–track–bridge interaction analysis.

    The speeds, realisations, quality and seed also reach the case mapping's
    ``[interaction]`` table (and so :attr:`Case.interaction <ttbi_excel.io.casefile.Case>`)
    when the analysis is requested; :func:`interaction_study` combines both.

    Attributes
    ----------
    requested : bool
        The method asks for the interaction analysis.
    realisations : int
        Irregularity profiles per speed.
    track_quality : str
        ``"lower"`` or ``"higher"``.
    seed : int
        Master seed of the profile generator.
    limits : dict
        Running-safety and comfort limits: ``unloading`` [-], ``unloading_unfiltered`` [-],
        ``contact_loss_s`` [s], ``carbody_acceleration`` [m/s²].
    track : dict
        The track model in SI units (``rail_E`` [Pa], ``rail_A`` [m²], ``rail_I`` [m⁴],
        ``rail_density`` [kg/m³], ``slab_E`` [Pa], ``slab_A`` [m²], ``slab_I`` [m⁴],
        ``slab_density`` [kg/m³], ``pad_k`` [N/m], ``pad_c`` [N s/m], ``pad_spacing`` [m],
        ``bed_modulus`` [N/m³], ``bed_width_embankment`` [m], ``bed_width_bridge`` [m]).
    """

    requested: bool
    realisations: int
    track_quality: str
    seed: int
    limits: dict[str, float]
    track: dict[str, float]

    def check_limits(self) -> tuple[tuple[str, float], ...]:
        """The Limits sheet's running-safety and comfort limits by check key (SI), as the
        design service takes them (:attr:`solver.design.service.InteractionRequest.limits`)."""
        return tuple(
            (LIMIT_CHECK_KEYS[k], float(v)) for k, v in self.limits.items() if k in LIMIT_CHECK_KEYS
        )

    def slab_track(self) -> SlabTrack:
        """The slab track of the Track sheet (solver units)."""
        t = self.track
        return SlabTrack(
            rail=BeamLayer(E=t["rail_E"], area=t["rail_A"], inertia=t["rail_I"],
                           density=t["rail_density"]),
            slab=BeamLayer(E=t["slab_E"], area=t["slab_A"], inertia=t["slab_I"],
                           density=t["slab_density"]),
            pad_stiffness=t["pad_k"],
            pad_damping=t["pad_c"],
            pad_spacing=t["pad_spacing"],
            bed_modulus=t["bed_modulus"],
            bed_width_embankment=t["bed_width_embankment"],
            bed_width_bridge=t["bed_width_bridge"],
        )


@dataclass(frozen=True)
class EchoLine:
    """One input, as echoed into the Log: where, what, the value as entered, its unit."""

    where: str
    item: str
    value: sc.CellValue
    unit: str


@dataclass
class Conversion:
    """Outcome of :func:`convert_inputs`.

    Attributes
    ----------
    case : Case or None
        The solver input; None when there are errors.
    mapping : dict
        The case-file mapping built from the workbook.
    locations : dict
        Case-file location → :class:`Loc`.
    messages : list of Message
        Errors (then ``case`` is None), warnings and notes.
    method : str
        One of :data:`ttbi_excel.excel.schema.METHODS`.
    interaction : WorkbookInteraction or None
    report : dict
        Report-only texts: ``name``, ``reference``, ``engineer``.
    echo : list of EchoLine
    """

    case: Case | None
    mapping: dict[str, Any]
    locations: dict[str, Loc]
    messages: list[Message]
    method: str
    interaction: WorkbookInteraction | None
    report: dict[str, str]
    echo: list[EchoLine] = field(default_factory=list)

    @property
    def errors(self) -> list[Message]:
        """The messages of level ERROR."""
        return [m for m in self.messages if m.level == "ERROR"]

    def raise_if_errors(self, source: str) -> None:
        """Raise :class:`InputError` listing every error."""
        if self.errors:
            raise InputError(source, [m.problem() for m in self.errors])


def show(v: sc.CellValue) -> str:
    """A cell value as shown in messages: ``'text'``, ``-5.0``, ``(empty)``."""
    if v is None or (isinstance(v, str) and not v.strip()):
        return "(empty)"
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    if isinstance(v, float):
        return f"{v:.10g}"
    return repr(v)


def _g(x: float) -> str:
    """A bound as text: integers in full (2147483647), others as ``:g``."""
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def _blank(v: sc.CellValue) -> bool:
    return v is None or (isinstance(v, str) and not v.strip())


def _is_num(v: sc.CellValue) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _text_value(v: sc.CellValue) -> sc.CellValue:
    """Normalise what crosses the port: stripped text, None for blank, dates as text."""
    if isinstance(v, datetime | date | time):
        return v.isoformat()
    if isinstance(v, str):
        s = v.strip()
        return s if s else None
    return v


def _number(v: sc.CellValue, kind: sc.Kind, scale: float) -> Any:
    """A cell value for the case file: numbers scaled (integers kept integral), anything
    else passed on unchanged so that the case-file parser reports it."""
    v = _text_value(v)
    if not _is_num(v):
        return v
    assert isinstance(v, int | float)
    if kind == "integer":
        return int(v) if float(v).is_integer() else float(v)
    return float(v) * scale


class _Builder:
    def __init__(self, inp: WorkbookInput) -> None:
        self.inp = inp
        self.locs: dict[str, Loc] = {}
        self.msgs: list[Message] = []
        self.echo: list[EchoLine] = []

    # -- helpers -------------------------------------------------------------------------
    def err(self, where: str, value: sc.CellValue | str, text: str, raw: bool = True) -> None:
        shown = show(value) if raw else str(value)
        self.msgs.append(Message("ERROR", where, shown, text))

    def note(self, text: str, where: str = "", level: Level = "NOTE") -> None:
        self.msgs.append(Message(level, where, "", text))

    def fv(self, name: str) -> FieldValue | None:
        return self.inp.fields.get(name)

    def raw(self, name: str) -> sc.CellValue:
        f = self.fv(name)
        return None if f is None else _text_value(f.value)

    def loc_field(self, key: str, name: str) -> None:
        f = self.fv(name)
        if f is None:
            return
        s = f.spec
        self.locs[key] = Loc(f.where, f.value, True, s.unit, s.case_unit or s.unit, s.scale)

    def put(self, table: dict[str, Any], key: str, name: str, case_key: str) -> None:
        """Copy a field into the mapping (blank: leave the key out = the case-file default)."""
        f = self.fv(name)
        if f is None:
            return
        self.loc_field(case_key, name)
        v = _text_value(f.value)
        if v is None:
            return
        s = f.spec
        if s.kind in ("number", "integer"):
            table[key] = _number(v, s.kind, s.scale)
        elif s.kind == "yesno":
            b = self.yesno(f.where, v, s.label)
            if b is not None:
                table[key] = b
        elif s.kind == "choice":
            table[key] = v.lower() if isinstance(v, str) and key != "dynamic_factor" else v
        else:
            table[key] = v if isinstance(v, str) else str(v)

    def yesno(self, where: str, v: sc.CellValue, label: str) -> bool | None:
        v = _text_value(v)
        if isinstance(v, bool):
            return v
        if isinstance(v, str) and v.lower() in (sc.YES, sc.NO):
            return v.lower() == sc.YES
        self.err(where, v, f"yes or no ({label})")
        return None

    def local_number(self, name: str, kind: sc.Kind = "number") -> float | None:
        """A number checked here against the schema (workbook-only inputs, and the inputs of
        the interaction analysis); a blank cell means the field's default (None if it has
        none). Errors name the cell, and the case-file key where there is one."""
        f = self.fv(name)
        if f is None:
            return None
        s = f.spec
        v = _text_value(f.value)
        if v is None:
            d = s.default
            return float(d) if isinstance(d, int | float) and _is_num(d) else None
        ok = _is_num(v)
        if ok:
            x = float(v)  # type: ignore[arg-type]
            if kind == "integer" and not x.is_integer():
                ok = False
            if s.minimum is not None and (x <= s.minimum if s.min_open else x < s.minimum):
                ok = False
            if s.maximum is not None and x > s.maximum:
                ok = False
        if not ok:
            rng = []
            if s.minimum is not None:
                rng.append(f"{'>' if s.min_open else '>='} {_g(s.minimum)}")
            if s.maximum is not None:
                rng.append(f"<= {_g(s.maximum)}")
            what = "an integer" if kind == "integer" else "a number"
            text = f"{what} {' and '.join(rng)} [{s.unit}] ({s.label})".replace("  ", " ")
            self.msgs.append(Message("ERROR", f.where, show(v), text, s.case_key or ""))
            return None
        return float(v)  # type: ignore[arg-type]

    def local_choice(self, name: str) -> str | None:
        f = self.fv(name)
        if f is None:
            return None
        v = _text_value(f.value)
        s = f.spec
        if isinstance(v, str):
            for c in s.choices:
                if v.lower() == c.lower():
                    return c
        if v is None and isinstance(s.default, str):
            return s.default
        self.err(f.where, v, "one of " + ", ".join(repr(c) for c in s.choices) + f" ({s.label})")
        return None

    def table(self, name: str) -> TableValue | None:
        return self.inp.tables.get(name)

    @staticmethod
    def used(row: list[sc.CellValue]) -> bool:
        return any(not _blank(v) for v in row)

    def cellwise_numbers(self, t: TableValue, keys: tuple[str, ...]) -> None:
        """Text in a number column of a list-valued table: report each cell."""
        for i, row in enumerate(t.rows):
            for key in keys:
                v = _text_value(row[t.spec.index(key)])
                if v is not None and not _is_num(v):
                    col = t.spec.columns[t.spec.index(key)]
                    self.err(t.cell(i, key), v, f"a number [{col.unit}] ({col.header})")

    def col_loc(self, t: TableValue, key: str, i: int, case_key: str) -> None:
        c = t.spec.columns[t.spec.index(key)]
        self.locs[case_key] = Loc(
            t.cell(i, key), t.value(i, key), True, c.unit, c.case_unit or c.unit, c.scale
        )

    def echo_all(self) -> None:
        for f in self.inp.fields.values():
            self.echo.append(EchoLine(f.where, f.spec.label, f.value, f.spec.unit))
        for t in self.inp.tables.values():
            for i, row in enumerate(t.rows):
                if self.used(row):
                    for j, c in enumerate(t.spec.columns):
                        if not _blank(row[j]):
                            self.echo.append(
                                EchoLine(t.ref.cell(i, j),
                                         f"{t.spec.row_label.format(i=i + 1)}: {c.header}",
                                         row[j], c.unit)
                            )

    # -- sections of the mapping ---------------------------------------------------------
    def project(self, m: dict[str, Any]) -> dict[str, str]:
        p: dict[str, Any] = {}
        self.put(p, "name", "in_project_name", "[project] name")
        self.put(p, "description", "in_description", "[project] description")
        if p:
            m["project"] = p
        self.locs["[project]"] = Loc(f"{sc.SHEET_PROJECT} (sheet)")
        rep = {k: ("" if self.raw(n) is None else str(self.raw(n)))
               for k, n in (("name", "in_project_name"), ("reference", "in_project_ref"),
                            ("engineer", "in_engineer"))}
        return rep

    def bridge(self, m: dict[str, Any]) -> None:
        b: dict[str, Any] = {}
        m["bridge"] = b
        spans = self.table("in_spans")
        self.locs["[bridge]"] = Loc(str(sc.SPANS.ref if spans is None else spans.ref))
        self.put(b, "continuous", "in_continuous", "[bridge] continuous")
        self.put(b, "element_length", "in_element_length", "[bridge] element_length")
        self.put(b, "additional_damping", "in_additional_damping", "[bridge] additional_damping")
        # damping: Table 6.6 or a user value in %
        method = self.raw("in_damping")
        pct = self.fv("in_damping_percent")
        if self.fv("in_damping") is not None:
            if isinstance(method, str) and method.lower() == sc.DAMPING_TABLE.lower():
                b["damping"] = "EN1991-2"
                self.loc_field("[bridge] damping", "in_damping")
                if pct is not None and not _blank(pct.value):
                    self.note("the damping ratio is not used: Damping = "
                              f"{sc.DAMPING_TABLE}", pct.where)
            elif isinstance(method, str) and method.lower() == sc.DAMPING_USER.lower():
                if pct is not None:
                    self.loc_field("[bridge] damping", "in_damping_percent")
                    b["damping"] = _number(pct.value, "number", pct.spec.scale)
            elif method is None:
                self.loc_field("[bridge] damping", "in_damping")
            else:
                self.loc_field("[bridge] damping", "in_damping")
                b["damping"] = method
        mat = self.raw("in_material")
        self.loc_field("[bridge] material", "in_material")
        if mat is not None and not (isinstance(mat, str) and mat.lower() == "auto"):
            b["material"] = mat.lower() if isinstance(mat, str) else mat
        self.spans(b)

    def spans(self, b: dict[str, Any]) -> None:
        t = self.table("in_spans")
        if t is None:
            return
        self.locs["[bridge] spans"] = Loc(t.ref.column(0))
        self.locs["[bridge] sections"] = Loc(str(t.ref))
        rows = [i for i, r in enumerate(t.rows) if self.used(r)]
        spans: list[Any] = []
        kept: list[int] = []
        for i in rows:
            length = _text_value(t.value(i, "length"))
            if length is None:
                self.err(t.cell(i, "length"), None,
                         "a span length [m]: this row has other entries (clear the row or "
                         "give its length)")
                continue
            self.col_loc(t, "length", i, f"[bridge] spans[{len(spans)}]")
            spans.append(_number(length, "number", 1.0))
            kept.append(i)
        b["spans"] = spans
        if not spans:
            return
        track_mass = self.fv("in_track_mass")
        direct_only = all(
            (_text_value(t.value(i, "type")) in (None, "direct", "Direct", "DIRECT"))
            and _blank(t.value(i, "track_mass"))
            and all(_blank(t.value(i, k)) for k in (*sc.SECTION_DIMENSIONS, "height", "tracks"))
            for i in kept
        )
        if direct_only:
            b["EI"] = []
            b["mass"] = []
            for n, i in enumerate(kept):
                for key in ("EI", "mass"):
                    c = t.spec.columns[t.spec.index(key)]
                    self.col_loc(t, key, i, f"[bridge] {key}[{n}]")
                    b[key].append(_number(t.value(i, key), "number", c.scale))
            self.locs["[bridge] EI"] = Loc(t.ref.column(t.spec.index("EI")))
            self.locs["[bridge] mass"] = Loc(t.ref.column(t.spec.index("mass")))
            if track_mass is not None and not _blank(track_mass.value):
                self.note("the track mass is not used: every span is a direct section whose "
                          "mass includes the track", track_mass.where)
            return
        secs: list[dict[str, Any]] = []
        for n, i in enumerate(kept):
            where = f"[bridge] sections[{n}]"
            self.locs[where] = Loc(str(t.ref.sub(i, 0, 1, len(t.spec.columns))))
            kind = _text_value(t.value(i, "type"))
            sec: dict[str, Any] = {"type": kind.lower() if isinstance(kind, str) else
                                   ("direct" if kind is None else kind)}
            self.col_loc(t, "type", i, f"{where} type")
            for c in t.spec.columns:
                if c.key in ("length", "type"):
                    continue
                self.col_loc(t, c.key, i, f"{where} {c.key}")
                v = _text_value(t.value(i, c.key))
                if v is not None:
                    sec[c.key] = _number(v, c.kind, c.scale)
            if (
                "track_mass" not in sec
                and sec["type"] != "direct"
                and track_mass is not None
                and not _blank(track_mass.value)
            ):
                s = track_mass.spec
                sec["track_mass"] = _number(track_mass.value, "number", s.scale)
                self.locs[f"{where} track_mass"] = Loc(
                    track_mass.where, track_mass.value, True, s.unit, s.case_unit, s.scale
                )
            secs.append(sec)
        b["sections"] = secs
        self.supports(b, len(spans))

    def supports(self, b: dict[str, Any], n: int) -> None:
        t = self.table("in_supports")
        if t is None:
            return
        used = [i for i, r in enumerate(t.rows) if self.used(r)]
        if not used:
            return
        for i in used:
            if i > n:
                self.err(t.ref.cell(i, 0), t.rows[i][0] if not _blank(t.rows[i][0])
                         else t.rows[i][1],
                         f"an empty row: {n} span(s) have {n + 1} supports")
        sup: dict[str, list[Any]] = {}
        for key, blank in (("k_vertical", "rigid"), ("k_rotation", 0.0)):
            c = t.spec.columns[t.spec.index(key)]
            vals: list[Any] = []
            for i in range(min(n + 1, len(t.rows))):
                self.col_loc(t, key, i, f"[bridge] supports {key}[{i}]")
                v = _text_value(t.value(i, key))
                vals.append(blank if v is None else
                            (v.lower() if isinstance(v, str) else _number(v, "number", c.scale)))
            self.locs[f"[bridge] supports {key}"] = Loc(t.ref.column(t.spec.index(key)))
            sup[key] = vals
        b["supports"] = sup

    def trains(self, a: dict[str, Any], m: dict[str, Any]) -> None:
        t = self.table("in_trains")
        if t is not None:
            names: list[Any] = []
            self.locs["[analysis] trains"] = Loc(t.ref.column(0))
            for i, row in enumerate(t.rows):
                v = _text_value(row[0])
                if v is None:
                    continue
                self.col_loc(t, "name", i, f"[analysis] trains[{len(names)}]")
                names.append(v)
            if names:
                a["trains"] = names
        ut = self.table("in_user_trains")
        ax = self.table("in_user_axles")
        if ut is None:
            return
        users: list[dict[str, Any]] = []
        user_rows: dict[str, int] = {}
        self.locs["[[train]]"] = Loc(str(ut.ref))
        for i, row in enumerate(ut.rows):
            if not self.used(row):
                continue
            name = _text_value(row[0])
            j = len(users) + 1
            where = f"[[train]] #{j}"
            self.locs[where] = Loc(str(ut.ref.sub(i, 0, 1, 2)))
            self.col_loc(ut, "name", i, f"{where} name")
            tr: dict[str, Any] = {"name": name if name is None or isinstance(name, str)
                                  else str(name)}
            cl = _text_value(row[1])
            if cl is not None:
                tr["coach_length"] = _number(cl, "number", 1.0)
                self.col_loc(ut, "coach_length", i, f"{where} coach_length")
            if isinstance(name, str):
                if name in user_rows:
                    self.err(ut.cell(i, "name"), name, "a unique user train name")
                user_rows[name] = len(users)
            tr["positions"] = []
            tr["loads_kN"] = []
            users.append(tr)
            # where the axles are: set below; default to the name cell
            self.locs[f"{where} positions"] = Loc(ut.cell(i, "name"))
            self.locs[f"{where} loads_kN"] = Loc(ut.cell(i, "name"))
        if ax is not None:
            self.cellwise_numbers(ax, ("position", "load"))
            rows_of: dict[int, list[int]] = {}
            for i, row in enumerate(ax.rows):
                if not self.used(row):
                    continue
                name = _text_value(row[0])
                if not isinstance(name, str) or name not in user_rows:
                    self.err(ax.cell(i, "train"), name,
                             "the name of a user train listed in the user-trains table")
                    continue
                k = user_rows[name]
                rows_of.setdefault(k, []).append(i)
                users[k]["positions"].append(_number(row[1], "number", 1.0))
                users[k]["loads_kN"].append(_number(row[2], "number", 1.0))
            for k, rws in rows_of.items():
                where = f"[[train]] #{k + 1}"
                pcol, lcol = ax.spec.index("position"), ax.spec.index("load")
                self.locs[f"{where} positions"] = Loc(ax.ref.column(pcol, rws[0], rws[-1]))
                self.locs[f"{where} loads_kN"] = Loc(ax.ref.column(lcol, rws[0], rws[-1]))
        if users:
            m["train"] = users

    def analysis(self, m: dict[str, Any]) -> None:
        a: dict[str, Any] = {}
        m["analysis"] = a
        self.put(a, "line_speed_kmh", "in_line_speed", "[analysis] line_speed_kmh")
        self.put(a, "track", "in_track_type", "[analysis] track")
        self.put(a, "comfort", "in_comfort", "[analysis] comfort")
        sp: dict[str, Any] = {}
        for key, name in (("min", "in_speed_min"), ("max", "in_speed_max"),
                          ("step", "in_speed_step")):
            self.put(sp, key, name, f"[analysis] speed_kmh {key}")
        # checked here too: the case-file parser skips the speed range when the line speed
        # is wrong, and an engineer should see every problem at once
        for name in ("in_line_speed", "in_speed_min", "in_speed_max", "in_speed_step"):
            f = self.fv(name)
            v = None if f is None else _text_value(f.value)
            if f is not None and v is not None and not (isinstance(v, int | float)
                                                        and _is_num(v) and v > 0):
                self.msgs.append(Message("ERROR", f.where, show(v), "a number > 0 [km/h]",
                                         f.spec.case_key or ""))
        lo, hi = self.fv("in_speed_min"), self.fv("in_speed_max")
        if lo is not None and hi is not None:
            where = f"{lo.where}:{hi.ref.local}"
            self.locs["[analysis] speed_kmh"] = Loc(where)
            v_lo, v_hi = _text_value(lo.value), _text_value(hi.value)
            if (isinstance(v_lo, int | float) and isinstance(v_hi, int | float)
                    and _is_num(v_lo) and _is_num(v_hi) and v_hi < v_lo):
                shown = f"(min = {float(v_lo):g}, max = {float(v_hi):g})"
                self.msgs.append(Message("ERROR", where, shown, "max >= min (the speed range "
                                         "is upside down or empty)", "[analysis] speed_kmh"))
        a["speed_kmh"] = sp
        self.put(a, "refine", "in_refine", "[analysis] refine")
        self.put(a, "f_max", "in_f_max", "[analysis] f_max")
        self.put(a, "n_modes", "in_n_modes", "[analysis] n_modes")
        self.put(a, "points_per_span", "in_points_per_span", "[analysis] points_per_span")
        self.put(a, "samples_per_period", "in_samples_per_period",
                 "[analysis] samples_per_period")
        self.put(a, "alpha", "in_alpha", "[analysis] alpha")
        self.put(a, "dynamic_factor", "in_dynamic_factor", "[analysis] dynamic_factor")
        self.put(a, "acceleration_limit", "in_acc_limit", "[analysis] acceleration_limit")
        self.trains(a, m)

    def figure(self, m: dict[str, Any]) -> None:
        t = self.table("in_fig_a23")
        if t is None:
            return
        self.cellwise_numbers(t, ("speed_kmh", "L", "L_over_delta"))
        used = [i for i, r in enumerate(t.rows) if self.used(r)]
        self.locs["[[figure_a2_3]]"] = Loc(str(t.ref))
        if not used:
            self.note("the Figure A2.3 table is empty: ttbi's built-in curves are used",
                      str(t.ref), "WARNING")
            return
        rows = [[_text_value(v) for v in t.rows[i]] for i in used]
        default = [list(r) for r in sc.FIGURE_A2_3.default_rows]
        if _same_table(rows, default):
            return
        groups: dict[Any, list[int]] = {}
        for i in used:
            sp = _text_value(t.value(i, "speed_kmh"))
            groups.setdefault(sp if not isinstance(sp, float) else round(sp, 9), []).append(i)
        curves = []
        for j, (sp, idx) in enumerate(groups.items()):
            where = f"[[figure_a2_3]] #{j + 1}"
            self.locs[where] = Loc(str(t.ref.sub(idx[0], 0, idx[-1] - idx[0] + 1, 3)))
            self.col_loc(t, "speed_kmh", idx[0], f"{where} speed_kmh")
            prov = False
            for i in idx:
                p = _text_value(t.value(i, "provisional"))
                if p is None:
                    continue
                b = self.yesno(t.cell(i, "provisional"), p, "provisional")
                prov = prov or bool(b)
            source = next((str(_text_value(t.value(i, "source"))) for i in idx
                           if _text_value(t.value(i, "source")) is not None), "workbook")
            curves.append({
                "speed_kmh": sp,
                "L": [_text_value(t.value(i, "L")) for i in idx],
                "L_over_delta": [_text_value(t.value(i, "L_over_delta")) for i in idx],
                "source": f"{source} ({t.ref.sheet} sheet)",
                "provisional": prov,
            })
        m["figure_a2_3"] = curves
        self.note(f"Figure A2.3: the workbook's table ({len(curves)} curves) replaces the "
                  "built-in curves", str(t.ref), "INFO")

    def interaction(self, method: str | None, m: dict[str, Any]) -> WorkbookInteraction | None:
        """The interaction inputs (checked whatever the method); when the method asks for the
        analysis, also the case mapping's ``[interaction]`` table."""
        reps = self.local_number("in_realisations", "integer")
        seed = self.local_number("in_seed", "integer")
        quality = self.local_choice("in_track_quality")
        speeds = {key: self.local_number(name) for key, name in INTERACTION_SPEEDS}
        lo, hi = self.fv("in_int_speed_min"), self.fv("in_int_speed_max")
        v_lo, v_hi = speeds["min"], speeds["max"]
        if lo is not None and hi is not None and v_lo is not None and v_hi is not None \
                and v_hi < v_lo:
            self.msgs.append(Message(
                "ERROR", f"{lo.where}:{hi.ref.local}", f"(min = {v_lo:g}, max = {v_hi:g})",
                "max >= min (the interaction speed range is upside down or empty)",
                "[interaction] speed_kmh"))
            speeds["max"] = None
        lims = {
            "unloading": self.local_number("in_lim_unloading"),
            "unloading_unfiltered": self.local_number("in_lim_unloading_unfiltered"),
            "contact_loss_s": self.local_number("in_lim_contact_loss"),
        }
        car = self.local_number("in_lim_carbody")
        comfort = self.raw("in_comfort")
        if car is None and isinstance(comfort, str) and comfort.lower() in COMFORT_LEVELS:
            car = COMFORT_LEVELS[comfort.lower()]
        lims["carbody_acceleration"] = car
        track: dict[str, float | None] = {}
        for f in sc.INPUT_FIELDS:
            if f.sheet == sc.SHEET_TRACK and f.name != "in_track_mass":
                x = self.local_number(f.name)
                key = f.name.removeprefix("in_")
                track[key] = None if x is None else x * _TRACK_SI[key]
        if method is None or reps is None or seed is None or quality is None:
            return None
        if any(v is None for v in (*lims.values(), *track.values(), *speeds.values())):
            return None
        if lims["contact_loss_s"] is not None:
            lims["contact_loss_s"] *= 1e-3
        settings = WorkbookInteraction(
            requested=method in (sc.METHOD_INTERACTION, sc.METHOD_BOTH),
            realisations=int(reps),
            track_quality=quality,
            seed=int(seed),
            limits={k: float(v) for k, v in lims.items() if v is not None},
            track={k: float(v) for k, v in track.items() if v is not None},
        )
        if settings.requested:
            self.interaction_table(m, settings, speeds)
        return settings

    def interaction_table(self, m: dict[str, Any], it: WorkbookInteraction,
                          speeds: Mapping[str, float | None]) -> None:
        """The case file's ``[interaction]`` table of a requested analysis, with the cell
        of every key (docs/case-file.md)."""
        w = "[interaction]"
        method = self.fv("in_method")
        if method is not None:
            self.locs[w] = Loc(method.where)
            self.locs[f"{w} train"] = Loc(method.where)
        for key, name in INTERACTION_SPEEDS:
            self.loc_field(f"{w} speed_kmh {key}", name)
        lo, hi = self.fv("in_int_speed_min"), self.fv("in_int_speed_max")
        if lo is not None and hi is not None:
            self.locs[f"{w} speed_kmh"] = Loc(f"{lo.where}:{hi.ref.local}")
        for key, name in (("realisations", "in_realisations"), ("seed", "in_seed"),
                          ("qualities", "in_track_quality"),
                          ("qualities[0]", "in_track_quality"),
                          ("pad_stiffness_MN_per_m", "in_pad_k")):
            self.loc_field(f"{w} {key}", name)
        m["interaction"] = {
            "train": "critical",
            "speed_kmh": dict(speeds),
            "qualities": [it.track_quality],
            "realisations": it.realisations,
            "seed": it.seed,
            "pad_stiffness_MN_per_m": it.track["pad_k"] / 1e6,
        }


INTERACTION_SPEEDS = (("min", "in_int_speed_min"), ("max", "in_int_speed_max"),
                      ("step", "in_int_speed_step"))
"""``[interaction] speed_kmh`` key → its input field [km/h]."""

_TRACK_SI = {
    "rail_E": 1e9, "rail_A": 1e-4, "rail_I": 1e-8, "rail_density": 1.0, "slab_E": 1e9,
    "slab_A": 1.0, "slab_I": 1.0, "slab_density": 1.0, "pad_k": 1e6, "pad_c": 1e3,
    "pad_spacing": 1.0, "bed_modulus": 1e6, "bed_width_embankment": 1.0,
    "bed_width_bridge": 1.0,
}
"""Track-sheet cell unit → SI factor (GPa, cm², cm⁴, MN/m, kN·s/m, MN/m³)."""


def _where(inp: WorkbookInput, name: str) -> str:
    """``Sheet!Cell`` of an input field (where the template has it when it was not read)."""
    f = inp.fields.get(name)
    if f is not None:
        return f.where
    ref = sc.input_field(name).ref
    return f"{ref.sheet}!{ref.local}"


def _interaction_messages(case: Case, it: WorkbookInteraction, inp: WorkbookInput,
                          method: str) -> list[Message]:
    """What the parsed case says about a requested interaction analysis: the critical train
    must come from an HSLM-A train of the check, some speed must be checked, and notes on
    what the workbook chose for the engineer."""
    out: list[Message] = []
    inter = case.interaction
    if inter is None:  # the [interaction] table was not built: its inputs were reported
        return out
    chk = case.check
    if not any(hslm_a_number(train.name) is not None for train in chk.trains):
        table = inp.tables.get(sc.TRAINS.name)
        where = (table.ref if table is not None else sc.TRAINS.ref).column(0)
        out.append(Message(
            "ERROR", where, ", ".join(repr(train.name) for train in chk.trains),
            f"at least one HSLM-A train (HSLM-A, or HSLM-A1 … HSLM-A10) among the trains to "
            f"run: Method = {method!r} ({_where(inp, 'in_method')}) runs the interaction "
            "analysis with the critical HSLM-A train of the moving-force check"))
    top = maximum_design_speed(ms_to_kmh(chk.line_speed))
    v = [ms_to_kmh(x) for x in inter.speeds]
    if min(v) > top + 1e-9:
        out.append(Message(
            "ERROR", _where(inp, "in_int_speed_min"), f"{min(v):g}",
            f"a lowest interaction speed <= 1.2 × line speed = {top:.1f} km/h (the checks use "
            "the speeds up to 1.2 × line speed; none would be checked)",
            "[interaction] speed_kmh min"))
    elif max(v) < top - 1e-6:
        out.append(Message(
            "WARNING", _where(inp, "in_int_speed_max"), f"{max(v):g}",
            f"the interaction speeds end below 1.2 × line speed = {top:.1f} km/h: the "
            "running-safety and comfort checks cover the speeds run only"))
    elif max(v) > top + 1e-6:
        out.append(Message(
            "NOTE", _where(inp, "in_int_speed_max"), "",
            f"interaction speeds above 1.2 × line speed = {top:.1f} km/h are on the "
            "Interaction sheet but not checked"))
    length = default_track_length(chk.bridge)
    if length > TRACK_SECTION:
        out.append(Message(
            "NOTE", "", "", f"interaction: {length:g} m of track modelled (the report's section "
            f"of {TRACK_SECTION:g} m, 500 m for three or more spans, holding the bridge and "
            f"{APPROACH_LENGTH:g} m of plain track on each side; docs/case-file.md "
            "[interaction] track_length)"))
    if chk.track == "ballasted":
        out.append(Message(
            "WARNING", _where(inp, "in_track_type"), repr(chk.track),
            "the interaction analysis models the slab track of the Track sheet (report "
            "Table 2.2); the workbook has no ballasted-track model for it"))
    if not _close(it.slab_track(), SlabTrack(pad_stiffness=it.track["pad_k"])):
        out.append(Message(
            "NOTE", f"{sc.SHEET_TRACK} (sheet)", "",
            "the Track sheet's rail, slab, pad damping, spacing or bed differ from ttbi's "
            "defaults: the equivalent case file in the Log holds only the pad stiffness of "
            "them, so `ttbi check` on it models the default slab track"))
    return out


def _close(a: object, b: object) -> bool:
    """Dataclasses (nested) equal up to the rounding of the unit conversion."""
    if is_dataclass(a) and is_dataclass(b):
        return type(a) is type(b) and all(
            _close(getattr(a, f.name), getattr(b, f.name)) for f in fields(a))
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-12)
    return a == b


def interaction_study(conv: Conversion, train: int) -> InteractionStudy:
    """The solver's study input of a workbook whose method asks for the interaction analysis.

    The case's interaction request (speeds, quality, realisations, seed: the ``[interaction]``
    table, as ``ttbi check`` builds it) with the whole slab track of the Track sheet and the
    Limits sheet's limits, which :func:`convert_inputs` puts into it
    (:meth:`solver.design.service.InteractionRequest.study`).

    Parameters
    ----------
    conv : Conversion
        Converted inputs without errors, the analysis requested.
    train : int
        HSLM-A number (1..10): the critical train of the moving-force check
        (:func:`solver.design.rules.critical_hslm_train`).

    Returns
    -------
    InteractionStudy
    """
    case, it = conv.case, conv.interaction
    if case is None or case.interaction is None or it is None or not it.requested:
        raise ValueError("interaction_study: the workbook does not ask for an interaction "
                         "analysis (Analysis ▸ Method) or its inputs have errors")
    return case.interaction.study(case.check.bridge, train)


def _same_table(rows: list[list[Any]], default: list[list[Any]]) -> bool:
    if len(rows) != len(default):
        return False
    for r, d in zip(rows, default, strict=True):
        for j in range(3):
            if not (_is_num(r[j]) and math.isclose(float(r[j]), float(d[j]), rel_tol=1e-9,
                                                    abs_tol=1e-9)):
                return False
        p = r[3]
        if isinstance(p, str):
            p = p.lower() == sc.YES
        if bool(p) != (d[3] == sc.YES):
            return False
    return True


def _lookup(key: str, locs: Mapping[str, Loc]) -> tuple[str, Loc] | None:
    k = key
    while k:
        if k in locs:
            return k, locs[k]
        cut = max(k.rfind(" "), k.rfind("["), k.rfind("#"))
        if cut <= 0:
            break
        k = k[:cut].rstrip()
    return None


def _inside(where: str, ranges: list[Ref]) -> bool:
    r = parse_ref(where)
    if r is None:
        return False
    return any(
        r.sheet == q.sheet and q.row <= r.row and r.last_row <= q.last_row and q.col <= r.col
        and r.last_col <= q.last_col
        for q in ranges
    )


def _contains_reported(where: str, reported: list[Ref]) -> bool:
    r = parse_ref(where)
    if r is None or (r.n_rows == 1 and r.n_cols == 1):
        return False
    return any(
        q.sheet == r.sheet and r.row <= q.row <= r.last_row and r.col <= q.col <= r.last_col
        for q in reported
    )


def translate(p: InputProblem, locs: Mapping[str, Loc], label: str) -> Message:
    """Move a case-file problem to the workbook cell its value came from."""
    hit = _lookup(p.where, locs)
    if hit is None:
        return Message("ERROR", label, p.value, p.expected, p.where)
    key, loc = hit
    value = p.value
    text = p.expected
    if loc.single and key == p.where:
        value = show(loc.raw)
        if loc.scale != 1.0 or (loc.case_unit and loc.case_unit != loc.unit):
            text += (f" — the case file's unit is {loc.case_unit}; this cell is in {loc.unit} "
                     f"(case value = cell × {loc.scale:g})")
    if value == "[]":
        value = "(empty)"
    if p.value.startswith("(unknown key"):
        text = f"an empty cell: this column does not apply to the row's section type ({text})"
    return Message("ERROR", loc.where, value, text, p.where)


def convert_inputs(inp: WorkbookInput) -> Conversion:
    """Build the case mapping from the workbook inputs and parse it.

    Parameters
    ----------
    inp : WorkbookInput
        From :func:`ttbi_excel.excel.reader.read_inputs`.

    Returns
    -------
    Conversion
        ``case`` is None when any ERROR message is present.
    """
    bld = _Builder(inp)
    mapping: dict[str, Any] = {}
    report = bld.project(mapping)
    bld.bridge(mapping)
    bld.analysis(mapping)
    bld.figure(mapping)
    method = bld.local_choice("in_method")
    settings = bld.interaction(method, mapping)
    bld.echo_all()
    structural = [Message("ERROR", p.where, p.value, p.expected) for p in inp.problems]
    own = [m for m in bld.msgs if m.level == "ERROR"]
    reported = [r for m in own if (r := parse_ref(m.where)) is not None]
    own_cells = {m.where for m in own}
    unreadable = [r for w in inp.unreadable if (r := parse_ref(w)) is not None]
    case: Case | None = None
    parsed: list[Message] = []
    try:
        case = parse_case(mapping, inp.label)
    except InputError as exc:
        for p in exc.problems:
            msg = translate(p, bld.locs, inp.label)
            if (_inside(msg.where, unreadable) or _contains_reported(msg.where, reported)
                    or msg.where in own_cells):
                continue
            parsed.append(msg)
    seen: set[tuple[str, str, str]] = set()
    errors: list[Message] = []
    for msg in [*structural, *own, *parsed]:
        k = (msg.where, msg.value, msg.text)
        if k not in seen:
            seen.add(k)
            errors.append(msg)
    others = [m for m in bld.msgs if m.level != "ERROR"]
    if case is not None:
        others += [Message("NOTE", "", "", n) for n in case.notes]
        if settings is not None and settings.requested and not errors:
            found = _interaction_messages(case, settings, inp, method or "")
            errors += [m for m in found if m.level == "ERROR"]
            others += [m for m in found if m.level != "ERROR"]
    if errors:
        case = None
    elif case is not None and case.interaction is not None and settings is not None:
        # the design service runs the workbook's whole slab track and its Limits sheet
        case = replace(case, interaction=replace(
            case.interaction, track=settings.slab_track(), limits=settings.check_limits()))
    return Conversion(
        case=case,
        mapping=mapping,
        locations=bld.locs,
        messages=[*errors, *others],
        method=method or sc.METHOD_EUROCODE,
        interaction=settings,
        report=report,
        echo=bld.echo,
    )
