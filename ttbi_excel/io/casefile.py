"""Case files: a human-readable TOML description of one bridge check.

The case file holds what an engineer enters in the Excel template, in SI units except
where a key names its unit (``speed_kmh``, ``line_speed_kmh``, ``loads_kN``)::

    [project]
    name = "Two-span viaduct"

    [bridge]
    spans = [20.0, 20.0]        # m
    EI = 30e9                   # N m², one value or one per span
    mass = 15000                # kg/m, one value or one per span (track included)
    damping = "EN1991-2"        # Table 6.6 lower limit, or a ratio such as 0.01
    material = "prestressed"

    [analysis]
    trains = ["HSLM-A1", "HSLM-A10"]   # or "HSLM-A" for all ten
    speed_kmh = { min = 150, max = 420, step = 2.5 }
    line_speed_kmh = 350
    track = "slab"                     # or "ballasted"

The full list of keys is in ``docs/case-file.md``. :func:`load_case` reads and checks a file
and returns a :class:`Case` holding the solver input; every problem found is reported at
once in one :class:`~ttbi_excel.io.errors.InputError`.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from solver.design.rules import (
    CONCRETE_PRESTRESSED_FROM,
    damping_material,
    hslm_a_number,
    maximum_design_speed,
)
from solver.design.service import DesignCase, InteractionRequest
from solver.eurocode.en1990_a2 import (
    COMFORT_LEVELS,
    FIGURE_A2_3_DEFAULT,
    FigureA23Curve,
    FigureA23Table,
)
from solver.eurocode.en1991_2 import TABLE_6_6, delta_zeta, zeta_table_6_6
from solver.interaction.contact import CONTACT_KINDS, HERTZ_FORMS, ContactLaw
from solver.interaction.irregularity import (
    GERMAN_HIGH,
    GERMAN_LOW,
    TRACK_QUALITIES,
    TrackQuality,
)
from solver.interaction.passage import InteractionSettings
from solver.interaction.study import (
    APPROACH_LENGTH,
    TRACK_SECTION,
    check_track_length,
    default_track_length,
    minimum_track_length,
)
from solver.interaction.track import SlabTrack
from solver.model.bridge import Bridge, Segment, Span, Support
from solver.model.sections import (
    BALLASTED_TRACK_MASS_PER_TRACK,
    SLAB_TRACK_MASS_PER_TRACK,
    BeamSection,
    CompositeBoxSection,
    DirectSection,
    SlabSection,
    TrackMass,
    report_section,
)
from solver.model.trains import Train, hslm_b_for_span, train_names, trains_by_name, user_train
from solver.moving_force.check import EurocodeCheckInput
from solver.moving_force.sweep import SweepSettings
from solver.provenance import Provenance
from solver.units import kmh_to_ms
from ttbi_excel.io.errors import InputError, InputProblem, Problems

DEFAULT_SPEED_MIN_KMH = 144.0
"""Default lowest speed: 40 m/s (EN 1991-2 6.4.6.2, UNVERIFIED – recollection) [km/h]."""

DEFAULT_SPEED_STEP_KMH = 5.0
"""Default speed step [km/h]."""

SECTION_TYPES = ("direct", "slab", "beam", "composite")

_KEYS: dict[str, set[str]] = {
    "": {"project", "bridge", "analysis", "train", "figure_a2_3", "interaction"},
    "interaction": {
        "enabled",
        "train",
        "speed_kmh",
        "qualities",
        "realisations",
        "seed",
        "psd",
        "track_length",
        "step_length",
        "f_cut",
        "contact",
        "hertz",
        "references",
        "workers",
        "pad_stiffness_MN_per_m",
        "refine_contact_loss",
    },
    "project": {"name", "description"},
    "bridge": {
        "spans",
        "EI",
        "mass",
        "damping",
        "material",
        "additional_damping",
        "continuous",
        "element_length",
        "section",
        "sections",
        "segments",
        "supports",
    },
    "analysis": {
        "trains",
        "speed_kmh",
        "line_speed_kmh",
        "track",
        "f_max",
        "n_modes",
        "comfort",
        "alpha",
        "dynamic_factor",
        "points_per_span",
        "refine",
        "acceleration_limit",
        "samples_per_period",
    },
    "supports": {"k_vertical", "k_rotation"},
    "segment": {"span", "length", "EI", "mass"},
    "train": {"name", "positions", "loads", "loads_kN", "coach_length"},
    "figure_a2_3": {"speed_kmh", "L", "L_over_delta", "source", "provisional"},
    "speed_kmh": {"min", "max", "step"},
}

_SECTION_FIELDS: dict[str, set[str]] = {
    "direct": {"EI", "mass", "height"},
    "slab": {"height", "slab_width", "deck_width", "edge_thickness", "E", "density"},
    "beam": {
        "height",
        "n_beams",
        "beam_width",
        "deck_width",
        "deck_thickness",
        "E",
        "density",
    },
    "composite": {
        "height",
        "top_flange_thickness",
        "bottom_flange_thickness",
        "web_thickness",
        "top_flange_width",
        "bottom_flange_width",
        "top_width",
        "deck_width",
        "deck_thickness",
        "E_steel",
        "density_steel",
        "E_concrete",
        "density_concrete",
    },
}
_SECTION_COMMON = {"type", "tracks", "track_mass"}


@dataclass(frozen=True)
class Case:
    """A case read from a file (or a mapping), ready for the solver.

    Attributes
    ----------
    name : str
        Project name.
    source : str
        File name (or a label) used in messages.
    check : EurocodeCheckInput
        The solver input in SI units.
    damping_note : str
        How the damping ratio was obtained.
    section_notes : tuple of str
        EI and mass of each span where they come from a section.
    notes : tuple of str
        Defaults taken and other remarks worth showing to the engineer.
    raw : Mapping
        The parsed file, for the run log.
    interaction : InteractionRequest or None
        The interaction study, when ``[interaction]`` is present and enabled.
    """

    name: str
    source: str
    check: EurocodeCheckInput
    damping_note: str
    section_notes: tuple[str, ...]
    notes: tuple[str, ...]
    raw: Mapping[str, Any]
    interaction: InteractionRequest | None = None

    def design(self) -> DesignCase:
        """The case for the design service (:func:`solver.design.service.run_design`)."""
        return DesignCase(self.name, self.check, self.interaction)


def _is_number(v: object) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


class _Reader:
    def __init__(self, data: Mapping[str, Any], source: str) -> None:
        self.data = data
        self.p = Problems(source)
        self.notes: list[str] = []

    # -- generic helpers -----------------------------------------------------------------
    def unknown_keys(self, table: Mapping[str, Any], allowed: set[str], where: str) -> None:
        for key in table:
            if key not in allowed:
                self.p.add(
                    f"{where} {key}".strip(),
                    f"(unknown key {key!r})",
                    "one of " + ", ".join(sorted(allowed)),
                )

    def table(self, parent: Mapping[str, Any], key: str, where: str) -> dict[str, Any]:
        val = parent.get(key, {})
        if not isinstance(val, dict):
            self.p.add(where, val, "a table")
            return {}
        return val

    def given(self, table: str, key: str) -> object:
        """The value the file gives for ``[table] key`` (None if absent or not a table)."""
        t = self.data.get(table)
        return t.get(key) if isinstance(t, dict) else None

    def number(
        self,
        where: str,
        value: object,
        unit: str,
        lo: float = 0.0,
        hi: float = math.inf,
        lo_open: bool = True,
    ) -> float | None:
        ok = _is_number(value)
        if ok:
            v = float(value)  # type: ignore[arg-type]
            ok = (v > lo if lo_open else v >= lo) and v <= hi
        if not ok:
            rng = f"{'>' if lo_open else '>='} {lo:g}" + (
                f" and <= {hi:g}" if hi < math.inf else ""
            )
            self.p.add(where, value, f"a number {rng} [{unit}]")
            return None
        return float(value)  # type: ignore[arg-type]

    def per_span(
        self, where: str, value: object, n: int, unit: str, lo: float = 0.0
    ) -> list[float] | None:
        if isinstance(value, list):
            if len(value) != n:
                self.p.add(where, value, f"one value or {n} values (one per span) [{unit}]")
                return None
            vals = [self.number(f"{where}[{i}]", v, unit, lo) for i, v in enumerate(value)]
            return (
                None if any(v is None for v in vals) else [float(v) for v in vals if v is not None]
            )
        v = self.number(where, value, unit, lo)
        return None if v is None else [v] * n

    def boolean(self, where: str, value: object, default: bool) -> bool:
        if value is None:
            return default
        if not isinstance(value, bool):
            self.p.add(where, value, "true or false")
            return default
        return value

    def choice(self, where: str, value: object, options: tuple[str, ...], default: str) -> str:
        if value is None:
            return default
        if not isinstance(value, str) or value.strip().lower() not in options:
            self.p.add(where, value, "one of " + ", ".join(repr(o) for o in options))
            return default
        return value.strip().lower()

    # -- sections ------------------------------------------------------------------------
    def section(
        self, where: str, sec: object, track_type: str
    ) -> tuple[float, float, str, str] | None:
        """EI [N m²], mass [kg/m], description and the concrete/steel kind of one section."""
        if not isinstance(sec, dict):
            self.p.add(where, sec, "a table with at least 'type'")
            return None
        kind = sec.get("type")
        if kind not in SECTION_TYPES:
            self.p.add(f"{where} type", kind, "one of " + ", ".join(repr(t) for t in SECTION_TYPES))
            return None
        self.unknown_keys(sec, _SECTION_FIELDS[kind] | _SECTION_COMMON, where)
        tracks = sec.get("tracks", 2)
        if isinstance(tracks, bool) or tracks not in (1, 2):
            self.p.add(f"{where} tracks", tracks, "1 or 2 (tracks on the section)")
            return None
        default_track = (
            BALLASTED_TRACK_MASS_PER_TRACK
            if track_type == "ballasted"
            else SLAB_TRACK_MASS_PER_TRACK
        )
        tm_val = sec.get("track_mass", default_track)
        tm = self.number(f"{where} track_mass", tm_val, "kg/m per track", 0.0, lo_open=False)
        if tm is None:
            return None
        fields = {k: v for k, v in sec.items() if k not in _SECTION_COMMON}
        for k, v in fields.items():
            if k in _SECTION_FIELDS[kind] and not _is_number(v):
                self.p.add(f"{where} {k}", v, "a number (SI units, see docs/case-file.md)")
                return None
        try:
            if kind == "direct":
                if "EI" not in fields or "mass" not in fields:
                    self.p.add(where, sec, "'EI' [N m²] and 'mass' [kg/m] for type 'direct'")
                    return None
                section: Any = DirectSection(
                    EI=float(fields["EI"]),
                    mass=float(fields["mass"]),
                    track=TrackMass(tm, tracks) if "track_mass" in sec else None,
                    height=fields.get("height"),
                )
            else:
                if "height" not in fields:
                    self.p.add(where, sec, f"'height' [m] for type {kind!r}")
                    return None
                base = report_section(kind, float(fields["height"]), tracks)
                cls = {"slab": SlabSection, "beam": BeamSection, "composite": CompositeBoxSection}[
                    kind
                ]
                args = {f: getattr(base, f) for f in base.__dataclass_fields__}
                args.update(
                    {k: (int(v) if k == "n_beams" else float(v)) for k, v in fields.items()}
                )
                args["track"] = TrackMass(tm, tracks)
                section = cls(**args)
            props = section.properties()
        except ValueError as exc:
            self.p.add(where, sec, str(exc))
            return None
        material = "composite" if kind == "composite" else "concrete"
        desc = (
            f"{kind} section: EI = {props.EI:.4g} N m², mass = {props.mass:.1f} kg/m "
            f"(structure {props.mass_structure:.1f} + track {props.mass_track:.1f})"
        )
        return props.EI, props.mass, desc, material

    # -- bridge --------------------------------------------------------------------------
    def bridge(self, track_type: str) -> Bridge | None:
        b = self.table(self.data, "bridge", "[bridge]")
        self.unknown_keys(b, _KEYS["bridge"], "[bridge]")
        spans_v = b.get("spans")
        if not isinstance(spans_v, list) or not spans_v:
            self.p.add("[bridge] spans", spans_v, "a list of one or more span lengths [m]")
            return None
        spans = [self.number(f"[bridge] spans[{i}]", v, "m") for i, v in enumerate(spans_v)]
        if any(s is None for s in spans):
            return None
        L = [float(s) for s in spans if s is not None]
        n = len(L)
        # stiffness and mass: direct values or sections
        EI: list[float] | None = None
        mass: list[float] | None = None
        self.section_notes: list[str] = []
        kinds: list[str] = []
        if "section" in b or "sections" in b:
            if "EI" in b or "mass" in b:
                self.p.add("[bridge]", "(EI/mass and section)", "either EI and mass, or section(s)")
            secs = b.get("sections") if "sections" in b else [b.get("section")] * n
            if not isinstance(secs, list) or len(secs) != n:
                self.p.add("[bridge] sections", secs, f"{n} section tables (one per span)")
                return None
            EI, mass = [], []
            for i, sec in enumerate(secs):
                where = f"[bridge] sections[{i}]" if "sections" in b else "[bridge] section"
                got = self.section(where, sec, track_type)
                if got is None:
                    return None
                EI.append(got[0])
                mass.append(got[1])
                self.section_notes.append(f"span {i + 1}: {got[2]}")
                kinds.append(got[3])
        else:
            EI = self.per_span("[bridge] EI", b.get("EI"), n, "N m²")
            mass = self.per_span("[bridge] mass", b.get("mass"), n, "kg/m")
        if EI is None or mass is None:
            return None
        span_objs = [Span.uniform(L[i], EI[i], mass[i]) for i in range(n)]
        # piecewise segments
        segs = b.get("segments", [])
        if not isinstance(segs, list):
            self.p.add("[bridge] segments", segs, "a list of tables {span, length, EI, mass}")
            segs = []
        by_span: dict[int, list[Segment]] = {}
        for j, seg in enumerate(segs):
            where = f"[bridge] segments[{j}]"
            if not isinstance(seg, dict):
                self.p.add(where, seg, "a table {span, length, EI, mass}")
                continue
            self.unknown_keys(seg, _KEYS["segment"], where)
            k = seg.get("span")
            if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= n:
                self.p.add(f"{where} span", k, f"a span number 1..{n}")
                continue
            vals = [
                self.number(f"{where} {f}", seg.get(f), u)
                for f, u in (("length", "m"), ("EI", "N m²"), ("mass", "kg/m"))
            ]
            if all(v is not None for v in vals):
                by_span.setdefault(k, []).append(
                    Segment(*(float(v) for v in vals if v is not None))
                )
        for k, lst in by_span.items():
            total = sum(s.length for s in lst)
            if abs(total - L[k - 1]) > 1e-6 * L[k - 1]:
                self.p.add(
                    f"[bridge] segments of span {k}",
                    f"(lengths summing to {total:g} m)",
                    f"segment lengths summing to the span length {L[k - 1]:g} m",
                )
            else:
                span_objs[k - 1] = Span(tuple(lst))
        # supports
        sup = self.table(b, "supports", "[bridge] supports")
        self.unknown_keys(sup, _KEYS["supports"], "[bridge] supports")
        kv = self.support_list(
            "[bridge] supports k_vertical", sup.get("k_vertical"), n + 1, math.inf
        )
        kr = self.support_list("[bridge] supports k_rotation", sup.get("k_rotation"), n + 1, 0.0)
        supports = tuple(Support(a, c) for a, c in zip(kv, kr, strict=True))
        # damping
        continuous = self.boolean("[bridge] continuous", b.get("continuous"), True)
        zeta = self.damping(b, L, kinds)
        el = b.get("element_length", 1.0)
        el_v = self.number("[bridge] element_length", el, "m")
        if zeta is None or el_v is None:
            return None
        try:
            return Bridge(
                tuple(span_objs),
                zeta,
                continuous=continuous,
                supports=supports,
                element_length=el_v,
                name=str(self.data.get("project", {}).get("name", "")),
            )
        except ValueError as exc:
            self.p.add("[bridge]", "(bridge)", str(exc))
            return None

    def support_list(self, where: str, value: object, n: int, default: float) -> list[float]:
        if value is None:
            return [default] * n
        items = value if isinstance(value, list) else [value] * n
        if len(items) != n:
            self.p.add(where, value, f"one value or {n} values (one per support, left to right)")
            return [default] * n
        out = []
        for i, v in enumerate(items):
            if isinstance(v, str) and v.strip().lower() in ("rigid", "inf", "clamped"):
                out.append(math.inf)
            elif _is_number(v) and float(v) >= 0 and not (default == math.inf and float(v) == 0):
                out.append(float(v))
            else:
                kind = "N/m" if default == math.inf else "N m/rad"
                self.p.add(f"{where}[{i}]", v, f"a stiffness >= 0 [{kind}] or 'rigid'")
                out.append(default)
        return out

    def damping(self, b: Mapping[str, Any], L: list[float], kinds: list[str]) -> float | None:
        d = b.get("damping", "EN1991-2")
        extra = self.boolean("[bridge] additional_damping", b.get("additional_damping"), False)
        if _is_number(d):
            z = float(d)
            if not 0 <= z < 0.2:
                self.p.add(
                    "[bridge] damping", d, "a damping ratio in [0, 0.2) (0.01 = 1 %), or 'EN1991-2'"
                )
                return None
            self.damping_note = f"damping ratio {z:.4g} (user value)"
            if extra:
                dz = delta_zeta(max(L))
                self.damping_note += f" + Δζ {dz * 100:.3f} % (EN 1991-2 Figure 6.15)"
                z += dz
            return z
        if not (isinstance(d, str) and d.replace("-", "").replace(" ", "").upper() == "EN19912"):
            self.p.add(
                "[bridge] damping", d, "'EN1991-2' (Table 6.6 lower limit) or a ratio such as 0.01"
            )
            return None
        Lmax = max(L)
        material = b.get("material")
        if material is None:
            if kinds and all(k == "composite" for k in kinds):
                material = "composite"
            elif kinds and all(k == "concrete" for k in kinds):
                material = damping_material(False, Lmax)
                self.notes.append(
                    f"damping: concrete taken as {material} (spans > "
                    f"{CONCRETE_PRESTRESSED_FROM:g} m prestressed, as in the KTH report); set "
                    "[bridge] material to choose"
                )
            else:
                self.p.add(
                    "[bridge] material",
                    None,
                    "one of 'steel', 'composite', 'prestressed', 'reinforced', 'filler beam' "
                    "with damping = 'EN1991-2'",
                )
                return None
        try:
            z = zeta_table_6_6(str(material), Lmax, TABLE_6_6)
        except ValueError as exc:
            self.p.add("[bridge] material", material, str(exc))
            return None
        self.damping_note = (
            f"EN 1991-2 Table 6.6 lower limit, {material}, L = {Lmax:g} m (longest span): "
            f"{z * 100:.3f} %"
        )
        if extra:
            dz = delta_zeta(Lmax)
            z += dz
            self.damping_note += f" + Δζ {dz * 100:.3f} % (EN 1991-2 Figure 6.15)"
        return z

    # -- trains --------------------------------------------------------------------------
    def user_trains(self) -> dict[str, Train]:
        out: dict[str, Train] = {}
        items = self.data.get("train", [])
        if not isinstance(items, list):
            self.p.add("[[train]]", items, "an array of tables [[train]]")
            return out
        for j, t in enumerate(items):
            where = f"[[train]] #{j + 1}"
            if not isinstance(t, dict):
                self.p.add(where, t, "a table")
                continue
            self.unknown_keys(t, _KEYS["train"], where)
            name = t.get("name")
            if not isinstance(name, str) or not name.strip():
                self.p.add(f"{where} name", name, "a non-empty name")
                continue
            pos = t.get("positions")
            if "loads_kN" in t:
                loads_raw, scale, unit = t.get("loads_kN"), 1e3, "kN"
            else:
                loads_raw, scale, unit = t.get("loads"), 1.0, "N"
            if not isinstance(pos, list) or not pos or not all(_is_number(v) for v in pos):
                self.p.add(f"{where} positions", pos, "a list of axle positions [m]")
                continue
            if (
                not isinstance(loads_raw, list)
                or len(loads_raw) != len(pos)
                or not all(_is_number(v) and v > 0 for v in loads_raw)
            ):
                self.p.add(
                    f"{where} loads{'_kN' if unit == 'kN' else ''}",
                    loads_raw,
                    f"{len(pos)} positive axle loads [{unit}] (one per position)",
                )
                continue
            cl = t.get("coach_length")
            try:
                out[name] = user_train(
                    name,
                    [float(v) for v in pos],
                    [float(v) * scale for v in loads_raw],
                    coach_length=None if cl is None else float(cl),
                )
            except (ValueError, TypeError) as exc:
                self.p.add(where, "(train)", str(exc))
        return out

    def trains(self, spans: list[float] | None) -> tuple[Train, ...]:
        a = self.data.get("analysis", {})
        names = a.get("trains", ["HSLM-A"])
        if isinstance(names, str):
            names = [names]
        user = self.user_trains()
        if not isinstance(names, list) or not names:
            self.p.add("[analysis] trains", names, "a list of train names")
            return ()
        out: list[Train] = []
        valid = list(dict.fromkeys([*train_names(), "HSLM-A", "HSLM-B", *user]))
        for i, nm in enumerate(names):
            where = f"[analysis] trains[{i}]"
            if not isinstance(nm, str):
                self.p.add(where, nm, "a train name: " + ", ".join(valid))
                continue
            if nm in user:
                out.append(user[nm])
                continue
            if nm.replace("-", "").replace(" ", "").upper() == "HSLMB":
                if spans is None or len(spans) != 1:
                    self.p.add(where, nm, "HSLM-B only on a single simply supported span")
                    continue
                try:
                    out.append(hslm_b_for_span(spans[0]))
                    self.notes.append(
                        "HSLM-B: N(L) and d(L) are a placeholder, not EN 1991-2 Figure 6.14"
                    )
                except ValueError as exc:
                    self.p.add(where, nm, str(exc))
                continue
            try:
                out.extend(trains_by_name(nm))
            except ValueError:
                self.p.add(where, nm, "a train name: " + ", ".join(valid))
        seen: set[str] = set()
        unique = []
        for t in out:
            if t.name not in seen:
                seen.add(t.name)
                unique.append(t)
        return tuple(unique)

    # -- analysis ------------------------------------------------------------------------
    def speeds(self, a: Mapping[str, Any]) -> tuple[list[float], float] | None:
        """Speeds [km/h] and the line speed [km/h]."""
        sp = a.get("speed_kmh", {})
        line = a.get("line_speed_kmh")
        line_v = None if line is None else self.number("[analysis] line_speed_kmh", line, "km/h")
        if line is not None and line_v is None:
            return None
        if isinstance(sp, list):
            vals = [self.number(f"[analysis] speed_kmh[{i}]", v, "km/h") for i, v in enumerate(sp)]
            if not vals:
                self.p.add("[analysis] speed_kmh", sp, "one or more speeds [km/h]")
                return None
            if any(v is None for v in vals):
                return None
            speeds = sorted({float(v) for v in vals if v is not None})
        elif isinstance(sp, dict):
            self.unknown_keys(sp, _KEYS["speed_kmh"], "[analysis] speed_kmh")
            lo = self.number(
                "[analysis] speed_kmh min", sp.get("min", DEFAULT_SPEED_MIN_KMH), "km/h"
            )
            default_max = None if line_v is None else maximum_design_speed(line_v)
            hi_raw = sp.get("max", default_max)
            if hi_raw is None:
                self.p.add(
                    "[analysis] speed_kmh max",
                    None,
                    "a maximum speed [km/h], or line_speed_kmh (then max = 1.2 × line speed)",
                )
                return None
            hi = self.number("[analysis] speed_kmh max", hi_raw, "km/h")
            step = self.number(
                "[analysis] speed_kmh step", sp.get("step", DEFAULT_SPEED_STEP_KMH), "km/h"
            )
            if lo is None or hi is None or step is None:
                return None
            if hi < lo:
                self.p.add(
                    "[analysis] speed_kmh",
                    f"(min = {lo:g}, max = {hi:g})",
                    "max >= min (the speed range is upside down or empty)",
                )
                return None
            n = math.floor((hi - lo) / step + 1e-9)
            speeds = [lo + i * step for i in range(n + 1)]
            if hi - speeds[-1] > 1e-9 * max(hi, 1.0):
                speeds.append(hi)
            if "max" not in sp:
                self.notes.append(f"speed range up to 1.2 × line speed = {hi:g} km/h")
        else:
            self.p.add("[analysis] speed_kmh", sp, "a table {min, max, step} or a list [km/h]")
            return None
        if line_v is None:
            line_v = max(speeds) / 1.2
            self.notes.append(f"line speed not given: taken as max speed / 1.2 = {line_v:.1f} km/h")
        return speeds, line_v

    def interaction(self) -> InteractionRequest | None:
        """The ``[interaction]`` section (None when absent or ``enabled = false``)."""
        if "interaction" not in self.data:
            return None
        w = "[interaction]"
        t = self.table(self.data, "interaction", w)
        self.unknown_keys(t, _KEYS["interaction"], w)
        if not self.boolean(f"{w} enabled", t.get("enabled"), True):
            return None
        train_raw = t.get("train", "critical")
        train: int | None = None
        if isinstance(train_raw, str) and train_raw.strip().lower() == "critical":
            train = None
        elif isinstance(train_raw, str) and hslm_a_number(train_raw) is not None:
            train = hslm_a_number(train_raw)
        else:
            self.p.add(f"{w} train", train_raw, "'critical' or 'HSLM-A1' … 'HSLM-A10'")
        sp = t.get("speed_kmh", {"min": 148.0, "max": 400.0, "step": 5.04})
        speeds: list[float] = []
        if isinstance(sp, list):
            for i, v in enumerate(sp):
                x = self.number(f"{w} speed_kmh[{i}]", v, "km/h")
                if x is not None:
                    speeds.append(x)
            if not sp:
                self.p.add(f"{w} speed_kmh", sp, "one or more speeds [km/h]")
        elif isinstance(sp, dict):
            self.unknown_keys(sp, _KEYS["speed_kmh"], f"{w} speed_kmh")
            lo = self.number(f"{w} speed_kmh min", sp.get("min", 148.0), "km/h")
            hi = self.number(f"{w} speed_kmh max", sp.get("max", 400.0), "km/h")
            step = self.number(f"{w} speed_kmh step", sp.get("step", 5.04), "km/h")
            if lo is not None and hi is not None and step is not None:
                if hi < lo:
                    self.p.add(
                        f"{w} speed_kmh",
                        f"(min = {lo:g}, max = {hi:g})",
                        "max >= min (the speed range is upside down or empty)",
                    )
                else:
                    n = math.floor((hi - lo) / step + 1e-9)
                    speeds = [lo + i * step for i in range(n + 1)]
                    if hi - speeds[-1] > 1e-6:
                        speeds.append(hi)
        else:
            self.p.add(f"{w} speed_kmh", sp, "a table {min, max, step} or a list [km/h]")
        qual_raw = t.get("qualities", ["lower"])
        qualities: list[TrackQuality] = []
        if not isinstance(qual_raw, list) or not qual_raw:
            self.p.add(f"{w} qualities", qual_raw, "a list of 'lower' and/or 'higher'")
        else:
            for i, q in enumerate(qual_raw):
                if isinstance(q, str) and q.strip().lower() in TRACK_QUALITIES:
                    qualities.append(TRACK_QUALITIES[q.strip().lower()])
                else:
                    self.p.add(f"{w} qualities[{i}]", q, "'lower' or 'higher'")
        n_real = t.get("realisations", 24)
        if isinstance(n_real, bool) or not isinstance(n_real, int) or not 1 <= n_real <= 1000:
            self.p.add(f"{w} realisations", n_real, "an integer 1..1000")
            n_real = 24
        seed = t.get("seed", 2017)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            self.p.add(f"{w} seed", seed, "an integer >= 0")
            seed = 2017
        workers = t.get("workers", 0)
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 0:
            self.p.add(f"{w} workers", workers, "an integer >= 0 (0 = all cores)")
            workers = 0
        psd_name = self.choice(f"{w} psd", t.get("psd"), ("low", "high"), "low")
        length = self.number(f"{w} track_length", t.get("track_length", TRACK_SECTION), "m")
        step_l = self.number(f"{w} step_length", t.get("step_length", 0.0375), "m", 0.0, 0.6)
        f_cut = self.number(f"{w} f_cut", t.get("f_cut", 400.0), "Hz", 20.0)
        kp = self.number(
            f"{w} pad_stiffness_MN_per_m", t.get("pad_stiffness_MN_per_m", 45.0), "MN/m"
        )
        contact = self.choice(f"{w} contact", t.get("contact"), CONTACT_KINDS, "hertz")
        hertz = self.choice(f"{w} hertz", t.get("hertz"), HERTZ_FORMS, "classical")
        refs = self.boolean(f"{w} references", t.get("references"), True)
        refine = self.boolean(f"{w} refine_contact_loss", t.get("refine_contact_loss"), False)
        if length is None or step_l is None or f_cut is None or kp is None or self.p.items:
            return None  # the problems are reported; the request is not built from them
        return InteractionRequest(
            train=train,
            speeds=tuple(kmh_to_ms(v) for v in speeds),
            qualities=tuple(qualities),
            n_realisations=n_real,
            seed=seed,
            psd=GERMAN_LOW if psd_name == "low" else GERMAN_HIGH,
            track_length=length,
            settings=InteractionSettings(
                step_length=step_l,
                f_cut=f_cut,
                contact=ContactLaw(contact, hertz=hertz),
                refine_contact_loss=refine,
            ),
            references=refs,
            workers=workers,
            track=SlabTrack(pad_stiffness=kp * 1e6),
        )

    def _fit_track(self, inter: InteractionRequest, bridge: Bridge) -> InteractionRequest:
        """The modelled track: the report's section (400 m, 500 m for three or more spans)
        holding the bridge and 150 m of approach on each side (report 3.1.3,
        :func:`solver.interaction.study.default_track_length`) unless given; a given length
        that is too short is a problem."""
        given = self.given("interaction", "track_length")
        if given is None:
            length = default_track_length(bridge)
            if length != inter.track_length:
                self.notes.append(
                    f"[interaction] track_length: {length:g} m (the report's section, holding "
                    f"the {bridge.length:g} m bridge and {APPROACH_LENGTH:g} m of approach "
                    "track on each side)"
                )
            return dataclasses.replace(inter, track_length=length)
        try:
            length = TRACK_SECTION if inter.track_length is None else inter.track_length
            check_track_length(bridge, length, "[interaction] track_length")
        except ValueError:
            need = minimum_track_length(bridge)
            self.p.add(
                "[interaction] track_length",
                given,
                f"at least the bridge length + 2 × {APPROACH_LENGTH:g} m of approach track = "
                f"{need:g} [m]",
            )
        return inter

    def figure_a23(self) -> FigureA23Table:
        items = self.data.get("figure_a2_3")
        if items is None:
            return FIGURE_A2_3_DEFAULT
        if not isinstance(items, list) or not items:
            self.p.add("[[figure_a2_3]]", items, "an array of tables {speed_kmh, L, L_over_delta}")
            return FIGURE_A2_3_DEFAULT
        curves = []
        for j, c in enumerate(items):
            where = f"[[figure_a2_3]] #{j + 1}"
            if not isinstance(c, dict):
                self.p.add(where, c, "a table {speed_kmh, L, L_over_delta}")
                continue
            self.unknown_keys(c, _KEYS["figure_a2_3"], where)
            v = self.number(f"{where} speed_kmh", c.get("speed_kmh"), "km/h")
            try:
                curves.append(
                    FigureA23Curve(
                        V=kmh_to_ms(v if v is not None else float("nan")),
                        L=np.asarray(c.get("L"), dtype=float),
                        l_over_delta=np.asarray(c.get("L_over_delta"), dtype=float),
                        provenance=Provenance(
                            status="user data",
                            source=str(c.get("source", "case file")),
                            clause="EN 1990 A2.4.4.3.2, Figure A2.3",
                        ),
                        provisional=bool(c.get("provisional", False)),
                    )
                )
            except (ValueError, TypeError) as exc:
                self.p.add(where, "(curve)", str(exc))
        try:
            return FigureA23Table(tuple(sorted(curves, key=lambda c: c.V)))
        except ValueError as exc:
            self.p.add("[[figure_a2_3]]", "(table)", str(exc))
            return FIGURE_A2_3_DEFAULT

    def read(self) -> Case:
        self.unknown_keys(self.data, _KEYS[""], "")
        proj = self.table(self.data, "project", "[project]")
        self.unknown_keys(proj, _KEYS["project"], "[project]")
        a = self.table(self.data, "analysis", "[analysis]")
        self.unknown_keys(a, _KEYS["analysis"], "[analysis]")
        self.damping_note = ""
        self.section_notes = []
        track = self.choice("[analysis] track", a.get("track"), ("slab", "ballasted"), "slab")
        bridge = self.bridge(track)
        trains = self.trains(None if bridge is None else bridge.span_lengths.tolist())
        sp = self.speeds(a)
        comfort = self.choice(
            "[analysis] comfort", a.get("comfort"), tuple(COMFORT_LEVELS), "very good"
        )
        dyn = a.get("dynamic_factor", "Phi3")
        if dyn not in ("Phi2", "Phi3"):
            self.p.add("[analysis] dynamic_factor", dyn, "'Phi2' (carefully maintained) or 'Phi3'")
        f_max = a.get("f_max")
        f_max_v = None if f_max is None else self.number("[analysis] f_max", f_max, "Hz")
        n_modes = a.get("n_modes")
        if n_modes is not None and (
            isinstance(n_modes, bool) or not isinstance(n_modes, int) or n_modes < 1
        ):
            self.p.add("[analysis] n_modes", n_modes, "an integer >= 1")
            n_modes = None
        alpha = self.number("[analysis] alpha", a.get("alpha", 1.0), "-")
        pps = a.get("points_per_span", 10)
        if isinstance(pps, bool) or not isinstance(pps, int) or not 2 <= pps <= 200:
            self.p.add("[analysis] points_per_span", pps, "an integer 2..200 (intervals per span)")
            pps = 10
        refine = self.boolean("[analysis] refine", a.get("refine"), True)
        acc = a.get("acceleration_limit")
        acc_v = None if acc is None else self.number("[analysis] acceleration_limit", acc, "m/s²")
        spp = self.number(
            "[analysis] samples_per_period",
            a.get("samples_per_period", SweepSettings().samples_per_period),
            "-",
            4.0,
            lo_open=False,
        )
        fig = self.figure_a23()
        inter = self.interaction()
        if inter is not None and bridge is not None:
            inter = self._fit_track(inter, bridge)
        self.p.raise_if_any()
        if bridge is None or sp is None or alpha is None or spp is None or not trains:
            # every path that leaves one of these unset has recorded a problem
            raise InputError(self.p.source, self.p.items)
        speeds_kmh, line_kmh = sp
        check = EurocodeCheckInput(
            bridge=bridge,
            trains=trains,
            speeds=tuple(kmh_to_ms(v) for v in speeds_kmh),
            line_speed=kmh_to_ms(line_kmh),
            track=track,  # type: ignore[arg-type]
            comfort_level=comfort,
            f_max=f_max_v,
            n_modes=n_modes,
            alpha=alpha,
            dynamic_factor=dyn,
            points_per_span=pps,
            refine=refine,
            acceleration_limit=acc_v,
            figure_a23=fig,
            settings=SweepSettings(samples_per_period=spp),
        )
        return Case(
            name=str(proj.get("name", "") or Path(self.p.source).stem),
            source=self.p.source,
            check=check,
            damping_note=self.damping_note,
            section_notes=tuple(self.section_notes),
            notes=tuple(self.notes),
            raw=self.data,
            interaction=inter,
        )


def parse_case(data: Mapping[str, Any], source: str = "case") -> Case:
    """Check a parsed case mapping and build the solver input.

    Raises
    ------
    InputError
        With every problem found (field, value, expectation).
    """
    return _Reader(data, source).read()


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML input file; an unreadable file or bad syntax is an :class:`InputError`."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(
            str(p), [InputProblem(str(p), "(file)", f"a readable file ({exc.strerror})")]
        ) from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(
            str(p), [InputProblem(str(p), "(TOML syntax)", f"valid TOML: {exc}")]
        ) from None


def load_case(path: str | Path) -> Case:
    """Read and check a TOML case file.

    Raises
    ------
    InputError
        If the file cannot be read or parsed, or holds invalid input (all problems listed).
    """
    return parse_case(read_toml(path), Path(path).name)
